// The OmniAD loads of model.md ("Loads"), at one state of the body:
//   u = wind - v (world),  u_b = R(q)^T u,  s = |u_b|,  d = u_b / s
//   f_b = 1/2 rho s^2 c_F(d),  f = R(q) f_b (world),   tau_b = 1/2 rho s^2 c_T(d) (body)
//   where s < 1e-9: f = tau_b = 0 (the field is not evaluated)
//   rotational drag, body axis i: tau_rot,i = -1/2 rho |omega| c_rot,i omega_i
// The torque returned (and written to the trajectory) is the whole aerodynamic torque
// tau_b + tau_rot, body frame. The direction returned where s < 1e-9 is the one the air
// takes once a body at rest starts to fall, R(q)^T (-g / |g|), or 0 without gravity.
#pragma once

#include "sim/coefficient_fields.h"
#include "sim/rigid_body.h"

namespace hedgehog {

constexpr double kMinAirSpeed = 1e-9;  // m/s: below it the aerodynamic loads are 0

struct Loads {
  Vec3 force = Vec3::Zero();      // aerodynamic force, world frame
  Vec3 torque = Vec3::Zero();     // tau_b + tau_rot, body frame
  Vec3 direction = Vec3::Zero();  // d, body frame
};

// r = R(q) (passed in because the caller needs it too).
Loads aerodynamic_loads(const BodyParams& body, const State& y, const Mat3& r,
                        CoefficientFields& fields);

}  // namespace hedgehog

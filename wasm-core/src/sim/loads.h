// The aerodynamic loads of model.md ("Loads" and "Beyond OmniAD"), at time t and one state
// of the body:
//   w = w(t, x) (gust.h; the steady wind where there are no gusts), u = w - v (world),
//   u_b = R(q)^T u,  s = |u_b|,  d = u_b / s
//   f_b = 1/2 rho s^2 c_F(d),   tau_b = 1/2 rho s^2 c_T(d) (body)
//   where s < 1e-9: f_b = tau_b = 0 (the field is not evaluated)
//   rotational lift, body frame: f_R = 1/2 rho (c_R o omega) x V with V = -u_b (the body's
//     velocity relative to the air), added to f_b (only where c_R != 0, so that c_R = 0 is
//     today's model bit for bit);  f = R(q) (f_b + f_R) (world)
//   the rotational lift acts at its aerodynamic centre (APW's circulation of rotation is a
//     bound vortex; like a wing's lift it acts a quarter chord up from the centre, the
//     centre of pressure of the per-face model at small incidence): per body axis i,
//     r_i = -k_i (d . c_i) c_i with k_i = air.rotationalLiftArm (a quarter of the mean chord
//     across axis i) and c_i = e_i x n / |e_i x n| the chord direction (n the plate normal:
//     the principal axis of the largest moment of inertia), so that the arm is k_i when the
//     air streams along the chord and 0 broadside (e(alpha) = 0.25 cos alpha of the faces);
//     tau_b += sum_i r_i x f_R,i (only where k != 0: k = 0 is the centred lift bit for bit)
//   rotational drag, body axis i: tau_rot,i = -1/2 rho |omega| c_rot,i omega_i
//   the rotation coupling of the surface panels (surface_loads.h), added to f_b and tau_b
//     (only where the body has panels)
// The torque returned (and written to the trajectory) is the whole aerodynamic torque
// tau_b + tau_rot, body frame. The direction returned where s < 1e-9 is the one the air
// takes once a body at rest starts to fall, R(q)^T (-g / |g|), or 0 without gravity.
#pragma once

#include "sim/coefficient_fields.h"
#include "sim/rigid_body.h"

namespace hedgehog {

constexpr double kMinAirSpeed = 1e-9;  // m/s: below it the aerodynamic loads are 0

struct Loads {
  Vec3 force = Vec3::Zero();      // aerodynamic force f, world frame
  Vec3 torque = Vec3::Zero();     // tau_b + tau_rot, body frame
  Vec3 direction = Vec3::Zero();  // d, body frame
  // What the added-mass equations need besides the loads:
  Vec3 force_body = Vec3::Zero();  // f_b + f_R, body frame
  Vec3 air_body = Vec3::Zero();    // u_b = -V, body frame
  Vec3 wind_rate = Vec3::Zero();   // dw/dt along the motion, world
};

// r = R(q) (passed in because the caller needs it too); t in s since the first frame.
// world_force false leaves force at 0 (the added-mass equations use force_body only).
Loads aerodynamic_loads(const BodyParams& body, double t, const State& y, const Mat3& r,
                        CoefficientFields& fields, bool world_force = true);

}  // namespace hedgehog

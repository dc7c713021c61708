// Aerodynamic force and torque on the body (the maths is in loads.h).
#include "sim/loads.h"

#include <cmath>

namespace hedgehog {

Loads aerodynamic_loads(const BodyParams& body, double t, const State& y, const Mat3& r,
                        CoefficientFields& fields, bool world_force) {
  Loads out;
  Vec3 wind = body.wind;
  if (body.gust.gusty()) {
    const WindSample w = body.gust.at(t, y.x, y.v);
    wind = w.wind;
    out.wind_rate = w.rate;
  }
  const Vec3 ub = r.transpose() * (wind - y.v);
  out.air_body = ub;
  const double s = ub.norm();
  if (s >= kMinAirSpeed) {
    out.direction = ub * (1 / s);
    double c[6];
    fields.eval(out.direction, c);
    const double q = 0.5 * body.density * s * s;
    out.force_body = q * Vec3(c[0], c[1], c[2]);
    out.torque = q * Vec3(c[3], c[4], c[5]);
  } else {
    const double g = body.gravity.norm();
    if (g > 0) out.direction = r.transpose() * (-body.gravity / g);
  }
  if (!body.rotational_lift.isZero(0)) {  // f_R = 1/2 rho (c_R o omega) x V, V = -u_b
    const double q = 0.5 * body.density;
    out.force_body -= q * body.rotational_lift.cwiseProduct(y.w).cross(ub);
    // Each axis's lift at its aerodynamic centre r_i = -k_i (d . c_i) c_i (up the chord c_i):
    // tau = sum_i r_i x f_R,i, f_R,i = -q c_R,i omega_i (e_i x u_b); with d = u_b / s,
    // r_i x f_R,i = q c_R,i omega_i k_i (u_b . c_i) / s  c_i x (e_i x u_b).
    if (body.lift_arm && s >= kMinAirSpeed) {
      for (int i = 0; i < 3; ++i) {
        const double k = body.rotational_lift_arm[i] * body.rotational_lift[i] * y.w[i];
        if (k == 0) continue;
        const Vec3 c = body.lift_chords.col(i);
        const Vec3 lift_dir = Mat3::Identity().col(i).cross(ub);  // e_i x u_b
        out.torque += (q * k * ub.dot(c) / s) * c.cross(lift_dir);
      }
    }
  }
  if (body.surface.on())
    add_surface_coupling(body.surface, body.density, ub, y.w, out.force_body, out.torque);
  if (world_force) out.force = r * out.force_body;
  const double spin = y.w.norm();
  out.torque -= (0.5 * body.density * spin) * body.rotational_drag.cwiseProduct(y.w);
  return out;
}

}  // namespace hedgehog

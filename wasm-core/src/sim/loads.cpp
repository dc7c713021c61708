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
  if (!body.rotational_lift.isZero(0))  // f_R = 1/2 rho (c_R o omega) x V, V = -u_b
    out.force_body -= (0.5 * body.density) * body.rotational_lift.cwiseProduct(y.w).cross(ub);
  if (body.surface.on())
    add_surface_coupling(body.surface, body.density, ub, y.w, out.force_body, out.torque);
  if (world_force) out.force = r * out.force_body;
  const double spin = y.w.norm();
  out.torque -= (0.5 * body.density * spin) * body.rotational_drag.cwiseProduct(y.w);
  return out;
}

}  // namespace hedgehog

// Aerodynamic force and torque on the body (the maths is in loads.h).
#include "sim/loads.h"

#include <cmath>

namespace hedgehog {

Loads aerodynamic_loads(const BodyParams& body, const State& y, const Mat3& r,
                        CoefficientFields& fields) {
  Loads out;
  const Vec3 ub = r.transpose() * (body.wind - y.v);
  const double s = ub.norm();
  if (s >= kMinAirSpeed) {
    out.direction = ub * (1 / s);
    double c[6];
    fields.eval(out.direction, c);
    const double q = 0.5 * body.density * s * s;
    out.force = r * (q * Vec3(c[0], c[1], c[2]));
    out.torque = q * Vec3(c[3], c[4], c[5]);
  } else {
    const double g = body.gravity.norm();
    if (g > 0) out.direction = r.transpose() * (-body.gravity / g);
  }
  const double spin = y.w.norm();
  out.torque -= (0.5 * body.density * spin) * body.rotational_drag.cwiseProduct(y.w);
  return out;
}

}  // namespace hedgehog

// Rigid-body equations of motion and the RK4 step (the maths is in dynamics.h).
#include "sim/dynamics.h"

namespace hedgehog {

State state_rate(const BodyParams& body, const State& y, CoefficientFields& fields,
                 Loads* loads) {
  const Mat3 r = rotation_matrix(y.q);
  const Loads l = aerodynamic_loads(body, y, r, fields);
  State dy;
  dy.x = y.v;
  dy.v = body.gravity + l.force / body.mass;
  dy.q = quat_rate(y.q, y.w);
  dy.w = body.inertia_inv * (l.torque - y.w.cross(body.inertia * y.w));
  if (loads) *loads = l;
  return dy;
}

State rk4_step(const BodyParams& body, const State& y, const State& k1, double h,
               CoefficientFields& fields) {
  const State k2 = state_rate(body, add_scaled(y, 0.5 * h, k1), fields);
  const State k3 = state_rate(body, add_scaled(y, 0.5 * h, k2), fields);
  const State k4 = state_rate(body, add_scaled(y, h, k3), fields);
  State out;
  const double w = h / 6;
  out.x = y.x + w * (k1.x + 2 * (k2.x + k3.x) + k4.x);
  out.v = y.v + w * (k1.v + 2 * (k2.v + k3.v) + k4.v);
  out.q = y.q + w * (k1.q + 2 * (k2.q + k3.q) + k4.q);
  out.w = y.w + w * (k1.w + 2 * (k2.w + k3.w) + k4.w);
  out.q /= out.q.norm();
  return out;
}

}  // namespace hedgehog

// Rigid-body equations of motion with added mass, and the RK4 step (maths in dynamics.h).
#include "sim/dynamics.h"

namespace hedgehog {

State state_rate(const BodyParams& body, double t, const State& y, CoefficientFields& fields,
                 Loads* loads) {
  const Mat3 r = rotation_matrix(y.q);
  // The world-frame force only where it is used: without added mass, or for the frame.
  const Loads l = aerodynamic_loads(body, t, y, r, fields, !body.kirchhoff || loads);
  State dy;
  dy.x = y.v;
  dy.q = quat_rate(y.q, y.w);
  Vec3 torque = l.torque - y.w.cross(body.moving_inertia * y.w);
  if (!body.kirchhoff) {
    dy.v = body.gravity + l.force / body.mass;
  } else {
    const Mat3& a = body.added_mass;
    const Vec3 vb = -l.air_body;  // V
    const Vec3 av = a * vb;
    const Vec3 rhs = r.transpose() * (body.mass * body.gravity) + l.force_body +
                     a * (r.transpose() * l.wind_rate + y.w.cross(vb)) - y.w.cross(av);
    dy.v = r * (body.moving_mass_inv * rhs);
    torque -= vb.cross(av);  // Munk's moment
  }
  dy.w = body.moving_inertia_inv * torque;
  if (loads) *loads = l;
  return dy;
}

State rk4_step(const BodyParams& body, double t, const State& y, const State& k1, double h,
               CoefficientFields& fields) {
  const double mid = t + 0.5 * h;
  const State k2 = state_rate(body, mid, add_scaled(y, 0.5 * h, k1), fields);
  const State k3 = state_rate(body, mid, add_scaled(y, 0.5 * h, k2), fields);
  const State k4 = state_rate(body, t + h, add_scaled(y, h, k3), fields);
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

// The falling body of model.md ("Rigid-body motion"): its constant parameters and its state.
//   state y = (x, v, q, omega): centre of mass position and velocity (world), orientation
//   q = [x, y, z, w] (body -> world), angular velocity omega (body frame).
// A time derivative of the state has the same shape (dq/dt is a 4-vector).
#pragma once

#include "sim/quaternion.h"

namespace hedgehog {

struct BodyParams {
  double mass = 1;
  Mat3 inertia = Mat3::Identity();      // body frame, about the centre of mass, SPD
  Mat3 inertia_inv = Mat3::Identity();  // precomputed inverse
  double density = 1.225;               // air, kg/m^3
  Vec3 wind = Vec3::Zero();             // world, m/s
  Vec3 rotational_drag = Vec3::Zero();  // c_rot per body axis, m^5
  Vec3 gravity = Vec3(0, -9.81, 0);     // world, m/s^2
};

struct State {
  Vec3 x = Vec3::Zero();
  Vec3 v = Vec3::Zero();
  Quat q = quat_identity();
  Vec3 w = Vec3::Zero();
};

// y + h k, component by component (a Runge-Kutta stage).
inline State add_scaled(const State& y, double h, const State& k) {
  State s;
  s.x = y.x + h * k.x;
  s.v = y.v + h * k.v;
  s.q = y.q + h * k.q;
  s.w = y.w + h * k.w;
  return s;
}

}  // namespace hedgehog

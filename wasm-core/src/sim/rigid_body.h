// The falling body of model.md ("Rigid-body motion" and "Beyond OmniAD"): its constant
// parameters and its state.
//   state y = (x, v, q, omega): centre of mass position and velocity (world), orientation
//   q = [x, y, z, w] (body -> world), angular velocity omega (body frame).
// A time derivative of the state has the same shape (dq/dt is a 4-vector).
// The parameters beyond OmniAD (added mass A, B, rotational lift c_R, gusts) are all zero
// by default, which is exactly the OmniAD model. prepare_body() forms what the equations of
// motion use from them (the inverses of m 1 + A and of I + B); call it after setting them.
#pragma once

#include <Eigen/Eigenvalues>

#include "sim/gust.h"
#include "sim/quaternion.h"
#include "sim/surface_loads.h"

namespace hedgehog {

struct BodyParams {
  double mass = 1;
  Mat3 inertia = Mat3::Identity();      // body frame, about the centre of mass, SPD
  Mat3 inertia_inv = Mat3::Identity();  // precomputed inverse
  double density = 1.225;               // air, kg/m^3
  Vec3 wind = Vec3::Zero();             // world, m/s
  Vec3 rotational_drag = Vec3::Zero();  // c_rot per body axis, m^5
  Vec3 gravity = Vec3(0, -9.81, 0);     // world, m/s^2
  Mat3 added_mass = Mat3::Zero();       // A, translational added mass, body frame, kg
  Mat3 added_inertia = Mat3::Zero();    // B, rotational added mass, body frame, kg m^2
  Vec3 rotational_lift = Vec3::Zero();  // c_R per body axis, m^3
  Vec3 rotational_lift_arm = Vec3::Zero();  // k per body axis, m: the lift's aerodynamic centre
  GustField gust;                       // the wind w(t, x) about the mean `wind`
  SurfacePanels surface;                // the rotation coupling's panels (none: off)

  // Formed by prepare_body (the defaults match the defaults above):
  bool kirchhoff = false;                     // A != 0: the added-mass translational equation
  Mat3 moving_inertia = Mat3::Identity();      // I + B
  Mat3 moving_inertia_inv = Mat3::Identity();  // (I + B)^-1
  Mat3 moving_mass_inv = Mat3::Identity();     // (m 1 + A)^-1, used where kirchhoff
  // The chord directions of the rotational lift's aerodynamic centre (loads.h): for body
  // axis i, e_i x n normalised, n the principal axis of the largest moment of inertia (a
  // plate's normal); formed where rotational_lift_arm != 0.
  Mat3 lift_chords = Mat3::Zero();  // column i: the chord direction for axis i
  bool lift_arm = false;
};

// Fills the derived members of body from mass, inertia, added_mass and added_inertia.
// With B = 0, I + B is I bit for bit, so (I + B)^-1 is today's I^-1.
inline void prepare_body(BodyParams& body) {
  body.inertia_inv = body.inertia.inverse();
  body.moving_inertia = body.inertia + body.added_inertia;
  body.moving_inertia_inv = body.moving_inertia.inverse();
  body.kirchhoff = !body.added_mass.isZero(0);
  body.moving_mass_inv = (body.mass * Mat3::Identity() + body.added_mass).inverse();
  body.lift_arm = !body.rotational_lift_arm.isZero(0) && !body.rotational_lift.isZero(0);
  if (body.lift_arm) {
    const Eigen::SelfAdjointEigenSolver<Mat3> eig(body.inertia);
    const Vec3 normal = eig.eigenvectors().col(2);  // the largest principal moment
    for (int i = 0; i < 3; ++i) {
      const Vec3 chord = Mat3::Identity().col(i).cross(normal);
      const double length = chord.norm();
      body.lift_chords.col(i) = length > 1e-9 ? Vec3(chord / length) : Vec3::Zero();
    }
  }
}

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

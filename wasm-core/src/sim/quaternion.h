// Quaternion maths for orientations, in the [x, y, z, w] order of model.md (glTF, three.js).
//
// q = (v, w) with v = (x, y, z). A unit q takes body vectors to world vectors:
//   v_world = R(q) v_body,   R(q) = (w^2 - v.v) I + 2 v v^T + 2 w [v]x
// Hamilton product: (v1, w1) (x) (v2, w2) = (w1 v2 + w2 v1 + v1 x v2, w1 w2 - v1 . v2).
// Kinematics with the angular velocity omega in the body frame (on the right):
//   dq/dt = 1/2 q (x) (omega, 0) = 1/2 (w omega + v x omega, -v . omega).
// Quaternion distance (how trajectories are compared): min(|q1 - q2|, |q1 + q2|), which does
// not see the sign ambiguity q ~ -q and is about half the rotation angle between q1 and q2.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>  // cross products
#include <algorithm>

namespace hedgehog {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Quat = Eigen::Vector4d;  // x, y, z, w

inline Quat quat_identity() { return Quat(0, 0, 0, 1); }

// R(q) of the rotation q represents; q need not be of unit length, as happens between the
// Runge-Kutta stages: this is R(q / |q|), written with s = 2 / |q|^2 to avoid the root.
inline Mat3 rotation_matrix(const Quat& q) {
  const double x = q[0], y = q[1], z = q[2], w = q[3];
  const double s = 2 / (x * x + y * y + z * z + w * w);
  const double xs = x * s, ys = y * s, zs = z * s;
  const double xx = x * xs, yy = y * ys, zz = z * zs, xy = x * ys, xz = x * zs, yz = y * zs;
  const double wx = w * xs, wy = w * ys, wz = w * zs;
  Mat3 r;
  r << 1 - (yy + zz), xy - wz, xz + wy,  //
      xy + wz, 1 - (xx + zz), yz - wx,   //
      xz - wy, yz + wx, 1 - (xx + yy);
  return r;
}

// dq/dt = 1/2 q (x) (omega, 0), omega in the body frame.
inline Quat quat_rate(const Quat& q, const Vec3& omega) {
  const Vec3 v = q.head<3>();
  Quat dq;
  dq.head<3>() = 0.5 * (q[3] * omega + v.cross(omega));
  dq[3] = -0.5 * v.dot(omega);
  return dq;
}

inline double quat_distance(const Quat& a, const Quat& b) {
  return std::min((a - b).norm(), (a + b).norm());
}

}  // namespace hedgehog

// The loads of the body's own rotation, from its surface elements (docs/physics.md,
// "Rotation-dependent loads from the surface").
//
// The fields c_F, c_T are the per-face model of model.md sampled at omega = 0: every face
// feels the air at the body's centre, u_b. A rotating body's face at r moves at omega x r,
// so it feels u_k = u_b - omega x r. With the same plate law per face (Wang, Birch &
// Dickinson's fits written without trigonometry; u_n = u.n, s = |u|, u_t = u - u_n n):
//   F(u) = 1/2 rho a [ u_n (2.8 s - 0.4 u_n^2 / s) n + 0.4 (|u_t|^2 / s) u_t ]
// (which is a (C_N sgn(d.n) n + C_A t) 1/2 rho s^2 with C_N = sin a (2.8 - 0.4 sin^2 a),
// C_A = 0.4 cos^3 a), the exact per-face load splits into three parts,
//   sum_k F_k(u_b - omega x r_k) = sum_k F_k(u_b)          (the fields: translation)
//                                + sum_k F_k(-omega x r_k)  (c_rot: spin in still air)
//                                + coupling,
// and this module computes the coupling on a coarse proxy of the surface (panels):
//   dF = sum_k [F_k(u_b - omega x r_k) - F_k(u_b) - F_k(-omega x r_k)],  dT = sum_k r_k x dF_k.
// It is zero at omega = 0 and at u_b = 0, so the fields stay the editable translational
// loads and c_rot the rotational drag in still air. It carries what the two lack: the
// damping of a rotation that grows with the speed of translation (a plate pitching at omega
// while falling at V feels a torque ~ rho V omega int r^2 da), the damping of a pitching
// blade that already meets the air at its spin speed (a maple seed), and the shift of the
// centre of pressure with the rate of rotation.
// One-sided panels (closed solids) feel the air on their windward side only (u.n < 0 with n
// the outward normal), as the fields' faces do.
#pragma once

#include "sim/quaternion.h"

namespace hedgehog {

constexpr int kMaxSurfacePanels = 16;

// Structure of arrays, padded with zero-area panels to a multiple of 4.
struct SurfacePanels {
  int count = 0;            // panels in use (0: the term is off)
  bool one_sided = false;   // closed solid: windward side only
  double rx[kMaxSurfacePanels] = {}, ry[kMaxSurfacePanels] = {}, rz[kMaxSurfacePanels] = {};
  double nx[kMaxSurfacePanels] = {}, ny[kMaxSurfacePanels] = {}, nz[kMaxSurfacePanels] = {};
  double area[kMaxSurfacePanels] = {};
  // Fills the arrays from rows of [x, y, z, a n_x, a n_y, a n_z] (position, area vector);
  // rows with zero area are skipped.
  void set(const double* rows, int n_rows, bool closed);
  bool on() const { return count > 0; }
};

// Adds the coupling force and torque (body frame, N and N m) for the air u_b (body frame)
// and the body-frame angular velocity omega, air density rho.
void add_surface_coupling(const SurfacePanels& panels, double rho, const Vec3& ub,
                          const Vec3& omega, Vec3& force, Vec3& torque);

}  // namespace hedgehog

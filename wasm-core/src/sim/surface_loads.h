// The loads of the body's own rotation, from its surface elements (docs/physics.md,
// "Rotation-dependent loads of a finite body", item 3).
//
// The fields c_F, c_T are the per-face model of model.md sampled at omega = 0: every face
// feels the air at the body's centre, u_b. A rotating body's face at r moves at omega x r,
// so it feels u_k = u_b - omega x r. For a load law F, the per-face load splits into three:
//   sum_k F_k(u_b - omega x r_k) = sum_k F_k(u_b)          (the fields: translation)
//                                + sum_k F_k(-omega x r_k)  (c_rot: spin in still air)
//                                + coupling,
// and this module computes the coupling on a coarse proxy of the surface (panels):
//   dF = sum_k [F_k(u_b - omega x r_k) - F_k(u_b) - F_k(-omega x r_k)],  dT = sum_k r_k x dF_k.
// It is zero at omega = 0 and at u_b = 0, so the fields stay the editable translational
// loads and c_rot the rotational drag in still air. The law F is the windward stagnation
// pressure, F(u) = 1/2 rho a u_n |u_n| n (u_n = u . n): the part of a face's load that its
// own motion changes (the leeward base suction belongs to the wake; the plate law's 2.4
// broadside is about 1 in front and 1.4 behind). It carries the damping of a rotation that
// grows with the speed of translation: a plate falling at V that pitches at omega feels
// -rho V omega int x^2 da (0.4 of Theodorsen's non-circulatory pitch damping).
// One-sided panels (closed solids) feel the air on their windward side only (u_n < 0 with n
// the outward normal), as the fields' faces do.
#pragma once

#include "sim/quaternion.h"

namespace hedgehog {

constexpr int kMaxSurfacePanels = 16;

// Structure of arrays (unused entries zero).
struct SurfacePanels {
  int count = 0;            // panels in use (0: the term is off)
  bool one_sided = false;   // closed solid: windward side only
  double rx[kMaxSurfacePanels] = {}, ry[kMaxSurfacePanels] = {}, rz[kMaxSurfacePanels] = {};
  double nx[kMaxSurfacePanels] = {}, ny[kMaxSurfacePanels] = {}, nz[kMaxSurfacePanels] = {};
  double area[kMaxSurfacePanels] = {};
  double mx[kMaxSurfacePanels] = {}, my[kMaxSurfacePanels] = {}, mz[kMaxSurfacePanels] = {};  // r x n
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

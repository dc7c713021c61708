// The per-face quasi-steady model of model.md ("Presets from geometry"), sampled at the
// hedgehog's Fibonacci directions. Full discussion with the choices and their reasons:
// docs/presets.md.
//
// Maths. d is the unit direction in which the air streams past the body (body frame). For a
// face of area a, unit normal n and centroid r:
//   sin(alpha) = |d.n|  (alpha in [0, 90 deg], the angle of attack), cos(alpha) = |d_perp|,
//   d_perp = d - (d.n) n (the in-plane part of d), t = d_perp / |d_perp| (t = 0 if d || n),
//   C_D = 1.4 - cos(2 alpha),  C_L = 1.2 sin(2 alpha)   (Wang, Birch & Dickinson 2004),
//   C_N = C_D sin(alpha) + C_L cos(alpha) = sin(alpha) (2.8 - 0.4 sin^2 alpha),
//   C_A = C_D cos(alpha) - C_L sin(alpha) = 0.4 cos^3(alpha),
//   face force per (rho s^2 / 2):  F_f = a (C_N sgn(d.n) n + C_A t).
// Its component along d is a C_D (drag, along +d: the air pushes the face downstream) and
// its component along l = cos(alpha) n' - sin(alpha) t, n' = sgn(d.n) n, is a C_L: lift
// pushes the face away from its windward side (n' points from the wetted side into the
// face), as for a wing whose lower surface meets the air.
//   centre of pressure  p_f = r - e(alpha) c(t) t,  e(alpha) = 0.25 cos(alpha)
// (upstream of the centroid, toward the leading edge: the air moves along +t in the face's
// plane, so the leading edge is on the -t side), c(t) the extent of the whole mesh's
// vertices along t (ExtentTable). Note e t = 0.25 d_perp, so the shift vanishes smoothly as
// d -> n and needs no special case.
//   force (m^2)  = sum_f F_f,   torque about the origin (m^3) = sum_f p_f x F_f.
// Thin shells: every face counts, from either side (the formulas are unchanged by n -> -n).
// Closed solids: only windward faces, those whose outward normal meets the oncoming air:
// the air moves along +d, so it strikes the faces with n.d < 0 (a face exactly edge-on,
// n.d = 0, counts half: the mean of its one-sided limits).
//   c_rot,i (m^5) = sum_f C_D,90 a |r_perp,i|^3, C_D,90 = 2.4, r_perp,i the distance of the
// face centroid from body axis i (through the origin); all faces, thin or closed.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "presets/extent.h"
#include "presets/mesh.h"

namespace hedgehog {

struct PlateCoefficients {
  double cd, cl, cn, ca;  // drag, lift, normal, axial (in-plane)
  double e;               // centre-of-pressure offset, in chords, toward the leading edge
};

// The coefficients at angle of attack alpha given sin(alpha) in [0, 1].
PlateCoefficients plate_coefficients(double sin_alpha);

constexpr double kDragBroadside = 2.4;  // C_D,90 = C_D(90 deg)

// The model for one mesh, its faces and chord table prepared once.
class FaceModel {
 public:
  // Returns "" and fills model, or the reason the mesh is unusable (closed: windward faces
  // only; an inside-out solid is detected and its normals flipped).
  static std::string build(const MeshView& mesh, bool closed, std::unique_ptr<FaceModel>& model);
  // Force (m^2) and torque about the origin (m^3) per (rho s^2 / 2) for the unit air
  // direction d.
  void loads(const Eigen::Vector3d& d, Eigen::Vector3d& force, Eigen::Vector3d& torque) const;
  // c_rot per body axis (m^5).
  const Eigen::Vector3d& rotational_drag() const { return c_rot_; }

 private:
  struct Face {
    double area;
    Eigen::Vector3d normal, centroid;
  };
  FaceModel(const MeshView& mesh, bool closed) : closed_(closed), chord_(mesh) {}
  bool closed_;
  ExtentTable chord_;
  std::vector<Face> faces_;
  Eigen::Vector3d c_rot_ = Eigen::Vector3d::Zero();
};

// The sampler's cost is samples x faces (about 50 ns each natively): 500 x 200 000 faces
// take some 5 s, so larger meshes are refused with a message (simplify them first).
constexpr int kMaxSampledFaces = 200000;

// force, torque: samples x 3; rotational_drag: 3. The mesh is taken as given (centred on the
// centre of mass by the caller: torques are about the origin). closed: windward faces only
// (inside-out meshes are detected and their normals flipped). Returns "" or the reason.
std::string sample_mesh_fields(const MeshView& mesh, bool closed, int samples, double* force,
                               double* torque, double* rotational_drag);

}  // namespace hedgehog

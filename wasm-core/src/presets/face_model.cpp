// The per-face quasi-steady model (maths in face_model.h, choices in docs/presets.md).
#include "presets/face_model.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <Eigen/Geometry>

#include "sh/samples.h"

namespace hedgehog {

PlateCoefficients plate_coefficients(double sin_alpha) {
  const double s = std::clamp(sin_alpha, 0.0, 1.0);
  const double c = std::sqrt(std::max(0.0, 1.0 - s * s));
  const double cos2 = 1.0 - 2.0 * s * s, sin2 = 2.0 * s * c;
  PlateCoefficients k;
  k.cd = 1.4 - cos2;
  k.cl = 1.2 * sin2;
  k.cn = k.cd * s + k.cl * c;
  k.ca = k.cd * c - k.cl * s;
  k.e = 0.25 * c;
  return k;
}

std::string FaceModel::build(const MeshView& mesh, bool closed,
                             std::unique_ptr<FaceModel>& model) {
  std::string error = validate_mesh(mesh);
  if (!error.empty()) return error;
  int orientation = 1;
  if (closed) {
    error = solid_orientation(mesh, orientation);
    if (!error.empty()) return error;
  }
  std::unique_ptr<FaceModel> m(new FaceModel(mesh, closed));
  m->faces_.reserve(mesh.n_tris);
  double total_area = 0;
  for (int f = 0; f < mesh.n_tris; ++f) {
    Eigen::Vector3d a, b, c;
    mesh.corners(f, a, b, c);
    const Eigen::Vector3d area_vector = 0.5 * (b - a).cross(c - a);
    const double area = area_vector.norm();
    if (!(area > 0)) continue;  // a zero-area face carries no load
    const Face face{area, orientation * area_vector / area, (a + b + c) / 3.0};
    total_area += area;
    const Eigen::Vector3d& r = face.centroid;
    for (int i = 0; i < 3; ++i) {
      const double r_perp = std::sqrt(std::max(0.0, r.squaredNorm() - r[i] * r[i]));
      m->c_rot_[i] += kDragBroadside * area * r_perp * r_perp * r_perp;
    }
    m->faces_.push_back(face);
  }
  const double size = bounding_diagonal(mesh);
  if (!(total_area > 1e-12 * size * size)) return "mesh is degenerate: its total area is zero";
  model = std::move(m);
  return "";
}

void FaceModel::loads(const Eigen::Vector3d& d, Eigen::Vector3d& force,
                      Eigen::Vector3d& torque) const {
  force.setZero();
  torque.setZero();
  for (const Face& face : faces_) {
    const double dn = d.dot(face.normal);
    // A solid's windward faces only. A face exactly edge-on (dn = 0) counts half: the mean of
    // its two one-sided limits (0 just leeward, 0.4 a d just windward), so that the field
    // has no dip at directions lying exactly in a face's plane (d = +y on the icosphere).
    double weight = 1;
    if (closed_) {
      if (dn > 0) continue;
      if (dn == 0) weight = 0.5;
    }
    const Eigen::Vector3d perp = d - dn * face.normal;
    const double perp_norm = perp.norm();
    const Eigen::Vector3d t =
        perp_norm > 1e-12 ? Eigen::Vector3d(perp / perp_norm) : Eigen::Vector3d::Zero();
    const PlateCoefficients k = plate_coefficients(std::abs(dn));
    const double sign = dn > 0 ? 1.0 : (dn < 0 ? -1.0 : 0.0);
    const Eigen::Vector3d f = weight * face.area * (k.cn * sign * face.normal + k.ca * t);
    const Eigen::Vector3d centre = face.centroid - k.e * chord_.extent(t) * t;
    force += f;
    torque += centre.cross(f);
  }
}

std::string sample_mesh_fields(const MeshView& mesh, bool closed, int samples, double* force,
                               double* torque, double* rotational_drag) {
  if (samples < 1 || samples > 100000) return "samples must be in 1..100000";
  if (mesh.n_tris > kMaxSampledFaces)
    return "mesh has " + std::to_string(mesh.n_tris) + " triangles; the per-face model takes " +
           "at most " + std::to_string(kMaxSampledFaces) + " (simplify the mesh)";
  std::unique_ptr<FaceModel> model;
  const std::string error = FaceModel::build(mesh, closed, model);
  if (!error.empty()) return error;
  std::vector<double> dirs(3 * std::size_t(samples));
  fibonacci_samples(samples, dirs.data());
  for (int i = 0; i < samples; ++i) {
    const Eigen::Vector3d d(dirs[3 * i], dirs[3 * i + 1], dirs[3 * i + 2]);
    Eigen::Vector3d f, t;
    model->loads(d, f, t);
    for (int c = 0; c < 3; ++c) {
      force[3 * i + c] = f[c];
      torque[3 * i + c] = t[c];
    }
  }
  for (int c = 0; c < 3; ++c) rotational_drag[c] = model->rotational_drag()[c];
  return "";
}

}  // namespace hedgehog

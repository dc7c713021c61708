// A body's contact hull: the few body-frame points that meet the ground and the set when the
// body settles (sim.contact "settle", docs/physics.md "Contact and settling").
//   1. Candidates: the vertices of the mesh's convex hull, found as the support points
//      argmax_p d . p of the mesh vertices p over kHullDirections Fibonacci directions d
//      (every point found is a hull vertex; a hull vertex whose normal cone holds none of
//      the directions, a nearly flat corner, is missed and changes the hull by little).
//      Support queries need no 3-D hull construction and are exact for flat meshes (a leaf,
//      a card), where a quickhull meets a degenerate, zero-volume hull.
//   2. Reduction: at most max_points of them by farthest-point sampling, starting from the
//      candidate farthest from the centre of mass, each next one the candidate farthest from
//      those taken (ties: the lowest vertex index), so that the points spread over the hull.
// Without vertices the hull is the centre of mass alone. Deterministic for given vertices.
#pragma once

#include <vector>

#include "sim/quaternion.h"

namespace hedgehog {

constexpr int kHullDirections = 512;
constexpr int kMaxHullPoints = 48;

struct ContactHull {
  std::vector<Vec3> points;  // body frame, about the centre of mass
  double radius = 0;         // max |p|
};

// vertices: count x 3 body-frame coordinates (null or count 0: the centre of mass).
ContactHull build_contact_hull(const double* vertices, int count,
                               int max_points = kMaxHullPoints);

}  // namespace hedgehog

// The shape's extent ("chord") along a direction: c(t) = max_v v.t - min_v v.t over the
// mesh's vertices v, for unit t. The per-face model needs it for every (sample, face) pair
// (500 x thousands), so a brute-force pass over the vertices each time is too slow.
//
// Maths. max_v v.t is the support function h(t) of the vertices' convex hull; the vertex
// that attains it is constant over regions of directions (the normal cones of the hull's
// vertices). A table stores, at the nodes of a cube map of directions (6 faces x (n+1)^2
// nodes, n = 32, nodes about 3.6 degrees apart), the vertex attaining the maximum and the
// one attaining the minimum. A query evaluates v.t only at the vertices stored at the four
// corners of the cube-map cell holding t, and takes the largest (and smallest). That is
// exact whenever the maximising vertex for t is also the maximiser at one of the corners,
// which fails only for hull vertices whose normal cone lies inside a single cell (a finely
// tessellated round shape). Otherwise the answer is a lower bound: v*.t - v_u.t =
// (v* - v_u).t <= (v* - v_u).(t - u) for a corner u, so short by at most (hull diameter) x
// |t - u|, and by far less in practice: 0.1% of the extent on a 1280-triangle sphere,
// exactly 0 on plates and boxes (the test compares with brute force). Cost: 8 dot products
// per query.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "presets/mesh.h"

namespace hedgehog {

class ExtentTable {
 public:
  explicit ExtentTable(const MeshView& mesh, int resolution = 32);
  // Extent of the vertices along the unit vector t (0 for t = 0).
  double extent(const Eigen::Vector3d& t) const;
  // The same by a pass over all vertices (tests).
  double extent_brute_force(const Eigen::Vector3d& t) const;

 private:
  int node(int face, int i, int j) const { return (face * (n_ + 1) + i) * (n_ + 1) + j; }
  int n_;
  std::vector<Eigen::Vector3d> vertices_;
  std::vector<int> max_index_, min_index_;
};

}  // namespace hedgehog

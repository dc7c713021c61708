// The set's triangles and their bounding-box hierarchy (see the header).
#include "sim/static_mesh.h"

#include <algorithm>
#include <cmath>

namespace hedgehog {

StaticMesh::StaticMesh(const double* vertices, int n_vertices, const int* triangles,
                       int n_tris) {
  if (!vertices || !triangles || n_vertices <= 0 || n_tris <= 0) {
    error_ = "the set mesh has no triangles";
    return;
  }
  if (n_tris > kMaxTriangles) {
    error_ = "the set mesh has " + std::to_string(n_tris) + " triangles, at most " +
             std::to_string(kMaxTriangles);
    return;
  }
  for (long i = 0; i < 3L * n_vertices; ++i)
    if (!std::isfinite(vertices[i])) {
      error_ = "the set mesh has a coordinate that is not a finite number (vertex " +
               std::to_string(i / 3) + ")";
      return;
    }
  const auto vertex = [&](int i) {
    return Vec3(vertices[3 * i], vertices[3 * i + 1], vertices[3 * i + 2]);
  };
  tris_.reserve(std::size_t(n_tris));
  for (int f = 0; f < n_tris; ++f) {
    const int* t = triangles + 3 * f;
    for (int k = 0; k < 3; ++k)
      if (t[k] < 0 || t[k] >= n_vertices) {
        error_ = "the set mesh's triangle " + std::to_string(f) + " names vertex " +
                 std::to_string(t[k]) + " of " + std::to_string(n_vertices);
        return;
      }
    Triangle tri{vertex(t[0]), vertex(t[1]), vertex(t[2]), Vec3::Zero()};
    const Vec3 n = (tri.b - tri.a).cross(tri.c - tri.a);
    const double len = n.norm();
    if (!(len > 0)) continue;  // degenerate: touches nothing
    tri.normal = n / len;
    tris_.push_back(tri);
  }
  if (tris_.empty()) {
    error_ = "the set mesh's triangles all have zero area";
    return;
  }
  const int n = int(tris_.size());
  boxes_.resize(std::size_t(n));
  centroids_.resize(std::size_t(n));
  order_.resize(std::size_t(n));
  for (int i = 0; i < n; ++i) {
    const Triangle& t = tris_[std::size_t(i)];
    boxes_[std::size_t(i)].add(t.a);
    boxes_[std::size_t(i)].add(t.b);
    boxes_[std::size_t(i)].add(t.c);
    centroids_[std::size_t(i)] = (t.a + t.b + t.c) / 3;
    order_[std::size_t(i)] = i;
  }
  nodes_.reserve(std::size_t(2 * n / kLeafTriangles + 2));
  nodes_.emplace_back();
  build(0, 0, n, 0);
  centroids_.clear();
  centroids_.shrink_to_fit();
}

// Fills node `at` for the triangles order_[begin, end) and, below it, their subtree.
void StaticMesh::build(int at, int begin, int end, int depth) {
  Box box, centres;
  for (int k = begin; k < end; ++k) {
    const int t = order_[std::size_t(k)];
    box.add(boxes_[std::size_t(t)]);
    centres.add(centroids_[std::size_t(t)]);
  }
  nodes_[std::size_t(at)].box = box;
  // A median split halves the count, so a 2e6-triangle set is some 20 levels deep; the cap
  // keeps the query's stack of 64 enough whatever the centroids.
  if (end - begin <= kLeafTriangles || depth >= 60) {
    nodes_[std::size_t(at)].first = begin;
    nodes_[std::size_t(at)].count = end - begin;
    return;
  }
  int axis = 0;
  const Vec3 extent = centres.hi - centres.lo;
  if (extent[1] > extent[axis]) axis = 1;
  if (extent[2] > extent[axis]) axis = 2;
  const int mid = (begin + end) / 2;
  std::nth_element(order_.begin() + begin, order_.begin() + mid, order_.begin() + end,
                   [&](int a, int b) {
                     const double ca = centroids_[std::size_t(a)][axis];
                     const double cb = centroids_[std::size_t(b)][axis];
                     return ca < cb || (ca == cb && a < b);
                   });
  const int left = int(nodes_.size());
  nodes_.emplace_back();
  nodes_.emplace_back();
  nodes_[std::size_t(at)].first = left;
  nodes_[std::size_t(at)].count = 0;
  build(left, begin, mid, depth + 1);
  build(left + 1, mid, end, depth + 1);
}

}  // namespace hedgehog

// The set: a static triangle mesh that bodies land on (a scene's `set`, formats.md), in world
// coordinates, with an axis-aligned bounding-box hierarchy over its triangles.
//   BVH: binary, built top-down once: a node's triangles are split at the median of their
//   centroids along the longest axis of the centroids' box (std::nth_element), down to
//   kLeafTriangles per leaf; nodes in one array, a node's two children next to each other.
//   Build O(n log n), a query visits the nodes whose box meets the query box.
//   Why no library: the one query the solver needs (the triangles whose box meets a small
//   box, a body's motion in one step) is some hundred lines, and the core builds from its own
//   sources and Eigen with Debian's Emscripten; BVH libraries bring SIMD ray kernels (embree)
//   or point k-d trees (nanoflann), neither of which is this query nor builds for
//   WebAssembly as is.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "sim/quaternion.h"

namespace hedgehog {

struct Box {
  Vec3 lo = Vec3::Constant(INFINITY);
  Vec3 hi = Vec3::Constant(-INFINITY);
  void add(const Vec3& p) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  void add(const Box& b) {
    lo = lo.cwiseMin(b.lo);
    hi = hi.cwiseMax(b.hi);
  }
  bool meets(const Box& b) const {
    return (lo.array() <= b.hi.array()).all() && (b.lo.array() <= hi.array()).all();
  }
};

class StaticMesh {
 public:
  static constexpr int kLeafTriangles = 4;
  static constexpr int kMaxTriangles = 2000000;

  // Copies the mesh (n_vertices x 3 world coordinates, n_tris x 3 indices). Check ok() and
  // error(): a message for the user where the arrays are unusable (bad index, not finite,
  // empty, too many triangles). Degenerate (zero-area) triangles are dropped.
  StaticMesh(const double* vertices, int n_vertices, const int* triangles, int n_tris);

  bool ok() const { return error_.empty(); }
  const std::string& error() const { return error_; }
  int triangle_count() const { return int(tris_.size()); }
  const Box& bounds() const { return nodes_.empty() ? empty_ : nodes_[0].box; }

  struct Triangle {
    Vec3 a, b, c;
    Vec3 normal;  // unit, right-hand rule on a -> b -> c
  };
  const Triangle& triangle(int i) const { return tris_[std::size_t(i)]; }
  const Box& box(int i) const { return boxes_[std::size_t(i)]; }

  // Calls visit(i) for every triangle i whose bounding box meets `query`.
  template <class Visit>
  void for_each_near(const Box& query, Visit&& visit) const {
    if (nodes_.empty()) return;
    int stack[64];
    int top = 0;
    stack[top++] = 0;
    while (top > 0) {
      const Node& node = nodes_[std::size_t(stack[--top])];
      if (!node.box.meets(query)) continue;
      if (node.count > 0) {
        for (int k = 0; k < node.count; ++k) {
          const int t = order_[std::size_t(node.first + k)];
          if (boxes_[std::size_t(t)].meets(query)) visit(t);
        }
      } else if (top + 2 <= 64) {
        stack[top++] = node.first;
        stack[top++] = node.first + 1;
      }
    }
  }

 private:
  struct Node {
    Box box;
    int first = 0;  // leaf: first index into order_; inner: the left child's node index
    int count = 0;  // triangles of a leaf, 0 for an inner node
  };
  void build(int at, int begin, int end, int depth);

  std::vector<Triangle> tris_;
  std::vector<Box> boxes_;
  std::vector<Vec3> centroids_;
  std::vector<int> order_;
  std::vector<Node> nodes_;
  std::string error_;
  Box empty_;
};

}  // namespace hedgehog

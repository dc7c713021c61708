// C API over contact and settling: the sets (static meshes with their hierarchy) by handle,
// and the contact hull of a body's vertices (sim/contact.h, sim/contact_hull.h).
#include <map>
#include <memory>
#include <string>

#include "bindings/api_errors.h"
#include "bindings/contact_sets.h"
#include "sim/contact_hull.h"

using namespace hedgehog;

namespace {
std::map<int, std::unique_ptr<StaticMesh>>& sets() {
  static std::map<int, std::unique_ptr<StaticMesh>> all;
  return all;
}
int next_handle = 1;
}  // namespace

namespace hedgehog {
const StaticMesh* contact_set(int handle) {
  const auto it = sets().find(handle);
  return it == sets().end() ? nullptr : it->second.get();
}
}  // namespace hedgehog

extern "C" {

int hh_set_create(const double* vertices, int n_vertices, const int* triangles, int n_tris) {
  auto mesh = std::make_unique<StaticMesh>(vertices, n_vertices, triangles, n_tris);
  if (!mesh->ok()) {
    fail(HH_BAD_ARGUMENT, "set: " + mesh->error());
    return 0;
  }
  const int handle = next_handle++;
  sets()[handle] = std::move(mesh);
  return handle;
}

void hh_set_destroy(int set) { sets().erase(set); }

int hh_contact_hull(const double* vertices, int n_vertices, int max_points, double* out) {
  if (!out || max_points < 1 || max_points > kMaxHullPoints || n_vertices < 0 ||
      (n_vertices > 0 && !vertices) || !all_finite(vertices, 3L * n_vertices)) {
    fail(HH_BAD_ARGUMENT, "contact hull: bad vertices, output or max_points (1..48)");
    return 0;
  }
  const ContactHull hull = build_contact_hull(vertices, n_vertices, max_points);
  for (std::size_t i = 0; i < hull.points.size(); ++i)
    for (int k = 0; k < 3; ++k) out[3 * i + std::size_t(k)] = hull.points[i][k];
  return int(hull.points.size());
}

}  // extern "C"

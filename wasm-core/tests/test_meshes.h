// Triangle meshes for the native tests: a growable mesh with a MeshView over it, and a minimal
// reader of the shipped OBJ files (public/meshes).
#pragma once

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "presets/mesh.h"

namespace hedgehog_test {

struct Mesh {
  std::vector<double> v;
  std::vector<int> f;
  int nv() const { return int(v.size() / 3); }
  int nf() const { return int(f.size() / 3); }
  hedgehog::MeshView view() const {
    hedgehog::MeshView m;
    m.vertices = v.data();
    m.n_vertices = nv();
    m.triangles = f.data();
    m.n_tris = nf();
    return m;
  }
  int add(const Eigen::Vector3d& p) {
    v.insert(v.end(), {p.x(), p.y(), p.z()});
    return nv() - 1;
  }
  void tri(int a, int b, int c) { f.insert(f.end(), {a, b, c}); }
  // Moves every vertex by -c (to put the centre of mass at the origin, as presets do).
  void shift(const Eigen::Vector3d& c) {
    for (int i = 0; i < nv(); ++i)
      for (int k = 0; k < 3; ++k) v[3 * i + k] -= c[k];
  }
};

// Minimal OBJ reader (v and f lines, triangles or fans, 1-based indices, v/vt/vn forms).
inline bool read_obj(const std::string& path, Mesh& m) {
  std::ifstream in(path);
  if (!in) return false;
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream s(line);
    std::string tag;
    s >> tag;
    if (tag == "v") {
      double x, y, z;
      s >> x >> y >> z;
      m.add(Eigen::Vector3d(x, y, z));
    } else if (tag == "f") {
      std::vector<int> idx;
      std::string w;
      while (s >> w) idx.push_back(std::stoi(w.substr(0, w.find('/'))) - 1);
      for (std::size_t k = 2; k < idx.size(); ++k) m.tri(idx[0], idx[k - 1], idx[k]);
    }
  }
  return m.nf() > 0;
}

}  // namespace hedgehog_test

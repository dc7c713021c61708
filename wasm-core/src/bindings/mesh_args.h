// The mesh arguments every mesh entry point of the C API takes (vertices, n_vertices,
// triangles, n_tris), gathered into the MeshView the presets validate and read (not copied).
#pragma once

#include "presets/mesh.h"

namespace hedgehog {

inline MeshView mesh_args(const double* vertices, int n_vertices, const int* triangles,
                          int n_tris) {
  MeshView mesh;
  mesh.vertices = vertices;
  mesh.n_vertices = n_vertices;
  mesh.triangles = triangles;
  mesh.n_tris = n_tris;
  return mesh;
}

}  // namespace hedgehog

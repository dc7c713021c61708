// A coarse proxy of a body's surface for the rotation coupling (sim/surface_loads.h): at
// most kMaxSurfacePanels panels, each a position r (area-weighted centroid), an area a and
// a unit normal n, stored as rows [r_x, r_y, r_z, a n_x, a n_y, a n_z].
// How the faces are grouped (docs/physics.md, "The surface panels"):
//   1. Thin shells: every face normal is turned to the side of the plane normal of the
//      equivalent ellipsoid (added_mass.h), so that the faces of one flat sheet add up.
//      Closed solids: outward normals (mesh.h solid_orientation); the faces are first
//      grouped by the nearest of the six principal directions +-e_i (a box: its six sides).
//   2. The group with the largest spread a * L^2 (L its longest extent across its mean
//      normal) is cut in two at the area-weighted median of that extent, until there are
//      kMaxSurfacePanels groups or no group has two faces: a square plate becomes 4 x 4
//      cells, a strip of six to one 8 x 2.
//   3. A panel per group: a = sum of its areas, r = its area-weighted centroid, n = the
//      normalised sum of its area vectors.
// The panel keeps the sum of its faces' areas, not the length of the sum of their area
// vectors (which a curved group makes shorter): the plate law acts on each face's area.
#pragma once

#include <string>

#include "presets/mesh.h"

namespace hedgehog {

// rows: room for 6 * kMaxSurfacePanels doubles; count: the panels made. "" or a message.
std::string mesh_surface_panels(const MeshView& mesh, bool closed, double* rows, int& count);

}  // namespace hedgehog

// The fast stand-in for ExactFields: both coefficient fields tabulated on a latitude-longitude
// grid of directions, filled lazily (only the nodes a trajectory needs are computed, each
// once, from the SH definition) and interpolated bicubically (tensor-product cubic Lagrange).
//
// Grid: theta_i = i h, phi_j = j h with h = pi / rows, i.e. rows cells in theta in [0, pi] and
// 2 rows cells in phi in [0, 2 pi). A node is the field at
//   (sin theta_i cos phi_j, sin theta_i sin phi_j, cos theta_i),
// which is a valid direction for every i and j, so the stencil simply runs past the poles
// (theta < 0 or > pi is the point across the pole) and past phi = 2 pi: the interpolated
// function f(theta, phi) is smooth on the whole plane and no seam needs stitching.
// A row shares its basis values: with Y_l,m(theta, phi) = Y_l,m(theta, 0) cos(m phi) and
// Y_l,-m(theta, phi) = Y_l,m(theta, 0) sin(m phi) (m > 0), each row keeps
//   G_0 = sum_l Y_l,0 A[l,0],  Gc_m = sum_l Y_l,m A[l,m],  Gs_m = sum_l Y_l,m A[l,-m]
// (basis at phi = 0, all six components), so that
//   f(theta_i, phi_j) = G_0 + sum_{m=1..N} cos(m phi_j) Gc_m + sin(m phi_j) Gs_m,
// where cos(m phi_j), sin(m phi_j) are shared by every row (one column table for all tables
// of a grid and degree, ColumnTrig). Nodes come in pairs across the polar axis: since
// cos(m (phi + pi)) = (-1)^m cos(m phi) (and sin alike), with E the m-even part of the sum
// (G_0 included) and O the m-odd part,
//   f(theta_i, phi_j) = E + O,   f(theta_i, phi_j + pi) = E - O,
// two nodes for 6 (2N) multiply-adds. A node of column j is that of j mod (2 rows): the
// stencil's columns past 0 and 2 pi are copies, written when the node is computed.
// Interpolation: for the query's (theta, phi) = ((i0 + t) h, (j0 + s) h), the 4 x 4 nodes
// i0 - 1 ... i0 + 2, j0 - 1 ... j0 + 2 are weighted by the cubic Lagrange polynomials of
// those offsets at t and at s. A cell's 16 nodes (and their pairs) are computed when a query
// first falls in it, and with them the interpolant in powers of t and s,
//   f(t, s) = sum_{p,q = 0..3} C_pq t^p s^q,  C_pq = sum_{a,b} L_ap L_bq N_ab,
// (L_kp the coefficient of t^p in the k-th Lagrange polynomial, N_ab the nodes), so that a
// query is 24 cubics in s and six in t (90 multiply-adds, no weights). The error is of order
// (l h)^4 for a harmonic of degree l; see default_table_rows.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "sim/coefficient_fields.h"

namespace hedgehog {

// Rows (cells in theta over [0, pi]) giving the fast path's accuracy at a degree.
int default_table_rows(int degree);

class FieldTable : public CoefficientFields {
 public:
  static constexpr int kStencil = 4;  // nodes per axis: cubic Lagrange interpolation

  FieldTable(int degree, const double* force, const double* torque, int rows);
  void eval(const Vec3& d, double out[6]) override;

  // True when the table was built from exactly these fields (so it can be reused).
  bool holds(int degree, const double* force, const double* torque) const;
  long nodes_computed() const { return nodes_computed_; }

 private:
  static constexpr int kBelow = kStencil / 2 - 1;  // stencil nodes before the cell

  struct Row {
    std::vector<double> harmonics;  // (2N + 1) x 6: G_0, then Gc_m, Gs_m for m = 1..N
    std::vector<double> nodes;      // (columns + kStencil - 1) x 6, column j at j + kBelow
    std::vector<std::uint8_t> pair_ready;  // rows: columns j and j + rows are computed
  };
  // cos(m phi_j), sin(m phi_j) for j in [0, rows), m = 1..N: N (cos, sin) pairs per column.
  struct ColumnTrig {
    int rows, degree;
    std::vector<double> values;
  };
  static std::shared_ptr<const ColumnTrig> column_trig(int rows, int degree);

  Row& row(int i);  // i in [-kBelow, rows + kStencil/2), the row at theta = i h
  const double* fill_cell(int i0, int j0);  // the cell's block
  void compute_pair(Row& r, int j);  // j in [0, rows): the nodes at phi_j and phi_j + pi
  void store_node(Row& r, int j, const double f[6]);  // j in [0, columns), and its copies

  int degree_, rows_, columns_;
  double step_, inv_step_;
  ShBasis basis_;
  std::vector<double> coeffs_;  // K x 6, as interleave_fields
  std::shared_ptr<const ColumnTrig> trig_;
  std::vector<double> y_;
  std::vector<Row> table_;      // index i + kBelow
  // rows x columns: 1 + the cell's block in cells_, or 0 before its stencil is computed.
  std::vector<std::int32_t> cell_slot_;
  // Per computed cell, kCellValues: its interpolant in powers of t and s (below).
  std::vector<double> cells_;
  static constexpr int kCellValues = kStencil * kStencil * 6;
  long nodes_computed_ = 0;
};

}  // namespace hedgehog

// The lazily filled direction table of field_table.h.
#include "sim/field_table.h"

#include <algorithm>
#include <cmath>

#include "sim/angles.h"

namespace hedgehog {

namespace {
constexpr double kPi = 3.14159265358979323846;

// The cubic Lagrange basis polynomials of the nodes at offsets -1, 0, 1, 2,
// w_k(t) = prod_{m != k} (t - o_m) / (o_k - o_m), in powers of t:
// w_k(t) = sum_p kLagrange[k][p] t^p.
static_assert(FieldTable::kStencil == 4, "kLagrange is the stencil's interpolation");
constexpr double kLagrange[4][4] = {{0, -1.0 / 3, 0.5, -1.0 / 6},
                                    {1, -0.5, -1, 0.5},
                                    {0, 1, 0.5, -0.5},
                                    {0, -1.0 / 6, 0, 1.0 / 6}};
}  // namespace

int default_table_rows(int degree) {
  // h = 0.5 / N (measured): the interpolation error is about 4e-4 of the field's largest
  // value for a field with equal energy in every degree (the worst case), 5e-5 for a leaf's
  // fitted thin-plate field, whose fluttering fall then stays within 3e-6 m and 2.2e-5
  // (quaternion distance) of the exact one over its first second. The error goes as
  // (N h)^4, the nodes a path visits as 1 / h.
  const int n = std::max(degree, 1);
  return std::max(FieldTable::kStencil, int(std::ceil(kPi * n / 0.5)));
}

FieldTable::FieldTable(int degree, const double* force, const double* torque, int rows)
    : degree_(degree),
      rows_(std::max(rows, kStencil)),
      columns_(2 * rows_),
      step_(kPi / rows_),
      inv_step_(rows_ / kPi),
      basis_(degree),
      coeffs_(interleave_fields(degree, force, torque)),
      trig_(column_trig(rows_, degree)),
      y_(sh_count(degree)),
      table_(rows_ + kStencil - 1),
      cell_slot_(std::size_t(rows_) * columns_, 0) {}

std::shared_ptr<const FieldTable::ColumnTrig> FieldTable::column_trig(int rows, int degree) {
  // The last grid's table is kept: every FieldTable of a run (and of a scene) has the same.
  static std::shared_ptr<const ColumnTrig> last;
  if (last && last->rows == rows && last->degree == degree) return last;
  auto t = std::make_shared<ColumnTrig>();
  t->rows = rows;
  t->degree = degree;
  t->values.resize(2 * std::size_t(rows) * std::max(degree, 0));
  const double h = kPi / rows;
  for (int j = 0; j < rows; ++j) {
    // cos, sin(m phi) by angle addition from cos, sin(phi).
    const double c1 = std::cos(j * h), s1 = std::sin(j * h);
    double cm = 1, sm = 0;
    double* out = t->values.data() + 2 * std::size_t(j) * degree;
    for (int m = 1; m <= degree; ++m) {
      const double cn = cm * c1 - sm * s1;
      sm = sm * c1 + cm * s1;
      cm = cn;
      out[2 * (m - 1)] = cm;
      out[2 * (m - 1) + 1] = sm;
    }
  }
  last = t;
  return last;
}

bool FieldTable::holds(int degree, const double* force, const double* torque) const {
  if (degree != degree_) return false;
  const int k = sh_count(degree);
  for (int i = 0; i < k; ++i)
    for (int j = 0; j < 3; ++j)
      if (coeffs_[6 * i + j] != force[3 * i + j] || coeffs_[6 * i + 3 + j] != torque[3 * i + j])
        return false;
  return true;
}

FieldTable::Row& FieldTable::row(int i) {
  Row& r = table_[i + kBelow];
  if (!r.harmonics.empty()) return r;
  const double theta = i * step_;
  basis_.eval(std::sin(theta), 0.0, std::cos(theta), y_.data());
  const int n = degree_;
  r.harmonics.assign(6 * std::size_t(2 * n + 1), 0.0);
  for (int m = 0; m <= n; ++m) {
    double* gc = r.harmonics.data() + 6 * (m == 0 ? 0 : 2 * m - 1);
    double* gs = gc + 6;
    for (int l = m; l <= n; ++l) {
      const double y = y_[l * l + l + m];
      const double* ac = coeffs_.data() + 6 * (l * l + l + m);
      const double* as = coeffs_.data() + 6 * (l * l + l - m);
      for (int c = 0; c < 6; ++c) gc[c] += y * ac[c];
      if (m > 0)
        for (int c = 0; c < 6; ++c) gs[c] += y * as[c];
    }
  }
  const std::size_t width = columns_ + kStencil - 1;
  r.nodes.assign(6 * width, 0.0);
  r.pair_ready.assign(rows_, 0);
  return r;
}

void FieldTable::store_node(Row& r, int j, const double f[6]) {
  // Extended column c = j + kBelow + t columns, t = -1, 0, 1, where it is on the stencil.
  const int width = columns_ + kStencil - 1;
  for (int c = j + kBelow - columns_; c < width; c += columns_)
    if (c >= 0) std::copy(f, f + 6, r.nodes.data() + 6 * std::size_t(c));
}

void FieldTable::compute_pair(Row& r, int j) {
  const double* g = r.harmonics.data();
  const double* t = trig_->values.data() + 2 * std::size_t(j) * degree_;
  double even[6], odd[6] = {0, 0, 0, 0, 0, 0};
  for (int c = 0; c < 6; ++c) even[c] = g[c];
  const auto add = [&](double* acc, int m) {
    const double cm = t[2 * (m - 1)], sm = t[2 * (m - 1) + 1];
    const double* gc = g + 6 * (2 * m - 1);
    const double* gs = gc + 6;
    for (int c = 0; c < 6; ++c) acc[c] += cm * gc[c] + sm * gs[c];
  };
  int m = 1;
  for (; m + 1 <= degree_; m += 2) {
    add(odd, m);
    add(even, m + 1);
  }
  if (m <= degree_) add(odd, m);
  double f[6];
  for (int c = 0; c < 6; ++c) f[c] = even[c] + odd[c];
  store_node(r, j, f);
  for (int c = 0; c < 6; ++c) f[c] = even[c] - odd[c];
  store_node(r, j + rows_, f);
  r.pair_ready[j] = 1;
  nodes_computed_ += 2;
}

const double* FieldTable::fill_cell(int i0, int j0) {
  for (int a = 0; a < kStencil; ++a) {
    Row& r = row(i0 - kBelow + a);
    for (int b = 0; b < kStencil; ++b) {
      // Column j0 - kBelow + b, in [-kBelow, columns + kStencil/2), taken mod columns, and
      // its pair's first column mod rows.
      const int j = (j0 - kBelow + b + columns_) % columns_ % rows_;
      if (!r.pair_ready[j]) compute_pair(r, j);
    }
  }
  // The interpolant's coefficients: first in s for each stencil row, then in t.
  double m[kStencil][kStencil][6];  // m[a][q] = sum_b L_bq N_ab
  for (int a = 0; a < kStencil; ++a) {
    const double* n = table_[i0 + a].nodes.data() + 6 * j0;
    for (int q = 0; q < kStencil; ++q)
      for (int c = 0; c < 6; ++c) {
        double sum = 0;
        for (int b = 0; b < kStencil; ++b) sum += kLagrange[b][q] * n[6 * b + c];
        m[a][q][c] = sum;
      }
  }
  const std::size_t at = cells_.size();
  cells_.resize(at + kCellValues);
  double* out = cells_.data() + at;  // C_pq at out[6 (4 p + q) + c]
  for (int p = 0; p < kStencil; ++p)
    for (int q = 0; q < kStencil; ++q)
      for (int c = 0; c < 6; ++c) {
        double sum = 0;
        for (int a = 0; a < kStencil; ++a) sum += kLagrange[a][p] * m[a][q][c];
        out[6 * (kStencil * p + q) + c] = sum;
      }
  cell_slot_[std::size_t(i0) * columns_ + j0] = std::int32_t(at / kCellValues) + 1;
  return out;
}

void FieldTable::eval(const Vec3& d, double out[6]) {
  const double x = d[0], y = d[1], z = d[2];
  const double theta = polar_angle(std::sqrt(x * x + y * y), z);
  const double phi = azimuth(y, x);
  const double u = theta * inv_step_, v = phi * inv_step_;
  const int i0 = std::min(int(u), rows_ - 1), j0 = std::min(int(v), columns_ - 1);
  const std::int32_t slot = cell_slot_[std::size_t(i0) * columns_ + j0];
  const double* k = slot ? cells_.data() + std::size_t(slot - 1) * kCellValues : fill_cell(i0, j0);
  const double t = u - i0, s = v - j0, t2 = t * t, s2 = s * s;
  // Each cubic as (c0 + c1 x) + x^2 (c2 + c3 x): two dependent steps.
  for (int c = 0; c < 6; ++c, ++k) {
    double g[kStencil];
    for (int p = 0; p < kStencil; ++p) {
      const double* r = k + 24 * p;
      g[p] = (r[0] + r[6] * s) + s2 * (r[12] + r[18] * s);
    }
    out[c] = (g[0] + g[1] * t) + t2 * (g[2] + g[3] * t);
  }
}

}  // namespace hedgehog

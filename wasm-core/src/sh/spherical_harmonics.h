// Real spherical harmonics of model.md: orthonormal, z polar axis, no Condon-Shortley phase,
// flat index k = l*l + l + m. Fast Cartesian recurrence plus the textbook definition, which
// tests and the benchmark use as the reference.
#pragma once

#include <vector>

namespace hedgehog {

inline int sh_count(int degree) { return (degree + 1) * (degree + 1); }
inline int sh_index(int l, int m) { return l * l + l + m; }

// Recurrence prefactors for one maximum degree, computed once and reused for every direction.
class ShBasis {
 public:
  explicit ShBasis(int degree);
  int degree() const { return degree_; }
  int count() const { return sh_count(degree_); }
  // All K basis values at the unit direction (x, y, z) into out[0..K).
  void eval(double x, double y, double z, double* out) const;
  // out[0..3) = sum_k Y_k(d) * coeffs[k*3 + c]: one vector field at one direction.
  void eval_field(double x, double y, double z, const double* coeffs, double* out) const;

 private:
  int degree_;
  std::vector<double> diag_;  // Qbar_m^m / Qbar_{m-1}^{m-1} = sqrt((2m+1)/(2m))
  std::vector<double> a_;     // a_lm, indexed [l*(degree+1) + m]
  std::vector<double> b_;     // b_lm, same indexing
  mutable std::vector<double> scratch_;
};

// The definition, with trigonometric calls and factorials (long double inside).
// Slow; for tests and the naive benchmark baseline.
void sh_eval_definition(int degree, double x, double y, double z, double* out);

}  // namespace hedgehog

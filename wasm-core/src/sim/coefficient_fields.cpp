// Exact evaluation of both coefficient fields: one pass of the SH recurrence, six sums.
#include "sim/coefficient_fields.h"

namespace hedgehog {

std::vector<double> interleave_fields(int degree, const double* force, const double* torque) {
  const int k = sh_count(degree);
  std::vector<double> c(6 * std::size_t(k));
  for (int i = 0; i < k; ++i)
    for (int j = 0; j < 3; ++j) {
      c[6 * i + j] = force[3 * i + j];
      c[6 * i + 3 + j] = torque[3 * i + j];
    }
  return c;
}

ExactFields::ExactFields(int degree, const double* force, const double* torque)
    : basis_(degree),
      coeffs_(interleave_fields(degree, force, torque)),
      y_(sh_count(degree)) {}

void ExactFields::eval(const Vec3& d, double out[6]) {
  basis_.eval(d[0], d[1], d[2], y_.data());
  double s[6] = {0, 0, 0, 0, 0, 0};
  const double* c = coeffs_.data();
  const int k = basis_.count();
  for (int i = 0; i < k; ++i, c += 6) {
    const double y = y_[i];
    for (int j = 0; j < 6; ++j) s[j] += y * c[j];
  }
  for (int j = 0; j < 6; ++j) out[j] = s[j];
}

}  // namespace hedgehog

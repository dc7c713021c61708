// C API over the spherical-harmonic kernels and the sample directions.
#include <cmath>
#include <memory>
#include <vector>

#include "bindings/api_errors.h"
#include "sh/samples.h"
#include "sh/spherical_harmonics.h"

using namespace hedgehog;

namespace {
constexpr int kMaxDegree = 60;

// One ShBasis per degree, built on first use.
const ShBasis& basis_for(int degree) {
  static std::vector<std::unique_ptr<ShBasis>> cache(kMaxDegree + 1);
  if (!cache[degree]) cache[degree] = std::make_unique<ShBasis>(degree);
  return *cache[degree];
}

int check(int degree, const double* dirs, int n) {
  if (degree < 0 || degree > kMaxDegree)
    return fail(HH_BAD_ARGUMENT, "degree must be in 0.." + std::to_string(kMaxDegree));
  if (n < 0 || (n > 0 && !dirs)) return fail(HH_BAD_ARGUMENT, "bad direction array");
  if (!all_finite(dirs, 3L * n)) return fail(HH_BAD_ARGUMENT, "direction is not finite");
  for (int i = 0; i < n; ++i) {
    const double* d = dirs + 3 * i;
    if (d[0] * d[0] + d[1] * d[1] + d[2] * d[2] == 0)
      return fail(HH_BAD_ARGUMENT, "direction " + std::to_string(i) + " is zero");
  }
  return HH_OK;
}

void unit(const double* d, double* u) {
  const double r = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
  u[0] = d[0] / r;
  u[1] = d[1] / r;
  u[2] = d[2] / r;
}
}  // namespace

extern "C" {

int hh_sh_count(int degree) { return sh_count(degree); }

int hh_sh_eval(int degree, const double* dirs, int n, double* out) {
  if (int s = check(degree, dirs, n)) return s;
  const ShBasis& basis = basis_for(degree);
  for (int i = 0; i < n; ++i) {
    double u[3];
    unit(dirs + 3 * i, u);
    basis.eval(u[0], u[1], u[2], out + std::size_t(i) * basis.count());
  }
  return HH_OK;
}

int hh_sh_eval_definition(int degree, const double* dirs, int n, double* out) {
  if (int s = check(degree, dirs, n)) return s;
  for (int i = 0; i < n; ++i) {
    double u[3];
    unit(dirs + 3 * i, u);
    sh_eval_definition(degree, u[0], u[1], u[2], out + std::size_t(i) * sh_count(degree));
  }
  return HH_OK;
}

int hh_field_eval(int degree, const double* coeffs, const double* dirs, int n, double* out) {
  if (int s = check(degree, dirs, n)) return s;
  if (!all_finite(coeffs, 3L * sh_count(degree)))
    return fail(HH_BAD_ARGUMENT, "coefficient is not finite");
  const ShBasis& basis = basis_for(degree);
  for (int i = 0; i < n; ++i) {
    double u[3];
    unit(dirs + 3 * i, u);
    basis.eval_field(u[0], u[1], u[2], coeffs, out + 3 * i);
  }
  return HH_OK;
}

int hh_samples(int count, double* out) {
  if (count < 1 || count > 100000) return fail(HH_BAD_ARGUMENT, "samples must be in 1..100000");
  fibonacci_samples(count, out);
  return HH_OK;
}

}  // extern "C"

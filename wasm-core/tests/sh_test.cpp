// Spherical harmonics: the recurrence against the definition, and orthonormality.
#include <doctest/doctest.h>

#include <cmath>
#include <random>
#include <vector>

#include "sh/spherical_harmonics.h"

using namespace hedgehog;

TEST_CASE("recurrence matches the definition to 1e-12 at N = 30 on 10 000 directions") {
  const int n = 30, k = sh_count(n);
  ShBasis basis(n);
  std::vector<double> fast(k), ref(k);
  std::mt19937_64 rng(7);
  std::normal_distribution<double> g;
  double worst = 0;
  for (int t = 0; t < 10000; ++t) {
    double d[3] = {g(rng), g(rng), g(rng)};
    const double r = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    for (double& c : d) c /= r;
    basis.eval(d[0], d[1], d[2], fast.data());
    sh_eval_definition(n, d[0], d[1], d[2], ref.data());
    for (int i = 0; i < k; ++i) {
      // Relative to the function's own scale sqrt((2l+1)/4pi): values pass through zero.
      const int l = int(std::sqrt(double(i)));
      const double scale = std::sqrt((2.0 * l + 1.0) / (4.0 * M_PI));
      worst = std::max(worst, std::abs(fast[i] - ref[i]) / scale);
    }
  }
  CHECK(worst < 1e-12);
}

TEST_CASE("low-degree harmonics are the closed forms of model.md") {
  ShBasis basis(2);
  std::vector<double> y(9);
  const double x = 0.48, yy = -0.6, z = 0.64;
  basis.eval(x, yy, z, y.data());
  const double c1 = std::sqrt(3.0 / (4.0 * M_PI));
  CHECK(y[0] == doctest::Approx(0.5 / std::sqrt(M_PI)).epsilon(1e-15));
  CHECK(y[1] == doctest::Approx(c1 * yy).epsilon(1e-15));
  CHECK(y[2] == doctest::Approx(c1 * z).epsilon(1e-15));
  CHECK(y[3] == doctest::Approx(c1 * x).epsilon(1e-15));
  // Y_2,-2 = (1/2) sqrt(15/pi) x y (no Condon-Shortley phase: positive)
  CHECK(y[4] == doctest::Approx(0.5 * std::sqrt(15.0 / M_PI) * x * yy).epsilon(1e-14));
}

TEST_CASE("basis is orthonormal by Gauss-Legendre x uniform quadrature to 1e-10") {
  const int n = 30, k = sh_count(n);
  ShBasis basis(n);
  // Gauss-Legendre nodes in z (exact for degree 2N polynomials) by Newton iteration.
  const int nz = n + 2, nphi = 2 * n + 3;
  std::vector<double> zs(nz), ws(nz);
  for (int i = 0; i < nz; ++i) {
    double z = std::cos(M_PI * (i + 0.75) / (nz + 0.5)), dp = 0;
    for (int it = 0; it < 100; ++it) {
      double p0 = 1, p1 = z;
      for (int l = 2; l <= nz; ++l) {
        const double p2 = ((2 * l - 1) * z * p1 - (l - 1) * p0) / l;
        p0 = p1;
        p1 = p2;
      }
      dp = nz * (z * p1 - p0) / (z * z - 1);
      const double step = p1 / dp;
      z -= step;
      if (std::abs(step) < 1e-16) break;
    }
    zs[i] = z;
    ws[i] = 2 / ((1 - z * z) * dp * dp);
  }
  std::vector<double> gram(std::size_t(k) * k, 0.0), y(k);
  for (int i = 0; i < nz; ++i) {
    const double r = std::sqrt(1 - zs[i] * zs[i]);
    for (int j = 0; j < nphi; ++j) {
      const double phi = 2 * M_PI * j / nphi, w = ws[i] * 2 * M_PI / nphi;
      basis.eval(r * std::cos(phi), r * std::sin(phi), zs[i], y.data());
      for (int a = 0; a < k; ++a) {
        const double wa = w * y[a];
        for (int b = a; b < k; ++b) gram[std::size_t(a) * k + b] += wa * y[b];
      }
    }
  }
  double worst = 0;
  for (int a = 0; a < k; ++a)
    for (int b = a; b < k; ++b)
      worst = std::max(worst, std::abs(gram[std::size_t(a) * k + b] - (a == b ? 1.0 : 0.0)));
  CHECK(worst < 1e-10);
}

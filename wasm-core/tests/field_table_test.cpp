// The direction table's angles (sim/angles.h) against libm's atan2.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>

#include "sim/angles.h"
#include "sim/gust.h"

using namespace hedgehog;

TEST_CASE("field table: polar angle and azimuth equal atan2's to 1e-15 rad") {
  SplitMix64 draw(17);
  double worst_theta = 0, worst_phi = 0;
  const auto check = [&](double x, double y, double z) {
    const double rho = std::sqrt(x * x + y * y);
    double phi = std::atan2(y, x);
    if (phi < 0) phi += 2 * M_PI;
    worst_theta = std::max(worst_theta, std::abs(polar_angle(rho, z) - std::atan2(rho, z)));
    if (x != 0 || y != 0)  // atan2(+-0, +-0) is a sign convention; a pole's azimuth is 0
      worst_phi = std::max(worst_phi, std::abs(azimuth(y, x) - phi));
    CHECK(polar_angle(rho, z) >= 0);
    CHECK(polar_angle(rho, z) <= M_PI);
    CHECK(azimuth(y, x) >= 0);
    CHECK(azimuth(y, x) <= 2 * M_PI);
  };
  for (int i = 0; i < 200000; ++i) {
    const double z = 2 * draw.next_uniform() - 1, a = 2 * M_PI * draw.next_uniform();
    const double s = std::sqrt(std::max(0.0, 1 - z * z));
    check(s * std::cos(a), s * std::sin(a), z);
  }
  // Near the axes, the octant boundaries and the reduction's splits tan((2k + 1) pi / 32).
  for (int k = 0; k < 64; ++k)
    for (const double e : {0.0, 1e-300, 1e-17, 1e-12, -1e-17, -1e-12}) {
      const double a = k * M_PI / 32 + e;
      check(std::cos(a), std::sin(a), std::cos(a + 1));
      check(std::cos(a) * 1e-8, std::sin(a) * 1e-8, 1);
    }
  // The axes and the poles, with either sign of zero.
  for (const double t : {0.0, -0.0, 1.0, -1.0})
    for (const double u : {0.0, -0.0, 1.0, -1.0}) check(t, u, 0.5), check(t * 1e-9, u * 1e-9, -1);
  MESSAGE("largest difference from atan2: theta " << worst_theta << ", phi " << worst_phi);
  CHECK(worst_theta < 1e-15);
  CHECK(worst_phi < 1e-15);
  CHECK(azimuth(0.0, 0.0) == 0);
  CHECK(azimuth(-0.0, -0.0) == 0);
  CHECK(polar_angle(0.0, 1.0) == 0);
  CHECK(polar_angle(0.0, -1.0) == M_PI);
}

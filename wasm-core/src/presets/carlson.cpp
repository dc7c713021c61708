// Carlson's R_D by duplication (maths and reference in carlson.h).
#include "presets/carlson.h"

#include <algorithm>
#include <cmath>

namespace hedgehog {

double carlson_rd(double x, double y, double z) {
  if (!(x >= 0 && y >= 0 && z > 0 && x + y > 0) || !std::isfinite(x + y + z)) return NAN;
  double sum = 0, scale = 1;  // scale = 4^-m
  for (int m = 0; m < 200; ++m) {
    const double a = (x + y + 3 * z) / 5;
    const double spread = std::max({std::abs(a - x), std::abs(a - y), std::abs(a - z)}) / a;
    if (spread < 1e-3) {
      const double dx = 1 - x / a, dy = 1 - y / a, dz = -(dx + dy) / 3;
      const double xy = dx * dy, z2 = dz * dz;
      const double e2 = xy - 6 * z2, e3 = (3 * xy - 8 * z2) * dz, e4 = 3 * (xy - z2) * z2,
                   e5 = xy * z2 * dz;
      const double series = 1 - 3.0 / 14 * e2 + e3 / 6 + 9.0 / 88 * e2 * e2 - 3.0 / 22 * e4 -
                            9.0 / 52 * e2 * e3 + 3.0 / 26 * e5;
      return 3 * sum + scale * series / (a * std::sqrt(a));
    }
    const double sx = std::sqrt(x), sy = std::sqrt(y), sz = std::sqrt(z);
    const double lambda = sx * sy + sy * sz + sz * sx;
    sum += scale / (sz * (z + lambda));
    scale *= 0.25;
    x = 0.25 * (x + lambda);
    y = 0.25 * (y + lambda);
    z = 0.25 * (z + lambda);
  }
  return NAN;
}

}  // namespace hedgehog

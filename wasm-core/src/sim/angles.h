// The two angles of a direction for the direction table (field_table.h), without libm's
// atan2: one division and a short odd polynomial, the same bits on every platform.
//
// For a, b >= 0 with a <= b (and b > 0), atan(a / b) in [0, pi / 4] is reduced about the
// nearest of the angles theta_k = k pi / 16, k = 0..4, with c_k = tan theta_k:
//   atan(a / b) = theta_k + atan(r),   r = (a - c_k b) / (b + c_k a),   |r| <= tan(pi / 32),
// (the tangent subtraction formula, so a single division), k chosen by comparing a with
// tan((2k + 1) pi / 32) b. Then atan(r) = r - r^3 / 3 + ... + r^13 / 13, whose remainder is
// below tan(pi / 32)^15 / 15 < 6e-17 rad; theta_k is stored as atan(c_k) of the stored c_k
// rounded, so the angles are within a few 1e-16 rad of the true ones (measured in
// wasm-core/tests/field_table_test.cpp). The octants are then unfolded as atan2 does.
#pragma once

#include <cmath>

namespace hedgehog {

namespace angles_detail {
constexpr double kHalfPi = 1.5707963267948966;
constexpr double kPi = 3.141592653589793;
constexpr double kTwoPi = 6.283185307179586;
// c_k = tan(k pi / 16) and theta_k = atan(c_k), both rounded to double.
constexpr double kTan[5] = {0.0, 0.198912367379658, 0.41421356237309503, 0.6681786379192989,
                            1.0};
constexpr double kAngle[5] = {0.0, 0.19634954084936207, 0.39269908169872414,
                              0.5890486225480862, 0.7853981633974483};
// tan((2k + 1) pi / 32): the boundaries between the k.
constexpr double kSplit[4] = {0.09849140335716425, 0.3033466836073424, 0.5345111359507917,
                              0.8206787908286604};

// atan(a / b) for 0 <= a <= b, b > 0.
inline double atan_ratio(double a, double b) {
  const int k = int(a > kSplit[0] * b) + int(a > kSplit[1] * b) + int(a > kSplit[2] * b) +
                int(a > kSplit[3] * b);
  const double c = kTan[k];
  const double r = (a - c * b) / (b + c * a);
  // The series' tail in z = r^2 by Estrin's scheme (a short chain of dependent steps).
  const double z = r * r, z2 = z * z, z4 = z2 * z2;
  const double p = (-1.0 / 3 + z * (1.0 / 5)) + z2 * (-1.0 / 7 + z * (1.0 / 9)) +
                   z4 * (-1.0 / 11 + z * (1.0 / 13));
  return kAngle[k] + (r + (r * z) * p);
}

// atan2(y, x) folded to |y|, |x|: the angle in [0, pi] of (x, |y|); 0 where x = y = 0.
inline double atan2_upper(double y, double x) {
  const double ax = std::fabs(x), ay = std::fabs(y);
  const bool steep = ay > ax;
  const double a = steep ? ax : ay, b = steep ? ay : ax;
  if (!(b > 0)) return 0;
  double t = atan_ratio(a, b);
  if (steep) t = kHalfPi - t;
  if (x < 0) t = kPi - t;
  return t;
}
}  // namespace angles_detail

// The polar angle in [0, pi] of (x, y, z) from its z axis, atan2(sqrt(x^2 + y^2), z).
inline double polar_angle(double rho, double z) { return angles_detail::atan2_upper(rho, z); }

// The azimuth in [0, 2 pi) of (x, y) (2 pi itself may come out by rounding, as from
// atan2(y, x) + 2 pi for tiny negative y); 0 for x = y = 0.
inline double azimuth(double y, double x) {
  const double t = angles_detail::atan2_upper(y, x);
  return y < 0 ? angles_detail::kTwoPi - t : t;
}

}  // namespace hedgehog

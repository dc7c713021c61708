// Gusty wind: partials, phases and the exact evaluation of w and wdot (maths in gust.h).
#include "sim/gust.h"

#include <algorithm>
#include <cmath>

namespace hedgehog {

namespace {
constexpr double kTwoPi = 6.28318530717958647692;
constexpr double kStillWind = 1e-9;  // m/s: below it the gusts do not travel
constexpr double kMaxFineAngle = 0.25;  // rad: omega_j |tau - tau_k| on the grid (gust.h)

// sum_{n=0..13} c_n x^n by Estrin's scheme, given x^2, x^4, x^8.
inline double estrin(const double* c, double x, double x2, double x4, double x8) {
  const double p0 = c[0] + c[1] * x, p1 = c[2] + c[3] * x, p2 = c[4] + c[5] * x,
               p3 = c[6] + c[7] * x, p4 = c[8] + c[9] * x, p5 = c[10] + c[11] * x,
               p6 = c[12] + c[13] * x;
  const double q0 = p0 + p1 * x2, q1 = p2 + p3 * x2, q2 = p4 + p5 * x2;
  return (q0 + q1 * x4) + (q2 + p6 * x4) * x8;
}
}  // namespace

std::uint64_t SplitMix64::next_bits() {
  state_ += 0x9E3779B97F4A7C15ULL;
  std::uint64_t z = state_;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

GustField::GustField(const Vec3& mean_wind, const GustParams& gust)
    : mean_(mean_wind), start_(gust.start) {
  const double speed2 = mean_wind.squaredNorm();
  if (std::sqrt(speed2) >= kStillWind) advection_ = mean_wind / speed2;
  sigma_[0] = sigma_[2] = gust.sigma_h;
  sigma_[1] = gust.sigma_v;
  gusty_ = gust.sigma_h != 0 || gust.sigma_v != 0;

  double sum = 0;  // sum_j f_j^(-2/3)
  for (int j = 0; j < kPartials; ++j) {
    const double f = gust.f_lo * std::pow(gust.f_hi / gust.f_lo, double(j) / (kPartials - 1));
    omega_[j] = kTwoPi * f;
    amplitude_[j] = std::pow(f, -1.0 / 3);
    sum += amplitude_[j] * amplitude_[j];
  }
  const double c = std::sqrt(2 / sum);  // sum_j alpha_j^2 / 2 = 1
  for (double& a : amplitude_) a *= c;
  const double omega_max = *std::max_element(omega_, omega_ + kPartials);
  while (omega_max * grid_ / 2 > kMaxFineAngle) grid_ /= 2;
  inv_grid_ = 1 / grid_;
  for (int j = 0; j < kPartials; ++j) {
    const double x = omega_[j] * grid_;  // <= 1/2
    taylor_[0][j] = 1;
    for (int n = 1; n <= kOrder; ++n) taylor_[n][j] = taylor_[n - 1][j] * x / n;
  }

  SplitMix64 random(gust.seed);
  for (int a = 0; a < 3; ++a)
    for (int j = 0; j < kPartials; ++j) {
      const double phi = kTwoPi * random.next_uniform();
      p_[a][j] = amplitude_[j] * std::cos(phi);
      q_[a][j] = amplitude_[j] * std::sin(phi);
    }
}

const GustField::GridPoint& GustField::grid_point(long long k) const {
  GridPoint& p = cache_[std::size_t(k) % kCached];
  if (p.ready && p.k == k) return p;
  const double tau = double(k) * grid_;
  double cos_phase[3][kPartials], sin_phase[3][kPartials];  // alpha_j {cos, sin}(theta + phi)
  for (int j = 0; j < kPartials; ++j) {
    const double c = std::cos(omega_[j] * tau), s = std::sin(omega_[j] * tau);
    for (int a = 0; a < 3; ++a) {
      cos_phase[a][j] = c * p_[a][j] - s * q_[a][j];
      sin_phase[a][j] = s * p_[a][j] + c * q_[a][j];
    }
  }
  for (int a = 0; a < 3; ++a)
    for (int n = 0; n <= kOrder; ++n) {
      // cos(theta + n pi / 2): cos, -sin, -cos, sin for n mod 4 = 0, 1, 2, 3.
      const double* phase = (n % 2 == 0) ? cos_phase[a] : sin_phase[a];
      const double sign = (n % 4 == 0 || n % 4 == 3) ? 1.0 : -1.0;
      double sum = 0;
      for (int j = 0; j < kPartials; ++j) sum += taylor_[n][j] * phase[j];
      p.b[a][n] = sign * sum;
    }
  for (int a = 0; a < 3; ++a) {
    for (int n = 0; n < kOrder; ++n) p.d[a][n] = (n + 1) * p.b[a][n + 1] * inv_grid_;
    p.d[a][kOrder] = 0;
  }
  p.k = k;
  p.ready = true;
  return p;
}

WindSample GustField::at(double t, const Vec3& x, const Vec3& v) const {
  WindSample out;
  out.wind = mean_;
  if (!gusty_) return out;
  const double tau = t + start_ - x.dot(advection_);
  const double dtau = 1 - v.dot(advection_);
  const double index = std::floor(tau * inv_grid_ + 0.5);
  const double fine = tau * inv_grid_ - index;  // x of gust.h, |x| <= 1/2
  const GridPoint& point = grid_point((long long)index);
  static_assert(kOrder == 13, "estrin() sums kOrder + 1 = 14 coefficients");
  const double x2 = fine * fine, x4 = x2 * x2, x8 = x4 * x4;
  for (int a = 0; a < 3; ++a) {
    const double g = estrin(point.b[a], fine, x2, x4, x8);
    const double dg = estrin(point.d[a], fine, x2, x4, x8);
    out.wind[a] += sigma_[a] * g;
    out.rate[a] = sigma_[a] * dg * dtau;
  }
  return out;
}

}  // namespace hedgehog

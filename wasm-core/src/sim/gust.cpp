// Gusty wind: partials, phases and the exact evaluation of w and wdot (maths in gust.h).
#include "sim/gust.h"

#include <algorithm>
#include <cmath>

namespace hedgehog {

namespace {
constexpr double kTwoPi = 6.28318530717958647692;
constexpr double kStillWind = 1e-9;  // m/s: below it the gusts do not travel
constexpr double kMaxFineAngle = 0.25;  // rad: |omega e| on the grid (see gust.h)

// 1 / (2k)! and 1 / (2k + 1)!, k = 0 ... 6.
constexpr double kInverseEven[7] = {1.0, 1.0 / 2, 1.0 / 24, 1.0 / 720, 1.0 / 40320,
                                    1.0 / 3628800, 1.0 / 479001600};
constexpr double kInverseOdd[7] = {1.0, 1.0 / 6, 1.0 / 120, 1.0 / 5040, 1.0 / 362880,
                                   1.0 / 39916800, 1.0 / 6227020800};

// cos x and sin x for |x| <= 0.25 by their Taylor series to x^12 and x^13, Horner in x^2:
// p <- 1 / (2k)! - x^2 p from k = 6 down to 0 (and the same with the odd factorials).
inline void small_angle_cos_sin(double x, double& c, double& s) {
  const double x2 = x * x;
  double pc = kInverseEven[6], ps = kInverseOdd[6];
  for (int k = 5; k >= 0; --k) {
    pc = kInverseEven[k] - x2 * pc;
    ps = kInverseOdd[k] - x2 * ps;
  }
  c = pc;
  s = x * ps;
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
  for (int j = 0; j < kPartials; ++j) {
    p.c[j] = std::cos(omega_[j] * tau);
    p.s[j] = std::sin(omega_[j] * tau);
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
  double g[3] = {0, 0, 0}, dg[3] = {0, 0, 0};
  const double index = std::floor(tau * inv_grid_ + 0.5);
  const double fine = tau - index * grid_;  // |fine| <= grid / 2
  const GridPoint& point = grid_point((long long)index);
  for (int j = 0; j < kPartials; ++j) {
    double cf, sf;
    small_angle_cos_sin(omega_[j] * fine, cf, sf);
    const double c = point.c[j] * cf - point.s[j] * sf;  // cos(omega_j tau)
    const double s = point.s[j] * cf + point.c[j] * sf;  // sin(omega_j tau)
    const double wc = omega_[j] * c, ws = omega_[j] * s;
    for (int a = 0; a < 3; ++a) {
      g[a] += c * p_[a][j] - s * q_[a][j];
      dg[a] -= ws * p_[a][j] + wc * q_[a][j];
    }
  }
  for (int k = 0; k < 3; ++k) {
    out.wind[k] += sigma_[k] * g[k];
    out.rate[k] = sigma_[k] * dg[k] * dtau;
  }
  return out;
}

}  // namespace hedgehog

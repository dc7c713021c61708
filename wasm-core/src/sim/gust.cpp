// Gusty wind: partials, phases and the exact evaluation of w and wdot (maths in gust.h).
#include "sim/gust.h"

#include <cmath>

namespace hedgehog {

namespace {
constexpr double kTwoPi = 6.28318530717958647692;
constexpr double kStillWind = 1e-9;  // m/s: below it the gusts do not travel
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

  SplitMix64 random(gust.seed);
  for (int a = 0; a < 3; ++a)
    for (int j = 0; j < kPartials; ++j) {
      const double phi = kTwoPi * random.next_uniform();
      cos_phase_[a][j] = std::cos(phi);
      sin_phase_[a][j] = std::sin(phi);
    }
}

WindSample GustField::at(double t, const Vec3& x, const Vec3& v) const {
  WindSample out;
  out.wind = mean_;
  if (!gusty_) return out;
  const double tau = t + start_ - x.dot(advection_);
  const double dtau = 1 - v.dot(advection_);
  double g[3] = {0, 0, 0}, dg[3] = {0, 0, 0};
  for (int j = 0; j < kPartials; ++j) {
    const double theta = omega_[j] * tau;
    const double c = std::cos(theta), s = std::sin(theta);
    const double a = amplitude_[j], da = omega_[j] * a;
    for (int k = 0; k < 3; ++k) {
      // cos(theta + phi) and sin(theta + phi)
      const double cp = c * cos_phase_[k][j] - s * sin_phase_[k][j];
      const double sp = s * cos_phase_[k][j] + c * sin_phase_[k][j];
      g[k] += a * cp;
      dg[k] -= da * sp;
    }
  }
  for (int k = 0; k < 3; ++k) {
    out.wind[k] += sigma_[k] * g[k];
    out.rate[k] = sigma_[k] * dg[k] * dtau;
  }
  return out;
}

}  // namespace hedgehog

// Gusty wind of model.md ("Beyond OmniAD"): a sum of J = 16 cosine partials per axis,
// frozen into the air and carried by the mean wind (Taylor's hypothesis).
//   f_j = f_lo (f_hi / f_lo)^(j / (J - 1)),  alpha_j = c f_j^(-1/3) with c such that
//   sum_j alpha_j^2 / 2 = 1 (each g_a has unit mean square),
//   g_a(tau) = sum_j alpha_j cos(2 pi f_j tau + phi_a,j),  phi_a,j = 2 pi u (splitmix64,
//   drawn for a = x (j = 0..15), then y, then z),
//   w(t, x) = wbar + (s_h g_x(tau), s_v g_y(tau), s_h g_z(tau)),
//   tau = t + start - (x . wbar) / |wbar|^2   (tau = t + start where |wbar| < 1e-9).
// Along the body's motion (velocity v) d tau / dt = 1 - (v . wbar) / |wbar|^2, so the
// wind's rate the added mass feels is exactly
//   wdot = (s_h g_x'(tau), s_v g_y'(tau), s_h g_z'(tau)) d tau / dt,
//   g_a'(tau) = -sum_j 2 pi f_j alpha_j sin(2 pi f_j tau + phi_a,j).
// Evaluation: the three axes share f_j and tau, so one sin/cos pair per partial,
//   cos(theta_j + phi) = cos theta_j cos phi - sin theta_j sin phi (cos phi, sin phi stored).
#pragma once

#include <cstdint>

#include "sim/quaternion.h"

namespace hedgehog {

// splitmix64 (Steele, Lea & Flood 2014) as model.md writes it; next() gives u in [0, 1).
class SplitMix64 {
 public:
  explicit SplitMix64(std::uint64_t seed) : state_(seed) {}
  std::uint64_t next_bits();
  double next_uniform() { return double(next_bits() >> 11) * 0x1.0p-53; }

 private:
  std::uint64_t state_;
};

struct GustParams {
  std::uint64_t seed = 0;
  double sigma_h = 0, sigma_v = 0;  // m/s
  double f_lo = 0.05, f_hi = 2;     // Hz
  double start = 0;                 // s, the scene time of t = 0 (sim.start)
};

struct WindSample {
  Vec3 wind = Vec3::Zero();  // w(t, x), world
  Vec3 rate = Vec3::Zero();  // dw/dt along the motion, world
};

class GustField {
 public:
  static constexpr int kPartials = 16;

  GustField() = default;  // steady: w = mean wind, wdot = 0
  GustField(const Vec3& mean_wind, const GustParams& gust);

  // False where sigma_h = sigma_v = 0: the wind is the mean wind everywhere.
  bool gusty() const { return gusty_; }
  const Vec3& mean() const { return mean_; }
  // The wind at time t (s since the first frame) at position x, and its rate along v.
  WindSample at(double t, const Vec3& x, const Vec3& v) const;

 private:
  Vec3 mean_ = Vec3::Zero();
  Vec3 advection_ = Vec3::Zero();  // wbar / |wbar|^2, or 0
  double start_ = 0;
  bool gusty_ = false;
  double sigma_[3] = {0, 0, 0};
  double omega_[kPartials] = {};      // 2 pi f_j
  double amplitude_[kPartials] = {};  // alpha_j
  double cos_phase_[3][kPartials] = {}, sin_phase_[3][kPartials] = {};
};

}  // namespace hedgehog

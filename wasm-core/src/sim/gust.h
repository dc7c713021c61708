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
// And theta_j = omega_j tau (omega_j = 2 pi f_j) by angle addition from a grid of times
// tau = k D + e, |e| <= D / 2, D = 2^-n s the largest with omega_max D / 2 <= 0.25:
//   cos(omega k D + omega e) = cos(omega k D) cos(omega e) - sin(omega k D) sin(omega e),
// where the grid point's 16 (cos, sin) pairs come from std::cos / std::sin once per grid
// point (kept in a small cache: a trajectory's tau moves by ~ h per step) and those of
// |omega e| <= 0.25 from their Taylor series to x^12 and x^13 (remainder < 1e-19). Same
// values to rounding as 16 calls of std::cos and std::sin per evaluation, at a fifth of the
// cost. With c_j, s_j = cos, sin(omega_j tau) and the per-axis constants
//   P_a,j = alpha_j cos phi_a,j, Q_a,j = alpha_j sin phi_a,j:
//   g_a = sum_j c_j P_a,j - s_j Q_a,j,   g_a' = -sum_j omega_j (s_j P_a,j + c_j Q_a,j).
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
  double p_[3][kPartials] = {}, q_[3][kPartials] = {};  // alpha_j cos phi, alpha_j sin phi
  double grid_ = 1, inv_grid_ = 1;  // D and 1 / D, s

  // cos and sin of omega_j k D at one grid point k.
  struct GridPoint {
    long long k = -1;
    bool ready = false;
    double c[kPartials], s[kPartials];
  };
  static constexpr int kCached = 4;  // grid points kept, direct-mapped by k mod kCached
  mutable GridPoint cache_[kCached];
  const GridPoint& grid_point(long long k) const;
};

}  // namespace hedgehog

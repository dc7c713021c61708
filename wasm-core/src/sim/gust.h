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
// Evaluation: around the nearest point tau_k = k D of a grid of times (D = 2^-n s, the largest
// with omega_max D / 2 <= 1/4), each axis is its Taylor polynomial in x = (tau - tau_k) / D,
// |x| <= 1/2, whose coefficients are computed once per grid point (a small cache keeps them:
// a trajectory's tau moves by ~ h per step):
//   g_a(tau_k + x D) = sum_{n=0..kOrder} b_a,n x^n,
//   b_a,n = sum_j ((omega_j D)^n / n!) alpha_j cos(omega_j tau_k + phi_a,j + n pi / 2),
// and cos(theta + n pi / 2) = cos theta, -sin theta, -cos theta, sin theta for n mod 4 =
// 0, 1, 2, 3. With c_j, s_j = cos, sin(omega_j tau_k) (std::cos / std::sin once per grid
// point) and the per-axis constants P_a,j = alpha_j cos phi_a,j, Q_a,j = alpha_j sin phi_a,j:
//   alpha_j cos(omega_j tau_k + phi_a,j) = c_j P_a,j - s_j Q_a,j,
//   alpha_j sin(omega_j tau_k + phi_a,j) = s_j P_a,j + c_j Q_a,j.
// The derivative is the polynomial's: g_a'(tau) = (1 / D) sum_n n b_a,n x^(n-1), with the
// coefficients d_a,n = (n + 1) b_a,n+1 / D kept beside the b_a,n. Both polynomials are
// evaluated by Estrin's scheme (pairs c_2i + c_2i+1 x, then pairs of pairs with x^2, x^4,
// x^8: four dependent steps instead of kOrder, and all six polynomials of a sample at once).
// Since omega_j D |x| <= 1/4 the remainders are below sum_j alpha_j 4^-(kOrder+1) /
// (kOrder+1)! ~ 2e-19 (value) and omega_max sum_j alpha_j 4^-kOrder / kOrder! ~ 1e-17
// omega_max (rate), and the rounding is that of the direct sum (|x| <= 1/2 and the terms are
// bounded by sum_j alpha_j e^(1/4)): the same values to rounding as 16 calls of std::cos and
// std::sin per evaluation, for 2 (kOrder + 1) multiply-adds per axis.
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
  static constexpr int kOrder = 13;  // degree of the Taylor polynomials in x
  double taylor_[kOrder + 1][kPartials] = {};  // (omega_j D)^n / n!

  // The Taylor coefficients b_a,n of the three axes at one grid point k.
  struct GridPoint {
    long long k = -1;
    bool ready = false;
    double b[3][kOrder + 1];  // g_a's Taylor coefficients in x
    double d[3][kOrder + 1];  // the derivative in tau: (n + 1) b_a,n+1 / D, and 0
  };
  static constexpr int kCached = 4;  // grid points kept, direct-mapped by k mod kCached
  mutable GridPoint cache_[kCached];
  const GridPoint& grid_point(long long k) const;
};

}  // namespace hedgehog

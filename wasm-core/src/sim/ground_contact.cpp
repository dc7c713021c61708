// Lowest point of the body and the ground-contact time within a step (maths in the header).
#include "sim/ground_contact.h"

#include <algorithm>
#include <cmath>

namespace hedgehog {

LowestPoint::LowestPoint(const double* vertices, int count)
    : vertices_(vertices), count_(vertices ? count : 0) {
  for (int i = 0; i < count_; ++i) {
    const double* p = vertices_ + 3 * i;
    radius_ = std::max(radius_, std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]));
  }
}

double LowestPoint::operator()(const State& y) const {
  if (count_ == 0) return y.x[1];
  const Vec3 up = rotation_matrix(y.q).row(1).transpose();
  double low = INFINITY;
  for (int i = 0; i < count_; ++i) {
    const double* p = vertices_ + 3 * i;
    low = std::min(low, up[0] * p[0] + up[1] * p[1] + up[2] * p[2]);
  }
  return y.x[1] + low;
}

double contact_time(const BodyParams& body, double t, const State& y, const State& k1, double h,
                    double gap_at_h, const LowestPoint& lowest, double ground, double tol,
                    CoefficientFields& fields) {
  auto gap = [&](double tau) {
    return lowest(rk4_step(body, t, y, k1, tau, fields)) - ground;
  };
  // Bracket [lo, hi] with gap(lo) > 0 >= gap(hi); flo, fhi are the values the secant uses
  // (Illinois: the value of an end kept twice in a row is halved).
  double lo = 0, hi = h, flo = lowest(y) - ground, fhi = gap_at_h, ghi = fhi;
  int kept = 0;  // +1: lo was kept last time, -1: hi was kept last time
  for (int it = 0; it < 100 && ghi < -tol && hi - lo > 1e-14 * h; ++it) {
    double c = hi - fhi * (hi - lo) / (fhi - flo);
    if (!(c > lo && c < hi)) c = 0.5 * (lo + hi);
    const double gc = gap(c);
    if (gc > 0 && gc <= tol) return c;  // above the ground by less than tol
    if (gc <= 0) {
      hi = c;
      fhi = ghi = gc;
      if (kept == 1) flo *= 0.5;
      kept = 1;
    } else {
      lo = c;
      flo = gc;
      if (kept == -1) fhi *= 0.5;
      kept = -1;
    }
  }
  return hi;
}

}  // namespace hedgehog

// The body's lowest point and the time within a step at which it reaches the ground.
//   lowest(y) = x_y + min_p (R(q) p)_y = x_y + min_p (row 1 of R(q)) . p over the body-frame
//   vertices p (x_y alone without vertices). No vertex can be lower than x_y - r with
//   r = max |p|, which lets most steps skip the vertex loop.
//   Contact time: see simulation.h (Illinois regula falsi on a partial RK4 step).
#pragma once

#include "sim/dynamics.h"

namespace hedgehog {

class LowestPoint {
 public:
  LowestPoint(const double* vertices, int count);
  double operator()(const State& y) const;
  // False when no vertex can be at or below the height `ground` in state y.
  bool may_touch(const State& y, double ground) const { return y.x[1] - radius_ <= ground; }

 private:
  const double* vertices_;
  int count_;
  double radius_ = 0;
};

// tau in (0, h] with lowest(step(tau)) = ground to tol, given lowest(y) > ground and
// gap_at_h = lowest(step(h)) - ground <= 0, where step(tau) is the RK4 step of size tau from
// y at time t with rate k1.
double contact_time(const BodyParams& body, double t, const State& y, const State& k1, double h,
                    double gap_at_h, const LowestPoint& lowest, double ground, double tol,
                    CoefficientFields& fields);

}  // namespace hedgehog

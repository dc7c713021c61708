// Degree weights of the fit's priors (see prior.h for the maths and the choice of numbers).
#include "fit/prior.h"

#include <cmath>

namespace hedgehog {

double prior_weight(int prior, int degree) {
  if (prior != kPriorSmooth) return 1.0;
  const double L = kSmoothPriorUnitDegree, l = degree;
  const double ratio = (kSmoothPriorShift + l * (l + 1)) / (kSmoothPriorShift + L * (L + 1));
  return std::pow(ratio, kSmoothPriorPower);
}

}  // namespace hedgehog

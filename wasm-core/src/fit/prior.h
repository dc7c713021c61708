// The fit's prior (model.md "A smoother fit"): a diagonal weight W on the coefficients, one
// value per degree, in the penalty lambda ||W^1/2 (A' - A)||^2 of the fit.
//
//   paper   w(l) = 1: the fit of HedgehogAD eq. 2-3, the default of a design naming no prior.
//   smooth  w(l) = ((c + l(l+1)) / (c + L(L+1)))^p,  c = 20, L = 8, p = 3.
//
// The smooth weight is a Sobolev-type (Matern-like) norm: l(l+1) is the eigenvalue of -Laplace
// on the sphere for degree l, so sum_k w(l_k) a_k^2 is ||(c - Laplace)^(p/2) f||^2 up to the
// normalisation, which puts w = 1 at degree L = 8. Why these numbers (docs/model.md, "A
// smoother fit", measured at M = 500, N = 30, lambda = 1):
//  - Below L the weight is small (w(0) = 0.0103, w(3) = 0.042) next to the data term's M/4pi
//    = 40 per well-sampled degree, so a fit shrinks the low degrees by lambda w / (M/4pi +
//    lambda w) < 0.1% (the paper's fit: 2.45% at every degree) and an edit meets its arrows.
//  - Beyond what 500 samples resolve (l > ~20) the weight is large (w(22) = 183, w(30) =
//    1101), so the fit no longer puts energy between the samples: the fitted sphere is
//    isotropic to 0.013% (the paper's: 126%), plates between the samples within 0.03% (force)
//    and 1.3% (torque) rms of the per-face model.
//  - p = 3 keeps the kernel Y W^-1 Y^T of an edit local: a 40-arrow scale edit changes the
//    field beyond twice the brush radius by 0.22% of its change inside (p = 2 with the same
//    L: 1%; the paper's fit: 8%); larger p or smaller c spread it (c = 2, p = 3: 19%).
#pragma once

namespace hedgehog {

// The priors, as the C API numbers them (hh_fit_prior).
constexpr int kPriorPaper = 0;
constexpr int kPriorSmooth = 1;

constexpr double kSmoothPriorShift = 20;  // c
constexpr int kSmoothPriorUnitDegree = 8;  // L, where w(L) = 1
constexpr double kSmoothPriorPower = 3;   // p

inline bool valid_prior(int prior) { return prior == kPriorPaper || prior == kPriorSmooth; }

// w(l) of the prior (valid_prior(prior) assumed).
double prior_weight(int prior, int degree);

}  // namespace hedgehog

// The regularised fit of HedgehogAD eq. 2-3 (model.md, "The fit", "A smoother fit").
//
// Y is M x K, Y[i,k] = Y_k(d_i) at the M Fibonacci samples; W = diag(w(l_k)) the prior's
// degree weight (fit/prior.h; W = I for the paper's prior). An edit turns C = Y A into
// C_edited and the new coefficients minimise
//   ||Y A' - C_edited||^2 + lambda ||W^1/2 (A' - A)||^2:
//   dense (paper):  A' = (Y^T Y + lambda W)^-1 (Y^T C_edited + lambda W A)        K x K solve
//   Woodbury:       A' = A + W^-1 Y^T (Y W^-1 Y^T + lambda I)^-1 (C_edited - Y A)  M x M
// (the two agree since (Y^T Y + lambda W) W^-1 Y^T = Y^T (Y W^-1 Y^T + lambda I), and the
// dense right-hand side is (Y^T Y + lambda W) A + Y^T r). With G = (Y W^-1 Y^T + lambda I)^-1
// and P = W^-1 Y^T G built once per (M, N, lambda, prior), and r = C_edited - C zero outside
// the selection S (C = Y A):
//   A'   = A + P[:, S] r_S
//   Y A' = Y A + Y W^-1 Y^T G r = C + (G^-1 - lambda I) G r = C_edited - lambda G[:, S] r_S
// so an edit costs O((K + M) |S|) whatever the prior. The Woodbury form stays defined at
// lambda = 0 (the W-smallest change of A meeting C_edited exactly) as long as Y W^-1 Y^T is
// non-singular (M <= K and well-spread samples); the dense form needs lambda > 0.
// Fitting a whole field from A = 0 is the edit with S = all samples and C_edited = target:
//   X = (Y W^-1 Y^T + lambda I)^-1 target (two triangular solves with the Cholesky factor L),
//   A = W^-1 Y^T X,  Y A = target - lambda X,
// which needs neither G nor P: a factorisation is created with L only (the M^3 / 3 of the
// Cholesky), and G (M^3) and P^T (K M^2) are formed on the first fast edit or by
// prepare_edits(), so that fitting the first preset does not wait for them.
//
// Storage: L column-major M x M (lower triangle); G (symmetric) and P^T row-major M x M and
// M x K, so that the columns G[:, i] and P[:, i] the edit needs are contiguous rows.
// Factorisations live in a small module-level LRU cache keyed by (M, N, lambda, prior); fitters
// share them, and G and P^T formed later count toward the cache's memory limit from then on.
#pragma once

#include <memory>
#include <vector>

#include "fit/edits.h"
#include "fit/prior.h"

namespace hedgehog {

constexpr int kMaxFitSamples = 100000;
constexpr int kMaxFitDegree = 60;
// Memory bound on one factorisation: 3 M^2 + 2 M K doubles (Y W^-1 Y^T, L, G, Y and P^T).
// 3.2e7 doubles = 256 MB; M = 500, N = 30 needs 1.7e6.
constexpr double kMaxFitDoubles = 3.2e7;

// Y and the samples for one (M, N); shared by every lambda and prior.
struct FitBasis {
  int samples = 0, degree = 0, count = 0;  // M, N, K
  std::vector<double> dirs;                // M x 3
  std::vector<double> Y;                   // M x K row-major
};

// The prior's weights and Y W^-1 Y^T for one (M, N, prior); shared by every lambda.
struct FitGram {
  std::shared_ptr<const FitBasis> basis;
  int prior = kPriorPaper;
  std::vector<double> weight;      // K: w(l_k); empty for the paper's prior (W = I)
  std::vector<double> inv_weight;  // K: 1 / w(l_k); empty for the paper's prior
  std::vector<double> gram;        // M x M, Y W^-1 Y^T (lower triangle filled)
};

struct DenseFactor;  // the Cholesky factor of Y^T Y + lambda W (K x K), Eigen inside

// The Cholesky factor for one (M, N, lambda, prior); G and P^T, built on first need; and,
// built on first use, the dense factor.
struct FitFactors {
  std::shared_ptr<const FitBasis> basis;
  std::shared_ptr<const FitGram> gram;
  double lambda = 1;
  int prior() const { return gram->prior; }
  std::vector<double> L;   // M x M column-major, lower triangle: L L^T = Y W^-1 Y^T + lambda I
  std::vector<double> G;   // M x M, symmetric: row i = G[:, i] (empty until prepared)
  std::vector<double> Pt;  // M x K row-major: row i = P[:, i] (empty until prepared)
  std::shared_ptr<DenseFactor> dense;
  bool edits_prepared() const { return !Pt.empty(); }
  ~FitFactors();
};

// Validates (M, N, lambda, prior) and returns the cached factorisation or builds it:
// HH_BAD_ARGUMENT for numbers out of range or an unknown prior, HH_NOT_CONVERGED when
// Y W^-1 Y^T + lambda I is not (numerically) positive definite.
int fit_factors(int samples, int degree, double lambda, int prior,
                std::shared_ptr<FitFactors>* out);
// Forms G and P^T if they are not built yet (they are shared by every fitter of these
// numbers), then drops least recently used factorisations beyond the cache's memory limit.
void prepare_edits(FitFactors* factors);
// How many (M, N, lambda, prior) factorisations were built so far (the cache's misses), for tests.
long fit_factorisations_built();
// Bytes held by the cached factorisations (L, G, P^T and dense factors), for tests.
double fit_cache_bytes();
// The 6-nearest-neighbour table for M samples (min(6, M-1) per row), cached per M.
std::shared_ptr<const std::vector<int>> fit_neighbours(const FitBasis& basis);

// One fitter: a shared factorisation plus its own scratch buffers, so that the fast edit
// allocates nothing after the first call. All arrays row-major: A K x 3, C M x 3.
class Fitter {
 public:
  explicit Fitter(std::shared_ptr<FitFactors> factors);
  int samples() const { return basis_->samples; }
  int degree() const { return basis_->degree; }
  int count() const { return basis_->count; }
  double lambda() const { return f_->lambda; }
  int prior() const { return f_->prior(); }

  // The Woodbury edit (O(K |S|)). C must be Y A (as returned by the previous edit, a fit or
  // arrows()): the residual outside S is taken to be zero. On failure writes nothing.
  // Outputs may alias inputs.
  int edit(const double* A, const double* C, const double* origin, int op,
           const double* params, const int* indices, const double* weights, int selected,
           double* A_out, double* C_out);
  // The paper's dense form (lambda > 0) with the prior's W, the reference: A' by the K x K
  // Cholesky solve of (Y^T Y + lambda W) A' = Y^T C_edited + lambda W A, the arrows as Y A'.
  int edit_dense(const double* A, const double* C, const double* origin, int op,
                 const double* params, const int* indices, const double* weights,
                 int selected, double* A_out, double* C_out);
  // Forgets the dense factor (shared by every fitter of this (M, N, lambda, prior)).
  void drop_dense_factor() { f_->dense.reset(); }
  // Builds G and P^T now (the first edit would otherwise).
  void prepare_edits() { hedgehog::prepare_edits(f_.get()); }
  // X = (Y W^-1 Y^T + lambda I)^-1 target by the Cholesky factor, A = W^-1 Y^T X,
  // Y A = target - lambda X. Does not need (nor build) G and P^T.
  int fit_arrows(const double* target, double* A_out, double* C_out);
  // C = Y A.
  int arrows(const double* A, double* C_out) const;

 private:
  int prepare(const double* A, const double* C, const double* origin, int op,
              const double* params, const int* indices, const double* weights, int selected,
              const double* A_out, const double* C_out, Edit* e);
  // ax/cx planar buffers hold A and C on entry; adds P[:, S] r and r - lambda G[:, S] r.
  void apply(const int* indices, int selected, const double* r);
  int write_out(double* A_out, double* C_out);

  std::shared_ptr<FitFactors> f_;
  const FitBasis* basis_;
  std::shared_ptr<const std::vector<int>> neighbours_;
  SelectionStamp seen_;
  std::vector<double> r_;        // |S| x 3 residual (M x 3 capacity)
  std::vector<double> rs_;       // |S| x 3, -lambda r
  std::vector<double> a_;        // 3 x K planar A
  std::vector<double> c_;        // 3 x M planar C
  std::vector<double> dense_c_;  // M x 3 C_edited for the dense form
};

}  // namespace hedgehog

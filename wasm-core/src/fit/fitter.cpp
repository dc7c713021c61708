// The regularised fit (see fitter.h for the maths): building and caching the factorisations,
// and the edit kernels.
//
// Building, per (M, N): Y row by row with ShBasis. Per prior: Y W^-1 Y^T by a symmetric
// rank-K update of Y W^-1/2. Per lambda: the Cholesky factor L L^T = Y W^-1 Y^T + lambda I
// (refused unless it succeeds and its reciprocal condition estimate exceeds kMinRcond, so
// lambda = 0 with M > K or clustered samples gives HH_NOT_CONVERGED rather than noise); on the
// first fast edit (or prepare_edits), G = L^-T L^-1 symmetrised and P^T = G Y W^-1. Fits from
// A = 0 use L alone. The dense reference factors Y^T Y + lambda W (K x K) on first use.
// The paper's prior (W = I) skips every multiplication by W, so its numbers are unchanged.
//
// The fast edit keeps A and C planar (x, y and z components each contiguous) so that the
// inner loops, P[:, i] r_i summed four selected columns at a time, run over contiguous
// memory and vectorise; everything is computed into the fitter's buffers and copied out only
// once it is known to be finite, so a refused edit leaves the outputs untouched.
#include "fit/fitter.h"

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>

#include "bindings/api_errors.h"
#include "bindings/hedgehog_api.h"
#include "fit/prior.h"
#include "sh/samples.h"
#include "sh/spherical_harmonics.h"

namespace hedgehog {

struct DenseFactor {
  Eigen::LLT<Eigen::MatrixXd> llt;
};

FitFactors::~FitFactors() = default;

namespace {

using RowMat = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
using Rows3 = Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>;

// Below this reciprocal condition number (1-norm estimate) of Y Y^T + lambda I the fit would
// amplify rounding beyond the accuracy model.md asks for; refuse instead.
constexpr double kMinRcond = 1e-12;
constexpr std::size_t kMaxCachedFactors = 8;
constexpr std::size_t kMaxCachedBases = 3;
constexpr std::size_t kMaxCachedGrams = 4;
constexpr std::size_t kMaxCachedNeighbours = 4;
constexpr double kFactorCacheBytes = 160e6;

long g_built = 0;

// Most recently used first.
std::vector<std::shared_ptr<FitFactors>>& factor_cache() {
  static std::vector<std::shared_ptr<FitFactors>> cache;
  return cache;
}
std::vector<std::shared_ptr<const FitBasis>>& basis_cache() {
  static std::vector<std::shared_ptr<const FitBasis>> cache;
  return cache;
}
std::vector<std::shared_ptr<const FitGram>>& gram_cache() {
  static std::vector<std::shared_ptr<const FitGram>> cache;
  return cache;
}
std::vector<std::pair<int, std::shared_ptr<const std::vector<int>>>>& neighbour_cache() {
  static std::vector<std::pair<int, std::shared_ptr<const std::vector<int>>>> cache;
  return cache;
}

template <class T>
void touch(std::vector<T>& cache, std::size_t i) {
  std::rotate(cache.begin(), cache.begin() + i, cache.begin() + i + 1);
}

double factor_bytes(const FitFactors& f) {
  double n = double(f.L.size() + f.G.size() + f.Pt.size());
  if (f.dense) n += double(f.basis->count) * f.basis->count;
  return 8.0 * n;
}

std::shared_ptr<const FitBasis> basis_for(int samples, int degree) {
  auto& cache = basis_cache();
  for (std::size_t i = 0; i < cache.size(); ++i) {
    if (cache[i]->samples == samples && cache[i]->degree == degree) {
      touch(cache, i);
      return cache.front();
    }
  }
  auto b = std::make_shared<FitBasis>();
  const int M = samples, K = sh_count(degree);
  b->samples = M;
  b->degree = degree;
  b->count = K;
  b->dirs.resize(3 * std::size_t(M));
  fibonacci_samples(M, b->dirs.data());
  b->Y.resize(std::size_t(M) * K);
  const ShBasis sh(degree);
  for (int i = 0; i < M; ++i)
    sh.eval(b->dirs[3 * i], b->dirs[3 * i + 1], b->dirs[3 * i + 2], &b->Y[std::size_t(i) * K]);
  cache.insert(cache.begin(), b);
  if (cache.size() > kMaxCachedBases) cache.pop_back();
  return b;
}

// W's diagonal and Y W^-1 Y^T for (M, N, prior), cached.
std::shared_ptr<const FitGram> gram_for(int samples, int degree, int prior) {
  auto& cache = gram_cache();
  for (std::size_t i = 0; i < cache.size(); ++i) {
    const FitBasis& b = *cache[i]->basis;
    if (b.samples == samples && b.degree == degree && cache[i]->prior == prior) {
      touch(cache, i);
      return cache.front();
    }
  }
  auto g = std::make_shared<FitGram>();
  g->basis = basis_for(samples, degree);
  g->prior = prior;
  const int M = samples, K = g->basis->count;
  Eigen::Map<const RowMat> Y(g->basis->Y.data(), M, K);
  g->gram.assign(std::size_t(M) * M, 0.0);
  Eigen::Map<Eigen::MatrixXd> gram(g->gram.data(), M, M);
  if (prior == kPriorPaper) {
    gram.selfadjointView<Eigen::Lower>().rankUpdate(Y);
  } else {
    g->weight.resize(K);
    g->inv_weight.resize(K);
    Eigen::VectorXd root(K);  // W^-1/2
    for (int l = 0; l <= degree; ++l) {
      const double w = prior_weight(prior, l);
      for (int k = l * l; k < (l + 1) * (l + 1); ++k) {
        g->weight[k] = w;
        g->inv_weight[k] = 1.0 / w;
        root[k] = 1.0 / std::sqrt(w);
      }
    }
    const RowMat scaled = Y * root.asDiagonal();
    gram.selfadjointView<Eigen::Lower>().rankUpdate(scaled);
  }
  cache.insert(cache.begin(), g);
  if (cache.size() > kMaxCachedGrams) cache.pop_back();
  return g;
}

// Drops least recently used factorisations (never the most recent one) beyond the limits.
void trim_factor_cache() {
  auto& cache = factor_cache();
  double bytes = 0;
  for (const auto& c : cache) bytes += factor_bytes(*c);
  while (cache.size() > 1 && (cache.size() > kMaxCachedFactors || bytes > kFactorCacheBytes)) {
    bytes -= factor_bytes(*cache.back());
    cache.pop_back();
  }
}


// (x, y, z)[k] += sum_j table[idx[j] * len + k] * r_j for k < len: the columns P[:, S] (or
// G[:, S]) of an edit times its residual rows r_j, into planar outputs. Four selected rows
// at a time, so each output element is loaded and stored once per four rows.
void accumulate_rows(const double* table, int len, const int* idx, int n, const double* r,
                     double* __restrict x, double* __restrict y, double* __restrict z) {
  int j = 0;
  for (; j + 4 <= n; j += 4) {
    const double* __restrict p0 = table + std::size_t(idx[j]) * len;
    const double* __restrict p1 = table + std::size_t(idx[j + 1]) * len;
    const double* __restrict p2 = table + std::size_t(idx[j + 2]) * len;
    const double* __restrict p3 = table + std::size_t(idx[j + 3]) * len;
    const double* q = r + 3 * j;
    const double x0 = q[0], y0 = q[1], z0 = q[2], x1 = q[3], y1 = q[4], z1 = q[5];
    const double x2 = q[6], y2 = q[7], z2 = q[8], x3 = q[9], y3 = q[10], z3 = q[11];
    for (int k = 0; k < len; ++k) {
      const double a0 = p0[k], a1 = p1[k], a2 = p2[k], a3 = p3[k];
      x[k] += (a0 * x0 + a1 * x1) + (a2 * x2 + a3 * x3);
      y[k] += (a0 * y0 + a1 * y1) + (a2 * y2 + a3 * y3);
      z[k] += (a0 * z0 + a1 * z1) + (a2 * z2 + a3 * z3);
    }
  }
  for (; j < n; ++j) {
    const double* __restrict p0 = table + std::size_t(idx[j]) * len;
    const double x0 = r[3 * j], y0 = r[3 * j + 1], z0 = r[3 * j + 2];
    for (int k = 0; k < len; ++k) {
      x[k] += p0[k] * x0;
      y[k] += p0[k] * y0;
      z[k] += p0[k] * z0;
    }
  }
}

}  // namespace

long fit_factorisations_built() { return g_built; }

double fit_cache_bytes() {
  double bytes = 0;
  for (const auto& c : factor_cache()) bytes += factor_bytes(*c);
  return bytes;
}

int fit_factors(int samples, int degree, double lambda, int prior,
                std::shared_ptr<FitFactors>* out) {
  if (samples < 1 || samples > kMaxFitSamples)
    return fail(HH_BAD_ARGUMENT, "samples must be in 1.." + std::to_string(kMaxFitSamples));
  if (degree < 0 || degree > kMaxFitDegree)
    return fail(HH_BAD_ARGUMENT, "degree must be in 0.." + std::to_string(kMaxFitDegree));
  if (!std::isfinite(lambda) || !(lambda >= 0))
    return fail(HH_BAD_ARGUMENT, "lambda must be finite and >= 0");
  if (!valid_prior(prior))
    return fail(HH_BAD_ARGUMENT, "unknown fit prior " + std::to_string(prior) +
                                     " (0: paper, 1: smooth)");
  lambda += 0.0;  // -0 -> +0, one cache key
  const double M = samples, K = sh_count(degree);
  if (3 * M * M + 2 * M * K > kMaxFitDoubles)
    return fail(HH_BAD_ARGUMENT, "the fit of " + std::to_string(samples) + " samples at degree " +
                                     std::to_string(degree) + " needs too much memory");

  auto& cache = factor_cache();
  for (std::size_t i = 0; i < cache.size(); ++i) {
    const FitFactors& f = *cache[i];
    if (f.basis->samples == samples && f.basis->degree == degree && f.lambda == lambda &&
        f.prior() == prior) {
      touch(cache, i);
      *out = cache.front();
      return HH_OK;
    }
  }

  auto gram = gram_for(samples, degree, prior);
  const int m = samples;
  auto f = std::make_shared<FitFactors>();
  f->basis = gram->basis;
  f->gram = gram;
  f->lambda = lambda;
  f->L = gram->gram;  // factored in place: L in the lower triangle
  Eigen::Map<Eigen::MatrixXd> H(f->L.data(), m, m);
  H.diagonal().array() += lambda;
  Eigen::LLT<Eigen::Ref<Eigen::MatrixXd>, Eigen::Lower> llt(H);
  if (llt.info() != Eigen::Success)
    return fail(HH_NOT_CONVERGED, "Y W^-1 Y^T + lambda I is not positive definite (lambda = 0 "
                                  "needs no more samples than basis functions)");
  const double rc = llt.rcond();
  if (!(rc > kMinRcond))
    return fail(HH_NOT_CONVERGED, "Y W^-1 Y^T + lambda I is too ill-conditioned to fit (reciprocal "
                                  "condition " + std::to_string(rc) + "); raise lambda");
  ++g_built;

  cache.insert(cache.begin(), f);
  trim_factor_cache();
  *out = f;
  return HH_OK;
}

void prepare_edits(FitFactors* f) {
  if (f->edits_prepared()) return;
  const int m = f->basis->samples, k = f->basis->count;
  // G = L^-T L^-1 I, formed in its own storage and symmetrised in place (so the peak stays at
  // the 3 M^2 + 2 M K doubles of the memory bound).
  f->G.assign(std::size_t(m) * m, 0.0);
  Eigen::Map<Eigen::MatrixXd> G(f->G.data(), m, m);
  G.diagonal().setOnes();
  const Eigen::Map<const Eigen::MatrixXd> L(f->L.data(), m, m);
  L.triangularView<Eigen::Lower>().solveInPlace(G);
  L.triangularView<Eigen::Lower>().adjoint().solveInPlace(G);
  for (int j = 0; j < m; ++j)
    for (int i = j + 1; i < m; ++i) G(i, j) = G(j, i) = 0.5 * (G(i, j) + G(j, i));
  f->Pt.resize(std::size_t(m) * k);
  Eigen::Map<RowMat> Pt(f->Pt.data(), m, k);
  Pt.noalias() = Eigen::Map<const RowMat>(f->G.data(), m, m) *
                 Eigen::Map<const RowMat>(f->basis->Y.data(), m, k);
  const auto& inv_weight = f->gram->inv_weight;  // P^T = G Y W^-1
  if (!inv_weight.empty())
    Pt.array().rowwise() *= Eigen::Map<const Eigen::RowVectorXd>(inv_weight.data(), k).array();
  // The factorisation grew: it counts as used now, and the cache may have to shed others.
  auto& cache = factor_cache();
  for (std::size_t i = 0; i < cache.size(); ++i) {
    if (cache[i].get() == f) {
      touch(cache, i);
      break;
    }
  }
  trim_factor_cache();
}

std::shared_ptr<const std::vector<int>> fit_neighbours(const FitBasis& basis) {
  auto& cache = neighbour_cache();
  for (std::size_t i = 0; i < cache.size(); ++i) {
    if (cache[i].first == basis.samples) {
      touch(cache, i);
      return cache.front().second;
    }
  }
  auto table = std::make_shared<const std::vector<int>>(
      nearest_neighbours(basis.dirs.data(), basis.samples, kSmoothNeighbours));
  cache.insert(cache.begin(), {basis.samples, table});
  if (cache.size() > kMaxCachedNeighbours) cache.pop_back();
  return table;
}

Fitter::Fitter(std::shared_ptr<FitFactors> factors)
    : f_(std::move(factors)), basis_(f_->basis.get()) {
  const int M = basis_->samples, K = basis_->count;
  seen_.resize(M);
  r_.resize(3 * std::size_t(M));
  rs_.resize(3 * std::size_t(M));
  a_.resize(3 * std::size_t(K));
  c_.resize(3 * std::size_t(M));
}

int Fitter::prepare(const double* A, const double* C, const double* origin, int op,
                    const double* params, const int* indices, const double* weights,
                    int selected, const double* A_out, const double* C_out, Edit* e) {
  const int M = basis_->samples, K = basis_->count;
  if (!A || !C) return fail(HH_BAD_ARGUMENT, "the edit needs the coefficients and the arrows");
  if (!A_out || !C_out) return fail(HH_BAD_ARGUMENT, "the edit needs output arrays");
  if (int s = parse_edit(op, params, indices, weights, selected, origin, M, seen_, e)) return s;
  if (!all_finite(A, 3L * K)) return fail(HH_BAD_ARGUMENT, "coefficients are not finite");
  if (!all_finite(C, 3L * M)) return fail(HH_BAD_ARGUMENT, "arrows are not finite");
  int per_row = 0;
  const int* nb = nullptr;
  if (op == HH_OP_SMOOTH) {
    if (!neighbours_) neighbours_ = fit_neighbours(*basis_);
    per_row = M > 1 ? int(neighbours_->size() / M) : 0;
    nb = neighbours_->data();
  }
  edit_residual(*e, C, nb, per_row, r_.data());
  return HH_OK;
}

void Fitter::apply(const int* idx, int n, const double* r) {
  const int K = basis_->count, M = basis_->samples;
  const double lambda = f_->lambda;
  accumulate_rows(f_->Pt.data(), K, idx, n, r, a_.data(), a_.data() + K, a_.data() + 2 * K);
  double* __restrict cx = c_.data();
  double* __restrict cy = cx + M;
  double* __restrict cz = cy + M;
  if (lambda != 0) {
    const double* G = f_->G.data();
    double* s = rs_.data();
    for (int j = 0; j < 3 * n; ++j) s[j] = -lambda * r[j];
    accumulate_rows(G, M, idx, n, s, cx, cy, cz);
  }
  for (int j = 0; j < n; ++j) {  // C_edited = C + r on the selection
    const int i = idx[j];
    cx[i] += r[3 * j];
    cy[i] += r[3 * j + 1];
    cz[i] += r[3 * j + 2];
  }
}

int Fitter::write_out(double* A_out, double* C_out) {
  const int K = basis_->count, M = basis_->samples;
  if (!all_finite(a_.data(), 3L * K) || !all_finite(c_.data(), 3L * M))
    return fail(HH_BAD_ARGUMENT, "the edit would make the field non-finite");
  const double *ax = a_.data(), *ay = ax + K, *az = ay + K;
  for (int k = 0; k < K; ++k) {
    A_out[3 * k] = ax[k];
    A_out[3 * k + 1] = ay[k];
    A_out[3 * k + 2] = az[k];
  }
  const double *cx = c_.data(), *cy = cx + M, *cz = cy + M;
  for (int i = 0; i < M; ++i) {
    C_out[3 * i] = cx[i];
    C_out[3 * i + 1] = cy[i];
    C_out[3 * i + 2] = cz[i];
  }
  return HH_OK;
}

int Fitter::edit(const double* A, const double* C, const double* origin, int op,
                 const double* params, const int* indices, const double* weights, int selected,
                 double* A_out, double* C_out) {
  Edit e;
  if (int s = prepare(A, C, origin, op, params, indices, weights, selected, A_out, C_out, &e))
    return s;
  if (!f_->edits_prepared()) hedgehog::prepare_edits(f_.get());
  const int K = basis_->count, M = basis_->samples;
  double *ax = a_.data(), *ay = ax + K, *az = ay + K;
  for (int k = 0; k < K; ++k) {
    ax[k] = A[3 * k];
    ay[k] = A[3 * k + 1];
    az[k] = A[3 * k + 2];
  }
  double *cx = c_.data(), *cy = cx + M, *cz = cy + M;
  for (int i = 0; i < M; ++i) {
    cx[i] = C[3 * i];
    cy[i] = C[3 * i + 1];
    cz[i] = C[3 * i + 2];
  }
  apply(e.indices, e.count, r_.data());
  return write_out(A_out, C_out);
}

int Fitter::edit_dense(const double* A, const double* C, const double* origin, int op,
                       const double* params, const int* indices, const double* weights,
                       int selected, double* A_out, double* C_out) {
  const double lambda = f_->lambda;
  if (!(lambda > 0)) return fail(HH_BAD_ARGUMENT, "the dense form needs lambda > 0");
  Edit e;
  if (int s = prepare(A, C, origin, op, params, indices, weights, selected, A_out, C_out, &e))
    return s;
  const int K = basis_->count, M = basis_->samples;
  Eigen::Map<const RowMat> Y(basis_->Y.data(), M, K);
  const auto& weight = f_->gram->weight;  // empty: W = I
  if (!f_->dense) {
    Eigen::MatrixXd H = Eigen::MatrixXd::Zero(K, K);
    H.selfadjointView<Eigen::Lower>().rankUpdate(Y.transpose());
    if (weight.empty())
      H.diagonal().array() += lambda;
    else
      H.diagonal() += lambda * Eigen::Map<const Eigen::VectorXd>(weight.data(), K);
    auto d = std::make_shared<DenseFactor>();
    d->llt.compute(H);
    if (d->llt.info() != Eigen::Success)
      return fail(HH_NOT_CONVERGED, "Y^T Y + lambda W is not positive definite");
    f_->dense = d;
  }
  dense_c_.assign(C, C + 3 * std::size_t(M));
  for (int j = 0; j < e.count; ++j)
    for (int c = 0; c < 3; ++c) dense_c_[3 * std::size_t(e.indices[j]) + c] += r_[3 * j + c];
  Rows3 rhs = Y.transpose() * Eigen::Map<const Rows3>(dense_c_.data(), M, 3);
  if (weight.empty())
    rhs += lambda * Eigen::Map<const Rows3>(A, K, 3);
  else
    rhs += lambda * Eigen::Map<const Eigen::VectorXd>(weight.data(), K).asDiagonal() *
           Eigen::Map<const Rows3>(A, K, 3);
  const Rows3 A_new = f_->dense->llt.solve(rhs);
  const Rows3 C_new = Y * A_new;
  if (!A_new.allFinite() || !C_new.allFinite())
    return fail(HH_BAD_ARGUMENT, "the edit would make the field non-finite");
  std::memcpy(A_out, A_new.data(), sizeof(double) * 3 * std::size_t(K));
  std::memcpy(C_out, C_new.data(), sizeof(double) * 3 * std::size_t(M));
  return HH_OK;
}

int Fitter::fit_arrows(const double* target, double* A_out, double* C_out) {
  const int M = basis_->samples;
  if (!target) return fail(HH_BAD_ARGUMENT, "the fit needs target arrows");
  if (!A_out || !C_out) return fail(HH_BAD_ARGUMENT, "the fit needs output arrays");
  if (!all_finite(target, 3L * M)) return fail(HH_BAD_ARGUMENT, "target arrows are not finite");
  const int K = basis_->count;
  const double lambda = f_->lambda;
  // Planar, as in the edit: X = L^-T L^-1 target in rs_ (x, y, z each M long), A = W^-1 Y^T X
  // in a_, Y A = target - lambda X in c_; plain loops over contiguous columns of L and rows of Y
  // (faster in WebAssembly than Eigen's triangular solve with three right-hand sides).
  double* __restrict xx = rs_.data();
  double* __restrict xy = xx + M;
  double* __restrict xz = xy + M;
  for (int i = 0; i < M; ++i) {
    xx[i] = target[3 * i];
    xy[i] = target[3 * i + 1];
    xz[i] = target[3 * i + 2];
  }
  const double* Ld = f_->L.data();
  for (int j = 0; j < M; ++j) {  // L y = t, column by column
    const double* __restrict l = Ld + std::size_t(j) * M;
    const double d = l[j];
    const double x0 = xx[j] /= d, y0 = xy[j] /= d, z0 = xz[j] /= d;
    for (int i = j + 1; i < M; ++i) {
      xx[i] -= l[i] * x0;
      xy[i] -= l[i] * y0;
      xz[i] -= l[i] * z0;
    }
  }
  for (int j = M - 1; j >= 0; --j) {  // L^T x = y, the dot of column j below the diagonal
    const double* __restrict l = Ld + std::size_t(j) * M;
    double sx = 0, sy = 0, sz = 0;
    for (int i = j + 1; i < M; ++i) {
      sx += l[i] * xx[i];
      sy += l[i] * xy[i];
      sz += l[i] * xz[i];
    }
    const double d = l[j];
    xx[j] = (xx[j] - sx) / d;
    xy[j] = (xy[j] - sy) / d;
    xz[j] = (xz[j] - sz) / d;
  }
  double* __restrict ax = a_.data();
  double* __restrict ay = ax + K;
  double* __restrict az = ay + K;
  std::fill(a_.begin(), a_.end(), 0.0);
  const double* Yd = basis_->Y.data();
  int i = 0;
  for (; i + 2 <= M; i += 2) {
    const double* __restrict y0 = Yd + std::size_t(i) * K;
    const double* __restrict y1 = y0 + K;
    const double x0 = xx[i], x1 = xx[i + 1], u0 = xy[i], u1 = xy[i + 1];
    const double v0 = xz[i], v1 = xz[i + 1];
    for (int k = 0; k < K; ++k) {
      ax[k] += y0[k] * x0 + y1[k] * x1;
      ay[k] += y0[k] * u0 + y1[k] * u1;
      az[k] += y0[k] * v0 + y1[k] * v1;
    }
  }
  for (; i < M; ++i) {
    const double* __restrict y0 = Yd + std::size_t(i) * K;
    const double x0 = xx[i], u0 = xy[i], v0 = xz[i];
    for (int k = 0; k < K; ++k) {
      ax[k] += y0[k] * x0;
      ay[k] += y0[k] * u0;
      az[k] += y0[k] * v0;
    }
  }
  const auto& inv_weight = f_->gram->inv_weight;  // empty: W = I
  if (!inv_weight.empty()) {
    for (int k = 0; k < K; ++k) {
      ax[k] *= inv_weight[k];
      ay[k] *= inv_weight[k];
      az[k] *= inv_weight[k];
    }
  }
  double* __restrict cx = c_.data();
  double* __restrict cy = cx + M;
  double* __restrict cz = cy + M;
  for (int j = 0; j < M; ++j) {
    cx[j] = target[3 * j] - lambda * xx[j];
    cy[j] = target[3 * j + 1] - lambda * xy[j];
    cz[j] = target[3 * j + 2] - lambda * xz[j];
  }
  return write_out(A_out, C_out);
}

int Fitter::arrows(const double* A, double* C_out) const {
  const int K = basis_->count, M = basis_->samples;
  if (!A || !C_out) return fail(HH_BAD_ARGUMENT, "arrows need coefficients and an output");
  if (!all_finite(A, 3L * K)) return fail(HH_BAD_ARGUMENT, "coefficients are not finite");
  const Rows3 C = Eigen::Map<const RowMat>(basis_->Y.data(), M, K) *
                  Eigen::Map<const Rows3>(A, K, 3);
  std::memcpy(C_out, C.data(), sizeof(double) * 3 * std::size_t(M));
  return HH_OK;
}

}  // namespace hedgehog

// The lazily formed parts of the fit (fit/fitter.h): a factorisation is created with the
// Cholesky factor only, the fit from zero uses that factor, and G and P are formed by the
// first fast edit or hh_fitter_prepare. Fits from zero agree before and after, edits agree
// with G and P formed independently (both priors), and the cache counts the memory added later.
#include <doctest/doctest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <memory>
#include <numeric>
#include <random>
#include <vector>

#include "bindings/hedgehog_api.h"
#include "fit/fitter.h"
#include "sh/spherical_harmonics.h"

using namespace hedgehog;

namespace {

using Vec = std::vector<double>;
using RowMat = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

double max_abs(const Vec& v) {
  double m = 0;
  for (double x : v) m = std::max(m, std::abs(x));
  return m;
}

double rel_diff(const Vec& a, const Vec& b) {
  REQUIRE(a.size() == b.size());
  double m = 0;
  for (std::size_t i = 0; i < a.size(); ++i) m = std::max(m, std::abs(a[i] - b[i]));
  return m / max_abs(b);
}

bool prepared(int samples, int degree, double lambda, int prior = HH_PRIOR_PAPER) {
  std::shared_ptr<FitFactors> f;
  REQUIRE(fit_factors(samples, degree, lambda, prior, &f) == HH_OK);
  return f->edits_prepared();
}

Vec random_arrows(int samples, std::mt19937_64& rng) {
  std::normal_distribution<double> g;
  Vec v(3 * std::size_t(samples));
  for (double& x : v) x = g(rng);
  return v;
}

// Y, G = (Y W^-1 Y^T + lambda I)^-1 and P = W^-1 Y^T G formed here, independently of the
// core, with the smooth prior's w(l) = ((20 + l(l+1)) / 92)^3 as docs/model.md states it.
struct Reference {
  RowMat Y, G, P;
  Reference(int M, int N, double lambda, int prior = HH_PRIOR_PAPER) {
    const int K = sh_count(N);
    Vec dirs(3 * std::size_t(M)), y(std::size_t(M) * K);
    hh_samples(M, dirs.data());
    REQUIRE(hh_sh_eval(N, dirs.data(), M, y.data()) == HH_OK);
    Y = Eigen::Map<const RowMat>(y.data(), M, K);
    Eigen::VectorXd inv_w(K);
    for (int l = 0; l <= N; ++l)
      for (int m = -l; m <= l; ++m)
        inv_w[sh_index(l, m)] =
            prior == HH_PRIOR_SMOOTH ? 1.0 / std::pow((20.0 + l * (l + 1)) / 92.0, 3) : 1.0;
    const RowMat YW = Y * inv_w.asDiagonal();
    const Eigen::MatrixXd H = YW * Y.transpose() + lambda * Eigen::MatrixXd::Identity(M, M);
    G = H.ldlt().solve(Eigen::MatrixXd::Identity(M, M));
    P = YW.transpose() * G;
  }
};

// A fit from zero before and after G and P exist, the first edit forming them, both against
// the independent reference.
void check_lazy_forms(int prior) {
  const int M = 500, N = 30, K = sh_count(N);
  const double lambda = 0.37;  // numbers no other test uses: a fresh factorisation
  std::mt19937_64 rng(31);
  const int h = hh_fitter_create(M, N, lambda, prior);
  REQUIRE(h > 0);
  CHECK_FALSE(prepared(M, N, lambda, prior));

  const Vec target = random_arrows(M, rng);
  Vec A0(3 * K), C0(3 * M);
  REQUIRE(hh_fit_arrows(h, target.data(), A0.data(), C0.data()) == HH_OK);
  CHECK_FALSE(prepared(M, N, lambda, prior));  // the fit from zero needs only the Cholesky factor

  const Reference ref(M, N, lambda, prior);
  {
    Eigen::Map<const RowMat> T(target.data(), M, 3);
    const RowMat A = ref.P * T, C = T - lambda * ref.G * T;
    CHECK(rel_diff(A0, Vec(A.data(), A.data() + A.size())) < 1e-12);
    CHECK(rel_diff(C0, Vec(C.data(), C.data() + C.size())) < 1e-12);
  }

  // The first edit forms G and P; its result is A + P[:, S] r_S, C_edited - lambda G[:, S] r_S.
  std::vector<int> S(M);
  std::iota(S.begin(), S.end(), 0);
  std::shuffle(S.begin(), S.end(), rng);
  S.resize(40);
  const double factor = 1.6;
  Vec A1(3 * K), C1(3 * M);
  REQUIRE(hh_edit(h, A0.data(), C0.data(), nullptr, HH_OP_SCALE, &factor, S.data(), nullptr, 40,
                  A1.data(), C1.data()) == HH_OK);
  CHECK(prepared(M, N, lambda, prior));
  {
    RowMat A = Eigen::Map<const RowMat>(A0.data(), K, 3);
    RowMat C = Eigen::Map<const RowMat>(C0.data(), M, 3);
    const Eigen::Map<const RowMat> C_before(C0.data(), M, 3);
    for (int i : S) {
      const Eigen::RowVector3d r = (factor - 1) * C_before.row(i);
      A += ref.P.col(i) * r;
      C -= lambda * ref.G.col(i) * r;
      C.row(i) += r;
    }
    CHECK(rel_diff(A1, Vec(A.data(), A.data() + A.size())) < 1e-12);
    CHECK(rel_diff(C1, Vec(C.data(), C.data() + C.size())) < 1e-12);
  }

  // The fit from zero again, now that G and P exist: the same coefficients.
  Vec A2(3 * K), C2(3 * M);
  REQUIRE(hh_fit_arrows(h, target.data(), A2.data(), C2.data()) == HH_OK);
  CHECK(rel_diff(A2, A0) < 1e-12);
  CHECK(rel_diff(C2, C0) < 1e-12);

  // And the fit from zero through P (the edit with every sample selected: set to a constant
  // vector from A = 0) agrees with the Cholesky solve.
  const double v[3] = {0.3, -1.2, 0.7};
  Vec constant(3 * M);
  for (int i = 0; i < M; ++i)
    for (int c = 0; c < 3; ++c) constant[3 * i + c] = v[c];
  std::vector<int> all(M);
  std::iota(all.begin(), all.end(), 0);
  const Vec zeroA(3 * K, 0.0), zeroC(3 * M, 0.0);
  Vec Ae(3 * K), Ce(3 * M), Af(3 * K), Cf(3 * M);
  REQUIRE(hh_edit(h, zeroA.data(), zeroC.data(), nullptr, HH_OP_SET, v, all.data(), nullptr, M,
                  Ae.data(), Ce.data()) == HH_OK);
  REQUIRE(hh_fit_arrows(h, constant.data(), Af.data(), Cf.data()) == HH_OK);
  CHECK(rel_diff(Af, Ae) < 1e-12);
  CHECK(rel_diff(Cf, Ce) < 1e-12);
  hh_fitter_destroy(h);
}

}  // namespace

TEST_CASE("fit lazy: a fit from zero is the same before and after the edit factors exist, and "
          "the first edit forms them and matches G and P formed independently, both priors") {
  for (int prior : {HH_PRIOR_PAPER, HH_PRIOR_SMOOTH}) {
    CAPTURE(prior);
    check_lazy_forms(prior);
  }
}

TEST_CASE("fit lazy: hh_fitter_prepare forms G and P once, counted in the cache's memory, and "
          "edits after it equal the reference") {
  const int M = 200, N = 12, K = sh_count(N);
  const double lambda = 0.43;
  const int h = hh_fitter_create(M, N, lambda, HH_PRIOR_PAPER);
  REQUIRE(h > 0);
  CHECK_FALSE(prepared(M, N, lambda));
  const double before = fit_cache_bytes();
  REQUIRE(hh_fitter_prepare(h) == HH_OK);
  CHECK(prepared(M, N, lambda));
  const double added = fit_cache_bytes() - before;
  CHECK(added == doctest::Approx(8.0 * (double(M) * M + double(M) * K)));
  REQUIRE(hh_fitter_prepare(h) == HH_OK);  // twice: nothing more
  CHECK(fit_cache_bytes() - before == doctest::Approx(added));
  // A second fitter with the same numbers shares the prepared factorisation.
  const long built = fit_factorisations_built();
  const int h2 = hh_fitter_create(M, N, lambda, HH_PRIOR_PAPER);
  REQUIRE(h2 > 0);
  CHECK(fit_factorisations_built() == built);
  CHECK(fit_cache_bytes() - before == doctest::Approx(added));

  const Reference ref(M, N, lambda);
  std::mt19937_64 rng(32);
  const Vec target = random_arrows(M, rng);
  Vec A(3 * K), C(3 * M), A1(3 * K), C1(3 * M);
  REQUIRE(hh_fit_arrows(h2, target.data(), A.data(), C.data()) == HH_OK);
  const std::vector<int> S{5, 17, 99, 150, 151};
  const double set[3] = {1.0, 2.0, -0.5};
  REQUIRE(hh_edit(h2, A.data(), C.data(), nullptr, HH_OP_SET, set, S.data(), nullptr,
                  int(S.size()), A1.data(), C1.data()) == HH_OK);
  RowMat Ar = Eigen::Map<const RowMat>(A.data(), K, 3);
  const Eigen::Map<const RowMat> Cm(C.data(), M, 3);
  for (int i : S) Ar += ref.P.col(i) * (Eigen::RowVector3d(set[0], set[1], set[2]) - Cm.row(i));
  CHECK(rel_diff(A1, Vec(Ar.data(), Ar.data() + Ar.size())) < 1e-12);

  CHECK(hh_fitter_prepare(h2 + 1000) == HH_BAD_ARGUMENT);
  hh_fitter_destroy(h);
  hh_fitter_destroy(h2);
}

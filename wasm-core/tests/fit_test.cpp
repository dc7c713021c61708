// The fit and the edits (model.md "The fit", "A smoother fit", "Edits"), through the C API as
// the worker uses it: the fast Woodbury form against the paper's dense form for both priors,
// lambda = 0 meeting the edit, each tool's formula, the reference vector, and refusals that
// write nothing.
#include <doctest/doctest.h>

#include "vector_reader.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <numeric>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "bindings/hedgehog_api.h"
#include "fit/fitter.h"
#include "sh/samples.h"
#include "sh/spherical_harmonics.h"

using namespace hedgehog;

namespace {

using Vec = std::vector<double>;

// Coefficients of a smooth-ish random field: amplitude falling with degree like a real one.
Vec random_field(int degree, std::mt19937_64& rng) {
  std::normal_distribution<double> g;
  Vec A(3 * std::size_t(sh_count(degree)));
  for (int l = 0; l <= degree; ++l)
    for (int m = -l; m <= l; ++m)
      for (int c = 0; c < 3; ++c) A[3 * sh_index(l, m) + c] = g(rng) / (1.0 + l);
  return A;
}

std::vector<int> random_selection(int samples, int count, std::mt19937_64& rng) {
  std::vector<int> all(samples);
  std::iota(all.begin(), all.end(), 0);
  std::shuffle(all.begin(), all.end(), rng);
  all.resize(count);
  return all;
}

Vec random_weights(int count, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.05, 1.0);
  Vec w(count);
  for (double& x : w) x = u(rng);
  w[0] = 1.0;
  return w;
}

Vec arrows_of(int fitter, const Vec& A, int samples) {
  Vec C(3 * std::size_t(samples));
  REQUIRE(hh_arrows(fitter, A.data(), C.data()) == HH_OK);
  return C;
}

double max_abs(const Vec& v) {
  double m = 0;
  for (double x : v) m = std::max(m, std::abs(x));
  return m;
}

double max_diff(const Vec& a, const Vec& b) {
  REQUIRE(a.size() == b.size());
  double m = 0;
  for (std::size_t i = 0; i < a.size(); ++i) m = std::max(m, std::abs(a[i] - b[i]));
  return m;
}

// The edited arrows by model.md's formulas, written independently of the core.
struct Op {
  int op;
  Vec params;
  const char* name;
};

Vec edited_arrows(const Op& op, const Vec& C, const Vec& origin, const std::vector<int>& S,
                  const Vec& w, int samples) {
  Vec out = C;
  std::vector<int> nb;
  if (op.op == HH_OP_SMOOTH) {
    Vec dirs(3 * std::size_t(samples));
    hh_samples(samples, dirs.data());
    nb = nearest_neighbours(dirs.data(), samples, 6);
  }
  for (std::size_t j = 0; j < S.size(); ++j) {
    const int i = S[j];
    const double wi = w.empty() ? 1.0 : w[j];
    Eigen::Vector3d c(C[3 * i], C[3 * i + 1], C[3 * i + 2]), e;
    switch (op.op) {
      case HH_OP_SCALE: e = std::pow(op.params[0], wi) * c; break;
      case HH_OP_ROTATE: {
        const Eigen::Vector3d axis =
            Eigen::Vector3d(op.params[0], op.params[1], op.params[2]).normalized();
        e = Eigen::AngleAxisd(wi * op.params[3], axis) * c;
        break;
      }
      case HH_OP_SET:
        e = (1 - wi) * c + wi * Eigen::Vector3d(op.params[0], op.params[1], op.params[2]);
        break;
      case HH_OP_SMOOTH: {
        Eigen::Vector3d mean = Eigen::Vector3d::Zero();
        for (int n = 0; n < 6; ++n) {
          const int k = nb[6 * i + n];
          mean += Eigen::Vector3d(C[3 * k], C[3 * k + 1], C[3 * k + 2]);  // before the edit
        }
        e = (1 - wi * op.params[0]) * c + wi * op.params[0] * mean / 6.0;
        break;
      }
      case HH_OP_RESET:
        e = (1 - wi) * c +
            wi * Eigen::Vector3d(origin[3 * i], origin[3 * i + 1], origin[3 * i + 2]);
        break;
    }
    for (int k = 0; k < 3; ++k) out[3 * i + k] = e[k];
  }
  return out;
}

const std::vector<Op>& all_ops() {
  static const std::vector<Op> ops = {
      {HH_OP_SCALE, {1.7}, "scale"},
      {HH_OP_ROTATE, {1.0, -2.0, 0.5, 0.9}, "rotate"},
      {HH_OP_SET, {0.3, -0.2, 0.8}, "set"},
      {HH_OP_SMOOTH, {0.7}, "smooth"},
      {HH_OP_RESET, {}, "reset"},
  };
  return ops;
}

const double* params_of(const Op& op) { return op.params.empty() ? nullptr : op.params.data(); }

using hedgehog_test::json_numbers;

constexpr int kPriors[] = {HH_PRIOR_PAPER, HH_PRIOR_SMOOTH};
const char* prior_name(int prior) { return prior == HH_PRIOR_SMOOTH ? "smooth" : "paper"; }

// The smooth prior's w(l) of model.md as docs/model.md states it, written here independently
// of fit/prior.cpp: ((20 + l(l+1)) / (20 + 8 * 9))^3; 1 for the paper's prior.
double stated_weight(int prior, int l) {
  return prior == HH_PRIOR_SMOOTH ? std::pow((20.0 + l * (l + 1)) / 92.0, 3) : 1.0;
}

}  // namespace

TEST_CASE("fit: fast fit equals the paper's dense form to 1e-9 for every operation, lambda in "
          "{0.01, 1, 10} and both priors") {
  const int M = 500, N = 30;
  std::mt19937_64 rng(11);
  for (int prior : kPriors)
    for (double lambda : {0.01, 1.0, 10.0}) {
      CAPTURE(prior_name(prior));
      const int h = hh_fitter_create(M, N, lambda, prior);
      REQUIRE(h > 0);
      const Vec A = random_field(N, rng), A0 = random_field(N, rng);
      const Vec C = arrows_of(h, A, M), origin = arrows_of(h, A0, M);
      const std::vector<int> S = random_selection(M, 40, rng);
      const Vec w = random_weights(40, rng);
      for (const Op& op : all_ops()) {
        CAPTURE(lambda);
        CAPTURE(op.name);
        const int K = sh_count(N);
        Vec Af(3 * K), Cf(3 * M), Ad(3 * K), Cd(3 * M);
        REQUIRE(hh_edit(h, A.data(), C.data(), origin.data(), op.op, params_of(op), S.data(),
                        w.data(), 40, Af.data(), Cf.data()) == HH_OK);
        REQUIRE(hh_edit_dense(h, A.data(), C.data(), origin.data(), op.op, params_of(op),
                              S.data(), w.data(), 40, Ad.data(), Cd.data()) == HH_OK);
        CHECK(max_diff(Af, Ad) / max_abs(Ad) < 1e-9);
        CHECK(max_diff(Cf, Cd) / max_abs(Cd) < 1e-9);
        // The edit moved the field: the comparison is not between two copies of A.
        CHECK(max_diff(Ad, A) > 1e-6 * max_abs(A));
      }
      hh_fitter_destroy(h);
    }
}

TEST_CASE("fit: at lambda = 0 the new arrows meet the edited arrows to 1e-9, both priors") {
  const int M = 500, N = 30;
  std::mt19937_64 rng(12);
  for (int prior : kPriors) {
    CAPTURE(prior_name(prior));
    const int h = hh_fitter_create(M, N, 0.0, prior);
    REQUIRE(h > 0);
    const Vec A = random_field(N, rng), A0 = random_field(N, rng);
    const Vec C = arrows_of(h, A, M), origin = arrows_of(h, A0, M);
    const std::vector<int> S = random_selection(M, 40, rng);
    const Vec w = random_weights(40, rng);
    for (const Op& op : all_ops()) {
      CAPTURE(op.name);
      const Vec target = edited_arrows(op, C, origin, S, w, M);
      Vec A1(A.size()), C1(C.size());
      REQUIRE(hh_edit(h, A.data(), C.data(), origin.data(), op.op, params_of(op), S.data(),
                      w.data(), 40, A1.data(), C1.data()) == HH_OK);
      const double scale = max_abs(target);
      CHECK(max_diff(C1, target) / scale < 1e-9);                  // the arrows returned
      CHECK(max_diff(arrows_of(h, A1, M), target) / scale < 1e-9);  // Y A' itself
    }
    hh_fitter_destroy(h);
  }
}

TEST_CASE("fit: the fit reproduces vectors/fit_n4_m30.json to 1e-10, fast and dense") {
  const std::string text = hedgehog_test::read_text(HEDGEHOG_VECTORS_DIR "/fit_n4_m30.json");
  const int N = int(json_numbers(text, "degree")[0]), M = int(json_numbers(text, "samples")[0]);
  const double lambda = json_numbers(text, "lambda")[0];
  REQUIRE(text.find("\"op\": \"scale\"") != std::string::npos);
  const Vec A = json_numbers(text, "A"), expected = json_numbers(text, "A_new");
  const Vec idx = json_numbers(text, "indices"), w = json_numbers(text, "weights");
  const double factor = json_numbers(text, "factor")[0];
  std::vector<int> S(idx.begin(), idx.end());
  const int h = hh_fitter_create(M, N, lambda, HH_PRIOR_PAPER);
  REQUIRE(h > 0);
  REQUIRE(A.size() == 3 * std::size_t(sh_count(N)));
  const Vec C = arrows_of(h, A, M);
  Vec Af(A.size()), Cf(C.size()), Ad(A.size()), Cd(C.size());
  REQUIRE(hh_edit(h, A.data(), C.data(), nullptr, HH_OP_SCALE, &factor, S.data(), w.data(),
                  int(S.size()), Af.data(), Cf.data()) == HH_OK);
  REQUIRE(hh_edit_dense(h, A.data(), C.data(), nullptr, HH_OP_SCALE, &factor, S.data(),
                        w.data(), int(S.size()), Ad.data(), Cd.data()) == HH_OK);
  CHECK(max_diff(Af, expected) / max_abs(expected) < 1e-10);
  CHECK(max_diff(Ad, expected) / max_abs(expected) < 1e-10);
  hh_fitter_destroy(h);
}

// Each tool at lambda = 0, where the new arrows are exactly the edited ones: the observable
// effect of the tool on the hedgehog. Few samples (M = 60 < K = 121) keep it quick.
namespace {
struct Small {
  static constexpr int M = 60, N = 10;
  int h;
  Vec A, C;
  std::vector<int> S{3, 17, 18, 40};
  Small() {
    std::mt19937_64 rng(5);
    h = hh_fitter_create(M, N, 0.0, HH_PRIOR_PAPER);
    REQUIRE(h > 0);
    A = random_field(N, rng);
    C = arrows_of(h, A, M);
  }
  ~Small() { hh_fitter_destroy(h); }
  Vec run(int op, const Vec& params, const Vec& w, const double* origin = nullptr) {
    Vec A1(A.size()), C1(C.size());
    REQUIRE(hh_edit(h, A.data(), C.data(), origin, op, params.empty() ? nullptr : params.data(),
                    S.data(), w.empty() ? nullptr : w.data(), int(S.size()), A1.data(),
                    C1.data()) == HH_OK);
    const Vec Y_A1 = arrows_of(h, A1, M);
    CHECK(max_diff(Y_A1, C1) < 1e-9 * max_abs(C1));  // what is drawn is the field
    return C1;
  }
  bool selected(int i) const { return std::find(S.begin(), S.end(), i) != S.end(); }
  void check_unselected_kept(const Vec& C1) const {
    for (int i = 0; i < M; ++i)
      if (!selected(i))
        for (int c = 0; c < 3; ++c) CHECK(std::abs(C1[3 * i + c] - C[3 * i + c]) < 1e-9);
  }
  Eigen::Vector3d at(const Vec& v, int i) const {
    return Eigen::Vector3d(v[3 * i], v[3 * i + 1], v[3 * i + 2]);
  }
};
}  // namespace

TEST_CASE("fit: scale tool doubles the selected arrows at full weight, factor^w at partial weight, "
          "and leaves the unselected arrows") {
  Small t;
  const Vec C1 = t.run(HH_OP_SCALE, {2.0}, {1.0, 0.5, 1.0, 0.25});
  const double f[4] = {2.0, std::sqrt(2.0), 2.0, std::pow(2.0, 0.25)};
  for (int j = 0; j < 4; ++j)
    CHECK((t.at(C1, t.S[j]) - f[j] * t.at(t.C, t.S[j])).norm() < 1e-9);
  t.check_unselected_kept(C1);
}

TEST_CASE("fit: rotate tool turns the selected arrows by w * angle about the axis, keeping their "
          "length") {
  Small t;
  const Vec C1 = t.run(HH_OP_ROTATE, {0, 0, 5.0, M_PI / 2}, {1.0, 0.5, 1.0, 1.0});
  for (int j = 0; j < 4; ++j) {
    const Eigen::Vector3d before = t.at(t.C, t.S[j]), after = t.at(C1, t.S[j]);
    const double angle = j == 1 ? M_PI / 4 : M_PI / 2;
    CHECK(std::abs(after.norm() - before.norm()) < 1e-9);
    CHECK(std::abs(after.z() - before.z()) < 1e-9);  // about z: z kept
    const double turned = std::atan2(after.y(), after.x()) - std::atan2(before.y(), before.x());
    CHECK(std::remainder(turned - angle, 2 * M_PI) == doctest::Approx(0).scale(1).epsilon(1e-8));
  }
  t.check_unselected_kept(C1);
}

TEST_CASE("fit: set tool puts the selected arrows on the vector at full weight and blends at "
          "partial weight") {
  Small t;
  const Eigen::Vector3d v(0.4, -1.0, 2.0);
  const Vec C1 = t.run(HH_OP_SET, {v.x(), v.y(), v.z()}, {1.0, 0.25, 1.0, 1.0});
  CHECK((t.at(C1, t.S[0]) - v).norm() < 1e-9);
  CHECK((t.at(C1, t.S[1]) - (0.75 * t.at(t.C, t.S[1]) + 0.25 * v)).norm() < 1e-9);
  t.check_unselected_kept(C1);
}

TEST_CASE("fit: smooth tool moves the selected arrows toward the mean of their 6 nearest samples' "
          "arrows before the edit") {
  Small t;
  // 17 and 18 are neighbours on the Fibonacci spiral: both selected, both use old arrows.
  const Op op{HH_OP_SMOOTH, {0.8}, "smooth"};
  const Vec w{1.0, 1.0, 0.5, 1.0};
  const Vec C1 = t.run(op.op, op.params, w);
  const Vec expected = edited_arrows(op, t.C, {}, t.S, w, Small::M);
  CHECK(max_diff(C1, expected) < 1e-9 * max_abs(t.C));
  t.check_unselected_kept(C1);
}

TEST_CASE("fit: reset tool brings the selected arrows back to the origin's arrows") {
  Small t;
  std::mt19937_64 rng(9);
  const Vec origin = arrows_of(t.h, random_field(Small::N, rng), Small::M);
  const Vec C1 = t.run(HH_OP_RESET, {}, {}, origin.data());
  for (int i : t.S) CHECK((t.at(C1, i) - t.at(origin, i)).norm() < 1e-9);
  t.check_unselected_kept(C1);
}

TEST_CASE("fit: with lambda > 0 a long chain of fast edits keeps the returned arrows equal to "
          "Y A'") {
  const int M = 500, N = 30;
  std::mt19937_64 rng(21);
  const int h = hh_fitter_create(M, N, 1.0, HH_PRIOR_PAPER);
  REQUIRE(h > 0);
  Vec A = random_field(N, rng), C = arrows_of(h, A, M);
  const Vec origin = C;
  for (int e = 0; e < 200; ++e) {
    const Op& op = all_ops()[e % all_ops().size()];
    const std::vector<int> S = random_selection(M, 1 + e % 60, rng);
    const Vec w = random_weights(int(S.size()), rng);
    REQUIRE(hh_edit(h, A.data(), C.data(), origin.data(), op.op, params_of(op), S.data(),
                    w.data(), int(S.size()), A.data(), C.data()) == HH_OK);
  }
  CHECK(max_diff(arrows_of(h, A, M), C) / max_abs(C) < 1e-9);
  hh_fitter_destroy(h);
}

TEST_CASE("fit: fitting target arrows from A = 0 is the regularised least-squares fit with the "
          "prior's stated weights, and meets the target at lambda = 0") {
  const int M = 200, N = 15, K = sh_count(N);
  std::mt19937_64 rng(3);
  std::normal_distribution<double> g;
  Vec target(3 * M);
  for (double& x : target) x = g(rng);
  for (int prior : kPriors)
    for (double lambda : {0.0, 0.5, 1.0}) {
      CAPTURE(lambda);
      CAPTURE(prior_name(prior));
      const int h = hh_fitter_create(M, N, lambda, prior);
      REQUIRE(h > 0);
      Vec A(3 * K), C(3 * M);
      REQUIRE(hh_fit_arrows(h, target.data(), A.data(), C.data()) == HH_OK);
      CHECK(max_diff(arrows_of(h, A, M), C) < 1e-9 * max_abs(target));
      if (lambda == 0) {
        CHECK(max_diff(C, target) < 1e-9 * max_abs(target));
      } else {
        // (Y^T Y + lambda W) A = Y^T target, solved here independently.
        Vec dirs(3 * M), Y(std::size_t(M) * K);
        hh_samples(M, dirs.data());
        REQUIRE(hh_sh_eval(N, dirs.data(), M, Y.data()) == HH_OK);
        using RowMat = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
        Eigen::Map<const RowMat> Ym(Y.data(), M, K);
        Eigen::Map<const RowMat> T(target.data(), M, 3);
        Eigen::VectorXd w(K);
        for (int l = 0; l <= N; ++l)
          for (int m = -l; m <= l; ++m) w[sh_index(l, m)] = stated_weight(prior, l);
        const Eigen::MatrixXd H = Ym.transpose() * Ym + Eigen::MatrixXd(lambda * w.asDiagonal());
        const Eigen::MatrixXd ref = H.ldlt().solve(Ym.transpose() * T);
        double worst = 0;
        for (int k = 0; k < K; ++k)
          for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(A[3 * k + c] - ref(k, c)));
        CHECK(worst / ref.cwiseAbs().maxCoeff() < 1e-9);
      }
      hh_fitter_destroy(h);
    }
}

TEST_CASE("fit: hh_arrows is the field evaluated at the Fibonacci samples") {
  const int M = 123, N = 9;
  std::mt19937_64 rng(4);
  const int h = hh_fitter_create(M, N, 1.0, HH_PRIOR_PAPER);
  REQUIRE(h > 0);
  const Vec A = random_field(N, rng);
  Vec dirs(3 * M), ref(3 * M);
  hh_samples(M, dirs.data());
  REQUIRE(hh_field_eval(N, A.data(), dirs.data(), M, ref.data()) == HH_OK);
  CHECK(max_diff(arrows_of(h, A, M), ref) < 1e-13);
  hh_fitter_destroy(h);
}

TEST_CASE("fit: an edit written over its own inputs equals the edit into fresh buffers") {
  const int M = 500, N = 30;
  std::mt19937_64 rng(8);
  const int h = hh_fitter_create(M, N, 1.0, HH_PRIOR_PAPER);
  REQUIRE(h > 0);
  const Vec A = random_field(N, rng), C = arrows_of(h, A, M);
  const std::vector<int> S = random_selection(M, 41, rng);
  const Vec w = random_weights(41, rng);
  for (const Op& op : all_ops()) {
    CAPTURE(op.name);
    Vec A1(A.size()), C1(C.size()), A2 = A, C2 = C;
    REQUIRE(hh_edit(h, A.data(), C.data(), C.data(), op.op, params_of(op), S.data(), w.data(),
                    41, A1.data(), C1.data()) == HH_OK);
    REQUIRE(hh_edit(h, A2.data(), C2.data(), C.data(), op.op, params_of(op), S.data(),
                    w.data(), 41, A2.data(), C2.data()) == HH_OK);
    CHECK(A1 == A2);
    CHECK(C1 == C2);
  }
  hh_fitter_destroy(h);
}

TEST_CASE("fit: invalid edits are refused with a message and write nothing") {
  const int M = 80, N = 8, K = sh_count(N);
  std::mt19937_64 rng(6);
  const int h = hh_fitter_create(M, N, 1.0, HH_PRIOR_PAPER);
  REQUIRE(h > 0);
  const Vec A = random_field(N, rng), C = arrows_of(h, A, M);
  const std::vector<int> S{1, 2, 3};
  const double nan = std::nan(""), inf = INFINITY;
  struct Case {
    const char* what;
    int op;
    Vec params;
    std::vector<int> idx;
    Vec w;
    bool with_origin;
    int selected;  // -1: idx.size()
  };
  const std::vector<Case> cases = {
      {"factor 0", HH_OP_SCALE, {0.0}, S, {}, false, -1},
      {"factor 1e12", HH_OP_SCALE, {1e12}, S, {}, false, -1},
      {"factor NaN", HH_OP_SCALE, {nan}, S, {}, false, -1},
      {"factor -2", HH_OP_SCALE, {-2.0}, S, {}, false, -1},
      {"factor inf", HH_OP_SCALE, {inf}, S, {}, false, -1},
      {"empty selection", HH_OP_SCALE, {2.0}, {}, {}, false, -1},
      {"negative count", HH_OP_SCALE, {2.0}, S, {}, false, -3},
      {"index out of range", HH_OP_SCALE, {2.0}, {1, M, 3}, {}, false, -1},
      {"negative index", HH_OP_SCALE, {2.0}, {1, -1, 3}, {}, false, -1},
      {"repeated index", HH_OP_SCALE, {2.0}, {1, 2, 1}, {}, false, -1},
      {"weight 0", HH_OP_SCALE, {2.0}, S, {1.0, 0.0, 1.0}, false, -1},
      {"weight 1.5", HH_OP_SCALE, {2.0}, S, {1.0, 1.5, 1.0}, false, -1},
      {"weight NaN", HH_OP_SCALE, {2.0}, S, {1.0, nan, 1.0}, false, -1},
      {"zero axis", HH_OP_ROTATE, {0, 0, 0, 1.0}, S, {}, false, -1},
      {"NaN axis", HH_OP_ROTATE, {nan, 0, 1, 1.0}, S, {}, false, -1},
      {"infinite angle", HH_OP_ROTATE, {0, 0, 1, inf}, S, {}, false, -1},
      {"NaN vector", HH_OP_SET, {0, nan, 1}, S, {}, false, -1},
      {"strength 1.5", HH_OP_SMOOTH, {1.5}, S, {}, false, -1},
      {"strength -0.1", HH_OP_SMOOTH, {-0.1}, S, {}, false, -1},
      {"reset without origin", HH_OP_RESET, {}, S, {}, false, -1},
      {"unknown operation", 17, {1.0}, S, {}, false, -1},
      {"no params", HH_OP_SCALE, {}, S, {}, false, -1},
  };
  for (bool dense : {false, true}) {
    for (const Case& c : cases) {
      CAPTURE(dense);
      CAPTURE(c.what);
      Vec A1(3 * K, 12345.0), C1(3 * M, 12345.0);
      const int n = c.selected == -1 ? int(c.idx.size()) : c.selected;
      auto call = dense ? hh_edit_dense : hh_edit;
      const int status = call(h, A.data(), C.data(), c.with_origin ? C.data() : nullptr, c.op,
                              c.params.empty() ? nullptr : c.params.data(),
                              c.idx.empty() ? nullptr : c.idx.data(),
                              c.w.empty() ? nullptr : c.w.data(), n, A1.data(), C1.data());
      CHECK(status == HH_BAD_ARGUMENT);
      CHECK(std::string(hh_last_error()).size() > 0);
      CHECK(std::all_of(A1.begin(), A1.end(), [](double x) { return x == 12345.0; }));
      CHECK(std::all_of(C1.begin(), C1.end(), [](double x) { return x == 12345.0; }));
    }
  }
  // Non-finite inputs and a bad handle.
  Vec badA = A, A1(3 * K, 7.0), C1(3 * M, 7.0);
  badA[5] = nan;
  const double two = 2.0;
  CHECK(hh_edit(h, badA.data(), C.data(), nullptr, HH_OP_SCALE, &two, S.data(), nullptr, 3,
                A1.data(), C1.data()) == HH_BAD_ARGUMENT);
  CHECK(hh_edit(h + 1000, A.data(), C.data(), nullptr, HH_OP_SCALE, &two, S.data(), nullptr, 3,
                A1.data(), C1.data()) == HH_BAD_ARGUMENT);
  CHECK(std::all_of(A1.begin(), A1.end(), [](double x) { return x == 7.0; }));
  CHECK(std::all_of(C1.begin(), C1.end(), [](double x) { return x == 7.0; }));
  // The message says what was wrong.
  const double zero = 0.0;
  hh_edit(h, A.data(), C.data(), nullptr, HH_OP_SCALE, &zero, S.data(), nullptr, 3, A1.data(),
          C1.data());
  CHECK(std::string(hh_last_error()).find("factor") != std::string::npos);
  hh_fitter_destroy(h);
}

TEST_CASE("fit: fitters with invalid numbers are refused, and the dense form refuses lambda = 0") {
  CHECK(hh_fitter_create(0, 30, 1.0, HH_PRIOR_PAPER) == 0);
  CHECK(hh_fitter_create(100001, 30, 1.0, HH_PRIOR_PAPER) == 0);
  CHECK(hh_fitter_create(500, -1, 1.0, HH_PRIOR_PAPER) == 0);
  CHECK(hh_fitter_create(500, 61, 1.0, HH_PRIOR_PAPER) == 0);
  CHECK(hh_fitter_create(500, 30, -0.5, HH_PRIOR_PAPER) == 0);
  CHECK(hh_fitter_create(500, 30, std::nan(""), HH_PRIOR_PAPER) == 0);
  CHECK(hh_fitter_create(500, 30, INFINITY, HH_PRIOR_PAPER) == 0);
  CHECK(hh_fitter_create(100000, 60, 1.0, HH_PRIOR_PAPER) == 0);  // far beyond the memory bound
  CHECK(std::string(hh_last_error()).find("memory") != std::string::npos);
  // lambda = 0 with more samples than basis functions: Y Y^T is singular.
  CHECK(hh_fitter_create(100, 3, 0.0, HH_PRIOR_PAPER) == 0);
  CHECK(hh_fitter_create(100, 3, 0.0, HH_PRIOR_SMOOTH) == 0);
  // Priors other than the two.
  CHECK(hh_fitter_create(500, 30, 1.0, 2) == 0);
  CHECK(std::string(hh_last_error()).find("prior") != std::string::npos);
  CHECK(hh_fitter_create(500, 30, 1.0, -1) == 0);
  // The dense form at lambda = 0.
  const int h = hh_fitter_create(30, 6, 0.0, HH_PRIOR_PAPER);
  REQUIRE(h > 0);
  const int K = sh_count(6);
  Vec A(3 * K, 0.0), C(90, 0.0), A1(3 * K, 3.0), C1(90, 3.0);
  const int S[1] = {4};
  const double two = 2.0;
  CHECK(hh_edit_dense(h, A.data(), C.data(), nullptr, HH_OP_SCALE, &two, S, nullptr, 1,
                      A1.data(), C1.data()) == HH_BAD_ARGUMENT);
  CHECK(std::all_of(A1.begin(), A1.end(), [](double x) { return x == 3.0; }));
  hh_fitter_destroy(h);
}

TEST_CASE("fit: a second fitter with the same numbers reuses the cached factorisation; destroyed "
          "handles are refused") {
  const int a = hh_fitter_create(200, 12, 0.75, HH_PRIOR_PAPER);
  REQUIRE(a > 0);
  const long built = fit_factorisations_built();
  const int b = hh_fitter_create(200, 12, 0.75, HH_PRIOR_PAPER);
  REQUIRE(b > 0);
  CHECK(b != a);
  CHECK(fit_factorisations_built() == built);
  // The same numbers with the other prior are another factorisation, with other results.
  const int c = hh_fitter_create(200, 12, 0.75, HH_PRIOR_SMOOTH);
  REQUIRE(c > 0);
  CHECK(fit_factorisations_built() == built + 1);
  {
    std::mt19937_64 rng(5);
    std::normal_distribution<double> g;
    Vec target(600), Ap(3 * sh_count(12)), As(Ap.size()), Cp(600), Cs(600);
    for (double& x : target) x = g(rng);
    REQUIRE(hh_fit_arrows(a, target.data(), Ap.data(), Cp.data()) == HH_OK);
    REQUIRE(hh_fit_arrows(c, target.data(), As.data(), Cs.data()) == HH_OK);
    CHECK(max_diff(Ap, As) > 1e-3 * max_abs(Ap));
  }
  hh_fitter_destroy(c);
  hh_fitter_destroy(a);
  const int K = sh_count(12);
  Vec A(3 * K, 0.0), C(600);
  CHECK(hh_arrows(a, A.data(), C.data()) == HH_BAD_ARGUMENT);
  CHECK(hh_arrows(b, A.data(), C.data()) == HH_OK);
  hh_fitter_destroy(b);
  hh_fitter_destroy(b);  // twice: harmless
}

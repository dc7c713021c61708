// The three targets of the smooth prior (model.md "A smoother fit"), measured on the shipped
// meshes at M = 500, N = 30, lambda = 1 between the samples (4000 random directions), with
// the paper's prior measured alongside to show what the smooth prior changes:
//   (a) the fitted sphere isotropic within 2% (max - min over mean of |c_F|);
//   (b) a plate preset's fit within 2% rms of the per-face model evaluated exactly there;
//   (c) a 40-arrow scale edit changes the field beyond twice the brush radius by under 5% of
//       its change inside the brush.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "bindings/hedgehog_api.h"
#include "presets/face_model.h"
#include "presets/mass_properties.h"
#include "sh/spherical_harmonics.h"
#include "test_meshes.h"

using namespace hedgehog;
using hedgehog_test::Mesh;

namespace {

using Vec = std::vector<double>;
constexpr int M = 500, N = 30, K = (N + 1) * (N + 1), kBetween = 4000;

Vec random_directions(int n, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g;
  Vec d(3 * std::size_t(n));
  for (int i = 0; i < n; ++i) {
    Eigen::Vector3d v(g(rng), g(rng), g(rng));
    v.normalize();
    for (int c = 0; c < 3; ++c) d[3 * i + c] = v[c];
  }
  return d;
}

Eigen::Vector3d row(const Vec& v, int i) { return Eigen::Vector3d(&v[3 * std::size_t(i)]); }

// A shipped preset mesh centred on its centre of mass, and its per-face model.
struct Preset {
  Mesh mesh;
  std::unique_ptr<FaceModel> model;
  bool closed;
  Preset(const std::string& name, bool solid, double density) : closed(solid) {
    REQUIRE(hedgehog_test::read_obj(std::string(HEDGEHOG_PUBLIC_DIR) + "/meshes/" + name + ".obj",
                                    mesh));
    MassProperties p;
    REQUIRE(mass_properties(mesh.view(), !solid, density, p).empty());
    mesh.shift(p.com);
    REQUIRE(FaceModel::build(mesh.view(), solid, model).empty());
  }
  // The sampled force and torque at the M Fibonacci samples, as presets are built.
  void sampled(Vec& force, Vec& torque) const {
    force.resize(3 * M);
    torque.resize(3 * M);
    double c_rot[3];
    REQUIRE(hh_sample_mesh_fields(mesh.v.data(), mesh.nv(), mesh.f.data(), mesh.nf(),
                                  closed ? 1 : 0, M, force.data(), torque.data(),
                                  c_rot) == HH_OK);
  }
  // The model evaluated exactly at the directions.
  void exact(const Vec& dirs, Vec& force, Vec& torque) const {
    const int n = int(dirs.size() / 3);
    force.resize(dirs.size());
    torque.resize(dirs.size());
    for (int i = 0; i < n; ++i) {
      Eigen::Vector3d f, t;
      model->loads(row(dirs, i), f, t);
      for (int c = 0; c < 3; ++c) {
        force[3 * i + c] = f[c];
        torque[3 * i + c] = t[c];
      }
    }
  }
};

struct Fit {
  int h;
  explicit Fit(int prior) : h(hh_fitter_create(M, N, 1.0, prior)) { REQUIRE(h > 0); }
  ~Fit() { hh_fitter_destroy(h); }
  Vec from_zero(const Vec& target) const {
    Vec A(3 * K), C(3 * M);
    REQUIRE(hh_fit_arrows(h, target.data(), A.data(), C.data()) == HH_OK);
    return A;
  }
};

Vec field_at(const Vec& A, const Vec& dirs) {
  Vec out(dirs.size());
  REQUIRE(hh_field_eval(N, A.data(), dirs.data(), int(dirs.size() / 3), out.data()) == HH_OK);
  return out;
}

double rms_relative(const Vec& fit, const Vec& exact) {
  double e = 0, s = 0;
  for (std::size_t i = 0; i < fit.size(); ++i) {
    e += (fit[i] - exact[i]) * (fit[i] - exact[i]);
    s += exact[i] * exact[i];
  }
  return std::sqrt(e / s);
}

// (a): max - min over mean of |c_F| between the samples.
double sphere_anisotropy(int prior) {
  const Preset sphere("sphere", true, 30);
  Vec force, torque;
  sphere.sampled(force, torque);
  const Vec F = field_at(Fit(prior).from_zero(force), random_directions(kBetween, 1));
  double lo = INFINITY, hi = 0, sum = 0;
  for (int i = 0; i < kBetween; ++i) {
    const double m = row(F, i).norm();
    lo = std::min(lo, m);
    hi = std::max(hi, m);
    sum += m;
  }
  return (hi - lo) / (sum / kBetween);
}

// (c): the largest change of the field beyond twice the brush radius over the largest change
// inside it, for a scale edit (factor 2) of the 40 samples nearest to `centre`, the brush
// radius R halfway between the 40th and 41st nearest; weights 1 or the editor's falloff
// (1 - s^2)^2, s = angle / R. Changes measured at the samples and between them.
double edit_spill(int h, const Vec& A, int centre, bool falloff) {
  Vec dirs(3 * M), C(3 * M);
  hh_samples(M, dirs.data());
  REQUIRE(hh_arrows(h, A.data(), C.data()) == HH_OK);
  const Eigen::Vector3d c0 = row(dirs, centre);
  auto angle = [&](const Eigen::Vector3d& d) {
    return std::acos(std::clamp(d.dot(c0), -1.0, 1.0));
  };
  std::vector<std::pair<double, int>> near;
  for (int i = 0; i < M; ++i) near.push_back({angle(row(dirs, i)), i});
  std::sort(near.begin(), near.end());
  const double R = 0.5 * (near[39].first + near[40].first);
  std::vector<int> S;
  Vec w;
  for (int j = 0; j < 40; ++j) {
    S.push_back(near[j].second);
    const double s = near[j].first / R;
    w.push_back(falloff ? std::max(1e-3, (1 - s * s) * (1 - s * s)) : 1.0);
  }
  const double factor = 2;
  Vec A1(A.size()), C1(C.size());
  REQUIRE(hh_edit(h, A.data(), C.data(), nullptr, HH_OP_SCALE, &factor, S.data(), w.data(), 40,
                  A1.data(), C1.data()) == HH_OK);
  Vec dA(A.size());
  for (std::size_t k = 0; k < A.size(); ++k) dA[k] = A1[k] - A[k];
  Vec where = random_directions(kBetween, 2);
  where.insert(where.end(), dirs.begin(), dirs.end());
  const Vec change = field_at(dA, where);
  double inside = 0, outside = 0;
  for (std::size_t i = 0; i < where.size() / 3; ++i) {
    const double a = angle(row(where, int(i))), v = row(change, int(i)).norm();
    if (a < R) inside = std::max(inside, v);
    if (a > 2 * R) outside = std::max(outside, v);
  }
  REQUIRE(inside > 0);
  return outside / inside;
}

}  // namespace

TEST_CASE("fit prior (a): the fitted sphere is isotropic within 2% with the smooth prior") {
  const double paper = sphere_anisotropy(HH_PRIOR_PAPER);
  const double smooth = sphere_anisotropy(HH_PRIOR_SMOOTH);
  MESSAGE("sphere |c_F| (max - min) / mean: paper " << 100 * paper << "%, smooth "
                                                     << 100 * smooth << "%");
  CHECK(smooth < 0.02);
  CHECK(paper > 0.5);  // what the smooth prior is for (126% measured)
}

TEST_CASE("fit prior (b): plate presets' fits are within 2% rms of the per-face model between "
          "the samples with the smooth prior") {
  const Vec between = random_directions(kBetween, 3);
  for (const auto& [name, density] : {std::pair<const char*, double>{"paper", 0.08},
                                      {"leaf", 0.15}, {"card", 0.3}}) {
    CAPTURE(name);
    const Preset plate(name, false, density);
    Vec force, torque, exact_force, exact_torque;
    plate.sampled(force, torque);
    plate.exact(between, exact_force, exact_torque);
    for (int prior : {HH_PRIOR_PAPER, HH_PRIOR_SMOOTH}) {
      const Fit fit(prior);
      const double f = rms_relative(field_at(fit.from_zero(force), between), exact_force);
      const double t = rms_relative(field_at(fit.from_zero(torque), between), exact_torque);
      const std::string label =
          std::string(name) + (prior == HH_PRIOR_SMOOTH ? ", smooth" : ", paper");
      MESSAGE(label << ": force " << 100 * f << "% rms, torque " << 100 * t << "% rms");
      if (prior == HH_PRIOR_SMOOTH) {
        CHECK(f < 0.02);
        CHECK(t < 0.02);
      } else {
        CHECK(f > 0.02);  // the paper's fit: 4.9% (its 2.45% shrink plus aliasing)
      }
    }
  }
}

TEST_CASE("fit prior (c): a 40-arrow scale edit changes the field beyond twice the brush "
          "radius by under 5% of its change inside, with the smooth prior") {
  const Preset leaf("leaf", false, 0.15);
  Vec force, torque;
  leaf.sampled(force, torque);
  double worst[2] = {0, 0};
  for (int prior : {HH_PRIOR_PAPER, HH_PRIOR_SMOOTH}) {
    const Fit fit(prior);
    const Vec A = fit.from_zero(force);
    for (int centre : {37, 120, 250, 333, 480})
      for (bool falloff : {false, true})
        worst[prior] = std::max(worst[prior], edit_spill(fit.h, A, centre, falloff));
  }
  MESSAGE("change beyond 2R / change inside R, worst of 10 edits: paper "
          << 100 * worst[HH_PRIOR_PAPER] << "%, smooth " << 100 * worst[HH_PRIOR_SMOOTH] << "%");
  CHECK(worst[HH_PRIOR_SMOOTH] < 0.05);
}

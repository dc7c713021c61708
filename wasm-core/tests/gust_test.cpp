// Gusty wind (sim/gust.h) against vectors/gust_seed3.json: the splitmix64 uniforms, the wind
// w(t, x) and its rate along the motion; and the rate against a finite difference.
#include <doctest/doctest.h>

#include <cmath>
#include <string>

#include "sim/gust.h"
#include "vector_reader.h"

using namespace hedgehog;
using hedgehog_test::json_numbers;

namespace {
Vec3 vec3(const std::vector<double>& v) { return Vec3(v[0], v[1], v[2]); }

GustField gust_of(const std::string& text) {
  GustParams g;
  g.seed = std::uint64_t(json_numbers(text, "seed")[0]);
  const auto intensity = json_numbers(text, "intensity");
  const auto band = json_numbers(text, "band");
  g.sigma_h = intensity[0];
  g.sigma_v = intensity[1];
  g.f_lo = band[0];
  g.f_hi = band[1];
  g.start = json_numbers(text, "start")[0];
  return GustField(vec3(json_numbers(text, "wind")), g);
}
}  // namespace

TEST_CASE("gust: splitmix64 of seed 3 gives the vector's first uniforms exactly") {
  const std::string text =
      hedgehog_test::read_text(std::string(HEDGEHOG_VECTORS_DIR) + "/gust_seed3.json");
  const auto want = json_numbers(text, "splitmix64_seed3");
  SplitMix64 random(3);
  for (double u : want) CHECK(random.next_uniform() == u);
}

TEST_CASE("gust: w(t, x) and its rate along v match vectors/gust_seed3.json to 1e-12") {
  const std::string text =
      hedgehog_test::read_text(std::string(HEDGEHOG_VECTORS_DIR) + "/gust_seed3.json");
  const GustField gust = gust_of(text);
  REQUIRE(gust.gusty());
  int cases = 0;
  for (std::size_t at = text.find("\"windRate\""); at != std::string::npos;
       at = text.find("\"windRate\"", at + 1))
    ++cases;
  REQUIRE(cases == 24);
  for (int c = 0; c < cases; ++c) {
    // Occurrence 0 of "wind" is the mean wind in "air"; case c's is occurrence c + 1.
    const double t = json_numbers(text, "t", c)[0];
    const Vec3 x = vec3(json_numbers(text, "x", c));
    const Vec3 v = vec3(json_numbers(text, "v", c));
    const Vec3 wind = vec3(json_numbers(text, "wind", c + 1));
    const Vec3 rate = vec3(json_numbers(text, "windRate", c));
    const WindSample got = gust.at(t, x, v);
    CAPTURE(c);
    CHECK((got.wind - wind).norm() < 1e-12 * std::max(1.0, wind.norm()));
    CHECK((got.rate - rate).norm() < 1e-12 * std::max(1.0, rate.norm()));
  }
}

TEST_CASE("gust: the rate is the derivative along the motion; no mean wind: gusts in place") {
  GustParams g;
  g.seed = 11;
  g.sigma_h = 0.7;
  g.sigma_v = 0.25;
  g.start = 4;
  for (const Vec3& mean : {Vec3(2, 0, -1), Vec3(0, 0, 0)}) {
    const GustField gust(mean, g);
    const Vec3 x(0.3, 1.2, -0.4), v(0.5, -1.1, 0.2);
    const double t = 0.8, dt = 1e-5;
    const Vec3 difference =
        (gust.at(t + dt, x + dt * v, v).wind - gust.at(t - dt, x - dt * v, v).wind) / (2 * dt);
    const Vec3 rate = gust.at(t, x, v).rate;
    CHECK((rate - difference).norm() < 1e-7 * rate.norm());
  }
  // Without a mean wind the field does not depend on x, and the mean square of each axis
  // over a long time is sigma^2 (sum alpha_j^2 / 2 = 1).
  const GustField still(Vec3::Zero(), g);
  CHECK(still.at(1.0, Vec3(5, 5, 5), Vec3::Zero()).wind ==
        still.at(1.0, Vec3(-3, 0, 1), Vec3(1, 2, 3)).wind);
  double square[3] = {0, 0, 0};
  const int n = 400000;
  for (int i = 0; i < n; ++i) {
    const Vec3 w = still.at(0.05 * i, Vec3::Zero(), Vec3::Zero()).wind;
    for (int k = 0; k < 3; ++k) square[k] += w[k] * w[k] / n;
  }
  CHECK(std::sqrt(square[0]) == doctest::Approx(0.7).epsilon(0.03));
  CHECK(std::sqrt(square[1]) == doctest::Approx(0.25).epsilon(0.03));
  CHECK(std::sqrt(square[2]) == doctest::Approx(0.7).epsilon(0.03));
  // No intensity: steady.
  g.sigma_h = g.sigma_v = 0;
  const GustField steady(Vec3(1, 0, 0), g);
  CHECK(!steady.gusty());
  CHECK(steady.at(3, Vec3(1, 2, 3), Vec3(1, 1, 1)).wind == Vec3(1, 0, 0));
  CHECK(steady.at(3, Vec3(1, 2, 3), Vec3(1, 1, 1)).rate == Vec3::Zero());
}

TEST_CASE("gust: the grid's Taylor polynomials equal the definition's 16 cosines to rounding") {
  // The definition of gust.h written out: w and wdot from std::cos / std::sin of every partial.
  GustParams g;
  g.seed = 5;
  g.sigma_h = 0.6;
  g.sigma_v = 0.2;
  g.f_lo = 0.1;
  g.f_hi = 3;
  g.start = 1.5;
  const Vec3 mean(1, 0, 0.3);
  const GustField gust(mean, g);
  const int partials = GustField::kPartials;
  double omega[partials], alpha[partials], phase[3][partials], sum = 0;
  for (int j = 0; j < partials; ++j) {
    const double f = g.f_lo * std::pow(g.f_hi / g.f_lo, double(j) / (partials - 1));
    omega[j] = 2 * M_PI * f;
    alpha[j] = std::pow(f, -1.0 / 3);
    sum += alpha[j] * alpha[j];
  }
  for (double& a : alpha) a *= std::sqrt(2 / sum);
  SplitMix64 random(g.seed);
  for (auto& axis : phase)
    for (double& p : axis) p = 2 * M_PI * random.next_uniform();
  const double sigma[3] = {g.sigma_h, g.sigma_v, g.sigma_h};
  const Vec3 advection = mean / mean.squaredNorm();

  SplitMix64 draw(99);
  double worst_wind = 0, worst_rate = 0;
  for (int i = 0; i < 20000; ++i) {
    // Times from -50 s to 150 s, in runs of nearby times as a trajectory makes them.
    const double t = 200 * draw.next_uniform() - 50;
    const Vec3 x(4 * draw.next_uniform() - 2, 30 * draw.next_uniform(), draw.next_uniform());
    const Vec3 v(draw.next_uniform() - 0.5, -1, draw.next_uniform() - 0.5);
    const double tau = t + g.start - x.dot(advection), dtau = 1 - v.dot(advection);
    Vec3 wind = mean, rate = Vec3::Zero();
    for (int a = 0; a < 3; ++a)
      for (int j = 0; j < partials; ++j) {
        wind[a] += sigma[a] * alpha[j] * std::cos(omega[j] * tau + phase[a][j]);
        rate[a] -= sigma[a] * alpha[j] * omega[j] * std::sin(omega[j] * tau + phase[a][j]) * dtau;
      }
    const WindSample got = gust.at(t, x, v);
    // Rounding: the phase omega tau is known to ~ 1e-16 omega |tau| rad.
    const double scale = 1 + omega[partials - 1] * std::abs(tau);
    worst_wind = std::max(worst_wind, (got.wind - wind).norm() / scale);
    worst_rate = std::max(worst_rate, (got.rate - rate).norm() / (omega[partials - 1] * scale));
  }
  CHECK(worst_wind < 1e-14);
  CHECK(worst_rate < 1e-14);
}

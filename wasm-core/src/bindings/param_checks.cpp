// The layout-driven checks of param_checks.h.
#include "bindings/param_checks.h"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "bindings/api_errors.h"
#include "sim/quaternion.h"

namespace hedgehog {

namespace {
constexpr double kSymmetryTol = 1e-9;      // relative to the largest entry
constexpr double kPsdTol = 1e-12;          // negative eigenvalues allowed, relative
constexpr double kUnitQuaternionTol = 1e-6;

std::string values_text(const double* v, int n) {
  if (n == 1) return number_text(v[0]);
  std::string s = "[";
  for (int i = 0; i < n; ++i) s += (i ? ", " : "") + number_text(v[i]);
  return s + "]";
}

// "in [1e-07, 1000] kg" and the like: the wording of rangeText in sim-layout.ts.
std::string range_text(const hh_param_field& f) {
  const std::string unit = f.unit[0] ? std::string(" ") + f.unit : "";
  const std::string lo = number_text(f.min), hi = number_text(f.max);
  switch (f.check) {
    case HH_CHECK_NORM: return "of length at most " + hi + unit;
    case HH_CHECK_SPD:
      return "symmetric positive definite, principal values in [" + lo + ", " + hi + "]" + unit;
    case HH_CHECK_PSD:
      return "symmetric positive semi-definite, principal values at most " + hi + unit;
    case HH_CHECK_BAND: return "0 < low < high <= " + hi + unit;
    case HH_CHECK_INTEGER: return "an integer in [" + lo + ", " + hi + "]";
    case HH_CHECK_QUATERNION: return "a unit quaternion";
    default: return std::string("in ") + (f.min_inclusive ? "[" : "(") + lo + ", " + hi + "]" + unit;
  }
}

int refuse(const hh_param_field& f, const std::string& what) {
  return fail(HH_BAD_ARGUMENT, std::string(f.key) + ": " + what + ", must be " + range_text(f));
}

bool above_min(const hh_param_field& f, double x) {
  return f.min_inclusive ? x >= f.min : x > f.min;
}

// Symmetric tensors: the symmetry test, then the principal values (ascending).
int check_tensor(const hh_param_field& f, const double* p) {
  const Mat3 m = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(p);
  const double scale = m.cwiseAbs().maxCoeff();
  if ((m - m.transpose()).cwiseAbs().maxCoeff() > kSymmetryTol * scale)
    return refuse(f, values_text(p, 9) + " is not symmetric");
  const Mat3 s = 0.5 * (m + m.transpose());
  const Vec3 e = Eigen::SelfAdjointEigenSolver<Mat3>(s, Eigen::EigenvaluesOnly).eigenvalues();
  const bool ok = f.check == HH_CHECK_SPD
                      ? e[0] >= f.min && e[2] <= f.max
                      : e[0] >= -kPsdTol * scale && e[2] <= f.max;
  if (!ok) return refuse(f, "principal values " + values_text(e.data(), 3) + " are out of range");
  return HH_OK;
}
}  // namespace

std::string number_text(double x) {
  char text[40];
  for (int digits = 1; digits <= 17; ++digits) {
    std::snprintf(text, sizeof text, "%.*g", digits, x);
    if (std::strtod(text, nullptr) == x) break;
  }
  // Whole numbers below 1e15 in full ("1000", not "1e+03"), as the layout's own text has them.
  if (std::strstr(text, "e+") && std::abs(x) < 1e15)
    std::snprintf(text, sizeof text, "%.*g", int(std::floor(std::log10(std::abs(x)))) + 1, x);
  return text;
}

const hh_param_field* sim_field(const char* key) {
  for (const hh_param_field& f : HH_SIM_FIELDS)
    if (std::strcmp(f.key, key) == 0) return &f;
  return nullptr;
}

int check_sim_field(const hh_param_field& f, const double* all) {
  const double* p = all + f.offset;
  const int n = f.length;
  if (!all_finite(p, n)) return refuse(f, values_text(p, n) + " is not finite");
  switch (f.check) {
    case HH_CHECK_SCALAR:
    case HH_CHECK_VECTOR:
    case HH_CHECK_PANELS:
      for (int i = 0; i < n; ++i)
        if (!above_min(f, p[i]) || p[i] > f.max)
          return refuse(f, values_text(p, n) + " is out of range");
      return HH_OK;
    case HH_CHECK_NORM:
    case HH_CHECK_QUATERNION: {
      double sum = 0;
      for (int i = 0; i < n; ++i) sum += p[i] * p[i];
      const double length = std::sqrt(sum);
      const bool ok = f.check == HH_CHECK_NORM ? length <= f.max
                                               : std::abs(length - 1) <= kUnitQuaternionTol;
      if (!ok) return refuse(f, values_text(p, n) + " has length " + number_text(length));
      return HH_OK;
    }
    case HH_CHECK_SPD:
    case HH_CHECK_PSD: return check_tensor(f, p);
    case HH_CHECK_INTEGER:
      for (int i = 0; i < n; ++i)
        if (p[i] != std::floor(p[i]) || p[i] < f.min || p[i] > f.max)
          return refuse(f, values_text(p, n) + " is not allowed");
      return HH_OK;
    case HH_CHECK_BAND:
      if (!(p[0] > 0 && p[0] < p[1] && p[1] <= f.max))
        return refuse(f, values_text(p, n) + " is not a band");
      return HH_OK;
    default: return fail(HH_BAD_ARGUMENT, std::string(f.key) + ": unknown check in the layout");
  }
}

int check_sim_fields(const double* p) {
  for (const hh_param_field& f : HH_SIM_FIELDS)
    if (int s = check_sim_field(f, p)) return s;
  return HH_OK;
}

}  // namespace hedgehog

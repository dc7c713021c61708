// Validation and application of the edit operations of model.md (see edits.h for the maths).
// Every refusal names the offending value; the checks are O(|S|) plus O(M) for the origin
// arrows of a reset.
#include "fit/edits.h"

#include <cmath>
#include <cstdio>
#include <string>

#include "bindings/api_errors.h"
#include "bindings/hedgehog_api.h"

namespace hedgehog {

namespace {
std::string num(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}
}  // namespace

int parse_edit(int op, const double* params, const int* indices, const double* weights,
               int selected, const double* origin_arrows, int samples, SelectionStamp& seen,
               Edit* edit) {
  Edit e;
  e.op = op;
  switch (op) {
    case HH_OP_SCALE: {
      if (!params) return fail(HH_BAD_ARGUMENT, "scale needs params[0] = factor");
      const double f = params[0];
      if (!std::isfinite(f)) return fail(HH_BAD_ARGUMENT, "scale factor is not finite");
      if (!(f >= kMinScaleFactor && f <= kMaxScaleFactor))
        return fail(HH_BAD_ARGUMENT, "scale factor " + num(f) + " is outside [1e-6, 1e6]");
      e.factor = f;
      break;
    }
    case HH_OP_ROTATE: {
      if (!params) return fail(HH_BAD_ARGUMENT, "rotate needs params = axis x, y, z, angle");
      if (!all_finite(params, 3)) return fail(HH_BAD_ARGUMENT, "rotation axis is not finite");
      if (!std::isfinite(params[3]))
        return fail(HH_BAD_ARGUMENT, "rotation angle is not finite");
      // Normalise without under/overflow: divide by the largest component first.
      const double big =
          std::fmax(std::fabs(params[0]), std::fmax(std::fabs(params[1]), std::fabs(params[2])));
      if (big == 0) return fail(HH_BAD_ARGUMENT, "rotation axis is zero");
      double a[3] = {params[0] / big, params[1] / big, params[2] / big};
      const double n = std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
      for (int c = 0; c < 3; ++c) e.axis[c] = a[c] / n;
      e.angle = params[3];
      break;
    }
    case HH_OP_SET:
      if (!params) return fail(HH_BAD_ARGUMENT, "set needs params = vector x, y, z");
      if (!all_finite(params, 3)) return fail(HH_BAD_ARGUMENT, "set vector is not finite");
      for (int c = 0; c < 3; ++c) e.vector[c] = params[c];
      break;
    case HH_OP_SMOOTH: {
      if (!params) return fail(HH_BAD_ARGUMENT, "smooth needs params[0] = strength");
      const double b = params[0];
      if (!std::isfinite(b)) return fail(HH_BAD_ARGUMENT, "smooth strength is not finite");
      if (!(b >= 0 && b <= 1))
        return fail(HH_BAD_ARGUMENT, "smooth strength " + num(b) + " is outside [0, 1]");
      e.strength = b;
      break;
    }
    case HH_OP_RESET:
      if (!origin_arrows) return fail(HH_BAD_ARGUMENT, "reset needs the origin arrows");
      if (!all_finite(origin_arrows, 3L * samples))
        return fail(HH_BAD_ARGUMENT, "origin arrows are not finite");
      e.origin = origin_arrows;
      break;
    default:
      return fail(HH_BAD_ARGUMENT, "unknown edit operation " + std::to_string(op));
  }

  if (selected <= 0 || !indices) return fail(HH_BAD_ARGUMENT, "the selection is empty");
  if (selected > samples)
    return fail(HH_BAD_ARGUMENT, "the selection has more indices (" + std::to_string(selected) +
                                     ") than there are samples (" + std::to_string(samples) +
                                     "), so some repeat");
  const std::uint32_t gen = seen.next();
  for (int j = 0; j < selected; ++j) {
    const int i = indices[j];
    if (i < 0 || i >= samples)
      return fail(HH_BAD_ARGUMENT, "sample index " + std::to_string(i) + " is outside 0.." +
                                       std::to_string(samples - 1));
    if (seen.stamp[i] == gen)
      return fail(HH_BAD_ARGUMENT, "sample index " + std::to_string(i) + " is selected twice");
    seen.stamp[i] = gen;
  }
  if (weights) {
    for (int j = 0; j < selected; ++j) {
      const double w = weights[j];
      if (!std::isfinite(w)) return fail(HH_BAD_ARGUMENT, "weight " + std::to_string(j) +
                                                              " is not finite");
      if (!(w > 0 && w <= 1))
        return fail(HH_BAD_ARGUMENT, "weight " + std::to_string(j) + " = " + num(w) +
                                         " is outside (0, 1]");
    }
  }
  e.indices = indices;
  e.weights = weights;
  e.count = selected;
  *edit = e;
  return HH_OK;
}

void edit_residual(const Edit& e, const double* C, const int* neighbours, int per_row,
                   double* r) {
  for (int j = 0; j < e.count; ++j) {
    const int i = e.indices[j];
    const double w = e.weights ? e.weights[j] : 1.0;
    const double* c = C + 3 * i;
    double* out = r + 3 * j;
    switch (e.op) {
      case HH_OP_SCALE: {
        // factor^w C_i - C_i
        const double s = (w == 1.0 ? e.factor : std::pow(e.factor, w)) - 1.0;
        for (int k = 0; k < 3; ++k) out[k] = s * c[k];
        break;
      }
      case HH_OP_ROTATE: {
        const double t = w * e.angle, ct = std::cos(t), st = std::sin(t);
        const double* a = e.axis;
        const double cross[3] = {a[1] * c[2] - a[2] * c[1], a[2] * c[0] - a[0] * c[2],
                                 a[0] * c[1] - a[1] * c[0]};
        const double dot = a[0] * c[0] + a[1] * c[1] + a[2] * c[2];
        // R c - c = (cos t - 1) c + sin t (a x c) + (1 - cos t)(a . c) a
        const double omc = 1.0 - ct;
        for (int k = 0; k < 3; ++k) out[k] = -omc * c[k] + st * cross[k] + omc * dot * a[k];
        break;
      }
      case HH_OP_SET:
        for (int k = 0; k < 3; ++k) out[k] = w * (e.vector[k] - c[k]);
        break;
      case HH_OP_SMOOTH: {
        if (per_row <= 0) {  // a single sample has no neighbours: nothing to average
          for (int k = 0; k < 3; ++k) out[k] = 0;
          break;
        }
        double mean[3] = {0, 0, 0};
        const int* nb = neighbours + std::size_t(i) * per_row;
        for (int n = 0; n < per_row; ++n)
          for (int k = 0; k < 3; ++k) mean[k] += C[3 * nb[n] + k];
        const double wb = w * e.strength;
        for (int k = 0; k < 3; ++k) out[k] = wb * (mean[k] / per_row - c[k]);
        break;
      }
      case HH_OP_RESET: {
        const double* o = e.origin + 3 * i;
        for (int k = 0; k < 3; ++k) out[k] = w * (o[k] - c[k]);
        break;
      }
      default:
        for (int k = 0; k < 3; ++k) out[k] = 0;
    }
  }
}

}  // namespace hedgehog

// C API over the fit (fit/fitter.h): fitters are small positive handles into a table of
// Fitter objects; freed slots are reused. The factorisations behind them are cached in the
// fit module, so handles are cheap and a fitter per field (or per worker) is fine.
#include <memory>
#include <string>
#include <vector>

#include "bindings/api_errors.h"
#include "fit/fitter.h"

using namespace hedgehog;

namespace {
constexpr std::size_t kMaxFitters = 4096;

std::vector<std::unique_ptr<Fitter>>& fitters() {
  static std::vector<std::unique_ptr<Fitter>> table;
  return table;
}

Fitter* lookup(int handle) {
  auto& t = fitters();
  if (handle < 1 || std::size_t(handle) > t.size()) return nullptr;
  return t[handle - 1].get();
}

int bad_handle(int handle) {
  return fail(HH_BAD_ARGUMENT, "no fitter with handle " + std::to_string(handle));
}
}  // namespace

extern "C" {

int hh_fitter_create(int samples, int degree, double lambda, int prior) {
  std::shared_ptr<FitFactors> factors;
  if (fit_factors(samples, degree, lambda, prior, &factors) != HH_OK) return 0;
  auto& t = fitters();
  std::size_t slot = 0;
  while (slot < t.size() && t[slot]) ++slot;
  if (slot == t.size()) {
    if (t.size() >= kMaxFitters) {
      fail(HH_BAD_ARGUMENT, "too many fitters (destroy unused ones)");
      return 0;
    }
    t.emplace_back();
  }
  t[slot] = std::make_unique<Fitter>(std::move(factors));
  return int(slot + 1);
}

void hh_fitter_destroy(int fitter) {
  auto& t = fitters();
  if (fitter < 1 || std::size_t(fitter) > t.size()) return;
  t[fitter - 1].reset();
}

int hh_fitter_prepare(int fitter) {
  Fitter* f = lookup(fitter);
  if (!f) return bad_handle(fitter);
  f->prepare_edits();
  return HH_OK;
}

int hh_edit(int fitter, const double* A, const double* C, const double* origin_arrows, int op,
            const double* params, const int* indices, const double* weights, int selected,
            double* A_out, double* C_out) {
  Fitter* f = lookup(fitter);
  if (!f) return bad_handle(fitter);
  return f->edit(A, C, origin_arrows, op, params, indices, weights, selected, A_out, C_out);
}

int hh_edit_dense(int fitter, const double* A, const double* C, const double* origin_arrows,
                  int op, const double* params, const int* indices, const double* weights,
                  int selected, double* A_out, double* C_out) {
  Fitter* f = lookup(fitter);
  if (!f) return bad_handle(fitter);
  return f->edit_dense(A, C, origin_arrows, op, params, indices, weights, selected, A_out,
                       C_out);
}

int hh_fitter_drop_dense_factor(int fitter) {
  Fitter* f = lookup(fitter);
  if (!f) return bad_handle(fitter);
  f->drop_dense_factor();
  return HH_OK;
}

int hh_fit_arrows(int fitter, const double* target_arrows, double* A_out, double* C_out) {
  Fitter* f = lookup(fitter);
  if (!f) return bad_handle(fitter);
  return f->fit_arrows(target_arrows, A_out, C_out);
}

int hh_arrows(int fitter, const double* A, double* C_out) {
  Fitter* f = lookup(fitter);
  if (!f) return bad_handle(fitter);
  return f->arrows(A, C_out);
}

}  // extern "C"

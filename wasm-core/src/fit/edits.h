// The edit operations of model.md ("Edits"), turning the current arrows C into C_edited on a
// selection S with weights w_i in (0, 1]:
//   scale  {factor > 0}        C_i <- factor^(w_i) C_i
//   rotate {unit axis, angle}  C_i <- Rot(axis, w_i angle) C_i, by Rodrigues' formula
//                              R v = v cos t + (a x v) sin t + a (a . v)(1 - cos t)
//   set    {vector v}          C_i <- (1 - w_i) C_i + w_i v
//   smooth {strength b}        C_i <- (1 - w_i b) C_i + w_i b mean(C_j : j in the 6 nearest
//                              samples of i, i excluded), all from the arrows before the edit
//   reset                      C_i <- (1 - w_i) C_i + w_i C0_i  (C0: the design's origin)
// Only the residual r_S = C_edited[S] - C[S] is produced: it is all the fit needs (outside S
// the residual is zero). Validation is separate from application, so that a refused edit
// writes nothing anywhere.
#pragma once

#include <algorithm>
#include <cstdint>
#include <vector>

namespace hedgehog {

// Parameter bounds that the editor and the API share.
constexpr double kMinScaleFactor = 1e-6;
constexpr double kMaxScaleFactor = 1e6;
constexpr int kSmoothNeighbours = 6;

// One validated edit. The pointers are borrowed from the caller for the duration of a call.
struct Edit {
  int op = 0;               // hh_edit_op
  double factor = 1;        // scale
  double axis[3] = {0, 0, 1};  // rotate: normalised
  double angle = 0;         // rotate
  double vector[3] = {0, 0, 0};  // set
  double strength = 0;      // smooth
  const int* indices = nullptr;
  const double* weights = nullptr;  // nullptr: all 1
  int count = 0;
  const double* origin = nullptr;  // reset: M x 3 origin arrows
};

// Scratch for the distinct-index check without clearing an M-array per call: a sample is
// "seen" in this call when stamp[i] == generation.
struct SelectionStamp {
  std::vector<std::uint32_t> stamp;
  std::uint32_t generation = 0;
  void resize(int samples) { stamp.assign(samples, 0); generation = 0; }
  std::uint32_t next() {
    if (++generation == 0) {  // wrapped: start over
      std::fill(stamp.begin(), stamp.end(), 0);
      generation = 1;
    }
    return generation;
  }
};

// Checks op, params, selection, weights and origin against `samples` arrows; on success
// fills *edit and returns HH_OK, else returns a status with hh_last_error() set.
int parse_edit(int op, const double* params, const int* indices, const double* weights,
               int selected, const double* origin_arrows, int samples, SelectionStamp& seen,
               Edit* edit);

// r (count x 3) = C_edited[S] - C[S] for the validated edit. neighbours: the nearest-sample
// table (per_row entries per sample), needed by smooth only.
void edit_residual(const Edit& edit, const double* C, const int* neighbours, int per_row,
                   double* r);

}  // namespace hedgehog

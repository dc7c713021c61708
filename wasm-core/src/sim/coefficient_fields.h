// The two coefficient fields of model.md evaluated together at one wind direction:
//   c_F(d) = sum_k Y_k(d) A_F[k]   (m^2),   c_T(d) = sum_k Y_k(d) A_T[k]   (m^3).
// Both share the basis values Y_k(d), so the exact evaluation computes them once and
// accumulates six outputs from coefficients interleaved as K rows of (A_F[k], A_T[k]).
// The simulation sees only CoefficientFields, so a faster evaluator (field_table.h) can
// stand in for the exact one.
#pragma once

#include <vector>

#include "sh/spherical_harmonics.h"
#include "sim/quaternion.h"

namespace hedgehog {

class CoefficientFields {
 public:
  virtual ~CoefficientFields() = default;
  // d: a unit body-frame direction; out[0..3) = c_F(d), out[3..6) = c_T(d).
  virtual void eval(const Vec3& d, double out[6]) = 0;
};

// K x 6 rows (A_F[k], A_T[k]) from two K x 3 row-major arrays.
std::vector<double> interleave_fields(int degree, const double* force, const double* torque);

// The definition: every call evaluates all K basis functions.
class ExactFields : public CoefficientFields {
 public:
  ExactFields(int degree, const double* force, const double* torque);
  void eval(const Vec3& d, double out[6]) override;

 private:
  ShBasis basis_;
  std::vector<double> coeffs_;  // K x 6
  std::vector<double> y_;       // K basis values
};

}  // namespace hedgehog

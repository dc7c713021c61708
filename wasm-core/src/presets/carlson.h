// Carlson's symmetric elliptic integral of the second kind,
//   R_D(x, y, z) = 3/2 integral_0^inf dt / ((t + z) sqrt((t + x)(t + y)(t + z))),
// x, y >= 0 (at most one of them 0), z > 0; R_D(r, r, r) = r^(-3/2).
// Written here (not taken from a library) with Carlson's duplication algorithm (B. C.
// Carlson, "Numerical computation of real or complex elliptic integrals", Numer. Algorithms
// 10, 1995, section 2): with lambda = sqrt(x y) + sqrt(y z) + sqrt(z x),
//   R_D(x, y, z) = 2 R_D(x + lambda, y + lambda, z + lambda) + 3 / (sqrt(z) (z + lambda))
//               = R_D(x', y', z') / 4 + 3 / (sqrt(z) (z + lambda)),  x' = (x + lambda) / 4
// (the same for y', z'; R_D is homogeneous of degree -3/2), repeated until the three arguments agree to a relative 1e-3; then
// with A = (x + y + 3 z) / 5, X = 1 - x / A, Y = 1 - y / A, Z = -(X + Y) / 3,
//   E2 = X Y - 6 Z^2, E3 = (3 X Y - 8 Z^2) Z, E4 = 3 (X Y - Z^2) Z^2, E5 = X Y Z^3,
//   R_D = A^(-3/2) (1 - 3/14 E2 + 1/6 E3 + 9/88 E2^2 - 3/22 E4 - 9/52 E2 E3 + 3/26 E5)
// for the last arguments, the truncation error being of order 1e-3^6 = 1e-18.
#pragma once

namespace hedgehog {

// NaN where the arguments are outside the domain above.
double carlson_rd(double x, double y, double z);

}  // namespace hedgehog

// The rotation coupling of the surface panels (maths in surface_loads.h).
#include "sim/surface_loads.h"

#include <cmath>

namespace hedgehog {

void SurfacePanels::set(const double* rows, int n_rows, bool closed) {
  count = 0;
  one_sided = closed;
  for (int i = 0; i < n_rows && count < kMaxSurfacePanels; ++i) {
    const double* p = rows + 6 * i;
    const double a = std::sqrt(p[3] * p[3] + p[4] * p[4] + p[5] * p[5]);
    if (!(a > 0)) continue;
    rx[count] = p[0], ry[count] = p[1], rz[count] = p[2];
    nx[count] = p[3] / a, ny[count] = p[4] / a, nz[count] = p[5] / a;
    area[count] = a;
    // m = r x n: the torque arm of a force along n, and omega . m = (omega x r) . n.
    mx[count] = ry[count] * nz[count] - rz[count] * ny[count];
    my[count] = rz[count] * nx[count] - rx[count] * nz[count];
    mz[count] = rx[count] * ny[count] - ry[count] * nx[count];
    ++count;
  }
}

void add_surface_coupling(const SurfacePanels& p, double rho, const Vec3& ub, const Vec3& omega,
                          Vec3& force, Vec3& torque) {
  // Per panel the stagnation law is a scalar along n: with U = u_b . n and W = (omega x r) . n
  // = omega . (r x n), the air meets the moving panel at U - W, and the coupling is
  // a [(U - W)|U - W| - U|U| - (-W)|-W|] n, its torque the same times r x n (= m).
  // One-sided panels feel each of the three terms only where its normal air speed is < 0.
  const double wx = omega[0], wy = omega[1], wz = omega[2];
  const double ux = ub[0], uy = ub[1], uz = ub[2];
  double fx = 0, fy = 0, fz = 0, tx = 0, ty = 0, tz = 0;
  for (int k = 0; k < p.count; ++k) {
    const double nx = p.nx[k], ny = p.ny[k], nz = p.nz[k];
    const double U = ux * nx + uy * ny + uz * nz;
    const double W = wx * p.mx[k] + wy * p.my[k] + wz * p.mz[k];
    const double moving = U - W;
    double g;
    if (p.one_sided) {
      g = (moving < 0 ? -moving * moving : 0) - (U < 0 ? -U * U : 0) - (W > 0 ? -W * W : 0);
    } else {
      g = moving * std::abs(moving) - U * std::abs(U) + W * std::abs(W);
    }
    g *= p.area[k];
    fx += g * nx, fy += g * ny, fz += g * nz;
    tx += g * p.mx[k], ty += g * p.my[k], tz += g * p.mz[k];
  }
  const double q = 0.5 * rho;
  force += q * Vec3(fx, fy, fz);
  torque += q * Vec3(tx, ty, tz);
}

}  // namespace hedgehog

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
    ++count;
  }
}

namespace {
// The windward stagnation pressure's load per (rho/2 a) for the air (ux, uy, uz) on a panel of
// unit normal n, u_n |u_n| n, added with weight w into (fx, fy, fz). One-sided: only where
// u.n < 0 (the outward normal meets the air).
inline void stagnation_load(double ux, double uy, double uz, double nx, double ny, double nz,
                            bool one_sided, double w, double& fx, double& fy, double& fz) {
  const double un = ux * nx + uy * ny + uz * nz;
  if (one_sided && un >= 0) return;
  const double cn = w * un * std::abs(un);
  fx += cn * nx;
  fy += cn * ny;
  fz += cn * nz;
}
}  // namespace

void add_surface_coupling(const SurfacePanels& p, double rho, const Vec3& ub, const Vec3& omega,
                          Vec3& force, Vec3& torque) {
  const double wx = omega[0], wy = omega[1], wz = omega[2];
  const double ux = ub[0], uy = ub[1], uz = ub[2];
  double fx = 0, fy = 0, fz = 0, tx = 0, ty = 0, tz = 0;
  for (int k = 0; k < p.count; ++k) {
    const double rx = p.rx[k], ry = p.ry[k], rz = p.rz[k];
    // The panel's velocity omega x r; the air it meets, u_b - omega x r.
    const double vx = wy * rz - wz * ry, vy = wz * rx - wx * rz, vz = wx * ry - wy * rx;
    double gx = 0, gy = 0, gz = 0;
    const double a = p.area[k];
    const double nx = p.nx[k], ny = p.ny[k], nz = p.nz[k];
    const bool one = p.one_sided;
    stagnation_load(ux - vx, uy - vy, uz - vz, nx, ny, nz, one, a, gx, gy, gz);
    stagnation_load(ux, uy, uz, nx, ny, nz, one, -a, gx, gy, gz);
    stagnation_load(-vx, -vy, -vz, nx, ny, nz, one, -a, gx, gy, gz);
    fx += gx, fy += gy, fz += gz;
    tx += ry * gz - rz * gy;
    ty += rz * gx - rx * gz;
    tz += rx * gy - ry * gx;
  }
  const double q = 0.5 * rho;
  force += q * Vec3(fx, fy, fz);
  torque += q * Vec3(tx, ty, tz);
}

}  // namespace hedgehog

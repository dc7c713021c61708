// The equations of motion of model.md and one classic Runge-Kutta step of them.
// OmniAD (no added mass, A = 0):
//   dx/dt = v,   m dv/dt = m g + f,   dq/dt = 1/2 q (x) (omega, 0),
// Kirchhoff's equations with added mass (A != 0), body frame, V = R(q)^T (v - w) = -u_b,
// a_b = R(q)^T dv/dt, wdot the wind's rate along the motion (gust.h):
//   (m 1 + A) a_b = R^T (m g) + f_b + f_R + A R^T wdot + A (omega x V) - omega x (A V),
//   dv/dt = R a_b;
// rotation, both cases (B = 0 and A = 0 give OmniAD's I domega/dt = tau - omega x (I omega)):
//   (I + B) domega/dt = tau_b + tau_rot - omega x ((I + B) omega) - V x (A V)
//   (the last term is Munk's moment), solved with (I + B)^-1 and (m 1 + A)^-1 precomputed
//   (prepare_body), f_b, f_R, tau_b, tau_rot the loads of loads.h at (t, y).
//   RK4:  k1 = F(t, y), k2 = F(t + h/2, y + h/2 k1), k3 = F(t + h/2, y + h/2 k2),
//         k4 = F(t + h, y + h k3), y' = y + h/6 (k1 + 2 k2 + 2 k3 + k4), then q' <- q' / |q'|.
// Between stages q is not renormalised; R(q) uses q / |q| (see quaternion.h).
#pragma once

#include "sim/loads.h"

namespace hedgehog {

// dy/dt at (t, y); the loads there go to *loads where it is not null.
State state_rate(const BodyParams& body, double t, const State& y, CoefficientFields& fields,
                 Loads* loads = nullptr);

// One RK4 step of size h from y at time t, with k1 = state_rate(t, y) already known (it is
// shared by the regular step and the partial steps of the ground-contact search).
State rk4_step(const BodyParams& body, double t, const State& y, const State& k1, double h,
               CoefficientFields& fields);

}  // namespace hedgehog

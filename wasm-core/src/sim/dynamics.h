// The equations of motion of model.md and one classic Runge-Kutta step of them:
//   dx/dt = v,   m dv/dt = m g + f,   dq/dt = 1/2 q (x) (omega, 0),
//   I domega/dt = tau_b + tau_rot - omega x (I omega)   (solved with I^-1, precomputed)
// with f, tau_b, tau_rot the loads of loads.h at the state.
//   RK4:  k1 = F(y), k2 = F(y + h/2 k1), k3 = F(y + h/2 k2), k4 = F(y + h k3),
//         y' = y + h/6 (k1 + 2 k2 + 2 k3 + k4), then q' <- q' / |q'|.
// Between stages q is not renormalised; R(q) uses q / |q| (see quaternion.h).
#pragma once

#include "sim/loads.h"

namespace hedgehog {

// dy/dt at y; the loads at y go to *loads where it is not null.
State state_rate(const BodyParams& body, const State& y, CoefficientFields& fields,
                 Loads* loads = nullptr);

// One RK4 step of size h from y, with k1 = state_rate(y) already known (it is shared by
// the regular step and the partial steps of the ground-contact search).
State rk4_step(const BodyParams& body, const State& y, const State& k1, double h,
               CoefficientFields& fields);

}  // namespace hedgehog

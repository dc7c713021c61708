// Damped Gauss–Newton (Levenberg–Marquardt) on residuals computed by simulating falls, with
// a forward-difference Jacobian (one fall per variable) and a projection that keeps every
// trial within its bounds. The solvers of land.ts and follow.ts share it. Residuals are
// those of a chaotic system: the Jacobian holds only near its point, so the damping grows
// quickly when a step fails and a solve gives up (stalls) rather than wander.

/** The residuals at x; null where the trial is unusable (no landing, diverged). */
export type ResidualFn = (x: Float64Array) => Float64Array | null;

export interface LeastSquaresProblem {
  residual: ResidualFn;
  /** x made feasible. */
  project: (x: Float64Array) => Float64Array;
  /** Forward-difference step per variable. */
  steps: Float64Array;
  /** Whether the residuals are good enough to stop. */
  done: (r: Float64Array) => boolean;
  /** Whether another fall may be simulated. */
  canSpend: () => boolean;
}

export interface LeastSquaresResult {
  x: Float64Array;
  r: Float64Array;
  cost: number;
  /** 'done' | 'stalled' | 'budget' | 'iterations' */
  reason: 'done' | 'stalled' | 'budget' | 'iterations';
}

export function sumOfSquares(r: ArrayLike<number>): number {
  let s = 0;
  for (let i = 0; i < r.length; i++) s += r[i] * r[i];
  return s;
}

/** Solves the symmetric positive definite system A x = b (n×n row-major); null if singular. */
export function solveSpd(a: Float64Array, b: Float64Array, n: number): Float64Array | null {
  const l = new Float64Array(n * n);
  for (let i = 0; i < n; i++) {
    for (let j = 0; j <= i; j++) {
      let s = a[i * n + j];
      for (let k = 0; k < j; k++) s -= l[i * n + k] * l[j * n + k];
      if (i === j) {
        if (!(s > 0)) return null;
        l[i * n + i] = Math.sqrt(s);
      } else {
        l[i * n + j] = s / l[j * n + j];
      }
    }
  }
  const y = new Float64Array(n);
  for (let i = 0; i < n; i++) {
    let s = b[i];
    for (let k = 0; k < i; k++) s -= l[i * n + k] * y[k];
    y[i] = s / l[i * n + i];
  }
  const x = new Float64Array(n);
  for (let i = n - 1; i >= 0; i--) {
    let s = y[i];
    for (let k = i + 1; k < n; k++) s -= l[k * n + i] * x[k];
    x[i] = s / l[i * n + i];
  }
  return x;
}

/**
 * Forward differences of the residuals at x (column j from x + h_j·e_j, or x − h_j·e_j
 * where the bound is in the way); a column is zero where its trial is unusable. Null where
 * the budget ran out.
 */
function jacobian(
  problem: LeastSquaresProblem,
  x: Float64Array,
  r: Float64Array,
): Float64Array | null {
  const n = x.length;
  const m = r.length;
  const jac = new Float64Array(m * n);
  for (let j = 0; j < n; j++) {
    if (!problem.canSpend()) return null;
    let trial: Float64Array = x.slice();
    trial[j] += problem.steps[j];
    trial = problem.project(trial);
    if (trial[j] === x[j]) {
      trial = x.slice();
      trial[j] -= problem.steps[j];
      trial = problem.project(trial);
    }
    const h = trial[j] - x[j];
    const rj = h === 0 ? null : problem.residual(trial);
    if (!rj) continue;
    for (let i = 0; i < m; i++) jac[i * n + j] = (rj[i] - r[i]) / h;
  }
  return jac;
}

/**
 * Levenberg–Marquardt from x0 (with its residuals r0): steps (JᵀJ + μ·diag)δ = −Jᵀr, the
 * damping μ divided by 3 on success and multiplied by 4 on failure; it stalls where μ grows
 * past 1e6 times the largest curvature or the cost falls by less than `minGain` (relative)
 * over two accepted steps.
 */
export function levenbergMarquardt(
  problem: LeastSquaresProblem,
  x0: Float64Array,
  r0: Float64Array,
  options: { maxIterations?: number; minGain?: number; marquardt?: boolean } = {},
): LeastSquaresResult {
  const maxIterations = options.maxIterations ?? 50;
  const minGain = options.minGain ?? 1e-3;
  let x = x0;
  let r = r0;
  let cost = sumOfSquares(r);
  const n = x.length;
  const m = r.length;
  if (problem.done(r)) return { x, r, cost, reason: 'done' };
  let mu = -1;
  let previousCost = Infinity;
  for (let iteration = 0; iteration < maxIterations; iteration++) {
    const jac = jacobian(problem, x, r);
    if (!jac) return { x, r, cost, reason: 'budget' };
    const a = new Float64Array(n * n);
    const g = new Float64Array(n);
    for (let i = 0; i < m; i++) {
      for (let p = 0; p < n; p++) {
        const jp = jac[i * n + p];
        if (jp === 0) continue;
        g[p] += jp * r[i];
        for (let q = 0; q <= p; q++) a[p * n + q] += jp * jac[i * n + q];
      }
    }
    for (let p = 0; p < n; p++) for (let q = 0; q < p; q++) a[q * n + p] = a[p * n + q];
    let largest = 0;
    for (let p = 0; p < n; p++) largest = Math.max(largest, a[p * n + p]);
    if (largest === 0) return { x, r, cost, reason: 'stalled' };
    if (mu < 0) mu = 1e-3 * largest;
    let accepted = false;
    while (!accepted) {
      if (mu > 1e6 * largest) return { x, r, cost, reason: 'stalled' };
      if (!problem.canSpend()) return { x, r, cost, reason: 'budget' };
      const damped = a.slice();
      for (let p = 0; p < n; p++) {
        const d = options.marquardt ? Math.max(a[p * n + p], 1e-9 * largest) / largest : 1;
        damped[p * n + p] += mu * d;
      }
      const step = solveSpd(
        damped,
        g.map((v) => -v),
        n,
      );
      if (!step) {
        mu *= 4;
        continue;
      }
      const trial = problem.project(x.map((v, p) => v + step[p]));
      const rt = problem.residual(trial);
      const trialCost = rt ? sumOfSquares(rt) : Infinity;
      if (rt && trialCost < cost) {
        x = trial;
        r = rt;
        previousCost = cost;
        cost = trialCost;
        mu = Math.max(mu / 3, 1e-12 * largest);
        accepted = true;
      } else {
        mu *= 4;
      }
    }
    if (problem.done(r)) return { x, r, cost, reason: 'done' };
    if (previousCost - cost < minGain * previousCost && iteration > 0) {
      return { x, r, cost, reason: 'stalled' };
    }
  }
  return { x, r, cost, reason: 'iterations' };
}

// The parameters of a design that a `params` history entry may set (formats.md "Every
// change is a history entry"): every key of the simulation block (sim-layout.ts), the fit's
// λ and prior. Their values along a history (the state after each entry), and the checks
// that concern several keys at once (the step count of a run).
import { MAX_LAMBDA, MAX_STEPS } from './limits.js';
import type { LayoutValue } from './layout-values.js';
import { flatValue, putValueAt, readLayoutValue, valueAt } from './layout-values.js';
import { fail, readNumber, readString } from './readers.js';
import { layoutField, SIM_FIELDS, SIM_OFFSETS, SIM_PARAM_COUNT } from './sim-layout.js';
import type { Design, FitPrior, HistoryEntry, ParamsEntry } from './types.js';
import { isParamsEntry } from './types.js';

export const FIT_PRIORS: readonly FitPrior[] = ['paper', 'smooth'];

/** Every key path a `params` entry may set, in the order of the format. */
export const PARAM_KEYS: readonly string[] = Object.freeze([
  ...SIM_FIELDS.map((f) => f.key),
  'lambda',
  'fit.prior',
]);

export type ParamValue = LayoutValue | string;

/** The value of every parameter key: a design's parameters at one point of its history. */
export type ParamState = Readonly<Record<string, ParamValue>>;

/** `history[3].set` + `body.mass` → `history[3].set["body.mass"]`. */
export function paramPath(path: string, key: string): string {
  return `${path}[${JSON.stringify(key)}]`;
}

/** Why a key is not a parameter, as a message says it. */
function notAParameter(key: string): string {
  const root = key.split('.')[0];
  if (root === 'force' || root === 'torque' || root === 'origin') {
    return `"${key}" is a coefficient key: coefficients change by field edits, not by params`;
  }
  if (['format', 'version', 'name', 'degree', 'samples', 'history'].includes(root)) {
    return `"${key}" is not a parameter a params entry can set`;
  }
  if (key === 'body.mesh' || key === 'body.meshScale' || key === 'body.meshData') {
    return `"${key}" belongs to the body's mesh and is not a parameter a params entry can set`;
  }
  return `unknown parameter "${key}" (parameters: ${PARAM_KEYS.join(', ')})`;
}

/** Whether a key path is one a `params` entry may set. */
export function isParamKey(key: string): boolean {
  return PARAM_KEYS.includes(key);
}

/**
 * One parameter's value read from untrusted input, checked as the design's own key (the
 * simulation keys against the limits table). InputError at `path`.
 */
export function readParamValue(key: string, value: unknown, path: string): ParamValue {
  if (key === 'lambda') {
    const x = readNumber(value, path);
    if (!(x >= 0 && x <= MAX_LAMBDA)) {
      fail(path, `${x} is out of range, must be in [0, ${MAX_LAMBDA}]`);
    }
    return x;
  }
  if (key === 'fit.prior') {
    const prior = readString(value, path);
    if (!(FIT_PRIORS as readonly string[]).includes(prior)) {
      fail(path, `unknown prior "${prior}" (expected "paper" or "smooth")`);
    }
    return prior;
  }
  const f = layoutField(key);
  if (!f) fail(path, notAParameter(key));
  return readLayoutValue(f, value, path);
}

/** Refuses a key that is not a parameter (at `path`, the key's own path). */
export function checkParamKey(key: string, path: string): void {
  if (!isParamKey(key)) fail(path, notAParameter(key));
}

function copyValue(value: ParamValue): ParamValue {
  return Array.isArray(value) ? (structuredClone(value) as ParamValue) : value;
}

/** A design's parameter values (copies). */
export function paramsOf(design: Design): ParamState {
  const state: Record<string, ParamValue> = {};
  for (const key of PARAM_KEYS) state[key] = copyValue(valueAt(design, key) as ParamValue);
  return state;
}

/** A copy of the design with these parameter values (the keys of `state` only). */
export function withParams(design: Design, state: Readonly<Record<string, ParamValue>>): Design {
  const copy = structuredClone(design);
  for (const [key, value] of Object.entries(state)) putValueAt(copy, key, copyValue(value));
  return copy;
}

/** The state after a params entry (a field edit leaves the parameters as they were). */
export function afterEntry(state: ParamState, entry: HistoryEntry): ParamState {
  if (!isParamsEntry(entry)) return state;
  const next: Record<string, ParamValue> = { ...state };
  for (const [key, value] of Object.entries(entry.set)) next[key] = copyValue(value as ParamValue);
  return next;
}

/**
 * The parameters after each of the first i entries, i = 0 … entries.length, given those after
 * all of them (`end`, a design's own keys). Walked back from the end: before an entry, each
 * key it sets has its `from` value; where the entry gives none, the value the last earlier
 * entry set, else (a hand-written entry on a design that does not say what it was before) the
 * value it sets, so that undoing it changes nothing.
 */
export function paramStates(end: ParamState, entries: readonly HistoryEntry[]): ParamState[] {
  const states: ParamState[] = new Array<ParamState>(entries.length + 1);
  states[entries.length] = end;
  for (let i = entries.length - 1; i >= 0; i--) {
    const entry = entries[i];
    if (!isParamsEntry(entry)) {
      states[i] = states[i + 1];
      continue;
    }
    const before: Record<string, ParamValue> = { ...states[i + 1] };
    for (const key of Object.keys(entry.set)) {
      const from = entry.from?.[key];
      before[key] = copyValue(
        (from !== undefined
          ? from
          : (lastSetBefore(entries, i, key) ?? entry.set[key])) as ParamValue,
      );
    }
    states[i] = before;
  }
  return states;
}

function lastSetBefore(entries: readonly HistoryEntry[], i: number, key: string): unknown {
  for (let j = i - 1; j >= 0; j--) {
    const e = entries[j];
    if (isParamsEntry(e) && Object.hasOwn(e.set, key)) return e.set[key];
  }
  return undefined;
}

/**
 * A params entry of `set` made at `state`: the values checked, `from` holding the values
 * before (so the history list reads "drop height 3 → 5 m"), keys that change nothing left
 * out. Null where nothing changes.
 */
export function makeParamsEntry(
  state: ParamState,
  set: Readonly<Record<string, unknown>>,
  path = 'params',
): ParamsEntry | null {
  const entry: ParamsEntry = { op: 'params', set: {}, from: {} };
  for (const [key, value] of Object.entries(set)) {
    checkParamKey(key, paramPath(path, key));
    const read = readParamValue(key, value, paramPath(path, key));
    if (sameValue(read, state[key])) continue;
    entry.set[key] = read;
    (entry.from as Record<string, unknown>)[key] = copyValue(state[key]);
  }
  if (Object.keys(entry.set).length === 0) return null;
  checkRun(afterEntry(state, entry), (key) => paramPath(path, key), Object.keys(entry.set));
  return entry;
}

function sameValue(a: unknown, b: unknown): boolean {
  return JSON.stringify(a) === JSON.stringify(b);
}

/**
 * The checks across keys of one state: the run's step count (as the core counts it) at most
 * MAX_STEPS. `pathOf` names a key's path; the message names the first of `blame` (the keys
 * just set) among sim.dt, sim.duration, sim.fps.
 */
export function checkRun(
  state: ParamState,
  pathOf: (key: string) => string,
  blame: readonly string[] = ['sim.dt'],
): void {
  const duration = state['sim.duration'] as number;
  const fps = state['sim.fps'] as number;
  const dt = state['sim.dt'] as number;
  const steps = runSteps(duration, fps, dt);
  if (steps > MAX_STEPS) {
    const key = ['sim.dt', 'sim.duration', 'sim.fps'].find((k) => blame.includes(k)) ?? 'sim.dt';
    fail(
      pathOf(key),
      `${steps.toExponential(3)} steps in a run (sim.duration ${duration} s, sim.fps ${fps}, ` +
        `sim.dt ${dt} s), at most ${MAX_STEPS.toExponential(0)}`,
    );
  }
}

/** Integration steps of one run, as the core counts them (simulation.cpp). */
export function runSteps(duration: number, fps: number, dt: number): number {
  const intervals = Math.floor(duration * fps + 1e-6);
  const perFrame = Math.max(1, Math.ceil(1 / fps / dt - 1e-9));
  return intervals * perFrame;
}

/** The packed simulation block of a state's parameters (every SIM_FIELDS key at its offset). */
export function packParams(state: ParamState): Float64Array {
  const block = new Float64Array(SIM_PARAM_COUNT);
  for (const f of SIM_FIELDS)
    block.set(flatValue(f, state[f.key] as LayoutValue), SIM_OFFSETS[f.key]);
  return block;
}

/** A state's parameters in the design's sections (only the parameter keys). */
export function paramSections(state: ParamState): Record<string, unknown> {
  const out: Record<string, unknown> = {
    body: { addedMass: {} },
    air: { gust: {}, surface: {} },
    initial: {},
    sim: {},
    fit: {},
  };
  for (const key of PARAM_KEYS) putValueAt(out, key, copyValue(state[key]));
  return out;
}

// Each history entry as the history list says it: a field edit ("scale ×1.50 · force · 12
// arrows") or a change of parameters in the panel's words and units ("drop height 3 → 5 m").
import { eulerDegreesFromQuaternion } from './orientation.js';
import type { TermName, TermValues } from './term-scales.js';
import { describeTermChange, TERMS } from './term-scales.js';
import type { FieldEdit, HistoryEntry, ParamsEntry, Quat } from './types.js';
import { isParamsEntry } from './types.js';

interface ParamLabel {
  label: string;
  unit: string;
  /** Shown value per stored value (1000 for kg shown in g). */
  scale?: number;
  /** The components' names where not x, y, z. */
  components?: readonly string[];
}

/** The words and unit of each parameter key (formats.md), as the parameters panel says them. */
export const PARAM_LABELS: Readonly<Record<string, ParamLabel>> = {
  'body.mass': { label: 'mass', unit: 'g', scale: 1000 },
  'body.inertia': { label: 'inertia', unit: 'kg m²' },
  'body.addedMass.translational': { label: 'added mass', unit: 'kg' },
  'body.addedMass.rotational': { label: 'added inertia', unit: 'kg m²' },
  'air.density': { label: 'air density', unit: 'kg/m³' },
  'air.wind': { label: 'wind', unit: 'm/s' },
  'air.rotationalDrag': { label: 'rotational drag', unit: 'm⁵' },
  'air.rotationalLift': { label: 'rotational lift', unit: 'm³' },
  'air.rotationalLiftArm': { label: 'rotational lift centre', unit: 'm' },
  'air.surface.panels': { label: 'surface panels', unit: 'm, m²' },
  'air.surface.oneSided': { label: 'one-sided panels', unit: '' },
  'air.gust.seed': { label: 'gust seed', unit: '' },
  'air.gust.intensity': { label: 'gust intensity', unit: 'm/s', components: ['σh', 'σv'] },
  'air.gust.band': { label: 'gust band', unit: 'Hz', components: ['low', 'high'] },
  gravity: { label: 'gravity', unit: 'm/s²' },
  'initial.position': { label: 'start position', unit: 'm' },
  'initial.orientation': { label: 'tilt', unit: '°' },
  'initial.velocity': { label: 'throw', unit: 'm/s' },
  'initial.angularVelocity': { label: 'spin', unit: 'rad/s' },
  'sim.duration': { label: 'duration', unit: 's' },
  'sim.dt': { label: 'time step', unit: 's' },
  'sim.fps': { label: 'frame rate', unit: 'fps' },
  'sim.ground': { label: 'ground height', unit: 'm' },
  'sim.start': { label: 'start time', unit: 's' },
  'sim.contact': { label: 'contact', unit: '' },
  'sim.friction': { label: 'friction', unit: '' },
  'sim.restitution': { label: 'restitution', unit: '' },
  lambda: { label: 'λ', unit: '' },
  'fit.prior': { label: 'fit prior', unit: '' },
};

const AXES = ['x', 'y', 'z', 'w'];

/** A number as the list shows it: four significant digits, no trailing zeros. */
function shown(x: number): string {
  return String(+x.toPrecision(4));
}

function withUnit(text: string, unit: string): string {
  if (unit === '') return text;
  return unit === '°' ? `${text}°` : `${text} ${unit}`;
}

/** "label a → b unit", one component where only one changed, or "label → b" without `from`. */
function change(
  label: string,
  unit: string,
  from: unknown,
  to: unknown,
  scale = 1,
  axes: readonly string[] = AXES,
): string {
  const text = (v: unknown): string => {
    if (typeof v === 'number') return shown(v * scale);
    if (typeof v === 'string') return v;
    if (Array.isArray(v) && v.every((x) => typeof x === 'number')) {
      return `(${v.map((x: number) => shown(x * scale)).join(', ')})`;
    }
    return '';
  };
  if (Array.isArray(to) && Array.isArray(to[0])) return `${label} changed`;
  if (Array.isArray(from) && Array.isArray(to) && from.length === to.length) {
    const changed = to.map((x, i) => x !== from[i]);
    if (changed.filter(Boolean).length === 1) {
      const i = changed.indexOf(true);
      return withUnit(`${label} ${axes[i]} ${text(from[i])} → ${text(to[i])}`, unit);
    }
  }
  if (from === undefined) return withUnit(`${label} → ${text(to)}`, unit);
  return withUnit(`${label} ${text(from)} → ${text(to)}`, unit);
}

/** One key's change: the drop height and the tilt in the panel's terms. */
function describeKey(key: string, from: unknown, to: unknown, ground: number): string {
  if (key === 'initial.position' && Array.isArray(to)) {
    const onlyHeight =
      Array.isArray(from) && from[0] === to[0] && from[2] === to[2] && from[1] !== to[1];
    if (onlyHeight) {
      return `drop height ${shown((from as number[])[1] - ground)} → ${shown((to[1] as number) - ground)} m`;
    }
  }
  if (key === 'initial.orientation') {
    const euler = (q: unknown) => (Array.isArray(q) ? eulerDegreesFromQuaternion(q as Quat) : q);
    return change('tilt', '°', euler(from), euler(to));
  }
  const label = PARAM_LABELS[key] ?? { label: key, unit: '' };
  return change(label.label, label.unit, from, to, label.scale, label.components);
}

/** Each term's estimate (term-scales.ts), so that its changes read as on/off and ×scale. */
export type TermEstimates = Partial<Record<TermName, TermValues>>;

/**
 * A params entry: each key it sets, "; "-joined (the inertia that follows a mass, noted; a
 * term's keys as one change of its on/off or scale where `estimates` gives its estimate).
 */
export function describeParams(
  entry: ParamsEntry,
  ground = 0,
  estimates: TermEstimates = {},
): string {
  const terms: string[] = [];
  const byTerm = new Set<string>();
  for (const term of Object.values(TERMS)) {
    const text = describeTermChange(term, entry, estimates[term.name]);
    if (text === null) continue;
    terms.push(text);
    for (const key of term.keys) byTerm.add(key);
  }
  const keys = Object.keys(entry.set).filter((key) => !byTerm.has(key));
  const withMass = keys.includes('body.mass') && keys.includes('body.inertia');
  const parts = keys
    .filter((key) => !(withMass && key === 'body.inertia'))
    .map((key) => {
      const text = describeKey(key, entry.from?.[key], entry.set[key], ground);
      return key === 'body.mass' && withMass ? `${text} (inertia with it)` : text;
    });
  return [...terms, ...parts].join('; ');
}

export function describeFieldEdit(entry: FieldEdit): string {
  const n = entry.indices.length;
  const what = `${entry.field} · ${n} arrow${n === 1 ? '' : 's'}`;
  switch (entry.op) {
    case 'scale':
      return `scale ×${(entry.factor ?? 1).toFixed(2)} · ${what}`;
    case 'rotate':
      return `rotate ${(((entry.angle ?? 0) * 180) / Math.PI).toFixed(0)}° · ${what}`;
    case 'set':
      return `set direction · ${what}`;
    case 'smooth':
      return `smooth ${(entry.strength ?? 0).toFixed(2)} · ${what}`;
    case 'reset':
      return `reset · ${what}`;
  }
}

/**
 * Any history entry in words; `ground` (m) is the ground height the drop height is above,
 * `estimates` the terms' estimates along its history (term-scales.ts `termEstimates`).
 */
export function describeEntry(
  entry: HistoryEntry,
  ground = 0,
  estimates: TermEstimates = {},
): string {
  return isParamsEntry(entry) ? describeParams(entry, ground, estimates) : describeFieldEdit(entry);
}

// The simulation input, defined once: every field of the packed parameter block the core's
// hh_simulate reads, in order, with its design key path, default and allowed range. The C
// header wasm-core/src/bindings/sim_layout.h is generated from this table
// (`npm run gen:layout`, checked by tests/unit/sim-layout.test.ts), so that C++ validation,
// TypeScript validation, the editor's inputs and the CLI share one set of limits.
//
// Ranges are physical: Hedgehog animates light objects falling through air (or water) on
// Earth-like worlds; the numbers and their reasons are in docs/limits.md.

/** How the components of a field are checked beyond their per-component range. */
export type FieldCheck =
  | 'scalar'
  /** Each component within [min, max]. */
  | 'vector'
  /** The vector's length within [min, max]; components unbounded otherwise. */
  | 'norm'
  /** A unit quaternion (length within 1e−6 of 1 in the core; normalised by the design reader). */
  | 'quaternion'
  /** A symmetric positive definite 3×3 tensor, principal values in [min, max]. */
  | 'spd'
  /** A symmetric positive semi-definite 3×3 tensor, principal values in [0, max]. */
  | 'psd'
  /** An integer in [min, max]. */
  | 'integer'
  /** Two numbers, 0 < lo < hi ≤ max (a frequency band). */
  | 'band'
  /**
   * Up to length / 6 rows of 6 numbers (a surface panel: position and area vector), each in
   * [min, max]; the block holds them padded with zero rows.
   */
  | 'panels';

export interface LayoutField {
  /** The design's dotted key path (formats.md). */
  key: string;
  /** The C identifier stem (HH_P_<NAME>). */
  name: string;
  /** Number of doubles. */
  length: number;
  check: FieldCheck;
  min: number;
  max: number;
  /** Whether min itself is allowed (a closed lower bound). */
  minInclusive: boolean;
  unit: string;
  /** The default of model.md / formats.md, one value per component. */
  defaults: readonly number[];
  /**
   * A key whose design value is one of these words (check 'integer', range [0, n − 1]): the
   * block holds the word's index, the design file the word (layout-values.ts).
   */
  choices?: readonly string[];
}

function field(
  key: string,
  name: string,
  length: number,
  check: FieldCheck,
  [min, max]: [number, number],
  unit: string,
  defaults: number[],
  minInclusive = true,
): LayoutField {
  return { key, name, length, check, min, max, minInclusive, unit, defaults };
}

/** sim.contact: "stop" (the first contact ends the fall; the default) or "settle". */
export const CONTACT_MODES = Object.freeze(['stop', 'settle'] as const);
export type ContactMode = (typeof CONTACT_MODES)[number];

const zeros = (n: number) => new Array<number>(n).fill(0);
const eye = (scale: number) => [scale, 0, 0, 0, scale * 2, 0, 0, 0, scale];

/** The packed block, in order (offsets follow from the lengths). */
export const SIM_FIELDS: readonly LayoutField[] = Object.freeze([
  field('body.mass', 'MASS', 1, 'scalar', [1e-7, 1e3], 'kg', [0.0021]),
  field('body.inertia', 'INERTIA', 9, 'spd', [1e-18, 1e3], 'kg m^2', eye(1e-6)),
  field('air.density', 'DENSITY', 1, 'scalar', [0, 1500], 'kg/m^3', [1.225]),
  field('air.wind', 'WIND', 3, 'norm', [0, 100], 'm/s', zeros(3)),
  field('air.rotationalDrag', 'ROTATIONAL_DRAG', 3, 'vector', [0, 1e3], 'm^5', zeros(3)),
  field('gravity', 'GRAVITY', 3, 'norm', [0, 100], 'm/s^2', [0, -9.81, 0]),
  field('initial.position', 'POSITION', 3, 'vector', [-1e5, 1e5], 'm', [0, 2, 0]),
  field('initial.orientation', 'ORIENTATION', 4, 'quaternion', [1, 1], '', [0, 0, 0, 1]),
  field('initial.velocity', 'VELOCITY', 3, 'norm', [0, 1e3], 'm/s', zeros(3)),
  field('initial.angularVelocity', 'ANGULAR_VELOCITY', 3, 'norm', [0, 1e4], 'rad/s', zeros(3)),
  field('sim.duration', 'DURATION', 1, 'scalar', [0, 3600], 's', [10], false),
  field('sim.dt', 'DT', 1, 'scalar', [1e-6, 0.1], 's', [0.001]),
  field('sim.fps', 'FPS', 1, 'scalar', [0, 1000], '1/s', [60], false),
  field('sim.ground', 'GROUND', 1, 'scalar', [-1e5, 1e5], 'm', [0]),
  field('body.addedMass.translational', 'ADDED_MASS', 9, 'psd', [0, 1e3], 'kg', zeros(9)),
  field('body.addedMass.rotational', 'ADDED_INERTIA', 9, 'psd', [0, 1e3], 'kg m^2', zeros(9)),
  field('air.rotationalLift', 'ROTATIONAL_LIFT', 3, 'vector', [0, 1e3], 'm^3', zeros(3)),
  field('air.gust.seed', 'GUST_SEED', 1, 'integer', [0, 4294967295], '', [0]),
  field('air.gust.intensity', 'GUST_INTENSITY', 2, 'vector', [0, 50], 'm/s', zeros(2)),
  field('air.gust.band', 'GUST_BAND', 2, 'band', [0, 50], 'Hz', [0.05, 2]),
  field('sim.start', 'START', 1, 'scalar', [0, 1e6], 's', [0]),
  field('air.surface.panels', 'SURFACE_PANELS', 96, 'panels', [-1e3, 1e3], 'm, m^2', zeros(96)),
  field('air.surface.oneSided', 'SURFACE_ONE_SIDED', 1, 'integer', [0, 1], '', [0]),
  field('air.rotationalLiftArm', 'ROTATIONAL_LIFT_ARM', 3, 'vector', [0, 1e3], 'm', zeros(3)),
  // Contact and settling (formats.md "Contact, sets …"; docs/physics.md "Contact and settling").
  { ...field('sim.contact', 'CONTACT', 1, 'integer', [0, 1], '', [0]), choices: CONTACT_MODES },
  field('sim.friction', 'FRICTION', 1, 'scalar', [0, 10], '', [0.5]),
  field('sim.restitution', 'RESTITUTION', 1, 'scalar', [0, 1], '', [0]),
]);

/** Offset of each field in the block, by key path. */
export const SIM_OFFSETS: Readonly<Record<string, number>> = Object.freeze(
  Object.fromEntries(
    SIM_FIELDS.map((f, i) => [f.key, SIM_FIELDS.slice(0, i).reduce((n, g) => n + g.length, 0)]),
  ),
);

/** Doubles in the block (HH_SIM_PARAMS). */
export const SIM_PARAM_COUNT = SIM_FIELDS.reduce((n, f) => n + f.length, 0);

/** The field of a key path, or undefined. */
export function layoutField(key: string): LayoutField | undefined {
  return SIM_FIELDS.find((f) => f.key === key);
}

/**
 * A number as the core's messages write it (number_text of param_checks.cpp): the shortest
 * `%.Pg` that reads back as the same double ("1e-07", "0.001", "1.5e-300"), whole numbers
 * below 1e15 in full ("1000", "4294967295"); "nan", "inf", "-inf" as C prints them.
 */
export function numberText(x: number): string {
  if (Number.isNaN(x)) return 'nan';
  if (!Number.isFinite(x)) return x > 0 ? 'inf' : '-inf';
  const sign = x < 0 || Object.is(x, -0) ? '-' : '';
  if (x === 0) return `${sign}0`;
  let rounded = decimalDigits(Math.abs(x), 1);
  for (
    let p = 2;
    p <= 17 && Number(`${sign}0.${rounded.digits}e${rounded.exponent + 1}`) !== x;
    p++
  ) {
    rounded = decimalDigits(Math.abs(x), p);
  }
  const { digits, exponent } = rounded;
  const p = digits.length;
  // Whole numbers in full where %g would write an exponent: C's "%.*g" with every digit.
  if (exponent >= p && Math.abs(x) < 1e15) return sign + digits + '0'.repeat(exponent + 1 - p);
  const trimmed = digits.replace(/0+$/, '');
  if (exponent < -4 || exponent >= p) {
    const mantissa = trimmed.length > 1 ? `${trimmed[0]}.${trimmed.slice(1)}` : trimmed;
    const e = String(Math.abs(exponent)).padStart(2, '0');
    return `${sign}${mantissa}e${exponent < 0 ? '-' : '+'}${e}`;
  }
  if (exponent < 0) return `${sign}0.${'0'.repeat(-exponent - 1)}${trimmed}`;
  const whole = trimmed.slice(0, exponent + 1).padEnd(exponent + 1, '0');
  const fraction = trimmed.slice(exponent + 1);
  return sign + whole + (fraction ? `.${fraction}` : '');
}

/**
 * x > 0 to `p` significant digits as printf rounds (the exact value, a tie to even):
 * x ≈ 0.DIGITS × 10^(exponent + 1).
 */
function decimalDigits(x: number, p: number): { digits: string; exponent: number } {
  // 100 significant digits: exact as far as a tie at digit p + 1 ≤ 18 can show.
  const [mantissa, e] = x.toExponential(99).split('e');
  const all = mantissa.replace('.', '');
  let exponent = Number(e);
  const next = all[p];
  const rest = all.slice(p + 1);
  const tie = next === '5' && /^0*$/.test(rest);
  const up = next > '5' || (next === '5' && !tie) || (tie && Number(all[p - 1]) % 2 === 1);
  let digits = all.slice(0, p);
  if (up) {
    const carried = (BigInt(digits) + 1n).toString();
    if (carried.length > p) {
      exponent += 1;
      digits = carried.slice(0, p);
    } else digits = carried;
  }
  return { digits, exponent };
}

/** The range a field allows, as a message says it: "in [1e-07, 1000] kg" (as the core does). */
export function rangeText(f: LayoutField): string {
  const unit = f.unit ? ` ${f.unit}` : '';
  const open = f.minInclusive ? '[' : '(';
  const [min, max] = [numberText(f.min), numberText(f.max)];
  switch (f.check) {
    case 'norm':
      return `of length at most ${max}${unit}`;
    case 'spd':
      return `symmetric positive definite, principal values in [${min}, ${max}]${unit}`;
    case 'psd':
      return `symmetric positive semi-definite, principal values at most ${max}${unit}`;
    case 'band':
      return `0 < low < high <= ${max}${unit}`;
    case 'integer':
      return `an integer in [${min}, ${max}]`;
    case 'quaternion':
      return 'a unit quaternion';
    default:
      return `in ${open}${min}, ${max}]${unit}`;
  }
}

/** The C header's text (generated; tests compare it with the committed file). */
export function renderCHeader(): string {
  const lines = [
    '// GENERATED by `npm run gen:layout` from web/design/sim-layout.ts: do not edit.',
    '// The packed simulation input of hh_simulate: offset, length, allowed range and default',
    '// of every field, and the key path a message names.',
    '#pragma once',
    '',
    'enum hh_sim_param {',
  ];
  for (const f of SIM_FIELDS) lines.push(`  HH_P_${f.name} = ${SIM_OFFSETS[f.key]},`);
  lines.push(`  HH_SIM_PARAMS = ${SIM_PARAM_COUNT}`, '};', '');
  for (const f of SIM_FIELDS.filter((g) => g.choices)) {
    const stem = `HH_${f.name}`;
    const words = (f.choices ?? []).map((c, i) => `${stem}_${c.toUpperCase()} = ${i}`);
    lines.push(`// ${f.key}: the index of its word in the block.`);
    lines.push(`enum hh_${f.name.toLowerCase()} { ${words.join(', ')} };`, '');
  }
  lines.push('enum hh_param_check {');
  const checks: FieldCheck[] = [
    'scalar',
    'vector',
    'norm',
    'quaternion',
    'spd',
    'psd',
    'integer',
    'band',
    'panels',
  ];
  checks.forEach((c, i) => lines.push(`  HH_CHECK_${c.toUpperCase()} = ${i},`));
  lines.push('};', '');
  lines.push('#ifdef __cplusplus', 'struct hh_param_field {');
  lines.push('  const char* key;', '  int offset;', '  int length;', '  int check;');
  lines.push('  double min;', '  double max;', '  int min_inclusive;', '  const char* unit;');
  lines.push('};', '');
  lines.push(`constexpr int HH_SIM_FIELD_COUNT = ${SIM_FIELDS.length};`);
  lines.push('constexpr hh_param_field HH_SIM_FIELDS[HH_SIM_FIELD_COUNT] = {');
  for (const f of SIM_FIELDS) {
    lines.push(
      `    {"${f.key}", HH_P_${f.name}, ${f.length}, HH_CHECK_${f.check.toUpperCase()}, ` +
        `${cNumber(f.min)}, ${cNumber(f.max)}, ${f.minInclusive ? 1 : 0}, "${f.unit}"},`,
    );
  }
  lines.push('};', '');
  lines.push('constexpr double HH_SIM_DEFAULTS[HH_SIM_PARAMS] = {');
  for (const f of SIM_FIELDS) lines.push(`    ${f.defaults.map(cNumber).join(', ')},  // ${f.key}`);
  lines.push('};', '#endif', '');
  return lines.join('\n');
}

function cNumber(x: number): string {
  const text = String(x);
  return /[.e]/.test(text) ? text : `${text}.0`;
}

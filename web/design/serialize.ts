// Writing a design file (formats.md): known keys in the order of the format, unknown keys
// after them as they came, one coefficient row per line, so that a 961-row file stays readable.
import { writeJson } from './json-writer.js';
import type { Design } from './types.js';

type Order = readonly string[];

const DESIGN_KEYS: Order = [
  'format',
  'version',
  'name',
  'degree',
  'samples',
  'lambda',
  'body',
  'air',
  'gravity',
  'initial',
  'sim',
  'fit',
  'force',
  'torque',
  'origin',
  'history',
];
const SECTION_KEYS: Readonly<Record<string, Order>> = {
  body: ['mass', 'inertia', 'mesh', 'meshScale', 'addedMass'],
  air: [
    'density',
    'wind',
    'rotationalDrag',
    'rotationalLift',
    'rotationalLiftArm',
    'gust',
    'surface',
  ],
  initial: ['position', 'orientation', 'velocity', 'angularVelocity'],
  sim: ['duration', 'dt', 'fps', 'ground', 'start', 'contact', 'friction', 'restitution'],
  fit: ['prior'],
  force: ['coefficients'],
  torque: ['coefficients'],
  origin: ['force', 'torque'],
};
/** Objects inside a section: section, key, order. */
const SUBSECTION_KEYS: readonly [string, string, Order][] = [
  ['body', 'addedMass', ['translational', 'rotational']],
  ['air', 'gust', ['seed', 'intensity', 'band']],
  ['air', 'surface', ['panels', 'oneSided']],
];
const EDIT_KEYS: Order = [
  'field',
  'op',
  'indices',
  'weights',
  'lambda',
  'factor',
  'axis',
  'angle',
  'vector',
  'strength',
  'set',
  'from',
];

/**
 * The design file's text (ends with a newline). Reading it back with parseDesign gives a
 * design deep-equal to `design`, and two designs equal as data give the same text whatever
 * the order their keys were set in.
 */
export function designToJson(design: Design): string {
  const top = ordered(design, DESIGN_KEYS);
  for (const [key, order] of Object.entries(SECTION_KEYS)) {
    if (isObject(top[key])) top[key] = ordered(top[key], order);
  }
  for (const [section, key, order] of SUBSECTION_KEYS) {
    const holder = top[section];
    if (isObject(holder) && isObject(holder[key])) holder[key] = ordered(holder[key], order);
  }
  if (Array.isArray(top.history)) {
    top.history = top.history.map((entry: unknown) =>
      isObject(entry) ? ordered(entry, EDIT_KEYS) : entry,
    );
  }
  return writeJson(top) + '\n';
}

function isObject(value: unknown): value is Record<string, unknown> {
  return typeof value === 'object' && value !== null && !Array.isArray(value);
}

/** A shallow copy with the keys of `order` first (those present), then the rest in order. */
function ordered(object: Record<string, unknown>, order: Order): Record<string, unknown> {
  const copy: Record<string, unknown> = {};
  const put = (key: string) =>
    Object.defineProperty(copy, key, {
      value: object[key],
      enumerable: true,
      writable: true,
      configurable: true,
    });
  for (const key of order) if (Object.hasOwn(object, key)) put(key);
  for (const key of Object.keys(object)) if (!order.includes(key)) put(key);
  return copy;
}

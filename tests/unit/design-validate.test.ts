// Loading design files and edits: every invalid case of formats.md refused with a message
// naming its key path, missing keys given their defaults, unknown keys kept.
import { describe, expect, it } from 'vitest';

import { DEFAULTS, defaultDesign, shCount } from '../../web/design/defaults.js';
import { MAX_NESTING, MAX_TEXT_LENGTH } from '../../web/design/limits.js';
import type { Design } from '../../web/design/types.js';
import {
  parseDesign,
  parseDesignText,
  parseEdit,
  parseEditText,
} from '../../web/design/validate.js';
import { refusal } from '../support/input-error.js';
import { diag, matrix } from '../support/matrix.js';

type Json = Record<string, unknown>;

/** A complete design as a plain JSON object: distinct coefficients, one edit. */
function designInput(degree = 2, samples = 500): Json {
  const rows = (scale: number) =>
    Array.from({ length: shCount(degree) }, (_, k) => [scale * k, -scale * (k + 1), 0.5 / (k + 1)]);
  const design = defaultDesign(degree, samples) as unknown as Json;
  design.name = 'maple leaf, slow flutter';
  (design.body as Json).mesh = 'preset:leaf';
  design.force = { coefficients: rows(1e-3) };
  design.torque = { coefficients: rows(1e-5) };
  design.origin = { force: rows(2e-3), torque: rows(2e-5) };
  design.history = [
    { field: 'force', op: 'scale', indices: [12, 13, 40], weights: [1, 0.8, 0.5], factor: 1.6 },
  ];
  return JSON.parse(JSON.stringify(design)) as Json;
}

/** The input with one change: `path` like 'body.inertia' or 'history.0.factor' set to value. */
function withValue(path: string, value: unknown, input = designInput()): Json {
  const keys = path.split('.');
  let node = input as Record<string, unknown>;
  for (const key of keys.slice(0, -1)) node = node[key] as Record<string, unknown>;
  const last = keys[keys.length - 1];
  if (value === undefined) delete node[last];
  else node[last] = value;
  return input;
}

function expectRefused(input: unknown, message: string, path: string): void {
  const error = refusal(() => parseDesign(input));
  expect(error.message).toBe(message);
  expect(error.path).toBe(path);
}

describe('parseDesign accepts', () => {
  it('a complete design and returns it unchanged', () => {
    const input = designInput();
    expect(parseDesign(input)).toEqual(input);
  });

  it('a degree-30 design of 961 rows', () => {
    const input = designInput(30);
    const design = parseDesign(input);
    expect(design.force.coefficients).toHaveLength(961);
    expect(design).toEqual(input);
  });

  it('an empty object as the default design', () => {
    expect(parseDesign({})).toEqual(defaultDesign());
  });

  it('a copy: changing the result leaves the input alone, and the defaults too', () => {
    const input = designInput();
    const design = parseDesign(input);
    design.force.coefficients[0][0] = 99;
    design.initial.position[1] = 99;
    expect((input.force as { coefficients: number[][] }).coefficients[0][0]).toBe(0);
    const defaulted = parseDesign({});
    defaulted.gravity[1] = 0;
    expect(DEFAULTS.gravity).toEqual([0, -9.81, 0]);
    expect(parseDesign({}).gravity).toEqual([0, -9.81, 0]);
  });
});

describe('parseDesign fills missing keys with their defaults', () => {
  it('scalars, sections and keys within sections', () => {
    const input = designInput();
    for (const key of ['name', 'lambda', 'air', 'gravity', 'format', 'version']) delete input[key];
    delete (input.body as Json).mesh;
    delete (input.sim as Json).dt;
    delete (input.initial as Json).position;
    const design = parseDesign(input);
    expect(design.format).toBe('hedgehog-design');
    expect(design.version).toBe(1);
    expect(design.name).toBe('untitled');
    expect(design.lambda).toBe(1);
    expect(design.air).toEqual({
      density: 1.225,
      wind: [0, 0, 0],
      rotationalDrag: [0, 0, 0],
      rotationalLift: [0, 0, 0],
      rotationalLiftArm: [0, 0, 0],
      gust: { seed: 0, intensity: [0, 0], band: [0.05, 2] },
      surface: { panels: [], oneSided: 0 },
    });
    expect(design.body.addedMass).toEqual({
      translational: diag(0, 0, 0),
      rotational: diag(0, 0, 0),
    });
    expect(design.body.meshScale).toBe(1);
    expect(design.sim.start).toBe(0);
    expect(design.fit).toEqual({ prior: 'paper' });
    expect(design.gravity).toEqual([0, -9.81, 0]);
    expect(design.body.mesh).toBeNull();
    expect(design.sim.dt).toBe(0.001);
    expect(design.initial.position).toEqual([0, 2, 0]);
  });

  it('degree 30 and samples 500, zero fields, origin copied from the fields', () => {
    const design = parseDesign({ force: designInput(30).force });
    expect(design.degree).toBe(30);
    expect(design.samples).toBe(500);
    expect(design.torque.coefficients).toHaveLength(961);
    expect(design.torque.coefficients.every((row) => row.every((x) => x === 0))).toBe(true);
  });

  it('origin: copies of the coefficients when absent with an empty history', () => {
    const input = withValue('history', []);
    delete input.origin;
    const design = parseDesign(input);
    expect(design.origin.force).toEqual(design.force.coefficients);
    expect(design.origin.torque).toEqual(design.torque.coefficients);
    expect(design.origin.force).not.toBe(design.force.coefficients);
    expect(design.origin.force[1]).not.toBe(design.force.coefficients[1]);
  });

  it('an undefined value counts as missing', () => {
    expect(parseDesign({ lambda: undefined, body: { mass: undefined } }).lambda).toBe(1);
  });
});

describe('parseDesign keeps unknown keys', () => {
  it('at the top, in sections and in history entries, deep-copied', () => {
    const input = designInput();
    input.tags = ['autumn', { season: 3 }];
    (input.body as Json).color = '#a33';
    (input.sim as Json).solver = { kind: 'rk4', notes: [null, true] };
    ((input.history as Json[])[0] as Json).note = 'first stroke';
    const design = parseDesign(input);
    expect(design.tags).toEqual(['autumn', { season: 3 }]);
    expect(design.tags).not.toBe(input.tags);
    expect(design.body.color).toBe('#a33');
    expect(design.sim.solver).toEqual({ kind: 'rk4', notes: [null, true] });
    expect(design.history[0].note).toBe('first stroke');
  });

  it('the parameters of another operation, as written', () => {
    const input = withValue('history.0.angle', 0.3);
    expect(parseDesign(input).history[0].angle).toBe(0.3);
  });

  it('a "__proto__" key as an ordinary key, without touching any prototype', () => {
    const design = parseDesignText('{"body": {"__proto__": {"polluted": 1}, "mass": 0.01}}');
    expect(Object.hasOwn(design.body, '__proto__')).toBe(true);
    expect(Object.getPrototypeOf(design.body)).toBe(Object.prototype);
    expect(({} as Json).polluted).toBeUndefined();
    expect(design.body.mass).toBe(0.01);
  });

  it('but refuses unknown values that JSON cannot hold', () => {
    expectRefused({ tags: [1, NaN] }, 'tags[1]: not a finite number', 'tags[1]');
    expectRefused({ body: { f: () => 1 } }, 'body.f: not a JSON value (a function)', 'body.f');
    let deep: unknown = 0;
    for (let i = 0; i < MAX_NESTING + 5; i++) deep = [deep];
    const error = refusal(() => parseDesign({ deep }));
    expect(error.message).toMatch(/^deep(\[0\])+: nested more than 64 levels deep$/);
  });
});

describe('parseDesign normalises', () => {
  it('a non-unit orientation, and keeps a unit one bit for bit', () => {
    expect(parseDesign(withValue('initial.orientation', [0, 0, 0, 2])).initial.orientation).toEqual(
      [0, 0, 0, 1],
    );
    const s = Math.SQRT1_2;
    const q = parseDesign(withValue('initial.orientation', [s, 0, 0, s])).initial.orientation;
    expect(q).toEqual([s, 0, 0, s]);
    const tiny = parseDesign(withValue('initial.orientation', [0, 3e-300, 0, 4e-300]));
    expect(tiny.initial.orientation).toEqual([0, 0.6, 0, 0.8]);
  });

  it('an inertia symmetric to 1e-9 relative is accepted as written', () => {
    const inertia = matrix(1e-6, 1e-16, 0, 0, 2e-6, 0, 0, 0, 1e-6);
    expect(parseDesign(withValue('body.inertia', inertia)).body.inertia).toEqual(inertia);
  });
});

describe('parseDesign refuses, naming the key path', () => {
  const spd = 'must be symmetric positive definite, principal values in [1e-18, 1000] kg m^2';
  const inertiaCases: [string, Json, string, string][] = (
    [
      ['asymmetric', matrix(1, 0.1, 0, 0, 1, 0, 0, 0, 1), 'not symmetric'],
      ['indefinite', matrix(1, 2, 0, 2, 1, 0, 0, 0, 1), 'not positive definite'],
      ['negative', diag(-1, -1, -1), 'not positive definite'],
      ['singular', diag(1, 1, 0), 'not positive definite'],
      ['zero', diag(0, 0, 0), 'not positive definite'],
    ] as const
  ).map(([what, inertia, reason]) => [
    `${what} inertia`,
    withValue('body.inertia', inertia),
    'body.inertia',
    `${reason}, ${spd}`,
  ]);

  /** What, the input, the key path refused and the message after "path: ". */
  const cases: [string, Json, string, string][] = [
    // the document
    ['format', withValue('format', 'hedgehog-trajectory'), 'format', 'expected "hedgehog-design"'],
    [
      'version',
      withValue('version', 2),
      'version',
      'unsupported version 2 (this Hedgehog reads version 1)',
    ],
    ['version type', withValue('version', '1'), 'version', 'expected a number, got a string'],
    ['name type', withValue('name', 5), 'name', 'expected a string, got a number'],
    // wrong types
    ['body type', withValue('body', 'leaf'), 'body', 'expected an object, got a string'],
    ['body null', withValue('body', null), 'body', 'expected an object, got null'],
    ['gravity type', withValue('gravity', 'down'), 'gravity', 'expected an array, got a string'],
    ['a string "NaN"', withValue('lambda', 'NaN'), 'lambda', 'expected a number, got a string'],
    ['null number', withValue('sim.ground', null), 'sim.ground', 'expected a number, got null'],
    ['boolean', withValue('air.density', true), 'air.density', 'expected a number, got a boolean'],
    ['force type', withValue('force', []), 'force', 'expected an object, got an array'],
    ['mesh type', withValue('body.mesh', 3), 'body.mesh', 'expected a string, got a number'],
    ['mesh empty', withValue('body.mesh', ''), 'body.mesh', 'expected a non-empty string or null'],
    ['history type', withValue('history', {}), 'history', 'expected an array, got an object'],
    // non-finite numbers
    ['NaN', withValue('lambda', NaN), 'lambda', 'not a finite number'],
    [
      'Infinity',
      withValue('body.mass', Infinity),
      'body.mass',
      'not a finite number, must be in [1e-07, 1000] kg',
    ],
    [
      '-Infinity in a vector',
      withValue('air.wind', [0, -Infinity, 0]),
      'air.wind[1]',
      'not a finite number, must be of length at most 100 m/s',
    ],
    [
      'NaN in the inertia',
      withValue('body.inertia.2', [0, 0, NaN]),
      'body.inertia[2][2]',
      `not a finite number, ${spd}`,
    ],
    [
      'NaN in a coefficient',
      withValue('force.coefficients.5', [0, NaN, 0]),
      'force.coefficients[5][1]',
      'not a finite number',
    ],
    // wrong array lengths
    ['vector length', withValue('air.wind', [0, 0]), 'air.wind', 'expected 3 numbers, got 2'],
    [
      'quaternion length',
      withValue('initial.orientation', [0, 0, 1]),
      'initial.orientation',
      'expected 4 numbers, got 3',
    ],
    [
      'inertia rows',
      withValue('body.inertia', [
        [1, 0, 0],
        [0, 1, 0],
      ]),
      'body.inertia',
      'expected 3 rows, got 2',
    ],
    [
      'inertia row length',
      withValue('body.inertia.1', [0, 1]),
      'body.inertia[1]',
      'expected 3 numbers, got 2',
    ],
    [
      'coefficient rows',
      withValue('torque.coefficients', [[0, 0, 0]]),
      'torque.coefficients',
      'expected 9 rows (degree 2), got 1',
    ],
    [
      'coefficient row length',
      withValue('torque.coefficients.3', [0, 0, 0, 0]),
      'torque.coefficients[3]',
      'expected 3 numbers, got 4',
    ],
    [
      'origin rows',
      withValue('origin.force', []),
      'origin.force',
      'expected 9 rows (degree 2), got 0',
    ],
    // the body
    [
      'zero mass',
      withValue('body.mass', 0),
      'body.mass',
      '0 is out of range, must be in [1e-07, 1000] kg',
    ],
    [
      'negative mass',
      withValue('body.mass', -0.002),
      'body.mass',
      '-0.002 is out of range, must be in [1e-07, 1000] kg',
    ],
    // ranges
    ['degree range', withValue('degree', 61), 'degree', 'out of range 0..60'],
    ['degree integer', withValue('degree', 2.5), 'degree', 'expected an integer, got 2.5'],
    ['samples range', withValue('samples', 0), 'samples', 'out of range 1..100000'],
    [
      'negative lambda',
      withValue('lambda', -1),
      'lambda',
      '-1 is out of range, must be in [0, 1000000]',
    ],
    [
      'negative density',
      withValue('air.density', -1),
      'air.density',
      '-1 is out of range, must be in [0, 1500] kg/m^3',
    ],
    [
      'negative rotational drag',
      withValue('air.rotationalDrag', [0, -1e-7, 0]),
      'air.rotationalDrag[1]',
      '-1e-07 is out of range, must be in [0, 1000] m^5',
    ],
    [
      'zero quaternion',
      withValue('initial.orientation', [0, 0, 0, 0]),
      'initial.orientation',
      '[0, 0, 0, 0] is the zero quaternion, must be a unit quaternion',
    ],
    [
      'zero duration',
      withValue('sim.duration', 0),
      'sim.duration',
      '0 is out of range, must be in (0, 3600] s',
    ],
    [
      'long duration',
      withValue('sim.duration', 3601),
      'sim.duration',
      '3601 is out of range, must be in (0, 3600] s',
    ],
    ['zero fps', withValue('sim.fps', 0), 'sim.fps', '0 is out of range, must be in (0, 1000] 1/s'],
    [
      'high fps',
      withValue('sim.fps', 1001),
      'sim.fps',
      '1001 is out of range, must be in (0, 1000] 1/s',
    ],
    ['zero dt', withValue('sim.dt', 0), 'sim.dt', '0 is out of range, must be in [1e-06, 0.1] s'],
    [
      'dt above the table (0.1 s)',
      withValue('sim.dt', 0.2),
      'sim.dt',
      '0.2 is out of range, must be in [1e-06, 0.1] s',
    ],
    // origin and history
    [
      'origin missing',
      withValue('origin', undefined),
      'origin',
      'required when history is not empty',
    ],
    [
      'origin half missing',
      withValue('origin.torque', undefined),
      'origin.torque',
      'required when history is not empty',
    ],
    [
      'index out of range',
      withValue(
        'history',
        [0, 1, 2, 500].map((i) => ({ field: 'force', op: 'reset', indices: [i] })),
      ),
      'history[3].indices[0]',
      'out of range 0..499',
    ],
    [
      'unknown operation',
      withValue('history.0.op', 'explode'),
      'history[0].op',
      'unknown operation "explode" (expected scale, rotate, set, smooth, reset or params)',
    ],
    [
      'unknown field',
      withValue('history.0.field', 'lift'),
      'history[0].field',
      'unknown field "lift" (expected "force" or "torque")',
    ],
    ['entry type', withValue('history', [7]), 'history[0]', 'expected an object, got a number'],
    ...inertiaCases,
  ];
  it.each(cases)('%s', (_what, input, path, reason) =>
    expectRefused(input, `${path}: ${reason}`, path),
  );

  it('a degree-30 file one row short', () => {
    const input = designInput(30);
    (input.force as { coefficients: unknown[] }).coefficients.pop();
    expectRefused(
      input,
      'force.coefficients: expected 961 rows (degree 30), got 960',
      'force.coefficients',
    );
    const nan = designInput(30);
    (nan.force as { coefficients: number[][] }).coefficients[12][1] = NaN;
    expectRefused(
      nan,
      'force.coefficients[12][1]: not a finite number',
      'force.coefficients[12][1]',
    );
  });

  it('anything but an object', () => {
    expectRefused([], 'expected an object, got an array', '');
    expectRefused(null, 'expected an object, got null', '');
    expectRefused('{}', 'expected an object, got a string', '');
  });
});

describe('parseEdit', () => {
  const edit = (params: Json): Json => ({ field: 'force', indices: [3, 4], ...params });
  const refused = (input: unknown, message: string, path: string, samples = 500) => {
    const error = refusal(() => parseEdit(input, samples));
    expect(error.message).toBe(message);
    expect(error.path).toBe(path);
  };

  it('accepts each operation and returns a copy, unknown keys kept', () => {
    const input = edit({
      op: 'set',
      vector: [0, 0.01, 0],
      weights: [1, 0.5],
      lambda: 0.1,
      by: 'me',
    });
    const entry = parseEdit(input, 500);
    expect(entry).toEqual(input);
    expect(entry.vector).not.toBe(input.vector);
    expect(parseEdit(edit({ op: 'scale', factor: 1e-6 }), 500).factor).toBe(1e-6);
    expect(parseEdit(edit({ op: 'scale', factor: 1e6 }), 500).factor).toBe(1e6);
    expect(parseEdit(edit({ op: 'smooth', strength: 0 }), 500).strength).toBe(0);
    expect(parseEdit(edit({ op: 'reset' }), 500)).toEqual(edit({ op: 'reset' }));
  });

  it('normalises the rotation axis', () => {
    const entry = parseEdit(edit({ op: 'rotate', axis: [0, 0, 2], angle: -0.5 }), 500);
    expect(entry.axis).toEqual([0, 0, 1]);
    expect(entry.angle).toBe(-0.5);
  });

  /** What, the edit, the key path refused and the message after "path: ". */
  const cases: [string, Json | null, string, string][] = [
    ['factor 0', edit({ op: 'scale', factor: 0 }), 'edit.factor', 'must be in [1e-6, 1e6]'],
    ['factor 1e12', edit({ op: 'scale', factor: 1e12 }), 'edit.factor', 'must be in [1e-6, 1e6]'],
    ['negative factor', edit({ op: 'scale', factor: -2 }), 'edit.factor', 'must be in [1e-6, 1e6]'],
    ['factor NaN', edit({ op: 'scale', factor: NaN }), 'edit.factor', 'not a finite number'],
    [
      'factor "2"',
      edit({ op: 'scale', factor: '2' }),
      'edit.factor',
      'expected a number, got a string',
    ],
    ['factor missing', edit({ op: 'scale' }), 'edit.factor', 'required by "scale"'],
    [
      'zero axis',
      edit({ op: 'rotate', axis: [0, 0, 0], angle: 1 }),
      'edit.axis',
      'must not be the zero vector',
    ],
    [
      'short axis',
      edit({ op: 'rotate', axis: [0, 1], angle: 1 }),
      'edit.axis',
      'expected 3 numbers, got 2',
    ],
    [
      'infinite angle',
      edit({ op: 'rotate', axis: [0, 1, 0], angle: Infinity }),
      'edit.angle',
      'not a finite number',
    ],
    [
      'angle missing',
      edit({ op: 'rotate', axis: [0, 1, 0] }),
      'edit.angle',
      'required by "rotate"',
    ],
    [
      'vector NaN',
      edit({ op: 'set', vector: [1, NaN, 0] }),
      'edit.vector[1]',
      'not a finite number',
    ],
    [
      'strength above 1',
      edit({ op: 'smooth', strength: 1.5 }),
      'edit.strength',
      'must be in [0, 1]',
    ],
    [
      'negative strength',
      edit({ op: 'smooth', strength: -0.1 }),
      'edit.strength',
      'must be in [0, 1]',
    ],
    [
      'empty selection',
      edit({ op: 'reset', indices: [] }),
      'edit.indices',
      'must not be empty (select at least one sample)',
    ],
    [
      'index out of range',
      edit({ op: 'reset', indices: [499, 500] }),
      'edit.indices[1]',
      'out of range 0..499',
    ],
    [
      'negative index',
      edit({ op: 'reset', indices: [-1] }),
      'edit.indices[0]',
      'out of range 0..499',
    ],
    [
      'fractional index',
      edit({ op: 'reset', indices: [1.5] }),
      'edit.indices[0]',
      'expected an integer, got 1.5',
    ],
    [
      'duplicate index',
      edit({ op: 'reset', indices: [12, 3, 12] }),
      'edit.indices[2]',
      'duplicate index 12',
    ],
    [
      'indices missing',
      { field: 'force', op: 'reset' },
      'edit.indices',
      'required: the selected sample indices',
    ],
    [
      'weights length',
      edit({ op: 'reset', weights: [1] }),
      'edit.weights',
      'expected 2 numbers (one per index), got 1',
    ],
    ['zero weight', edit({ op: 'reset', weights: [1, 0] }), 'edit.weights[1]', 'must be in (0, 1]'],
    [
      'weight above 1',
      edit({ op: 'reset', weights: [1.5, 1] }),
      'edit.weights[0]',
      'must be in (0, 1]',
    ],
    [
      'negative lambda',
      edit({ op: 'reset', lambda: -1 }),
      'edit.lambda',
      '-1 is out of range, must be in [0, 1000000]',
    ],
    [
      'unknown operation',
      edit({ op: 'explode' }),
      'edit.op',
      'unknown operation "explode" (expected scale, rotate, set, smooth, reset or params)',
    ],
    ['op missing', edit({}), 'edit.op', 'required: one of scale, rotate, set, smooth, reset'],
    ['field missing', { op: 'reset', indices: [1] }, 'edit.field', 'required: "force" or "torque"'],
    ['not an object', null, 'edit', 'expected an object, got null'],
  ];
  it.each(cases)('refuses %s', (_what, input, path, reason) =>
    refused(input, `${path}: ${reason}`, path),
  );

  it('checks indices against the design’s samples, under the given path', () => {
    const error = refusal(() => parseEdit(edit({ op: 'reset' }), 4, 'op'));
    expect(error.message).toBe('op.indices[1]: out of range 0..3');
  });

  it('reads JSON text', () => {
    expect(parseEditText('{"field":"torque","op":"reset","indices":[0]}', 10).field).toBe('torque');
    expect(refusal(() => parseEditText('{"field":', 10)).message).toMatch(
      /^edit is not valid JSON/,
    );
  });
});

describe('parseDesignText', () => {
  it('reads a design', () => {
    const input = designInput();
    expect(parseDesignText(JSON.stringify(input))).toEqual(input);
  });

  it('turns a syntax error into an InputError for the whole input', () => {
    const error = refusal(() => parseDesignText('{\n  "degree": 2,\n  "samples": }'));
    expect(error.path).toBe('');
    expect(error.message).toMatch(/^design is not valid JSON/);
    const positioned = refusal(() => parseDesignText('{\n  "degree": 2,\n}'));
    expect(positioned.message).toMatch(/^design is not valid JSON at line 3, column 1: /);
  });

  it('refuses empty, too deep and too large text before parsing', () => {
    expect(refusal(() => parseDesignText('  \n')).message).toBe(
      'design is empty: expected JSON text',
    );
    const deep = '{"tags":' + '['.repeat(MAX_NESTING) + ']'.repeat(MAX_NESTING) + '}';
    expect(refusal(() => parseDesignText(deep)).message).toBe(
      'design nested more than 64 levels deep',
    );
    const shallowEnough =
      '{"tags":' + '['.repeat(MAX_NESTING - 1) + ']'.repeat(MAX_NESTING - 1) + '}';
    expect(parseDesignText(shallowEnough).tags).toBeDefined();
    const brackets = JSON.stringify({ name: '['.repeat(200) });
    expect(parseDesignText(brackets).name).toBe('['.repeat(200));
    const huge = ' '.repeat(MAX_TEXT_LENGTH + 1);
    expect(refusal(() => parseDesignText(huge)).message).toBe(
      `design too large: ${MAX_TEXT_LENGTH + 1} characters (at most ${MAX_TEXT_LENGTH})`,
    );
  });

  it('refuses a JSON value that is not a design', () => {
    expect(refusal(() => parseDesignText('[1, 2]')).message).toBe(
      'expected an object, got an array',
    );
    const design: Design = parseDesignText('{"format": "hedgehog-design", "version": 1}');
    expect(design).toEqual(defaultDesign());
  });
});

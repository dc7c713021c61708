// The contact keys of a design (formats.md "Contact, sets …"): sim.contact "stop" where absent
// (so every existing file keeps its meaning), read and written as its word, packed as its
// index in the simulation block (the C header's HH_CONTACT_*), friction and restitution with
// their defaults and ranges, and a params entry that sets them, with its words in the history.
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';

import { defaultDesign } from '../../web/design/defaults.js';
import { describeEntry } from '../../web/design/history-text.js';
import { packSimulation } from '../../web/design/layout-values.js';
import { makeParamsEntry, packParams, paramsOf } from '../../web/design/params.js';
import { designToJson } from '../../web/design/serialize.js';
import { SIM_OFFSETS } from '../../web/design/sim-layout.js';
import { parseDesign, parseDesignText } from '../../web/design/validate.js';
import { refusal } from '../support/input-error.js';

const fileWith = (sim: Record<string, unknown>) => {
  const design = JSON.parse(designToJson(defaultDesign(1, 12)));
  delete design.sim.contact;
  delete design.sim.friction;
  delete design.sim.restitution;
  return { ...design, sim: { ...design.sim, ...sim } };
};

describe('the contact keys', () => {
  it('a file without them stops at the first contact, μ 0.5, e 0, packed as 0, 0.5, 0', () => {
    const design = parseDesign(fileWith({}));
    expect(design.sim).toMatchObject({ contact: 'stop', friction: 0.5, restitution: 0 });
    const block = packSimulation(design);
    expect(block[SIM_OFFSETS['sim.contact']]).toBe(0);
    expect(block[SIM_OFFSETS['sim.friction']]).toBe(0.5);
    expect(block[SIM_OFFSETS['sim.restitution']]).toBe(0);
  });

  it('"settle" is read, written back as the word, and packed as the header says (1)', () => {
    const design = parseDesign(fileWith({ contact: 'settle', friction: 0.8, restitution: 0.3 }));
    const text = designToJson(design);
    expect(text).toContain('"contact": "settle"');
    expect(parseDesignText(text).sim).toEqual(design.sim);
    expect(packSimulation(design)[SIM_OFFSETS['sim.contact']]).toBe(1);
    const header = readFileSync('wasm-core/src/bindings/sim_layout.h', 'utf8');
    expect(header).toContain('HH_CONTACT_STOP = 0, HH_CONTACT_SETTLE = 1');
  });

  it('refuses another word, a number, and friction or restitution out of range', () => {
    expect(refusal(() => parseDesign(fileWith({ contact: 'Settle' }))).message).toBe(
      'sim.contact: expected "stop" or "settle", got "Settle"',
    );
    expect(refusal(() => parseDesign(fileWith({ contact: 1 }))).path).toBe('sim.contact');
    expect(refusal(() => parseDesign(fileWith({ friction: -0.1 }))).message).toContain(
      'sim.friction: -0.1 is out of range, must be in [0, 10]',
    );
    expect(refusal(() => parseDesign(fileWith({ restitution: 1.5 }))).path).toBe('sim.restitution');
  });

  it('a params entry sets them, packs them and says so in the history', () => {
    const state = paramsOf(defaultDesign(1, 12));
    const entry = makeParamsEntry(state, { 'sim.contact': 'settle', 'sim.friction': 0.2 });
    expect(entry?.set).toEqual({ 'sim.contact': 'settle', 'sim.friction': 0.2 });
    expect(entry?.from).toEqual({ 'sim.contact': 'stop', 'sim.friction': 0.5 });
    const after = { ...state, ...(entry!.set as Record<string, string | number>) };
    expect(packParams(after)[SIM_OFFSETS['sim.contact']]).toBe(1);
    expect(describeEntry(entry!)).toContain('contact stop → settle');
    expect(() => makeParamsEntry(state, { 'sim.contact': 'glue' })).toThrow(/"stop" or "settle"/);
  });
});

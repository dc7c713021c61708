// `hedgehog scene --shard i/n` and `hedgehog merge` as a farm runs them: each shard holds the
// objects ≡ i − 1 (mod n) with its record; the merged .json is the whole scene's .json byte for
// byte and the merged .glb its .glb; shards of other scenes, seeds or splits, a shard twice
// or missing, a broken part, a bad --shard and a path that cannot be written are refused
// with exit 2, a message naming what and where, and nothing written.
import { existsSync, mkdirSync, readdirSync, readFileSync, writeFileSync } from 'node:fs';
import { validateBytes } from 'gltf-validator';
import { beforeAll, describe, expect, it } from 'vitest';

import { writeJson } from '../../web/design/json-writer.js';
import { cliSandbox } from './cli-runner.js';

const { dir, file, hedgehog } = cliSandbox('hedgehog-shard-');

// eslint-disable-next-line @typescript-eslint/no-explicit-any -- scene files as raw JSON
function sceneFile(overrides: Record<string, unknown> = {}): any {
  return {
    format: 'hedgehog-scene',
    version: 1,
    name: 'farm',
    designs: [{ design: 'leaf.json', weight: 2 }, { design: 'paper.json' }],
    emitter: { shape: 'box', center: [0, 2.5, 0], size: [2, 0.5, 2] },
    count: 10,
    release: [0, 1],
    seed: 7,
    variation: { tilt: 30, yaw: 180, spin: 1, throw: 0.2, size: 0.15 },
    air: { wind: [1, 0, 0], gust: { seed: 4, intensity: [0.6, 0.2] } },
    duration: 3,
    fps: 30,
    ...overrides,
  };
}

function run(...args: string[]) {
  const result = hedgehog(...args);
  expect(result.stderr).toBe('');
  expect(result.status).toBe(0);
  return result;
}

/** Shard i/n of `scene` to part-<tag>-i.<ext>: its path. */
function shard(scene: string, i: number, n: number, ext: string, tag = 'a'): string {
  const out = file(`part-${tag}-${i}.${ext}`);
  run('scene', file(scene), '--shard', `${i}/${n}`, '-o', out, '--threads', '1');
  return out;
}

beforeAll(() => {
  run('preset', 'leaf', '-o', file('leaf.json'));
  run('preset', 'paper', '-o', file('paper.json'));
  writeFileSync(file('scene.json'), JSON.stringify(sceneFile()));
  writeFileSync(file('seed8.json'), JSON.stringify(sceneFile({ seed: 8 })));
  writeFileSync(file('windier.json'), JSON.stringify(sceneFile({ air: { wind: [2, 0, 0] } })));
  for (const ext of ['json', 'glb']) run('scene', file('scene.json'), '-o', file(`whole.${ext}`));
});

describe('shards and merge', () => {
  it('a shard holds the objects ≡ i − 1 (mod n), and its record', () => {
    const whole = JSON.parse(readFileSync(file('whole.json'), 'utf8'));
    const part = JSON.parse(readFileSync(shard('scene.json', 2, 3, 'json'), 'utf8'));
    expect(part.shard).toMatchObject({ index: 2, of: 3, seed: 7, count: 10 });
    expect(part.shard.scene).toMatch(/^[0-9a-f]{32}$/);
    expect(part.objects).toEqual([1, 4, 7].map((i) => whole.objects[i]));
    expect(whole.shard).toBeUndefined();
  });

  it('the merged .json is the whole scene’s, byte for byte, whatever the order given', () => {
    const text = readFileSync(file('whole.json'), 'utf8');
    // The streamed JSON is the JSON writer's text of the whole value.
    expect(writeJson(JSON.parse(text), { width: Infinity }) + '\n').toBe(text);
    for (const n of [1, 3, 4]) {
      const parts = Array.from({ length: n }, (_, i) => shard('scene.json', i + 1, n, 'json'));
      const out = file(`merged-${n}.json`);
      run('merge', ...parts.reverse(), '-o', out);
      expect(readFileSync(out, 'utf8')).toBe(text);
    }
  });

  it('the merged .glb is the whole scene’s .glb; a shard’s .glb is validator clean', async () => {
    const parts = [1, 2, 3].map((i) => shard('scene.json', i, 3, 'glb'));
    const report = await validateBytes(new Uint8Array(readFileSync(parts[1])));
    expect(report.issues.numErrors).toBe(0);
    run('merge', parts[2], parts[0], parts[1], '-o', file('merged.glb'));
    expect(readFileSync(file('merged.glb')).equals(readFileSync(file('whole.glb')))).toBe(true);
  });
});

describe('bad input: exit 2, what and where, nothing written', () => {
  /** Runs and expects a refusal naming `message`, with `out` not written. */
  function refused(out: string, message: string, ...args: string[]): void {
    const before = readdirSync(dir).filter((f) => f.includes('.tmp-'));
    const result = hedgehog(...args);
    expect(result.status).toBe(2);
    expect(result.stderr).toContain(message);
    expect(existsSync(out)).toBe(false);
    expect(readdirSync(dir).filter((f) => f.includes('.tmp-'))).toEqual(before);
  }

  it.each([
    ['3/2', '--shard 3/2: there is no shard 3 of 2'],
    ['0/0', '--shard 0/0: no shards (n = 0)'],
    ['0/3', '--shard 0/3: there is no shard 0 of 3'],
    ['a/b', '--shard a/b: expected i/n'],
    ['1/', '--shard 1/: expected i/n'],
    ['2.5/4', '--shard 2.5/4: expected i/n'],
    ['11/11', '--shard 11/11: the scene has 10 objects, so at most 10 shards'],
  ])('--shard %s', (value, message) => {
    const out = file('bad-shard.json');
    refused(out, message, 'scene', file('scene.json'), '--shard', value, '-o', out);
  });

  it('a shard written as .csv or .usdz', () => {
    for (const ext of ['csv', 'usdz']) {
      const out = file(`bad-shard.${ext}`);
      refused(
        out,
        'a shard writes .json, .usda or .glb',
        'scene',
        file('scene.json'),
        '--shard',
        '1/2',
        '-o',
        out,
      );
    }
  });

  it('shards of different seeds, scenes or splits', () => {
    const out = file('mixed.json');
    const a1 = shard('scene.json', 1, 2, 'json');
    const s2 = shard('seed8.json', 2, 2, 'json', 'seed8');
    refused(out, `${s2}: a shard of seed 8, but ${a1} is of seed 7`, 'merge', a1, s2, '-o', out);
    const w2 = shard('windier.json', 2, 2, 'json', 'wind');
    refused(out, `${w2}: a shard of another scene than ${a1}`, 'merge', a1, w2, '-o', out);
    const t2 = shard('scene.json', 2, 3, 'json', 'three');
    refused(out, `${t2}: shard 2/3, but ${a1} is shard 1/2`, 'merge', a1, t2, '-o', out);
    // The same for the other kinds of shard.
    for (const ext of ['usda', 'glb']) {
      const x1 = shard('scene.json', 1, 2, ext);
      const y2 = shard('seed8.json', 2, 2, ext, 'seed8');
      const o = file(`mixed.${ext}`);
      refused(o, `${y2}: a shard of seed 8, but ${x1} is of seed 7`, 'merge', x1, y2, '-o', o);
    }
  });

  it('a shard missing or given twice; a whole scene given as a shard', () => {
    const out = file('gaps.json');
    const parts = [1, 2, 3].map((i) => shard('scene.json', i, 3, 'json'));
    refused(out, 'shard 2/3 missing (given: 1/3, 3/3)', 'merge', parts[0], parts[2], '-o', out);
    writeFileSync(file('copy-1.json'), readFileSync(parts[0]));
    refused(
      out,
      `${parts[0]} and ${file('copy-1.json')} are both shard 1/3`,
      'merge',
      ...parts,
      file('copy-1.json'),
      '-o',
      out,
    );
    refused(out, `${file('whole.json')}: not a shard`, 'merge', file('whole.json'), '-o', out);
    refused(
      out,
      `${parts[0]}: merge -o ${file('g.glb')} joins .glb shards`,
      'merge',
      parts[0],
      '-o',
      file('g.glb'),
    );
    refused(out, 'nowhere.json: no such file', 'merge', file('nowhere.json'), '-o', out);
  });

  it('a truncated shard: refused, nothing written', () => {
    const parts = [1, 2].map((i) => shard('scene.json', i, 2, 'json'));
    const text = readFileSync(parts[1], 'utf8');
    writeFileSync(file('cut-2.json'), text.slice(0, Math.floor(text.length * 0.6)));
    const out = file('cut.json');
    refused(
      out,
      `${file('cut-2.json')}: not a shard`,
      'merge',
      parts[0],
      file('cut-2.json'),
      '-o',
      out,
    );
    writeFileSync(
      file('cut-2.glb'),
      new Uint8Array(readFileSync(shard('scene.json', 2, 2, 'glb')).subarray(0, 500)),
    );
    const glb = file('cut.glb');
    refused(
      glb,
      `${file('cut-2.glb')}: not a shard`,
      'merge',
      shard('scene.json', 1, 2, 'glb'),
      file('cut-2.glb'),
      '-o',
      glb,
    );
  });

  it('an output path that cannot be written: the scene’s (USD and others) and the merge’s', () => {
    const nowhere = `${dir}/no-such-folder/shot`;
    for (const ext of ['usda', 'usdz', 'json', 'glb']) {
      refused(
        `${nowhere}.${ext}`,
        `-o ${nowhere}.${ext}: cannot write there`,
        'scene',
        file('scene.json'),
        '-o',
        `${nowhere}.${ext}`,
      );
    }
    mkdirSync(file('a-folder.usda'), { recursive: true });
    const folder = hedgehog('scene', file('scene.json'), '-o', file('a-folder.usda'));
    expect(folder.status).toBe(2);
    expect(folder.stderr).toContain(`-o ${file('a-folder.usda')}: cannot write there (a folder)`);
    const parts = [1, 2].map((i) => shard('scene.json', i, 2, 'usda'));
    refused(
      `${nowhere}.usda`,
      `-o ${nowhere}.usda: cannot write there`,
      'merge',
      ...parts,
      '-o',
      `${nowhere}.usda`,
    );
  });
});

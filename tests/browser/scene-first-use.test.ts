// The scene mode's first use: opened with a design open, it starts a scene with that design
// (40 bodies from a box over the ground) and plays it, without a click more; opened again it
// adds nothing. Then File ▸ Export scene (.usdz) and (JSON): the package's one stored entry
// 64-byte aligned, and (where usd-core is installed, scripts/setup-usd.sh) the editor's .usdz
// read by Pixar's USD with every body's transform equal to the editor's JSON frames.
import { spawnSync } from 'node:child_process';
import { existsSync, mkdirSync, writeFileSync } from 'node:fs';
import { readFile } from 'node:fs/promises';
import { join } from 'node:path';
import { unzipSync } from 'fflate';
import type { Page } from 'playwright-core';
import { describe, expect, it } from 'vitest';
import { openEditor, ARTIFACTS, ROOT } from './harness.js';
import { sharedChromium } from './helpers.js';
import { sceneState, simulated } from './scene-helpers.js';

const { browser, url } = sharedChromium();

async function downloaded(page: Page, button: string): Promise<Buffer> {
  await page.click('#file-menu > summary');
  const [file] = await Promise.all([page.waitForEvent('download'), page.click(button)]);
  return readFile(await file.path());
}

describe('scene mode, first use', () => {
  it('opened with a design open: a scene of it, 40 bodies from a box, simulated and playing', async () => {
    const { page, errors } = await openEditor(browser(), `${url()}?preset=maple-seed`);
    await page.click('#scene-toggle');
    await simulated(page, 40);
    const s = await sceneState(page);
    expect(s.active).toBe(true);
    expect(s.designs).toBe(1);
    expect(s.count).toBe(40);
    expect(s.step).toMatch(/added Maple seed/);
    const emitter = s.emitter as { shape: string; center: number[]; size: number[] };
    expect(emitter.shape).toBe('box');
    expect(emitter.center[1] - emitter.size[1] / 2).toBeGreaterThan(0); // over the ground
    expect(await page.textContent('#scene-designs')).toContain('Maple seed');
    expect(s.drawCalls).toBe(1);
    // Playing: the playhead moves without a click.
    expect(s.playing).toBe(true);
    await page.waitForFunction((t0) => window.__hedgehogScene!.state().time !== t0, s.time);

    // The mode off and on again: the same scene, no second design.
    await page.click('#scene-toggle');
    await page.click('#scene-toggle');
    await page.waitForTimeout(300);
    expect((await sceneState(page)).designs).toBe(1);

    // The scene exported as .usdz and as JSON.
    const usdz = await downloaded(page, '#scene-export-usdz');
    const entries = unzipSync(new Uint8Array(usdz));
    expect(Object.keys(entries)).toEqual(['scene.usda']);
    expect(usdz.readUInt16LE(8)).toBe(0); // stored
    const headerLength = 30 + usdz.readUInt16LE(26) + usdz.readUInt16LE(28);
    expect(headerLength % 64).toBe(0);
    const layer = new TextDecoder().decode(entries['scene.usda']);
    expect(layer).toMatch(/^#usda 1\.0\n/);
    expect(layer.match(/def Xform "obj_\d{4}"/g)).toHaveLength(40);
    const json = await downloaded(page, '#scene-export-json');
    expect(JSON.parse(json.toString('utf8')).objects).toHaveLength(40);

    const python = join(ROOT, 'build', 'usd-venv', 'bin', 'python');
    if (existsSync(python)) {
      mkdirSync(ARTIFACTS, { recursive: true });
      writeFileSync(join(ARTIFACTS, 'first-use.usdz'), usdz);
      writeFileSync(join(ARTIFACTS, 'first-use.json'), json);
      const run = spawnSync(
        python,
        [
          join(ROOT, 'tests', 'support', 'usd_report.py'),
          join(ARTIFACTS, 'first-use.usdz'),
          join(ARTIFACTS, 'first-use.json'),
          '--package',
        ],
        { encoding: 'utf8' },
      );
      expect(run.stderr).toBe('');
      const report = JSON.parse(run.stdout);
      expect(report.validationErrors).toEqual([]);
      expect(report.primCount).toBe(40);
      for (const o of report.objects) {
        expect(o.instance).toBe(true);
        expect(o.positionError).toBeLessThanOrEqual(1e-6);
        expect(o.orientationError).toBeLessThanOrEqual(1e-6);
      }
    }
    expect(errors).toEqual([]);
    await page.close();
  });
});

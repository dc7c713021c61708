// The scene mode as an animator uses it: the current design added with the mouse, the emitter
// dragged by its centre and corner handles, the count typed, the scene simulated on the
// scene workers, played instanced (one draw call per design), a body clicked for its stats,
// and the scene exported as a .glb (one animated node per object, validator clean); a
// refused value and a corrupt scene link leave the scene as it was, with a message.
import { copyFile, mkdir, readFile } from 'node:fs/promises';
import { join } from 'node:path';
import { validateBytes } from 'gltf-validator';
import { describe, expect, it } from 'vitest';
import { openEditor, ROOT, screenshot, settle } from './harness.js';
import { drag, sampleNear, sharedChromium } from './helpers.js';
import { dragFrom, sceneState, simulated, waitForSceneAutosave } from './scene-helpers.js';

const { browser, url } = sharedChromium();

const state = sceneState;

/** The JSON chunk of a .glb. */
function glbJson(glb: Buffer): {
  nodes: { mesh?: number; name?: string }[];
  meshes: unknown[];
  animations: { channels: unknown[] }[];
} {
  const length = glb.readUInt32LE(12);
  return JSON.parse(glb.subarray(20, 20 + length).toString('utf8'));
}

describe('scene mode', () => {
  it('builds, simulates, plays and exports a scene with the mouse', async () => {
    const { page, errors } = await openEditor(browser(), `${url()}?preset=leaf`);
    await page.click('#scene-toggle'); // first use: the open design is the scene's
    await simulated(page, 40);
    let s = await state(page);
    expect(s.designs).toBe(1);
    expect(s.drawCalls).toBe(1);

    // The emitter's centre handle dragged over the ground: the centre moves, one undo step.
    const before = s.emitter as { center: number[]; size: number[] };
    const centre = await page.evaluate(() => window.__hedgehogScene!.handleScreen('centre'));
    await dragFrom(page, centre, 90, 40);
    s = await state(page);
    const moved = s.emitter as { center: number[]; size: number[] };
    expect(
      Math.hypot(moved.center[0] - before.center[0], moved.center[2] - before.center[2]),
    ).toBeGreaterThan(0.2);
    expect(moved.center[1]).toBe(before.center[1]);
    // The corner handle: the box grows.
    const corner = await page.evaluate(() => window.__hedgehogScene!.handleScreen('size'));
    await dragFrom(page, corner, 40, 25);
    s = await state(page);
    const sized = s.emitter as { center: number[]; size: number[] };
    expect(sized.size[0] * sized.size[2]).not.toBeCloseTo(moved.size[0] * moved.size[2], 2);
    expect(sized.center).toEqual(moved.center);

    // A count over the limit is refused with its key path, the scene unchanged.
    await page.fill('#scene-count', '9000');
    await page.press('#scene-count', 'Enter');
    expect(await page.evaluate(() => window.__hedgehog!.message())).toMatch(
      /count: 9000 objects, more than 5000.*unchanged/,
    );
    expect((await state(page)).count).toBe(40);
    await page.fill('#scene-count', '120');
    await page.press('#scene-count', 'Enter');
    await simulated(page, 120);

    // Playing: the playhead moves; every body of the design is one draw call.
    s = await state(page);
    expect(s.playing).toBe(true);
    const t0 = s.time;
    await page.waitForFunction((t0) => window.__hedgehogScene!.state().time !== t0, t0);
    expect((await state(page)).drawCalls).toBe(1);
    const pixels = await page.evaluate(() => window.__hedgehog!.pixels('preview'));
    void pixels;

    // A body clicked: its design and its numbers.
    await page.evaluate(() => {
      window.__hedgehogScene!.pause();
      window.__hedgehogScene!.seek(4);
    });
    await settle(page);
    let clicked = false;
    for (let i = 0; i < 120 && !clicked; i += 7) {
      const p = await page.evaluate((i) => window.__hedgehogScene!.objectScreen(i), i);
      if (!p) continue;
      await page.mouse.click(p.x, p.y);
      clicked = (await state(page)).selected !== null;
    }
    expect(clicked).toBe(true);
    expect(await page.textContent('#scene-selection')).toMatch(/descent.*m\/s/);
    await page.evaluate(() => window.__hedgehogScene!.seek(2.5));
    // The refused count's message, where it has not gone by itself yet (12 s on a busy machine).
    if (await page.isVisible('#message-close')) await page.click('#message-close');
    await page.click('#scene-frame');
    await page.evaluate(() => {
      const hook = window.__hedgehogScene!;
      const c = (hook.state().emitter as { center: number[] }).center;
      hook.aim([c[0] + 3, 2.5, c[2] + 4.6], [c[0] + 0.8, 1.5, c[2]]);
    });
    await settle(page);
    const shot = await screenshot(page, 'scene');
    // README's picture, only when asked for (HEDGEHOG_DOC_IMAGES=1), as the other tests do.
    if (process.env.HEDGEHOG_DOC_IMAGES) {
      await mkdir(join(ROOT, 'docs', 'images'), { recursive: true });
      await copyFile(shot, join(ROOT, 'docs', 'images', 'scene.png'));
    }

    // Undo gives back the count before.
    await page.click('#scene-undo');
    expect((await state(page)).count).toBe(40);
    await page.click('#scene-redo');
    await simulated(page, 120);

    // Export: one node per object, each animated, one mesh for the design; validator clean.
    await page.click('#file-menu > summary');
    const [file] = await Promise.all([
      page.waitForEvent('download'),
      page.click('#scene-export-glb'),
    ]);
    const glb = await readFile(await file.path());
    const json = glbJson(glb);
    const objects = json.nodes.filter((n) => n.mesh !== undefined);
    expect(objects.length).toBe(120);
    expect(json.meshes.length).toBe(1);
    expect(json.animations[0].channels.length).toBe(3 * 120);
    const report = await validateBytes(new Uint8Array(glb));
    expect(report.issues.numErrors).toBe(0);

    // A long run cancelled: the bodies of the last run stay.
    await page.fill('#scene-count', '4000');
    await page.press('#scene-count', 'Enter');
    await page.waitForFunction(() => window.__hedgehogScene!.state().running);
    await page.click('#scene-cancel');
    await page.waitForFunction(() => !window.__hedgehogScene!.state().running);
    s = await state(page);
    expect(s.status).toMatch(/Cancelled/);
    expect(s.objects).toBe(120);
    await page.click('#scene-undo');
    await simulated(page, 120);

    // An edit of the design in the hedgehogs comes back to the scene, which re-simulates.
    const runs = (await state(page)).runs;
    const sample = await sampleNear(page, 'force', 0.5, 0.4);
    await drag(page, sample, 0, -50);
    await page.waitForFunction(
      (runs) => {
        const s = window.__hedgehogScene!.state();
        return s.step === 'edited design 1' && !s.running && s.runs > runs;
      },
      runs,
      { timeout: 60_000 },
    );
    expect(errors).toEqual([]);
    await page.close();
  });

  it('saves, opens and autosaves scene files; a bad file is refused with the scene kept', async () => {
    const { page, errors } = await openEditor(browser(), `${url()}?preset=paper`);
    await page.click('#scene-toggle'); // first use: the open design is the scene's
    await simulated(page, 40);
    await page.fill('#scene-count', '12');
    await page.press('#scene-count', 'Enter');
    await simulated(page, 12);
    await page.click('#file-menu > summary');
    const [saved] = await Promise.all([page.waitForEvent('download'), page.click('#scene-save')]);
    const text = await readFile(await saved.path(), 'utf8');
    const file = JSON.parse(text) as { format: string; count: number; designs: unknown[] };
    expect(file.format).toBe('hedgehog-scene');
    expect(file.count).toBe(12);
    expect(file.designs.length).toBe(1);

    // A scene file with a bad key: its path in the message, the scene as it was.
    const bad = JSON.stringify({
      ...file,
      emitter: { shape: 'box', center: [0, 0.1, 0], size: [1, 1, 1] },
    });
    await page.setInputFiles('#scene-file-input', {
      name: 'bad.scene.json',
      mimeType: 'application/json',
      buffer: Buffer.from(bad),
    });
    await page.waitForFunction(() =>
      /bad\.scene\.json.*emitter: reaches down/.test(window.__hedgehog!.message()),
    );
    expect((await state(page)).count).toBe(12);
    // The saved file opens (as one undo step).
    await page.setInputFiles('#scene-file-input', {
      name: 'paper.scene.json',
      mimeType: 'application/json',
      buffer: Buffer.from(text.replace('"count": 12', '"count": 9')),
    });
    await simulated(page, 9);
    expect((await state(page)).step).toBe('opened paper.scene.json');

    // A reload brings the autosaved scene back.
    await waitForSceneAutosave(page, (scene) => scene.settings.count === 9);
    await page.reload();
    await page.waitForFunction(() => window.__hedgehog?.ready === true, null, { timeout: 60_000 });
    await page.waitForFunction(() => window.__hedgehogScene?.state().designs === 1, null, {
      timeout: 30_000,
    });
    expect((await state(page)).count).toBe(9);
    expect(errors).toEqual([]);
    await page.close();
  });

  it('says why a corrupt scene link cannot be opened', async () => {
    const { page, errors } = await openEditor(
      browser(),
      `${url()}?preset=leaf#s=h1.AAAA-not-a-scene`,
    );
    await page.waitForFunction(() =>
      /scene link cannot be opened/.test(window.__hedgehog!.message()),
    );
    expect((await state(page)).designs).toBe(0);
    expect(errors).toEqual([]);
    await page.close();
  });
});

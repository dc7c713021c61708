// "Draw path" as an animator meets it: the button on, a drag with the mouse over the preview
// from where the leaf starts down to the ground (many small moves); the stroke is drawn as it
// goes, the camera does not orbit, and on release the path is followed (RMS before → after,
// the solve's history entries, one undo step back). A flick too short to be a path, or a
// stroke upward, gives a message and changes nothing; Esc turns drawing off (orbiting again).
import type { Page } from 'playwright-core';
import { describe, expect, it } from 'vitest';
import { openEditor, screenshot, settle } from './harness.js';
import { sharedChromium } from './helpers.js';

const { browser, url } = sharedChromium();
const STRIDE = 23;

async function settleAll(page: Page): Promise<void> {
  await page.waitForFunction(() => window.__hedgehogExplore?.busy() === 0, null, {
    timeout: 90_000,
  });
  await settle(page);
}

/** The page position of a world point in the preview. */
const screenOf = (page: Page, p: { x: number; y: number; z: number }) =>
  page.evaluate(([x, y, z]) => window.__hedgehogExplore!.screenOf(x, y, z), [
    p.x,
    p.y,
    p.z,
  ] as const);

/** A drag along `at(f)`, f from 0 to 1, in `steps` small moves; `beforeUp` with the button down. */
async function stroke(
  page: Page,
  at: (f: number) => { x: number; y: number },
  steps: number,
  beforeUp?: () => Promise<void>,
): Promise<void> {
  const a = at(0);
  await page.mouse.move(a.x, a.y);
  await page.mouse.down();
  for (let i = 1; i <= steps; i++) {
    const p = at(i / steps);
    await page.mouse.move(p.x, p.y);
  }
  await beforeUp?.();
  await page.mouse.up();
}

const state = (page: Page) =>
  page.evaluate(() => ({
    entries: window.__hedgehog!.history().entries.length,
    frames: window.__hedgehog!.trajectory().frames,
    message: window.__hedgehog!.message(),
    follow: window.__hedgehogExplore!.lastFollow(),
    camera: window.__hedgehogExplore!.cameraPosition(),
  }));

describe('draw path', () => {
  it('a drag down from the start is followed; too short or upward: a message, nothing changed', async () => {
    const { page, errors } = await openEditor(browser(), url());
    await page.evaluate(() => window.__hedgehog!.pause());
    await page.click('#draw-path');
    await settle(page);
    expect(await page.evaluate(() => window.__hedgehogExplore!.drawArmed())).toBe(true);
    const before = await state(page);
    const f = before.frames;
    const frameCount = f.length / STRIDE;
    const start = { x: f[1], y: f[2], z: f[3] };
    /** The fall's height at frame i, straight under (or over) the start: on the drawing plane. */
    const under = (i: number) => ({ x: start.x, y: f[i * STRIDE + 2], z: start.z });
    const landing = under(frameCount - 1);
    const s0 = await screenOf(page, start);
    const s1 = await screenOf(page, landing);
    expect(s1.y - s0.y).toBeGreaterThan(150); // the fall spans the preview's height

    // A flick: from the fall's height at 1.0 s to its height at 1.1 s (0.1 s of the fall).
    const a = await screenOf(page, under(60));
    const b = await screenOf(page, under(66));
    await stroke(page, (t) => ({ x: a.x + 4 * t, y: a.y + t * (b.y - a.y) }), 8);
    await settleAll(page);
    let now = await state(page);
    expect(now.message).toMatch(/too short.*0\.2 s/);
    expect(now.entries).toBe(0);
    expect(now.frames).toEqual(before.frames);
    expect(now.follow).toBeNull();
    expect(now.camera).toEqual(before.camera);
    expect(await page.evaluate(() => window.__hedgehogExplore!.pathPoints())).toBe(0);

    // Upward, from half way down: refused too.
    const mid = await screenOf(page, under(Math.floor(frameCount / 2)));
    await stroke(page, (t) => ({ x: mid.x + 10 * t, y: mid.y - 120 * t }), 30);
    await settleAll(page);
    now = await state(page);
    expect(now.message).toMatch(/goes up/);
    expect(now.entries).toBe(0);
    expect(now.frames).toEqual(before.frames);
    expect(now.camera).toEqual(before.camera);
    expect(await page.evaluate(() => window.__hedgehogExplore!.drawArmed())).toBe(true);

    // The path: from the start down to the ground, drifting right as it comes down.
    let live = 0;
    await stroke(
      page,
      (t) => ({ x: s0.x + 90 * t * t, y: s0.y + t * (s1.y - s0.y) }),
      80,
      async () => {
        live = await page.evaluate(() => window.__hedgehogExplore!.pathPoints());
        await settle(page);
        await screenshot(page, 'explore-draw-stroke');
      },
    );
    expect(live).toBeGreaterThan(40); // drawn as it went
    expect(await page.evaluate(() => window.__hedgehogExplore!.drawArmed())).toBe(false);
    await page.waitForFunction(() => window.__hedgehogExplore!.lastFollow() !== null, null, {
      timeout: 90_000,
    });
    await settleAll(page);
    now = await state(page);
    expect(now.camera).toEqual(before.camera); // the drag drew; it did not orbit

    // The rows: from the start, timed by the fall's heights, coming down to the ground.
    const rows = (await page.evaluate(() => window.__hedgehogExplore!.lastSketch()))!;
    // Pressed on the leaf: the path starts exactly at its start.
    expect(rows[0]).toEqual({ t: 0, ...start });
    for (let i = 1; i < rows.length; i++) {
      expect(rows[i].t).toBeGreaterThan(rows[i - 1].t);
      expect(rows[i].y).toBeLessThan(rows[i - 1].y);
    }
    const end = rows[rows.length - 1];
    expect(end.y).toBeLessThan(landing.y + 0.05);
    expect(end.t).toBeGreaterThan(0.8 * f[(frameCount - 1) * STRIDE]);
    // Drifting right on screen: its last point is well away from the start's vertical.
    expect(Math.hypot(end.x - start.x, end.z - start.z)).toBeGreaterThan(0.05);

    const follow = now.follow!;
    expect(follow.rmsBefore).toBeGreaterThan(0.02);
    expect(follow.rmsAfter).toBeLessThan(follow.rmsBefore / 2);
    expect(now.entries).toBe(follow.entries.length);
    expect(now.message).toMatch(/Following drawn path: RMS .* → .*history entries/);
    expect(await page.evaluate(() => window.__hedgehogExplore!.pathPoints())).toBe(rows.length);
    await screenshot(page, 'explore-draw-followed');

    // One undo step takes the whole fit back.
    await page.click('#undo');
    await settleAll(page);
    now = await state(page);
    expect(now.entries).toBe(follow.entries.length);
    expect(await page.evaluate(() => window.__hedgehog!.history().cursor)).toBe(0);
    expect(now.frames).toEqual(before.frames);

    // Esc turns drawing off: a drag orbits the camera again.
    await page.click('#draw-path');
    expect(await page.evaluate(() => window.__hedgehogExplore!.drawArmed())).toBe(true);
    await page.keyboard.press('Escape');
    expect(await page.evaluate(() => window.__hedgehogExplore!.drawArmed())).toBe(false);
    await stroke(page, (t) => ({ x: mid.x + 120 * t, y: mid.y }), 20);
    await settleAll(page);
    now = await state(page);
    expect(now.camera).not.toEqual(before.camera);
    expect(now.entries).toBe(follow.entries.length);
    expect(errors).toEqual([]);
    await page.close();
  });
});

// The emitter gizmo's disk and point shapes as an animator uses them: the shape switched in
// the card, the disk's rim handle and the point's centre handle dragged with the mouse; each
// drag changes the scene as the handle says and is one undo step (↶ and Ctrl+Z take it back
// whole). README-style picture of the disk in test-artifacts/browser/scene-disk.png.
import type { Page } from 'playwright-core';
import { describe, expect, it } from 'vitest';
import { openEditor, screenshot, settle } from './harness.js';
import { sharedChromium } from './helpers.js';
import { dragFrom, sceneState, simulated } from './scene-helpers.js';

const { browser, url } = sharedChromium();

type AnyEmitter = { shape: string; center: number[]; radius?: number; horizontal?: boolean };

const state = sceneState;
const emitterOf = async (page: Page) => (await state(page)).emitter as AnyEmitter;
const handle = (page: Page, name: 'centre' | 'size') =>
  page.evaluate((name) => window.__hedgehogScene!.handleScreen(name), name);

/** Frame (under the view): the whole emitter and the landings in view; both handles inside. */
async function frame(page: Page): Promise<void> {
  await page.click('#scene-frame');
  await settle(page);
  const view = (await page.locator('#scene-view').boundingBox())!;
  for (const name of ['centre', 'size'] as const) {
    const p = await handle(page, name);
    expect(p.x).toBeGreaterThan(view.x + 10);
    expect(p.x).toBeLessThan(view.x + view.width - 10);
    expect(p.y).toBeGreaterThan(view.y + 10);
    expect(p.y).toBeLessThan(view.y + view.height - 10);
  }
}

/** A drag of a handle: the scene's undo cursor while the button is down, and after. */
async function dragHandle(
  page: Page,
  from: { x: number; y: number },
  dx: number,
  dy: number,
): Promise<{ cursorWhileDown: number }> {
  let cursorWhileDown = -1;
  await dragFrom(page, from, dx, dy, async () => {
    cursorWhileDown = (await state(page)).cursor;
  });
  await settle(page);
  return { cursorWhileDown };
}

describe('scene emitter gizmo: disk and point', () => {
  it('switches to a disk, sizes it by its rim handle and moves a point, one undo step each', async () => {
    const { page, errors } = await openEditor(browser(), `${url()}?preset=leaf`);
    await page.click('#scene-toggle'); // first use: the open design is the scene's
    await simulated(page, 40);
    const box = await emitterOf(page);
    expect(box.shape).toBe('box');

    // The shape in the card: a disk of the box's half width, centred where the box was.
    await page.selectOption('#scene-emitter-shape', 'disk');
    let s = await state(page);
    const disk = s.emitter as AnyEmitter;
    expect(disk).toEqual({ shape: 'disk', center: box.center, radius: 1, horizontal: true });
    expect(s.step).toBe('emitter shape box → disk');
    // The card shows the disk's own fields.
    expect(await page.inputValue('#scene-emitter-radius')).toBe('1');
    await simulated(page, 40);
    await frame(page);

    // The rim handle stands on the disk's edge, apart from the centre on screen; dragged
    // outward (away from the centre on screen) it widens the disk, the centre staying.
    const centre = await handle(page, 'centre');
    const rim = await handle(page, 'size');
    const away = { x: rim.x - centre.x, y: rim.y - centre.y };
    const length = Math.hypot(away.x, away.y);
    expect(length).toBeGreaterThan(20);
    const before = (await state(page)).cursor;
    const drag = await dragHandle(page, rim, (away.x / length) * 70, (away.y / length) * 70);
    // While the button is down the drag is previewed only; at the release it is one step.
    expect(drag.cursorWhileDown).toBe(before);
    s = await state(page);
    expect(s.cursor).toBe(before + 1);
    expect(s.step).toBe('moved the emitter');
    const wide = s.emitter as AnyEmitter;
    expect(wide.shape).toBe('disk');
    expect(wide.radius!).toBeGreaterThan(1.4);
    expect(wide.center).toEqual(disk.center);
    // The rim handle followed the edge: it is farther from the centre on screen now.
    const rimAfter = await handle(page, 'size');
    expect(Math.hypot(rimAfter.x - centre.x, rimAfter.y - centre.y)).toBeGreaterThan(length + 20);
    expect(await page.inputValue('#scene-emitter-radius')).toBe(String(wide.radius));
    await simulated(page, 40);

    // The picture: the disk's ring, its footprint on the ground, the handles and the bodies,
    // as Frame shows them (the whole disk in view).
    await page.evaluate(() => {
      window.__hedgehogScene!.pause();
      window.__hedgehogScene!.seek(2);
    });
    await frame(page);
    await screenshot(page, 'scene-disk');

    // Stood up facing the wind (+x here): a curtain; the rim handle goes across the wind.
    expect(await page.isChecked('#scene-emitter-horizontal')).toBe(true);
    await page.uncheck('#scene-emitter-horizontal');
    s = await state(page);
    expect((s.emitter as AnyEmitter).horizontal).toBe(false);
    expect(s.step).toBe('disk horizontal true → false');

    // ↶ takes back the stand-up; ↶ again the whole drag, to the disk of radius 1.
    await page.click('#scene-undo');
    expect(((await state(page)).emitter as AnyEmitter).horizontal).toBe(true);
    await page.click('#scene-undo');
    expect(await emitterOf(page)).toEqual(disk);
    await page.click('#scene-redo');
    expect(await emitterOf(page)).toEqual(wide);

    // A point: no size handle; its centre dragged over the ground, its height kept.
    await page.selectOption('#scene-emitter-shape', 'point');
    const point = await emitterOf(page);
    expect(point).toEqual({ shape: 'point', center: wide.center });
    await simulated(page, 40);
    await frame(page);
    const pointAt = await handle(page, 'centre');
    const stepsBefore = (await state(page)).cursor;
    await dragHandle(page, pointAt, -80, 30);
    s = await state(page);
    expect(s.cursor).toBe(stepsBefore + 1);
    const moved = s.emitter as AnyEmitter;
    expect(moved.shape).toBe('point');
    expect(
      Math.hypot(moved.center[0] - point.center[0], moved.center[2] - point.center[2]),
    ).toBeGreaterThan(0.3);
    expect(moved.center[1]).toBe(point.center[1]);
    // The point's handle is where the mouse let go.
    const dropped = await handle(page, 'centre');
    expect(Math.hypot(dropped.x - (pointAt.x - 80), dropped.y - (pointAt.y + 30))).toBeLessThan(4);
    // Ctrl+Z (outside an input, in scene mode) takes the drag back whole.
    await page.click('#scene-view', { position: { x: 5, y: 5 } });
    await page.keyboard.press('Control+z');
    expect(await emitterOf(page)).toEqual(point);
    await page.keyboard.press('Control+Shift+z');
    expect(await emitterOf(page)).toEqual(moved);
    await simulated(page, 40);
    expect(errors).toEqual([]);
    await page.close();
  });
});

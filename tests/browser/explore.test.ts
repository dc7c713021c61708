// Explore and steer (issue 10) as an animator meets it: the Variations view (32 worlds, hover
// one, click adopts its start; undo gives the old start back), the plots (pixels of the
// chart canvases: the fall's line and the variations' band), "land here" (a click on the
// ground: the fall then lands within 2 cm of it, one params entry) and "follow a path" (a CSV
// dropped on the preview: RMS drops; a bad CSV: a message, nothing changed).
import { copyFile, mkdir } from 'node:fs/promises';
import { join } from 'node:path';
import type { Browser, Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, inject, it } from 'vitest';
import { launchChromium, openEditor, ROOT, screenshot, settle } from './harness.js';

let browser: Browser;
const url = () => inject('editorUrl');
const STRIDE = 23;

beforeAll(async () => {
  browser = await launchChromium();
});

afterAll(async () => {
  await browser?.close();
});

/** Waits until both workers have answered everything. */
async function settleAll(page: Page): Promise<void> {
  await page.waitForFunction(() => window.__hedgehogExplore?.busy() === 0, null, {
    timeout: 60_000,
  });
  await settle(page);
}

async function waitEnsemble(page: Page) {
  await page.waitForFunction(() => window.__hedgehogExplore?.ensemble() !== null, null, {
    timeout: 60_000,
  });
  await settleAll(page);
  return (await page.evaluate(() => window.__hedgehogExplore!.ensemble()))!;
}

/**
 * Waits for the message line to match (a dropped file is read before its solve starts, so
 * the workers can be idle before the answer comes); the last message where it never does.
 */
async function messageMatching(page: Page, pattern: RegExp): Promise<void> {
  await page
    .waitForFunction(
      (source) => new RegExp(source).test(window.__hedgehog!.message()),
      pattern.source,
      {
        timeout: 30_000,
      },
    )
    .catch(() => undefined);
}

const lastPosition = (frames: number[]) => {
  const o = frames.length - STRIDE;
  return { x: frames[o + 1], y: frames[o + 2], z: frames[o + 3] };
};

/** A screenshot in test-artifacts/; with HEDGEHOG_DOC_IMAGES=1 also README's docs/images/. */
async function docImage(page: Page, name: string): Promise<void> {
  const path = await screenshot(page, name);
  if (!process.env.HEDGEHOG_DOC_IMAGES) return;
  await mkdir(join(ROOT, 'docs', 'images'), { recursive: true });
  await copyFile(path, join(ROOT, 'docs', 'images', `${name}.png`));
}

describe('explore and steer', () => {
  it('variations: 32 worlds, hover highlights one, click adopts its start, undo restores', async () => {
    const { page, errors } = await openEditor(browser, url());
    await page.evaluate(() => window.__hedgehog!.pause());
    const before = await page.evaluate(() => window.__hedgehog!.trajectory());
    await page.click('#variations-toggle');
    const ensemble = await waitEnsemble(page);
    expect(ensemble.count).toBe(32);
    expect(ensemble.landings.filter((l) => l !== null).length).toBeGreaterThan(20);
    expect(ensemble.radius_90!).toBeGreaterThan(ensemble.radius_50!);
    // World 0 is the design's own start: it lands where the fall shown does.
    const own = lastPosition(before.frames);
    expect(ensemble.landings[0]!.x).toBeCloseTo(own.x, 9);
    expect(ensemble.landings[0]!.z).toBeCloseTo(own.z, 9);

    // The plots: the fall's line and the band of the variations are drawn (pixels).
    const pixels = await page.evaluate(() => window.__hedgehogExplore!.plotPixels('sideways'));
    expect(pixels.current).toBeGreaterThan(100);
    expect(pixels.band).toBeGreaterThan(300);
    const speed = await page.evaluate(() => window.__hedgehogExplore!.plotPixels('speed'));
    expect(speed.current).toBeGreaterThan(100);

    // Hover the landing of a world that lands away from the others, then click it.
    const target = await page.evaluate(() => {
      const hook = window.__hedgehogExplore!;
      const e = hook.ensemble()!;
      const view = document.getElementById('preview-view')!.getBoundingClientRect();
      let best = { i: -1, x: 0, y: 0, d: -1 };
      e.landings.forEach((l, i) => {
        if (!l || i === 0) return;
        const s = hook.landingOnScreen(i)!;
        if (s.x < 20 || s.y < 20 || s.x > view.width - 20 || s.y > view.height - 20) return;
        const d = Math.min(
          ...e.landings.map((m, j) => {
            if (!m || j === i) return Infinity;
            const t = hook.landingOnScreen(j)!;
            return Math.hypot(t.x - s.x, t.y - s.y);
          }),
        );
        if (d > best.d) best = { i, x: view.left + s.x, y: view.top + s.y, d };
      });
      return best;
    });
    expect(target.i).toBeGreaterThan(0);
    await page.mouse.move(target.x, target.y);
    await page.waitForFunction((i) => window.__hedgehogExplore!.highlighted() === i, target.i);
    await docImage(page, 'explore-variations');
    await page.mouse.click(target.x, target.y);
    await settleAll(page);
    const history = await page.evaluate(() => window.__hedgehog!.history());
    expect(history.cursor).toBe(1);
    const entry = history.entries[0] as { op: string; set: Record<string, unknown> };
    expect(entry.op).toBe('params');
    const start = ensemble.starts[target.i] as { orientation: number[] };
    expect(entry.set['initial.orientation']).toEqual(start.orientation);
    const adopted = await page.evaluate(() => window.__hedgehog!.trajectory());
    const landed = lastPosition(adopted.frames);
    expect(landed.x).toBeCloseTo(ensemble.landings[target.i]!.x, 6);
    expect(landed.z).toBeCloseTo(ensemble.landings[target.i]!.z, 6);

    // Undo gives the design's own start and fall back.
    await page.click('#undo');
    await settleAll(page);
    const undone = await page.evaluate(() => window.__hedgehog!.trajectory());
    expect(undone.frames).toEqual(before.frames);
    expect(errors).toEqual([]);
    await page.close();
  });

  it('land here: a click on the ground, and the fall lands there within 2 cm', async () => {
    const { page, errors } = await openEditor(browser, url());
    await page.evaluate(() => window.__hedgehog!.pause());
    await page.click('#land-here');
    await settle(page);
    const before = await page.evaluate(() => window.__hedgehog!.trajectory());
    const own = lastPosition(before.frames);
    // 0.25 m from its landing, away from the release's vertical.
    const r = Math.hypot(own.x, own.z) || 1;
    const goal = { x: own.x + (0.25 * own.x) / r, z: own.z + (0.25 * own.z) / r };
    const s = await page.evaluate(([x, z]) => window.__hedgehogExplore!.screenOf(x, 0, z), [
      goal.x,
      goal.z,
    ] as const);
    await page.mouse.click(s.x, s.y);
    await page.waitForFunction(() => window.__hedgehogExplore!.lastLand() !== null, null, {
      timeout: 60_000,
    });
    await settleAll(page);
    const land = (await page.evaluate(() => window.__hedgehogExplore!.lastLand()))!;
    expect(Math.hypot(land.target.x - goal.x, land.target.z - goal.z)).toBeLessThan(0.02);
    expect(land.reached).toBe(true);
    const history = await page.evaluate(() => window.__hedgehog!.history());
    expect(history.entries.length).toBe(1);
    expect((history.entries[0] as { op: string }).op).toBe('params');
    const keys = Object.keys((history.entries[0] as { set: object }).set);
    expect(keys.every((k) => !k.startsWith('initial.position'))).toBe(true);
    const after = await page.evaluate(() => window.__hedgehog!.trajectory());
    expect(after.end).toBe('ground');
    const landed = lastPosition(after.frames);
    expect(Math.hypot(landed.x - land.target.x, landed.z - land.target.z)).toBeLessThanOrEqual(
      0.02,
    );
    await docImage(page, 'explore-land-here');

    // Off the ground (the sky above the horizon): a message, nothing changed.
    await page.click('#land-here');
    const view = await page.locator('#preview-view').boundingBox();
    await page.mouse.click(view!.x + view!.width / 2, view!.y + 8);
    await settleAll(page);
    expect(await page.evaluate(() => window.__hedgehog!.message())).toMatch(/not on the ground/);
    expect((await page.evaluate(() => window.__hedgehog!.history())).entries.length).toBe(1);
    expect(errors).toEqual([]);
    await page.close();
  });

  it('follow a path: a dropped CSV is followed (RMS drops); a bad one changes nothing', async () => {
    const { page, errors } = await openEditor(browser, url());
    await page.evaluate(() => window.__hedgehog!.pause());
    const before = await page.evaluate(() => window.__hedgehog!.trajectory());
    // The leaf's own first 1.5 s with a steady sideways drift of 6 cm/s added.
    const fps = 60;
    const rows = ['t,px,py,pz'];
    for (let i = 0; i * STRIDE < before.frames.length; i++) {
      const o = i * STRIDE;
      const t = before.frames[o];
      if (t > 1.5) break;
      rows.push(
        [t, before.frames[o + 1] + 0.06 * t, before.frames[o + 2], before.frames[o + 3]].join(','),
      );
    }
    expect(rows.length).toBeGreaterThan(fps);
    const drop = (name: string, text: string) =>
      page.evaluate(
        ([name, text]) => {
          const data = new DataTransfer();
          data.items.add(new File([text], name, { type: 'text/csv' }));
          const view = document.getElementById('preview-view')!;
          view.dispatchEvent(
            new DragEvent('drop', { dataTransfer: data, bubbles: true, cancelable: true }),
          );
        },
        [name, text] as const,
      );

    // A bad file first: a message naming the problem; the design and its history unchanged.
    await drop('bad.csv', 't,px,py\n0,0,1\n0.1,0,0.9\n');
    await messageMatching(page, /pz|column/);
    await settleAll(page);
    expect(await page.evaluate(() => window.__hedgehog!.message())).toMatch(/pz|column/);
    expect((await page.evaluate(() => window.__hedgehog!.history())).entries.length).toBe(0);
    await drop('nan.csv', 't,px,py,pz\n0,0,1,0\n0.1,NaN,0.9,0\n');
    await messageMatching(page, /NaN|finite/);
    await settleAll(page);
    expect(await page.evaluate(() => window.__hedgehog!.message())).toMatch(/NaN|finite/);
    expect((await page.evaluate(() => window.__hedgehog!.history())).entries.length).toBe(0);

    // Cancelled midway: a message, nothing changed.
    await drop('drift.csv', `${rows.join('\n')}\n`);
    await page.waitForSelector('#explore-cancel:not([hidden])');
    await page.click('#explore-cancel');
    await settleAll(page);
    expect(await page.evaluate(() => window.__hedgehog!.message())).toMatch(/cancelled/);
    expect((await page.evaluate(() => window.__hedgehog!.history())).entries.length).toBe(0);
    expect(await page.evaluate(() => window.__hedgehogExplore!.lastFollow())).toBeNull();

    await drop('drift.csv', `${rows.join('\n')}\n`);
    await page.waitForFunction(() => window.__hedgehogExplore!.lastFollow() !== null, null, {
      timeout: 90_000,
    });
    await settleAll(page);
    const follow = (await page.evaluate(() => window.__hedgehogExplore!.lastFollow()))!;
    expect(follow.rmsBefore).toBeGreaterThan(0.03);
    expect(follow.rmsAfter).toBeLessThan(follow.rmsBefore / 4);
    const history = await page.evaluate(() => window.__hedgehog!.history());
    expect(history.entries.length).toBe(follow.entries.length);
    expect(await page.evaluate(() => window.__hedgehog!.message())).toMatch(/RMS/);
    await screenshot(page, 'explore-follow');

    // One undo step takes the whole fit back.
    await page.click('#undo');
    await settleAll(page);
    expect((await page.evaluate(() => window.__hedgehog!.trajectory())).frames).toEqual(
      before.frames,
    );
    expect(errors).toEqual([]);
    await page.close();
  });
});

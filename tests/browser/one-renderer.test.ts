// The editor draws every view through one WebGL context: getContext is counted from before
// the page's first script, the three views are drawn (pixels) in the one canvas, and a resize
// of the window keeps both true.
import type { Browser, Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, inject, it } from 'vitest';
import { launchChromium, openEditor, screenshot, settle } from './harness.js';

declare global {
  interface Window {
    __contexts?: { kind: string; canvas: string }[];
  }
}

/** Records every WebGL context the page creates, on any canvas (DOM or offscreen). */
function countContexts(): void {
  window.__contexts = [];
  const seen = new WeakSet<object>();
  for (const type of [HTMLCanvasElement, OffscreenCanvas]) {
    const original = type.prototype.getContext as (...args: unknown[]) => unknown;
    type.prototype.getContext = function (this: HTMLCanvasElement, ...args: unknown[]) {
      const context = original.apply(this, args);
      const kind = String(args[0]);
      if (context && /webgl/.test(kind) && !seen.has(context as object)) {
        seen.add(context as object);
        const canvas = this instanceof HTMLCanvasElement ? this.className || 'canvas' : 'offscreen';
        window.__contexts!.push({ kind, canvas });
      }
      return context;
    } as typeof type.prototype.getContext;
  }
}

let browser: Browser;
let page: Page;
let errors: string[];

beforeAll(async () => {
  browser = await launchChromium();
  ({ page, errors } = await openEditor(browser, inject('editorUrl'), async (p) => {
    await p.addInitScript(countContexts);
  }));
  await page.evaluate(() => window.__hedgehog!.pause());
  await settle(page);
});

afterAll(async () => {
  await browser?.close();
});

async function expectEveryViewDrawn(): Promise<void> {
  for (const view of ['force', 'torque', 'preview'] as const) {
    const stats = await page.evaluate((v) => window.__hedgehog!.pixels(v), view);
    expect(stats.width * stats.height, view).toBeGreaterThan(100 * 100);
    expect(stats.drawn / (stats.width * stats.height), `${view} drawn`).toBeGreaterThan(0.03);
  }
}

describe('one renderer', () => {
  it('has exactly one WebGL context, on the stage canvas behind the panels', async () => {
    const contexts = await page.evaluate(() => window.__contexts);
    expect(contexts).toEqual([{ kind: 'webgl2', canvas: 'stage-canvas' }]);
    // One canvas besides the plots' (web/explore: uPlot's 2D canvases, no WebGL).
    const canvases = await page.evaluate(() =>
      [...document.querySelectorAll('canvas')].filter((c) => !c.closest('.explore-plots')),
    );
    expect(canvases.length).toBe(1);
    const plots = await page.evaluate(() =>
      [...document.querySelectorAll('.explore-plots canvas')].map(
        (c) => (c as HTMLCanvasElement).getContext('2d') !== null,
      ),
    );
    expect(plots.every(Boolean)).toBe(true);
    await expectEveryViewDrawn();
    expect(errors).toEqual([]);
  });

  it('keeps one context and draws every view after the window is resized', async () => {
    await page.setViewportSize({ width: 1100, height: 680 });
    await settle(page);
    await expectEveryViewDrawn();
    await screenshot(page, 'one-renderer-resized');
    expect(await page.evaluate(() => window.__contexts!.length)).toBe(1);
    await page.setViewportSize({ width: 1280, height: 720 });
    await settle(page);
    expect(errors).toEqual([]);
  });
});

// What the editor tests do as an animator would: pick arrows on a hedgehog by their place on
// screen, drag with the mouse in small steps, and compare arrows before and after.
import { isDeepStrictEqual } from 'node:util';
import type { Browser, Page } from 'playwright-core';
import { afterAll, beforeAll, expect, inject } from 'vitest';
import { decodeLink } from '../../web/share/link.js';
import { launchChromium, settle } from './harness.js';

/**
 * One Chromium for the tests of a file, launched before them and closed after them:
 * `browser()` is that browser, `url()` the editor the global set-up serves.
 */
export function sharedChromium(): { browser: () => Browser; url: () => string } {
  let browser: Browser | undefined;
  beforeAll(async () => {
    browser = await launchChromium();
  });
  afterAll(async () => {
    await browser?.close();
  });
  return { browser: () => browser!, url: () => inject('editorUrl') };
}

export type Field = 'force' | 'torque';

/** The front-facing sample nearest to a point of the panel (fractions of its size). */
export async function sampleNear(page: Page, field: Field, fx: number, fy: number) {
  return page.evaluate(
    ([field, fx, fy]) => {
      const hook = window.__hedgehog!;
      const view = document.getElementById(`${field}-view`)!.getBoundingClientRect();
      const x = view.left + view.width * (fx as number);
      const y = view.top + view.height * (fy as number);
      let best = { index: -1, x: 0, y: 0, d: Infinity };
      const count = hook.arrows(field as Field).length / 3;
      for (let i = 0; i < count; i++) {
        const s = hook.screenOf(field as Field, i);
        const d = Math.hypot(s.x - x, s.y - y);
        if (s.front && d < best.d) best = { index: i, x: s.x, y: s.y, d };
      }
      return best;
    },
    [field, fx, fy] as const,
  );
}

/** A mouse drag from `from` by (dx, dy) in `steps` moves; `beforeUp` runs with the button down. */
export async function drag(
  page: Page,
  from: { x: number; y: number },
  dx: number,
  dy: number,
  options: { steps?: number; beforeUp?: () => Promise<void>; modifier?: 'Shift' | 'Control' } = {},
): Promise<void> {
  const steps = options.steps ?? 16;
  if (options.modifier) await page.keyboard.down(options.modifier);
  await page.mouse.move(from.x, from.y);
  await page.mouse.down();
  for (let i = 1; i <= steps; i++) {
    await page.mouse.move(from.x + (dx * i) / steps, from.y + (dy * i) / steps);
  }
  if (options.beforeUp) await options.beforeUp();
  await page.mouse.up();
  if (options.modifier) await page.keyboard.up(options.modifier);
  await settle(page);
}

/**
 * A burst faster than any mouse: a press on the force hedgehog at `from`, `moves` pointer
 * moves by `dy` px in all, dispatched 17 a frame (1000 in about a second), and a release.
 */
export async function pointerBurst(
  page: Page,
  from: { x: number; y: number },
  dy: number,
  moves: number,
): Promise<void> {
  await page.evaluate(
    async ([x, y, dy, moves]) => {
      const target = document.getElementById('force-view')!;
      const event = (type: string, py: number, buttons: number) =>
        new PointerEvent(type, {
          bubbles: true,
          cancelable: true,
          pointerId: 1,
          pointerType: 'mouse',
          isPrimary: true,
          button: 0,
          buttons,
          clientX: x,
          clientY: py,
        });
      target.dispatchEvent(event('pointerdown', y, 1));
      const frame = () => new Promise((resolve) => requestAnimationFrame(resolve));
      for (let i = 1; i <= moves; i++) {
        target.dispatchEvent(event('pointermove', y + (dy * i) / moves, 1));
        if (i % 17 === 0) await frame();
      }
      target.dispatchEvent(event('pointerup', y + dy, 0));
    },
    [from.x, from.y, dy, moves] as const,
  );
}

export interface Observed {
  force: number[];
  torque: number[];
  frames: number[];
  cursor: number;
  entries: number;
}

export async function observe(page: Page): Promise<Observed> {
  return page.evaluate(() => {
    const hook = window.__hedgehog!;
    const history = hook.history();
    return {
      force: hook.arrows('force'),
      torque: hook.arrows('torque'),
      frames: hook.trajectory().frames,
      cursor: history.cursor,
      entries: history.entries.length,
    };
  });
}

export interface LastEntry {
  field: Field;
  op: string;
  indices: number[];
  weights?: number[];
  factor?: number;
  angle?: number;
  axis?: number[];
  vector?: number[];
  strength?: number;
}

export async function lastCommitted(page: Page): Promise<LastEntry> {
  return (await page.evaluate(() => window.__hedgehog!.lastCommitted())) as LastEntry;
}

/** |a_i - b_i| per arrow (3-vectors). */
export function arrowChanges(a: number[], b: number[]): number[] {
  const out: number[] = [];
  for (let i = 0; i < a.length; i += 3)
    out.push(Math.hypot(a[i] - b[i], a[i + 1] - b[i + 1], a[i + 2] - b[i + 2]));
  return out;
}

export function lengths(a: number[]): number[] {
  const out: number[] = [];
  for (let i = 0; i < a.length; i += 3) out.push(Math.hypot(a[i], a[i + 1], a[i + 2]));
  return out;
}

export async function selectTool(page: Page, tool: string): Promise<void> {
  await page.click(`#tools button[data-tool="${tool}"]`);
}

/** The editor's autosave (web/ui/share-actions.ts AUTOSAVE_KEY). */
const AUTOSAVE_KEY = 'hedgehog.autosave.v1';

/**
 * Waits until the autosave holds the page's current history and cursor: the app has taken
 * its copy of the design (the one a restarted worker gets back), which it does shortly after
 * each change and saves at once.
 */
export async function waitForAutosave(page: Page): Promise<void> {
  const current = async () => {
    const { raw, history } = await page.evaluate((key) => {
      return { raw: localStorage.getItem(key), history: window.__hedgehog!.history() };
    }, AUTOSAVE_KEY);
    if (raw === null) return false;
    const saved = decodeLink((JSON.parse(raw) as { link: string }).link);
    return (
      saved.ok &&
      saved.content.cursor === history.cursor &&
      isDeepStrictEqual(saved.content.design.history, history.entries)
    );
  };
  await expect.poll(current, { timeout: 30_000, interval: 50 }).toBe(true);
}

// The editor in headless Chromium, driven with the mouse as an animator would: it loads
// cleanly, every view draws, each tool's stroke edits the brushed arrows and the fall, and
// undo/redo give back exactly the arrows and the fall of each state.
import type { Browser, Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, inject, it } from 'vitest';
import { launchChromium, openEditor, screenshot, settle } from './harness.js';
import type { LastEntry, Observed } from './helpers.js';
import {
  arrowChanges,
  drag,
  lastCommitted,
  lengths,
  observe,
  pointerBurst,
  sampleNear,
  selectTool,
  waitForAutosave,
} from './helpers.js';

let browser: Browser;
let page: Page;
let errors: string[];

beforeAll(async () => {
  browser = await launchChromium();
  ({ page, errors } = await openEditor(browser, inject('editorUrl')));
  await page.evaluate(() => window.__hedgehog!.pause());
  await settle(page);
});

afterAll(async () => {
  await browser?.close();
});

/** Largest change of the arrows outside `selected`, over the largest change inside. */
function leakage(before: number[], after: number[], selected: number[]) {
  const changes = arrowChanges(before, after);
  const inside = new Set(selected);
  let changedIn = 0;
  let changedOut = 0;
  changes.forEach((c, i) => {
    if (inside.has(i)) changedIn = Math.max(changedIn, c);
    else changedOut = Math.max(changedOut, c);
  });
  return { changedIn, changedOut };
}

async function undoAll(): Promise<void> {
  await page.evaluate(() => document.getElementById('history')!.querySelector('li')!.click());
  await settle(page);
}

describe('the editor', () => {
  it('loads the leaf with no console error', async () => {
    expect(await page.evaluate(() => window.__hedgehog!.ready)).toBe(true);
    expect(await page.evaluate(() => window.__hedgehog!.message())).toBe('');
    expect(errors).toEqual([]);
    await screenshot(page, '01-loaded');
  });

  it('draws both hedgehogs and the preview (pixels, not just the DOM)', async () => {
    for (const view of ['force', 'torque', 'preview'] as const) {
      const stats = await page.evaluate((v) => window.__hedgehog!.pixels(v), view);
      expect(stats.width * stats.height, view).toBeGreaterThan(100 * 100);
      expect(stats.drawn / (stats.width * stats.height), `${view} drawn fraction`).toBeGreaterThan(
        0.03,
      );
      expect(stats.colours, `${view} colours`).toBeGreaterThan(view === 'preview' ? 8 : 20);
    }
    const frames = (await observe(page)).frames.length / 23;
    expect(frames).toBeGreaterThan(10);
  });

  it('a scale stroke on the force hedgehog changes the brushed arrows, not the others, and the fall', async () => {
    await selectTool(page, 'scale');
    const before = await observe(page);
    const start = await sampleNear(page, 'force', 0.5, 0.35);
    let during: Observed | null = null;
    await drag(page, start, 0, -80, {
      beforeUp: async () => {
        await settle(page);
        during = await observe(page);
        await screenshot(page, '02-scale-dragging');
      },
    });
    const after = await observe(page);
    await screenshot(page, '03-scale-committed');
    const entry = await lastCommitted(page);

    // While dragging: the arrows follow the pointer, but nothing is committed yet.
    expect(during!.cursor).toBe(before.cursor);
    expect(during!.force).not.toEqual(before.force);
    // One stroke, one entry, equal to the last preview.
    expect(after.cursor).toBe(before.cursor + 1);
    expect(after.force).toEqual(during!.force);
    expect(entry.op).toBe('scale');
    expect(entry.field).toBe('force');
    expect(entry.factor).toBeGreaterThan(1.5);
    expect(entry.indices).toContain(start.index);

    // The brushed arrows grow (the one under the cursor by about the factor) ...
    const lenBefore = lengths(before.force);
    const lenAfter = lengths(after.force);
    const ratio = lenAfter[start.index] / lenBefore[start.index];
    expect(ratio).toBeGreaterThan(1 + 0.8 * (entry.factor! - 1));
    entry.indices.forEach((i, k) => {
      if ((entry.weights?.[k] ?? 1) > 0.5) expect(lenAfter[i]).toBeGreaterThan(lenBefore[i]);
    });
    // ... the others hardly move (the fit's λ term spreads a little), the torque not at all.
    const { changedIn, changedOut } = leakage(before.force, after.force, entry.indices);
    expect(changedOut).toBeLessThan(0.15 * changedIn);
    expect(after.torque).toEqual(before.torque);
    // The fall changed.
    expect(after.frames).not.toEqual(before.frames);
  });

  it('undo restores the previous arrows and fall exactly; redo brings the edit back', async () => {
    const edited = await observe(page);
    await page.keyboard.press('Control+z');
    await settle(page);
    const undone = await observe(page);
    await screenshot(page, '04-undone');
    expect(undone.cursor).toBe(edited.cursor - 1);
    expect(undone.entries).toBe(edited.entries);

    await page.keyboard.press('Control+Shift+z');
    await settle(page);
    const redone = await observe(page);
    await screenshot(page, '05-redone');
    expect(redone.force).toEqual(edited.force);
    expect(redone.frames).toEqual(edited.frames);

    // The buttons and Ctrl+Y do the same.
    await page.click('#undo');
    await settle(page);
    const undoneAgain = await observe(page);
    expect(undoneAgain.force).toEqual(undone.force);
    expect(undoneAgain.frames).toEqual(undone.frames);
    await page.keyboard.press('Control+y');
    await settle(page);
    expect((await observe(page)).force).toEqual(edited.force);

    // Undo back to the origin gives the preset's arrows and fall.
    await undoAll();
    const origin = await observe(page);
    expect(origin.cursor).toBe(0);
    await page.click('#redo');
    await settle(page);
    expect((await observe(page)).force).toEqual(edited.force);
  });

  it('undo to the origin restores the preset exactly', async () => {
    const first = await observe(page);
    await undoAll();
    const origin = await observe(page);
    expect(origin.cursor).toBe(0);
    expect(origin.force).not.toEqual(first.force);
    // The preset's own arrows: reloading it gives the same numbers.
    await page.selectOption('#preset', 'leaf');
    await settle(page);
    const reloaded = await observe(page);
    expect(reloaded.force).toEqual(origin.force);
    expect(reloaded.frames).toEqual(origin.frames);
    expect(reloaded.entries).toBe(0);
  });

  it('the rotate tool turns the brushed arrows about the view and keeps their lengths', async () => {
    await selectTool(page, 'rotate');
    const before = await observe(page);
    const start = await sampleNear(page, 'torque', 0.5, 0.45);
    await drag(page, start, 70, 0);
    await screenshot(page, '06-rotate');
    const after = await observe(page);
    const entry = await lastCommitted(page);
    expect(entry.op).toBe('rotate');
    expect(entry.field).toBe('torque');
    expect(entry.angle).toBeGreaterThan(0.3);
    const i = start.index;
    const a = before.torque.slice(3 * i, 3 * i + 3);
    const b = after.torque.slice(3 * i, 3 * i + 3);
    const cos = (a[0] * b[0] + a[1] * b[1] + a[2] * b[2]) / (Math.hypot(...a) * Math.hypot(...b));
    expect(Math.acos(Math.min(1, cos))).toBeGreaterThan(0.25);
    expect(Math.hypot(...b) / Math.hypot(...a)).toBeCloseTo(1, 0);
    expect(after.force).toEqual(before.force);
    expect(after.frames).not.toEqual(before.frames);
  });

  it('the direction tool points the brushed arrows toward the pointer', async () => {
    await selectTool(page, 'set');
    const start = await sampleNear(page, 'force', 0.5, 0.5);
    await drag(page, start, -60, -30);
    await screenshot(page, '07-direction');
    const entry = await lastCommitted(page);
    expect(entry.op).toBe('set');
    expect(entry.vector).toHaveLength(3);
    const after = await observe(page);
    const i = start.index;
    const c = after.force.slice(3 * i, 3 * i + 3);
    const v = entry.vector!;
    const cos = (c[0] * v[0] + c[1] * v[1] + c[2] * v[2]) / (Math.hypot(...c) * Math.hypot(...v));
    expect(cos).toBeGreaterThan(0.8);
  });

  it('the smooth tool blends the brushed arrows with their neighbours', async () => {
    await selectTool(page, 'smooth');
    const before = await observe(page);
    const start = await sampleNear(page, 'force', 0.45, 0.5);
    await drag(page, start, 20, 20);
    await screenshot(page, '08-smooth');
    const entry = await lastCommitted(page);
    expect(entry.op).toBe('smooth');
    expect(entry.strength).toBeGreaterThan(0);
    const after = await observe(page);
    expect(after.cursor).toBe(before.cursor + 1);
    expect(after.force).not.toEqual(before.force);
  });

  it('the reset tool brings the brushed arrows back to the preset', async () => {
    const origin = await (async () => {
      const now = await observe(page);
      await undoAll();
      const o = await observe(page);
      await page.evaluate((n) => {
        const items = document.getElementById('history')!.querySelectorAll('li');
        (items[n] as HTMLElement).click();
      }, now.cursor);
      await settle(page);
      return o;
    })();
    await selectTool(page, 'scale');
    const start = await sampleNear(page, 'force', 0.5, 0.35);
    await drag(page, start, 0, -100);
    const scaled = await observe(page);
    await selectTool(page, 'reset');
    await drag(page, start, 0, 0, { steps: 1 });
    await screenshot(page, '09-reset');
    const entry = await lastCommitted(page);
    expect(entry.op).toBe('reset');
    const reset = await observe(page);
    const i = start.index;
    const far = arrowChanges(scaled.force, origin.force)[i];
    const near = arrowChanges(reset.force, origin.force)[i];
    expect(near).toBeLessThan(0.5 * far);
  });

  it('shift paints a selection that a stroke then edits; ctrl removes from it', async () => {
    await selectTool(page, 'scale');
    const a = await sampleNear(page, 'force', 0.35, 0.45);
    await drag(page, a, 60, 0, { modifier: 'Shift' });
    const painted = await page.evaluate(() => window.__hedgehog!.selection('force'));
    expect(painted.indices.length).toBeGreaterThan(5);
    await screenshot(page, '10-selection');
    const b = await sampleNear(page, 'force', 0.35, 0.45);
    await drag(page, b, 0, 0, { modifier: 'Control', steps: 1 });
    const trimmed = await page.evaluate(() => window.__hedgehog!.selection('force'));
    expect(trimmed.indices.length).toBeLessThan(painted.indices.length);
    const before = await observe(page);
    const c = await sampleNear(page, 'force', 0.5, 0.45);
    await drag(page, c, 0, -50);
    const entry = await lastCommitted(page);
    expect(entry.indices).toEqual(trimmed.indices);
    expect((await observe(page)).cursor).toBe(before.cursor + 1);
    await page.keyboard.press('Escape');
    expect((await page.evaluate(() => window.__hedgehog!.selection('force'))).indices).toEqual([]);
  });

  it('a refused edit shows a message and keeps the design', async () => {
    const before = await observe(page);
    await page.evaluate(() =>
      window.__hedgehog!.commit({ field: 'force', op: 'scale', indices: [1, 2], factor: 0 }),
    );
    await settle(page);
    await page.waitForFunction(() => window.__hedgehog!.message() !== '');
    await screenshot(page, '11-refused-edit');
    expect(await page.evaluate(() => window.__hedgehog!.message())).toMatch(/factor/);
    const after = await observe(page);
    expect(after.force).toEqual(before.force);
    expect(after.cursor).toBe(before.cursor);
  });

  it('the parameters re-simulate: a higher drop makes a longer fall', async () => {
    const before = await observe(page);
    await page.fill('#param-dropHeight-0', '4');
    await page.press('#param-dropHeight-0', 'Enter');
    await settle(page);
    const after = await observe(page);
    await screenshot(page, '12-drop-height');
    expect(after.frames[2]).toBeCloseTo(4, 1);
    expect(after.frames.length).toBeGreaterThan(before.frames.length);
    expect(after.force).toEqual(before.force);
    // The change is one history entry; undo gives the fall back (and the next tests a clean
    // history: their first stroke drops the undone entry).
    expect(after.entries).toBe(before.entries + 1);
    await page.click('#undo');
    await settle(page);
    expect((await observe(page)).frames).toEqual(before.frames);
  });

  it('left no console error behind', () => {
    expect(errors).toEqual([]);
  });
});

describe('the mirror option', () => {
  it('a scale stroke with mirror on changes the brushed arrows and their mirror images; undo restores both', async () => {
    await page.selectOption('#preset', 'leaf');
    await settle(page);
    await page.evaluate(() => window.__hedgehog!.pause());
    await selectTool(page, 'scale');
    await page.keyboard.press('i');
    expect(await page.evaluate(() => window.__hedgehog!.mirror())).toBe(true);
    expect(await page.getAttribute('#mirror', 'aria-pressed')).toBe('true');
    const symmetry = (await page.evaluate(() => window.__hedgehog!.symmetry()))!;
    expect(symmetry.normal).toEqual([0, 0, 1]); // the leaf's midrib plane
    expect(symmetry.error).toBeLessThan(1e-6);

    const before = await observe(page);
    const start = await sampleNear(page, 'force', 0.5, 0.35);
    await drag(page, start, 0, -80, {
      beforeUp: async () => {
        await settle(page);
        await screenshot(page, '14-mirror-dragging');
      },
    });
    const after = await observe(page);
    await screenshot(page, '15-mirror-committed');

    // One stroke: two entries of one group, one undo step, one line in the history list.
    const { entries, cursor } = (await page.evaluate(() => window.__hedgehog!.history())) as {
      entries: LastEntry[];
      cursor: number;
    };
    expect(cursor).toBe(2);
    const [edit, mirrored] = entries;
    expect(edit.indices).toContain(start.index);
    expect((mirrored as unknown as { group: number }).group).toBe(
      (edit as unknown as { group: number }).group,
    );
    expect(mirrored.factor).toBe(edit.factor);
    const own = new Set(edit.indices);
    const images = edit.indices.map((i) => symmetry.map[i]).filter((j) => !own.has(j));
    expect(new Set(mirrored.indices)).toEqual(new Set(images));
    expect(await page.locator('#history li').count()).toBe(2);

    // The brushed arrow and its mirror image both grow, by about the same ratio; arrows far
    // from both brushes hardly move.
    const lenBefore = lengths(before.force);
    const lenAfter = lengths(after.force);
    const image = symmetry.map[start.index];
    const ratio = lenAfter[start.index] / lenBefore[start.index];
    const imageRatio = lenAfter[image] / lenBefore[image];
    expect(ratio).toBeGreaterThan(1 + 0.8 * (edit.factor! - 1));
    expect(imageRatio).toBeGreaterThan(1 + 0.8 * (edit.factor! - 1));
    expect(Math.abs(imageRatio - ratio) / ratio).toBeLessThan(0.1);
    // "Far": more than twice the brush radius on screen from every brushed arrow (the
    // presets' smooth prior spreads an edit smoothly into its near neighbours by design).
    const brushed = [...edit.indices, ...mirrored.indices];
    const near = await page.evaluate(
      ([brushed, radius]) => {
        const hook = window.__hedgehog!;
        const count = hook.arrows('force').length / 3;
        const at = brushed.map((i) => hook.screenOf('force', i));
        const out: number[] = [];
        for (let i = 0; i < count; i++) {
          const s = hook.screenOf('force', i);
          if (at.some((b) => Math.hypot(b.x - s.x, b.y - s.y) <= 2 * radius)) out.push(i);
        }
        return out;
      },
      [brushed, Number(await page.inputValue('#brush'))] as const,
    );
    const { changedIn, changedOut } = leakage(before.force, after.force, [...brushed, ...near]);
    expect(changedOut).toBeLessThan(0.15 * changedIn);
    expect(after.frames).not.toEqual(before.frames);

    // Undo takes both entries back at once, exactly; redo brings both.
    await page.keyboard.press('Control+z');
    await settle(page);
    const undone = await observe(page);
    expect(undone.cursor).toBe(0);
    expect(undone.force).toEqual(before.force);
    expect(undone.frames).toEqual(before.frames);
    await page.keyboard.press('Control+Shift+z');
    await settle(page);
    const redone = await observe(page);
    expect(redone.cursor).toBe(2);
    expect(redone.force).toEqual(after.force);
    expect(redone.frames).toEqual(after.frames);

    await page.click('#mirror');
    expect(await page.evaluate(() => window.__hedgehog!.mirror())).toBe(false);
    expect(errors).toEqual([]);
  });
});

describe('a burst of pointer moves', () => {
  /**
   * 1000 pointer moves dispatched 17 a frame (about one second), then a release; resolves
   * once the stroke's entry is committed (the history's cursor is `cursor`) and answered.
   * (Whether the page stays responsive meanwhile, no long task over 50 ms, is a figure of
   * `npm run bench`: burst_long_task_max_ms, bench/browser-bench.ts.)
   */
  async function burst(from: { x: number; y: number }, dy: number, moves: number, cursor: number) {
    await pointerBurst(page, from, dy, moves);
    await page.waitForFunction(
      (cursor) => window.__hedgehog!.history().cursor === cursor && window.__hedgehog!.busy() === 0,
      cursor,
      { timeout: 60_000 },
    );
    await settle(page);
  }

  it('1000 moves in one drag end as the last move alone, one entry', async () => {
    await page.selectOption('#preset', 'leaf');
    await settle(page);
    await page.evaluate(() => window.__hedgehog!.pause());
    await selectTool(page, 'scale');
    const start = await sampleNear(page, 'force', 0.5, 0.4);
    const before = (await observe(page)).cursor;
    await burst(start, -90, 1000, before + 1);
    const many = await observe(page);
    const manyEntry = await lastCommitted(page);
    expect(many.entries).toBe(1);

    await page.keyboard.press('Control+z');
    await settle(page);
    await burst(start, -90, 1, before + 1);
    const single = await observe(page);
    expect(await lastCommitted(page)).toEqual(manyEntry);
    expect(single.force).toEqual(many.force);
    expect(single.frames).toEqual(many.frames);
    expect(single.entries).toBe(1);
  });
});

describe('a worker that dies', () => {
  it('is restarted with the design, its history and the view, without a reload', async () => {
    await selectTool(page, 'scale');
    const start = await sampleNear(page, 'force', 0.5, 0.4);
    await drag(page, start, 0, -60);
    await drag(page, start, 0, 40);
    await page.keyboard.press('Control+z');
    await settle(page);
    // The app has taken its copy of the design (it does so shortly after each change).
    await waitForAutosave(page);
    const before = await observe(page);
    const history = await page.evaluate(() => window.__hedgehog!.history());
    await page.evaluate(() => {
      (window as unknown as { __marker: number }).__marker = 42;
      window.__hedgehog!.killWorker();
    });
    await page.waitForFunction(() => /restarted/.test(window.__hedgehog!.message()), null, {
      timeout: 60_000,
    });
    await settle(page);
    await screenshot(page, '13-worker-restarted');
    expect(await page.evaluate(() => (window as unknown as { __marker: number }).__marker)).toBe(
      42,
    );
    expect(await page.evaluate(() => window.__hedgehog!.restarts())).toBe(1);
    const after = await observe(page);
    expect(await page.evaluate(() => window.__hedgehog!.history())).toEqual(history);
    expect(after.force).toEqual(before.force);
    expect(after.torque).toEqual(before.torque);
    expect(after.frames.length).toBe(before.frames.length);
    // Redo still has the undone stroke, and editing goes on.
    await page.keyboard.press('Control+Shift+z');
    await settle(page);
    expect((await observe(page)).cursor).toBe(before.cursor + 1);
    await drag(page, start, 0, -30);
    expect((await observe(page)).cursor).toBe(before.cursor + 2);
    expect(errors).toEqual([]);
  });
});

describe('a worker that hangs', () => {
  it('is stopped by the watchdog and restarted with the design and its history, without a reload', async () => {
    await selectTool(page, 'scale');
    const start = await sampleNear(page, 'force', 0.5, 0.4);
    await drag(page, start, 0, -50);
    await waitForAutosave(page); // the app's copy of the design
    const before = await observe(page);
    const history = await page.evaluate(() => window.__hedgehog!.history());
    const restarts = await page.evaluate(() => window.__hedgehog!.restarts());
    await page.evaluate(() => {
      (window as unknown as { __marker: number }).__marker = 7;
      // The worker spins for ever; the watchdog's limit is shortened for the test.
      window.__hedgehog!.hangWorker(1500);
    });
    // Nothing answers while it hangs: an undo waits, then is given up with the worker.
    await page.keyboard.press('Control+z');
    await page.waitForFunction(() => /restarted/.test(window.__hedgehog!.message()), null, {
      timeout: 30_000,
    });
    await settle(page);
    await screenshot(page, '16-hung-worker-restarted');
    expect(await page.evaluate(() => (window as unknown as { __marker: number }).__marker)).toBe(7);
    expect(await page.evaluate(() => window.__hedgehog!.restarts())).toBe(restarts + 1);
    expect(await page.evaluate(() => window.__hedgehog!.history())).toEqual(history);
    const after = await observe(page);
    expect(after.force).toEqual(before.force);
    expect(after.frames).toEqual(before.frames);
    // And editing goes on.
    await page.keyboard.press('Control+z');
    await settle(page);
    expect((await observe(page)).cursor).toBe(before.cursor - 1);
    expect(errors).toEqual([]);
  });
});

// `npm run bench`: the Node figures of `hedgehog bench --json` and the browser ones of
// targets.md (edit_roundtrip_ms, startup_ms), measured in headless Chromium against the
// production build served on 127.0.0.1, printed as one JSON object. Times are not asserted.
import { execFile } from 'node:child_process';
import { existsSync } from 'node:fs';
import { join } from 'node:path';
import { promisify } from 'node:util';
import type { Browser, Page } from 'playwright-core';
import { buildAndServe, CHROMIUM_FLAGS, launchChromium, ROOT } from '../tests/browser/harness.js';
import { pointerBurst, sampleNear } from '../tests/browser/helpers.js';

const STARTUP_LOADS = 9;
const EDIT_WARMUP = 5;
const EDIT_RUNS = 30;

function median(values: number[]): number {
  const s = [...values].sort((a, b) => a - b);
  const mid = s.length >> 1;
  return s.length % 2 ? s[mid] : (s[mid - 1] + s[mid]) / 2;
}

const round = (x: number) => Number(x.toPrecision(4));

async function nodeFigures(): Promise<Record<string, unknown>> {
  const { stdout } = await promisify(execFile)(
    process.execPath,
    [join(ROOT, 'bin', 'hedgehog.js'), 'bench', '--json'],
    { maxBuffer: 1 << 20 },
  );
  return JSON.parse(stdout) as Record<string, unknown>;
}

async function openLeaf(browser: Browser, url: string): Promise<Page> {
  const context = await browser.newContext({ viewport: { width: 1280, height: 720 } });
  const page = await context.newPage();
  await page.goto(`${url}?preset=leaf`);
  await page.waitForFunction(() => window.__hedgehog?.startupMs() != null, null, {
    timeout: 60_000,
  });
  return page;
}

/** Page load (the navigation's time origin) to the first frame with every view drawn. */
async function startupMs(
  browser: Browser,
  url: string,
): Promise<{ median: number; runs: number[]; phases: Record<string, number> }> {
  const runs: number[] = [];
  const marks: Record<string, number[]> = {};
  for (let i = 0; i <= STARTUP_LOADS; i++) {
    const page = await openLeaf(browser, url); // a fresh context: nothing cached
    const ms = (await page.evaluate(() => window.__hedgehog!.startupMs())) as number;
    const phases = (await page.evaluate(() =>
      performance
        .getEntriesByType('mark')
        .filter((m) => m.name.startsWith('hedgehog:'))
        .map((m) => [m.name.slice('hedgehog:'.length), m.startTime]),
    )) as [string, number][];
    if (i > 0) {
      runs.push(ms); // the first load warms the server and Chromium's disk state
      for (const [name, at] of phases) (marks[name] ??= []).push(at);
    }
    await page.context().close();
  }
  const phases = Object.fromEntries(
    Object.entries(marks).map(([name, at]) => [name, round(median(at))]),
  );
  return { median: median(runs), runs, phases };
}

/**
 * One stroke of the scale tool on the force hedgehog, pointer moves one at a time, each
 * waiting for its answer: the app measures each from the pointer event to the new arrows
 * and fall applied on the main thread (performance.measure 'hedgehog:edit-roundtrip').
 */
async function editRoundtripMs(page: Page, playing: boolean): Promise<number[]> {
  return page.evaluate(
    async ([warmup, runs, playing]) => {
      const hook = window.__hedgehog!;
      if (!playing) hook.pause();
      const view = document.getElementById('force-view')!;
      const rect = view.getBoundingClientRect();
      let best = { i: -1, d: Infinity, x: 0, y: 0 };
      const cx = rect.left + rect.width / 2;
      const cy = rect.top + rect.height * 0.4;
      for (let i = 0; i < 500; i++) {
        const s = hook.screenOf('force', i);
        const d = Math.hypot(s.x - cx, s.y - cy);
        if (s.front && d < best.d) best = { i, d, x: s.x, y: s.y };
      }
      const event = (type: string, y: number, buttons: number) =>
        new PointerEvent(type, {
          bubbles: true,
          cancelable: true,
          pointerId: 1,
          pointerType: 'mouse',
          isPrimary: true,
          button: 0,
          buttons,
          clientX: best.x,
          clientY: y,
        });
      const frame = () => new Promise((resolve) => requestAnimationFrame(resolve));
      const answered = async (count: number) => {
        while (hook.roundTrips().length < count) await new Promise((r) => setTimeout(r, 0));
      };
      performance.clearMeasures('hedgehog:edit-roundtrip');
      view.dispatchEvent(event('pointerdown', best.y, 1));
      for (let k = 1; k <= (warmup as number) + (runs as number); k++) {
        await frame(); // moves come with frames, as a real drag's do
        view.dispatchEvent(event('pointermove', best.y - 2 * k, 1));
        await answered(k);
      }
      view.dispatchEvent(
        event('pointerup', best.y - 2 * ((warmup as number) + (runs as number)), 0),
      );
      const all = hook.roundTrips();
      await new Promise((r) => setTimeout(r, 300));
      return all.slice(warmup as number);
    },
    [EDIT_WARMUP, EDIT_RUNS, playing] as const,
  );
}

/** Bursts of pointer moves measured (each about one second). */
const BURSTS = 5;

/**
 * targets.md, Reliability: 1000 pointer moves within about a second of dragging (17 a frame)
 * keep the page responsive, no long task over 50 ms. For each burst (the fall paused, as the
 * test drags): the longest task while the moves are dispatched, and the longest from the
 * release until the worker has answered and two frames have drawn (the commit shown). The
 * baseline: the longest task of the same number of frames with no move and the fall playing
 * (the page drawing every frame: what drawing alone costs on this machine), started once the
 * page is settled. tests/browser/editor.test.ts checks the burst's result.
 */
async function burstLongTasks(
  page: Page,
): Promise<{ moves: number[]; release: number[]; playing: number[] }> {
  const out = { moves: [] as number[], release: [] as number[], playing: [] as number[] };
  await page.evaluate(() => {
    const long: number[] = [];
    new PerformanceObserver((list) =>
      list.getEntries().forEach((e) => long.push(e.duration)),
    ).observe({ type: 'longtask' });
    Object.assign(window, { __benchLongTasks: long });
  });
  /** The longest task since the last call (0: none); with `settled`, once the page is. */
  const longest = (settled: boolean) =>
    page.evaluate(async (settled) => {
      const frame = () => new Promise((resolve) => requestAnimationFrame(resolve));
      if (settled) {
        while (window.__hedgehog!.busy() > 0) await frame();
        await frame();
        await frame();
      }
      const long = (window as unknown as { __benchLongTasks: number[] }).__benchLongTasks;
      return Math.max(0, ...long.splice(0));
    }, settled);
  await page.evaluate(() => window.__hedgehog!.pause());
  const start = await sampleNear(page, 'force', 0.5, 0.4);
  for (let k = 0; k < BURSTS; k++) {
    await longest(true);
    await pointerBurst(page, start, -90, 1000);
    out.moves.push(await longest(false));
    out.release.push(await longest(true));
    await page.keyboard.press('Control+z');
    await longest(true);
    await page.evaluate(async () => {
      const frame = () => new Promise((resolve) => requestAnimationFrame(resolve));
      document.getElementById('play')!.click();
      for (let i = 0; i < Math.ceil(1000 / 17); i++) await frame();
    });
    out.playing.push(await longest(false));
    await page.evaluate(() => window.__hedgehog!.pause());
  }
  return out;
}

/** Drops of the 1 M-triangle binary STL measured. */
const MESH_DROPS = 9;

/**
 * A 1 M-triangle binary STL (50 MB) dropped on the editor: ms from the drop to its refusal's
 * message shown (read in the page, sent to the core worker, refused from its header).
 * tests/browser/mesh-import.test.ts checks the message and that nothing changes.
 */
async function meshDropRefusedMs(page: Page): Promise<number[]> {
  const runs: number[] = [];
  for (let k = 0; k <= MESH_DROPS; k++) {
    const ms = await page.evaluate(async () => {
      document.getElementById('message-close')?.click();
      const data = new Uint8Array(84 + 50 * 1_000_000);
      new DataView(data.buffer).setUint32(80, 1_000_000, true);
      const transfer = new DataTransfer();
      transfer.items.add(new File([data], 'huge.stl'));
      const start = performance.now();
      document.body.dispatchEvent(
        new DragEvent('drop', { dataTransfer: transfer, bubbles: true, cancelable: true }),
      );
      while (!/1,000,000 triangles/.test(window.__hedgehog!.message())) {
        await new Promise((resolve) => requestAnimationFrame(resolve));
      }
      return performance.now() - start;
    });
    if (k > 0) runs.push(ms); // the first drop warms the path
  }
  return runs;
}

/** Types `value` into the parameters panel's input `#id` and commits it (Enter), as a user. */
async function typeParameter(page: Page, id: string, value: string): Promise<void> {
  const input = page.locator(`#${id}`);
  await input.click();
  await input.fill(value);
  await input.press('Enter');
  await page.waitForFunction(() => window.__hedgehog!.busy() === 0);
}

/**
 * Every term of the model on (issue 8): the leaf as loaded has its mesh's added mass and
 * rotational lift; wind (1.5, 0, 0.5) m/s and gusts σ = (0.8, 0.3) m/s are typed in the panel.
 */
async function everyTermOn(page: Page): Promise<void> {
  await typeParameter(page, 'param-wind-0', '1.5');
  await typeParameter(page, 'param-wind-2', '0.5');
  await typeParameter(page, 'param-gustIntensity-0', '0.8');
  await typeParameter(page, 'param-gustIntensity-1', '0.3');
  await page.evaluate(() => (document.activeElement as HTMLElement | null)?.blur());
}

/** Bodies of the scene-mode playback figure (issue 9, targets.md). */
const SCENE_BODIES = 200;

/**
 * `scene_play_fps`: the scene mode with the leaf and 200 bodies, simulated on its workers,
 * then frames drawn one after the other as playback draws them (every instance matrix
 * written from the falls, the view rendered and read back, so the GPU's work counts):
 * frames per second, after a warm-up.
 */
async function scenePlayFps(
  browser: Browser,
  url: string,
): Promise<{ fps: number; simulateMs: number; drawCalls: number }> {
  const page = await openLeaf(browser, url);
  await page.waitForFunction(() => window.__hedgehog!.busy() === 0);
  await page.click('#scene-toggle'); // first use: the open design is the scene's
  await page.waitForFunction(() => window.__hedgehogScene!.state().designs === 1);
  await page.fill('#scene-count', String(SCENE_BODIES));
  await page.press('#scene-count', 'Enter');
  await page.waitForFunction(
    (n) => {
      const s = window.__hedgehogScene!.state();
      return !s.running && s.objects === n;
    },
    SCENE_BODIES,
    { timeout: 120_000 },
  );
  const figures = await page.evaluate(() => {
    const hook = window.__hedgehogScene!;
    hook.pause();
    hook.seek(3);
    hook.measurePlayFps(20); // warm-up
    const fps = hook.measurePlayFps(150);
    const s = hook.state();
    return { fps, simulateMs: s.lastRunMs, drawCalls: s.drawCalls };
  });
  await page.context().close();
  return figures;
}

async function browserFigures(): Promise<Record<string, unknown>> {
  const { server, url } = await buildAndServe();
  const browser = await launchChromium();
  try {
    const startup = await startupMs(browser, url);
    const page = await openLeaf(browser, url);
    await page.waitForFunction(() => window.__hedgehog!.busy() === 0);
    const paused = await editRoundtripMs(page, false);
    await page.keyboard.press('Control+z');
    await page.waitForFunction(() => window.__hedgehog!.busy() === 0);
    const playing = await editRoundtripMs(page, true);
    await page.keyboard.press('Control+z');
    await page.waitForFunction(() => window.__hedgehog!.busy() === 0);
    const bursts = await burstLongTasks(page);
    const drops = await meshDropRefusedMs(page);
    await everyTermOn(page);
    const full = await editRoundtripMs(page, false);
    const scene = await scenePlayFps(browser, url);
    const machine = await page.evaluate(() => ({
      cores: navigator.hardwareConcurrency,
      userAgent: navigator.userAgent,
    }));
    return {
      edit_roundtrip_ms: round(median(paused)),
      edit_roundtrip_p90_ms: round(
        [...paused].sort((a, b) => a - b)[Math.floor(0.9 * paused.length)],
      ),
      edit_roundtrip_playing_ms: round(median(playing)),
      edit_roundtrip_full_ms: round(median(full)),
      edit_roundtrip_full_p90_ms: round(
        [...full].sort((a, b) => a - b)[Math.floor(0.9 * full.length)],
      ),
      startup_ms: round(startup.median),
      burst_long_task_max_ms: round(Math.max(...bursts.moves)),
      burst_long_task_median_ms: round(median(bursts.moves)),
      burst_release_long_task_max_ms: round(Math.max(...bursts.release)),
      playing_long_task_max_ms: round(Math.max(...bursts.playing)),
      mesh_drop_refused_ms: round(median(drops)),
      scene_play_fps: round(scene.fps),
      scene_play: {
        bodies: SCENE_BODIES,
        draw_calls: scene.drawCalls,
        simulate_ms: round(scene.simulateMs),
        note: 'scene mode, leaf, 200 bodies: frames drawn back to back (instances posed, view rendered, read back); simulate_ms: the run on the scene workers',
      },
      startup_runs_ms: startup.runs.map(round),
      // Medians of when each phase ended, ms after navigation (web/ui/main.ts marks them).
      startup_phases_ms: startup.phases,
      browser: {
        bursts: `burst_long_task_*: the longest long task (0: none over 50 ms) while the moves of each of ${BURSTS} bursts of 1000 pointer moves at 17 a frame are dispatched (fall paused), max and median; burst_release_: from each release to its commit answered and drawn; playing_long_task_max_ms: the same frames with no move, the fall playing`,
        mesh_drops: `mesh_drop_refused_ms: median of ${drops.length} drops of a 1 M-triangle binary STL (50 MB) after 1 warm-up, drop to message`,
        runs: `edit: median of ${paused.length} pointer moves after ${EDIT_WARMUP} warm-up (playback paused; _playing: while the fall plays; _full: wind (1.5, 0, 0.5) m/s and gusts σ (0.8, 0.3) m/s typed in the panel on top of the leaf's added mass and rotational lift), startup: median of ${startup.runs.length} fresh page loads after 1 warm-up`,
        chromium: await browser.version(),
        flags: CHROMIUM_FLAGS.join(' '),
        viewport: '1280x720',
        ...machine,
      },
    };
  } finally {
    await browser.close();
    await server.close();
  }
}

/** `npm run bench -- --browser`: the browser figures only (the Node ones take a while). */
export async function main(): Promise<void> {
  const figures = process.argv.includes('--browser') ? {} : await nodeFigures();
  const chromium = process.env.CHROMIUM_PATH ?? '/usr/bin/chromium';
  const browser = existsSync(chromium)
    ? await browserFigures()
    : { browser: 'skipped: chromium not found' };
  process.stdout.write(JSON.stringify({ ...figures, ...browser }, null, 2) + '\n');
}

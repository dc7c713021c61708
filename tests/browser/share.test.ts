// Designs leaving the page as a user sends them: 50 edits make a link of at most 8 KB that
// opens in a fresh browser to the same coefficients and history; bad and hostile links open
// the default design with a message; a tab closed mid-drag comes back at the last finished
// edit; files save, open and export (the .glb passes the Khronos validator).
import { readFile } from 'node:fs/promises';
import { deflateSync } from 'fflate';
import { validateBytes } from 'gltf-validator';
import type { Page } from 'playwright-core';
import { describe, expect, it } from 'vitest';
import { toBase64Url } from '../../web/share/base64url.js';
import { openEditor, screenshot, settle } from './harness.js';
import { drag, observe, sampleNear, sharedChromium, waitForAutosave } from './helpers.js';

const { browser, url } = sharedChromium();

interface DesignFile {
  force: { coefficients: number[][] };
  torque: { coefficients: number[][] };
  history: unknown[];
}

/** Largest |a − b| over the largest |b|. */
function relativeError(a: number[], b: number[]): number {
  let diff = 0;
  let scale = 0;
  b.forEach((x, i) => {
    diff = Math.max(diff, Math.abs(a[i] - x));
    scale = Math.max(scale, Math.abs(x));
  });
  return diff / (scale || 1);
}

async function waitReady(page: Page): Promise<void> {
  await page.waitForFunction(() => window.__hedgehog?.ready === true, null, { timeout: 60_000 });
  await settle(page);
}

/** Clicks an item of the File menu that downloads a file; its bytes. */
async function download(page: Page, button: string): Promise<Buffer> {
  await page.click('#file-menu > summary');
  const [file] = await Promise.all([page.waitForEvent('download'), page.click(button)]);
  const path = await file.path();
  return readFile(path);
}

async function savedDesign(page: Page): Promise<DesignFile> {
  return JSON.parse((await download(page, '#save-file')).toString('utf8')) as DesignFile;
}

/** `count` edits as strokes would commit them: brush footprints at spread-out points. */
async function makeEdits(page: Page, count: number): Promise<void> {
  for (let n = 0; n < count; n++) {
    await page.evaluate((n) => {
      const hook = window.__hedgehog!;
      const field = n % 3 === 2 ? 'torque' : 'force';
      const view = document.getElementById(`${field}-view`)!.getBoundingClientRect();
      const fx = 0.3 + 0.4 * ((n * 0.618) % 1);
      const fy = 0.3 + 0.4 * ((n * 0.382 + 0.1) % 1);
      const { indices, weights } = hook.footprintAt(
        field,
        view.left + view.width * fx,
        view.top + view.height * fy,
      );
      const round = (x: number, p: number) => Math.round(x * p) / p;
      const ops = [
        { op: 'scale', factor: round(2 ** ((((n * 37) % 21) - 10) / 25), 1e6) },
        { op: 'rotate', axis: [0.6, 0.8, 0], angle: round(0.05 + (n % 7) * 0.03, 1e9) },
        { op: 'smooth', strength: round(0.3 + (n % 5) * 0.1, 1e4) },
      ];
      hook.commit({ field, indices, weights, ...ops[n % ops.length] });
    }, n);
    await settle(page);
  }
}

describe('share links in the app', () => {
  it('50 edits make a link of at most 8 KB that opens to the same design elsewhere', async () => {
    const { page, errors } = await openEditor(browser(), url());
    await page.evaluate(() => window.__hedgehog!.pause());
    await makeEdits(page, 50);
    const before = await observe(page);
    expect(before.entries).toBe(50);
    const history = await page.evaluate(() => window.__hedgehog!.history());
    const file = await savedDesign(page);

    await page.click('#copy-link');
    await page.waitForFunction(() => location.hash.startsWith('#d=h1.'));
    const link = page.url();
    expect(link.length).toBeLessThanOrEqual(8 * 1024);
    console.log(`a 50-edit link: ${link.length} characters`);
    await page.close();

    const context = await browser().newContext({ viewport: { width: 1280, height: 720 } });
    const fresh = await context.newPage();
    const freshErrors: string[] = [];
    fresh.on('pageerror', (e) => freshErrors.push(String(e)));
    await fresh.goto(link);
    await waitReady(fresh);
    await fresh.evaluate(() => window.__hedgehog!.pause());
    const after = await observe(fresh);
    expect(await fresh.evaluate(() => window.__hedgehog!.history())).toEqual(history);
    expect(relativeError(after.force, before.force)).toBeLessThan(1e-9);
    expect(relativeError(after.torque, before.torque)).toBeLessThan(1e-9);
    const reopened = await savedDesign(fresh);
    expect(reopened.history).toEqual(file.history);
    for (const f of ['force', 'torque'] as const) {
      const err = relativeError(reopened[f].coefficients.flat(), file[f].coefficients.flat());
      expect(err).toBeLessThan(1e-9);
    }
    // Undo works on the restored history.
    await fresh.click('#undo');
    await settle(fresh);
    expect((await observe(fresh)).cursor).toBe(49);
    await screenshot(fresh, 'share-01-opened-link');
    expect(errors).toEqual([]);
    expect(freshErrors).toEqual([]);
    await context.close();
  });

  it('a corrupt link opens the default design with a message', async () => {
    const { page, errors } = await openEditor(browser(), `${url()}#d=h1.dVNdb6Mw-broken`);
    const message = await page.evaluate(() => window.__hedgehog!.message());
    expect(message).toMatch(/^This link cannot be opened: /);
    expect((await observe(page)).entries).toBe(0);
    expect(
      await page.evaluate(() => (document.getElementById('preset') as HTMLSelectElement).value),
    ).toBe('leaf');
    expect(errors).toEqual([]);
    await page.close();
  });

  it('a hostile link runs nothing: script in the name is refused', async () => {
    const payload = JSON.stringify({
      design: { name: '<img src=x onerror="window.__pwned=1">' },
      history: [],
    });
    const hostile = 'h1.' + toBase64Url(deflateSync(new TextEncoder().encode(payload)));
    const { page } = await openEditor(browser(), `${url()}#d=${hostile}`);
    expect(await page.evaluate(() => window.__hedgehog!.message())).toMatch(/markup/);
    expect(await page.evaluate(() => (window as { __pwned?: number }).__pwned)).toBeUndefined();
    expect(await page.evaluate(() => document.querySelectorAll('img').length)).toBe(0);
    await page.close();
  });
});

describe('autosave', () => {
  it('a tab closed mid-drag comes back at the last finished edit with its history', async () => {
    const context = await browser().newContext({ viewport: { width: 1280, height: 720 } });
    const page = await context.newPage();
    await page.goto(url());
    await waitReady(page);
    await page.evaluate(() => window.__hedgehog!.pause());
    const target = await sampleNear(page, 'force', 0.5, 0.45);
    await drag(page, target, 0, -60);
    const finished = await observe(page);
    expect(finished.entries).toBe(1);
    await waitForAutosave(page);

    // A second stroke, previewed but never finished: the tab closes with the button down,
    // once the worker has answered its previews.
    const revision = await page.evaluate(() => window.__hedgehog!.revision());
    await page.mouse.move(target.x, target.y);
    await page.mouse.down();
    for (let i = 1; i <= 10; i++) await page.mouse.move(target.x, target.y + 8 * i);
    await page.waitForFunction(
      (r) => window.__hedgehog!.revision() > r && window.__hedgehog!.busy() === 0,
      revision,
    );
    await page.close();

    const again = await context.newPage();
    await again.goto(url());
    await waitReady(again);
    await again.evaluate(() => window.__hedgehog!.pause());
    const restored = await observe(again);
    expect(restored.entries).toBe(1);
    expect(restored.cursor).toBe(1);
    expect(relativeError(restored.force, finished.force)).toBeLessThan(1e-9);
    expect(relativeError(restored.torque, finished.torque)).toBeLessThan(1e-9);
    expect(await again.evaluate(() => window.__hedgehog!.message())).toMatch(/autosaved/);
    await context.close();
  });
});

describe('files', () => {
  it('saves, opens and exports; a bad file leaves the design as it was', async () => {
    const { page, errors } = await openEditor(browser(), `${url()}?preset=paper`);
    await page.evaluate(() => window.__hedgehog!.pause());
    await makeEdits(page, 2);
    const saved = await download(page, '#save-file');
    const before = await observe(page);

    await page.setInputFiles('#file-input', {
      name: 'broken.json',
      mimeType: 'application/json',
      buffer: Buffer.from('{"body": {"mass": -1}}'),
    });
    await page.waitForFunction(() => window.__hedgehog!.message().includes('broken.json'));
    expect(await page.evaluate(() => window.__hedgehog!.message())).toMatch(/body.mass/);
    expect((await observe(page)).entries).toBe(2);

    await page.click('#undo');
    await settle(page);
    await page.setInputFiles('#file-input', {
      name: 'paper.hedgehog.json',
      mimeType: 'application/json',
      buffer: saved,
    });
    await page.waitForFunction(() => window.__hedgehog!.message().startsWith('Opened'));
    await settle(page);
    const opened = await observe(page);
    expect(opened.entries).toBe(2);
    expect(relativeError(opened.force, before.force)).toBeLessThan(1e-9);

    const csv = (await download(page, '#export-csv')).toString('utf8');
    expect(csv.split('\n')[0]).toBe(
      't,px,py,pz,qx,qy,qz,qw,vx,vy,vz,wx,wy,wz,dx,dy,dz,fx,fy,fz,tx,ty,tz',
    );
    const json = JSON.parse((await download(page, '#export-json')).toString('utf8'));
    expect(json.format).toBe('hedgehog-trajectory');
    expect(json.frames.length).toBe(opened.frames.length / 23);
    const glb = new Uint8Array(await download(page, '#export-glb'));
    const report = await validateBytes(glb);
    expect(report.issues.numErrors).toBe(0);
    expect(errors).toEqual([]);
    await page.close();
  });
});

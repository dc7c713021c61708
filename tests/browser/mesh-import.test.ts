// Mesh import in the app: an STL dropped on the page opens the import dialog, becomes the
// design (mass from its geometry, the mesh in the saved file) and falls; it is then edited
// like a preset. Garbage and a 1 M-triangle STL dropped after it give a message, and the
// design and its history are untouched.
import { readFile } from 'node:fs/promises';
import type { Browser, Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, inject, it } from 'vitest';
import { FRAME_OFFSETS, FRAME_STRIDE } from '../../web/design/trajectory.js';
import { plate, toBinaryStl } from '../support/mesh-files.js';
import { launchChromium, openEditor, screenshot, settle } from './harness.js';
import { observe } from './helpers.js';

let browser: Browser;

beforeAll(async () => {
  browser = await launchChromium();
});

afterAll(async () => {
  await browser?.close();
});

/** Drops a file on the page as a user would (a drop event with a DataTransfer). */
async function dropFile(page: Page, name: string, bytes: Uint8Array): Promise<void> {
  const base64 = Buffer.from(bytes).toString('base64');
  await page.evaluate(
    ({ name, base64 }) => {
      const binary = atob(base64);
      const data = new Uint8Array(binary.length);
      for (let i = 0; i < binary.length; i++) data[i] = binary.charCodeAt(i);
      const transfer = new DataTransfer();
      transfer.items.add(new File([data], name));
      const event = new DragEvent('drop', {
        dataTransfer: transfer,
        bubbles: true,
        cancelable: true,
      });
      document.body.dispatchEvent(event);
    },
    { name, base64 },
  );
}

/** Drops a binary STL of `count` (zero) triangles, made in the page (50 MB for 1 M). */
async function dropHugeStl(page: Page, name: string, count: number): Promise<void> {
  await page.evaluate(
    ({ name, count }) => {
      const data = new Uint8Array(84 + 50 * count);
      new DataView(data.buffer).setUint32(80, count, true);
      const transfer = new DataTransfer();
      transfer.items.add(new File([data], name));
      const event = new DragEvent('drop', {
        dataTransfer: transfer,
        bubbles: true,
        cancelable: true,
      });
      document.body.dispatchEvent(event);
    },
    { name, count },
  );
}

async function message(page: Page): Promise<string> {
  return page.evaluate(() => window.__hedgehog!.message());
}

describe('mesh import', () => {
  it('a dropped STL becomes the design and falls; garbage leaves it untouched; a reload keeps it', async () => {
    const { page, errors } = await openEditor(browser, inject('editorUrl'));
    await page.evaluate(() => window.__hedgehog!.pause());
    const leaf = await observe(page);

    // A 6 cm plate, written in millimetres: the dialog's scale makes it metres.
    await dropFile(page, 'plate.stl', toBinaryStl(plate(60, 6)));
    await page.waitForSelector('#mesh-import[open]');
    expect(await page.textContent('#mesh-import')).toMatch(/72 triangles.*open surface/s);
    await page.fill('#mesh-scale', '0.001');
    await page.selectOption('#mesh-up', 'y');
    await screenshot(page, 'mesh-import-01-dialog');
    await page.click('#mesh-import-ok');
    await page.waitForFunction(() => window.__hedgehog!.message().startsWith('Imported'));
    await settle(page);
    expect(await message(page)).toMatch(/thin shell of 0\.15 kg\/m²/);
    await page.evaluate(() => window.__hedgehog!.pause());
    const imported = await observe(page);
    expect(imported.entries).toBe(0);
    expect(imported.force).not.toEqual(leaf.force);
    const fall = await page.evaluate(() => window.__hedgehog!.trajectory());
    expect(fall.frameCount).toBeGreaterThan(10);
    expect(fall.end).not.toBe('diverged');
    const height = (frame: number) =>
      fall.frames[FRAME_STRIDE * frame + FRAME_OFFSETS.position + 1];
    expect(height(fall.frameCount - 1)).toBeLessThan(height(0) - 1);
    const preview = await page.evaluate(() => window.__hedgehog!.pixels('preview'));
    expect(preview.drawn).toBeGreaterThan(0);

    // Edited like a preset.
    await page.evaluate(() => {
      window.__hedgehog!.commit({ field: 'force', op: 'scale', indices: [1, 2, 3], factor: 1.5 });
    });
    await settle(page);
    const edited = await observe(page);
    expect(edited.entries).toBe(1);

    // The saved design carries the mesh and the mass of a 6 × 6 cm sheet of 0.15 kg/m².
    await page.click('#file-menu > summary');
    const [file] = await Promise.all([page.waitForEvent('download'), page.click('#save-file')]);
    const design = JSON.parse((await readFile(await file.path())).toString('utf8'));
    expect(design.body.mesh).toBe('plate.stl');
    expect(design.body.meshData.triangles).toHaveLength(72 * 3);
    expect(Math.abs(design.body.mass - 0.15 * 0.06 * 0.06) / design.body.mass).toBeLessThan(1e-5);
    await screenshot(page, 'mesh-import-02-imported');

    // Garbage, a wrong extension and a 1 M-triangle STL: a message each, nothing changes.
    const garbage = new Uint8Array(4096).map((_, i) => (i * 7919 + 13) % 256);
    const refused: [string, Uint8Array | null, RegExp][] = [
      ['garbage.stl', garbage, /^garbage\.stl: .*The design is unchanged\.$/],
      ['model.ply', garbage, /\.ply files are not read/],
      ['huge.stl', null, /1,000,000 triangles.*simplify the mesh/],
    ];
    for (const [name, bytes, expected] of refused) {
      await page.evaluate(() => document.getElementById('message-close')!.click());
      if (bytes) await dropFile(page, name, bytes);
      else await dropHugeStl(page, name, 1_000_000);
      await page.waitForFunction(() => window.__hedgehog!.message() !== '');
      expect(await message(page)).toMatch(expected);
      await settle(page);
      expect(await page.$('#mesh-import')).toBeNull();
      const after = await observe(page);
      expect(after).toEqual(edited);
    }

    // The autosave keeps the mesh beside the link: a reload comes back with it.
    await page.waitForFunction(() => {
      const raw = localStorage.getItem('hedgehog.autosave.v1');
      return (
        raw !== null && (JSON.parse(raw) as { mesh?: { name: string } }).mesh?.name === 'plate.stl'
      );
    });
    await page.reload();
    await page.waitForFunction(() => window.__hedgehog?.ready === true, null, { timeout: 60_000 });
    await settle(page);
    await page.evaluate(() => window.__hedgehog!.pause());
    expect((await observe(page)).entries).toBe(1);
    expect(await message(page)).toMatch(/autosaved/);
    await page.click('#file-menu > summary');
    const [again] = await Promise.all([page.waitForEvent('download'), page.click('#save-file')]);
    const reloaded = JSON.parse((await readFile(await again.path())).toString('utf8'));
    expect(reloaded.body.meshData).toEqual(design.body.meshData);
    expect(errors).toEqual([]);
    await page.close();
  });
});

// Scene files and links as an animator moves them between pages: a scene file dropped on the
// page opens as the scene; a scene that names its designs by path opens when dropped (or
// picked) together with those design files, and alone it is refused with the missing path
// named, the scene as it was; a design file dropped alone still opens in the editor; the
// "Copy scene link" button's link opens the same scene, designs and histories, in a fresh page.
import { readFile } from 'node:fs/promises';
import type { Page } from 'playwright-core';
import { describe, expect, it } from 'vitest';
import { openEditor } from './harness.js';
import { drag, sampleNear, sharedChromium } from './helpers.js';
import { sceneState, simulated } from './scene-helpers.js';

const { browser, url } = sharedChromium();

const state = sceneState;
const message = (page: Page) => page.evaluate(() => window.__hedgehog!.message());

interface Dropped {
  name: string;
  text: string;
}

/** Drops files on the page together, as a user would (one drop event, one DataTransfer). */
async function dropFiles(page: Page, files: Dropped[]): Promise<void> {
  await page.evaluate((files) => {
    const transfer = new DataTransfer();
    for (const f of files) transfer.items.add(new File([f.text], f.name));
    const event = new DragEvent('drop', {
      dataTransfer: transfer,
      bubbles: true,
      cancelable: true,
    });
    document.body.dispatchEvent(event);
  }, files);
}

/** Clicks an item of the File menu that downloads a file; its text. */
async function downloaded(page: Page, button: string): Promise<string> {
  await page.click('#file-menu > summary');
  const [file] = await Promise.all([page.waitForEvent('download'), page.click(button)]);
  return readFile(await file.path(), 'utf8');
}

const designNames = (page: Page) =>
  page.$$eval('#scene-designs .scene-design-name', (els) => els.map((e) => e.textContent));

describe('scene files and links', () => {
  it('opens a dropped scene file, and one naming its designs with them; alone it is refused', async () => {
    const { page, errors } = await openEditor(browser(), `${url()}?preset=card`);
    // A design file of the editor's own, renamed, to be named by a scene.
    const design = JSON.parse(await downloaded(page, '#save-file')) as { name: string };
    const designText = JSON.stringify({ ...design, name: 'dropped card' });

    // A scene file with its designs inline, dropped: it opens as the scene, in scene mode.
    await page.click('#scene-toggle'); // first use: the open design is the scene's
    await simulated(page, 40);
    const saved = JSON.parse(await downloaded(page, '#scene-save')) as Record<string, unknown>;
    await page.click('#scene-toggle'); // the mode off: the drop turns it on
    await dropFiles(page, [
      { name: 'inline.scene.json', text: JSON.stringify({ ...saved, count: 11 }) },
    ]);
    await simulated(page, 11);
    let s = await state(page);
    expect(s.active).toBe(true);
    expect(s.step).toBe('opened inline.scene.json');
    expect(s.designs).toBe(1);

    // A scene naming its design by a path relative to it, dropped with that design file: the
    // path is matched by the file's name; the design is the file's (its name shows).
    const named = JSON.stringify({
      format: 'hedgehog-scene',
      version: 1,
      name: 'yard',
      designs: [{ design: 'designs/card.hedgehog.json', weight: 2 }],
      emitter: { shape: 'disk', center: [0.5, 2.5, 0], radius: 0.8 },
      count: 7,
      release: [0, 1],
      duration: 5,
    });
    const design1 = { name: 'card.hedgehog.json', text: designText };
    await dropFiles(page, [{ name: 'yard.scene.json', text: named }, design1]);
    await simulated(page, 7);
    s = await state(page);
    expect(s.step).toBe('opened yard.scene.json');
    expect(s.emitter).toEqual({
      shape: 'disk',
      center: [0.5, 2.5, 0],
      radius: 0.8,
      horizontal: true,
    });
    expect(await designNames(page)).toEqual(['dropped card']);
    expect(await message(page)).toMatch(
      /Opened the scene yard\.scene\.json with card\.hedgehog\.json/,
    );
    // Its designs are kept inline: saved again, the scene file holds the design itself.
    const resaved = JSON.parse(await downloaded(page, '#scene-save')) as {
      designs: { design: { name: string }; weight: number }[];
    };
    expect(resaved.designs.map((d) => [d.design.name, d.weight])).toEqual([['dropped card', 2]]);

    // The same scene file dropped alone: refused with the missing path named, nothing changed.
    const before = await state(page);
    await dropFiles(page, [
      { name: 'yard.scene.json', text: named.replace('"count":7', '"count":9') },
    ]);
    await page.waitForFunction(() => /not among the files/.test(window.__hedgehog!.message()));
    expect(await message(page)).toMatch(
      /^yard\.scene\.json is not a scene this editor can open: designs\[0\]\.design: designs\/card\.hedgehog\.json: not among the files opened with the scene: drop \(or pick\) the scene file together with the design files it names\. The scene is unchanged\.$/,
    );
    s = await state(page);
    expect(s.count).toBe(7);
    expect(s.cursor).toBe(before.cursor);
    expect(s.step).toBe(before.step);
    expect(await designNames(page)).toEqual(['dropped card']);

    // A path naming a shipped preset's file, not dropped: the path and the way to add it.
    await dropFiles(page, [
      {
        name: 'p.scene.json',
        text: named.replace('designs/card.hedgehog.json', 'presets/leaf.json'),
      },
    ]);
    await page.waitForFunction(() => /presets\/leaf\.json/.test(window.__hedgehog!.message()));
    expect(await message(page)).toMatch(
      /designs\[0\]\.design: presets\/leaf\.json: not among the files.*leaf is a shipped preset.*\+ Preset….*The scene is unchanged\./,
    );
    expect((await state(page)).cursor).toBe(before.cursor);

    // The file picker (Open scene…) takes the scene and its design together too.
    await page.setInputFiles('#scene-file-input', [
      {
        name: 'picked.scene.json',
        mimeType: 'application/json',
        buffer: Buffer.from(named.replace('"count":7', '"count":5')),
      },
      { name: design1.name, mimeType: 'application/json', buffer: Buffer.from(design1.text) },
    ]);
    await simulated(page, 5);
    expect((await state(page)).step).toBe('opened picked.scene.json');

    // A design file dropped alone still opens in the editor (the scene stays as it was).
    const cursor = (await state(page)).cursor;
    await dropFiles(page, [
      { name: 'card.hedgehog.json', text: JSON.stringify({ ...design, name: 'opened card' }) },
    ]);
    await page.waitForFunction(() =>
      /Opened card\.hedgehog\.json/.test(window.__hedgehog!.message()),
    );
    expect((await state(page)).cursor).toBe(cursor);
    expect(errors).toEqual([]);
    await page.close();
  });

  it('copies a scene link that opens the same scene in a fresh page', async () => {
    const { page, errors } = await openEditor(browser(), `${url()}?preset=leaf`);
    // One edit of the design first, so that the link carries a history.
    const sample = await sampleNear(page, 'force', 0.5, 0.4);
    await drag(page, sample, 0, -40);
    await page.click('#scene-toggle'); // first use: the open design is the scene's
    await page.waitForFunction(() => window.__hedgehogScene!.state().designs === 1);
    await page.selectOption('#scene-add-preset', 'paper');
    await page.waitForFunction(() => window.__hedgehogScene!.state().designs === 2);
    await page.selectOption('#scene-emitter-shape', 'disk');
    await page.fill('#scene-count', '14');
    await page.press('#scene-count', 'Enter');
    await simulated(page, 14);
    const made = await state(page);

    await page.click('#file-menu > summary');
    await page.click('#scene-copy-link');
    await page.waitForFunction(() => /scene link/i.test(window.__hedgehog!.message()));
    expect(await message(page)).toMatch(
      /Scene link copied \(\d+\.\d KB\)|The scene link \(\d+\.\d KB\) is in the address bar/,
    );
    const link = page.url();
    expect(link).toMatch(/#s=h1\.[A-Za-z0-9_-]+$/);
    const text = await page.evaluate(() => window.__hedgehogScene!.link());
    const titles = await page.$$eval('#scene-designs .scene-design-name', (els) =>
      els.map((e) => [e.textContent, e.getAttribute('title')]),
    );
    expect(titles[0][1]).toBe('1 edits');

    // A fresh page (its own storage: nothing autosaved) opens the link: the same scene.
    const fresh = await openEditor(browser(), link);
    await simulated(fresh.page, 14);
    const opened = await state(fresh.page);
    expect(opened.active).toBe(true);
    expect(opened.designs).toBe(2);
    expect(opened.count).toBe(14);
    expect(opened.emitter).toEqual(made.emitter);
    expect(opened.step).toBe('opened link');
    expect(
      await fresh.page.$$eval('#scene-designs .scene-design-name', (els) =>
        els.map((e) => [e.textContent, e.getAttribute('title')]),
      ),
    ).toEqual(titles);
    // Its link is the same link: settings, designs and histories all came through.
    expect(await fresh.page.evaluate(() => window.__hedgehogScene!.link())).toBe(text);
    expect(fresh.errors).toEqual([]);
    expect(errors).toEqual([]);
    await fresh.page.close();
    await page.close();
  });
});

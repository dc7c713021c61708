// A typed parameter is an undoable step, as an animator meets it: the drop height typed in the
// parameters panel changes the fall, is one line of the history list ("drop height … → 5 m"),
// ctrl+Z gives back the old value and the old fall, and a link made now carries the change.
import { describe, expect, it } from 'vitest';
import { decodeLink } from '../../web/share/link.js';
import { openEditor, screenshot, settle } from './harness.js';
import { sharedChromium } from './helpers.js';

const { browser, url } = sharedChromium();

/** y of the first frame of the fall shown (frames: t, px, py, pz, …). */
const startHeight = (frames: number[]) => frames[2];

describe('the parameters panel', () => {
  it('a typed drop height is one undoable step, listed in words and carried by the link', async () => {
    const { page, errors } = await openEditor(browser(), url());
    await page.evaluate(() => window.__hedgehog!.pause());
    const input = page.locator('#param-dropHeight-0');
    const oldValue = await input.inputValue();
    const before = await page.evaluate(() => window.__hedgehog!.trajectory());
    expect(Number(oldValue)).toBeCloseTo(startHeight(before.frames), 3);

    // Typed key by key: previews on the way, one entry when Enter is pressed.
    await input.click();
    await input.fill('');
    await input.pressSequentially('5', { delay: 30 });
    await input.press('Enter');
    await settle(page);
    const after = await page.evaluate(() => window.__hedgehog!.trajectory());
    expect(startHeight(after.frames)).toBeCloseTo(5, 9);
    const history = await page.evaluate(() => window.__hedgehog!.history());
    expect(history.cursor).toBe(1);
    expect(history.entries).toEqual([
      {
        op: 'params',
        set: { 'initial.position': [0, 5, 0] },
        from: { 'initial.position': [0, startHeight(before.frames), 0] },
      },
    ]);
    const line = await page.locator('#history li.current').innerText();
    expect(line).toContain(`drop height ${+Number(oldValue).toPrecision(4)} → 5 m`);
    await screenshot(page, 'parameters-01-typed-height');

    // The link made now holds the change (and its undo history).
    await page.click('#copy-link');
    await page.waitForFunction(() => location.hash.startsWith('#d=h1.'));
    const decoded = decodeLink(page.url());
    if (!decoded.ok) throw new Error(decoded.message);
    expect(decoded.content.design.initial.position).toEqual([0, 5, 0]);
    expect(decoded.content.design.history).toEqual(history.entries);

    // ctrl+Z (outside the input) gives back the old value and the old fall.
    await page.evaluate(() => (document.activeElement as HTMLElement | null)?.blur());
    await page.keyboard.press('Control+z');
    await settle(page);
    expect(await input.inputValue()).toBe(oldValue);
    const undone = await page.evaluate(() => window.__hedgehog!.trajectory());
    expect(undone.frames).toEqual(before.frames);
    expect((await page.evaluate(() => window.__hedgehog!.history())).cursor).toBe(0);

    // An absurd value is refused with the table's range; the design keeps the old one.
    await input.fill('1e9');
    await input.press('Enter');
    await settle(page);
    expect(await page.evaluate(() => window.__hedgehog!.message())).toContain('out of range');
    expect((await page.evaluate(() => window.__hedgehog!.history())).entries).toHaveLength(1);
    expect(await input.inputValue()).toBe(oldValue);
    expect(errors).toEqual([]);
  });
});

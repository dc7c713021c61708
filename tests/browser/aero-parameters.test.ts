// The terms beyond OmniAD and the gusts in the parameters panel, as an animator meets them:
// added mass switched off is one history entry ("added mass on → off") that changes the fall
// and is undone; a gust intensity typed is one entry ("gust intensity σh 0 → 0.8 m/s") that
// changes the fall and the numbers under the preview; a rotational-lift scale reads
// "×1 → ×1.5"; off → on gives the mesh's estimate back; an invalid gust band, a seed of 1.5
// and a scale beyond the table are refused with a message and change nothing.
import type { Page } from 'playwright-core';
import { describe, expect, it } from 'vitest';
import { openEditor, screenshot, settle } from './harness.js';
import { sharedChromium } from './helpers.js';

const { browser, url } = sharedChromium();

const trajectory = (page: Page) => page.evaluate(() => window.__hedgehog!.trajectory());
const history = (page: Page) => page.evaluate(() => window.__hedgehog!.history());
const message = (page: Page) => page.evaluate(() => window.__hedgehog!.message());
const currentLine = (page: Page) => page.locator('#history li.current').innerText();

async function typeValue(page: Page, id: string, value: string): Promise<void> {
  const input = page.locator(`#${id}`);
  await input.click();
  await input.fill(value);
  await input.press('Enter');
  await settle(page);
}

async function undo(page: Page): Promise<void> {
  await page.evaluate(() => (document.activeElement as HTMLElement | null)?.blur());
  await page.keyboard.press('Control+z');
  await settle(page);
}

/** Shows frame time `t` (s) of the fall in the preview. */
async function seek(page: Page, t: number): Promise<void> {
  await page.evaluate((time) => {
    const scrub = document.getElementById('scrub') as HTMLInputElement;
    scrub.value = String(time);
    scrub.dispatchEvent(new Event('input'));
  }, t);
  await settle(page);
}

describe('added mass, rotational lift and gusts in the parameters panel', () => {
  it('are history entries in words that change the fall; bad values change nothing', async () => {
    const { page, errors } = await openEditor(browser(), url());
    await page.evaluate(() => window.__hedgehog!.pause());
    const toggle = page.locator('#param-addedMass-on');
    const scale = page.locator('#param-addedMass-scale');
    expect(await toggle.isChecked()).toBe(true);
    expect(await scale.inputValue()).toBe('1');
    expect(await page.locator('#param-rotationalLift-scale').inputValue()).toBe('1');
    const before = await trajectory(page);
    const stats = await page.locator('#stats-readout').innerText();
    await screenshot(page, 'aero-01-panel');

    // Added mass off: one entry, the tensors to zero (from: the mesh's estimate), a new fall.
    await toggle.click();
    await settle(page);
    let h = await history(page);
    expect(h.cursor).toBe(1);
    const off = h.entries[0] as {
      set: Record<string, number[][]>;
      from: Record<string, number[][]>;
    };
    expect(off.set['body.addedMass.translational'].flat().every((x) => x === 0)).toBe(true);
    expect(off.from['body.addedMass.translational'].flat().some((x) => x !== 0)).toBe(true);
    expect(await currentLine(page)).toContain('added mass on → off');
    expect(await scale.isDisabled()).toBe(true);
    const withoutAddedMass = await trajectory(page);
    expect(withoutAddedMass.frames).not.toEqual(before.frames);

    // Undone: the estimate and the very same fall are back.
    await undo(page);
    expect((await history(page)).cursor).toBe(0);
    expect(await toggle.isChecked()).toBe(true);
    expect((await trajectory(page)).frames).toEqual(before.frames);

    // Off, then on again: the mesh's estimate comes back exactly.
    await toggle.click();
    await settle(page);
    await toggle.click();
    await settle(page);
    h = await history(page);
    expect(h.entries).toHaveLength(2);
    expect(await currentLine(page)).toContain('added mass off → on');
    expect((await trajectory(page)).frames).toEqual(before.frames);
    await undo(page);
    await undo(page);

    // A gust intensity: one entry, in words; the fall and its numbers change.
    await typeValue(page, 'param-gustIntensity-0', '0.8');
    h = await history(page);
    expect(h.entries).toEqual([
      {
        op: 'params',
        set: { 'air.gust.intensity': [0.8, 0] },
        from: { 'air.gust.intensity': [0, 0] },
      },
    ]);
    expect(await currentLine(page)).toContain('gust intensity σh 0 → 0.8 m/s');
    const gusty = await trajectory(page);
    expect(gusty.frames).not.toEqual(before.frames);
    expect(await page.locator('#stats-readout').innerText()).not.toBe(stats);

    // A rotational-lift scale reads as a factor of the estimate.
    await typeValue(page, 'param-rotationalLift-scale', '1.5');
    expect(await currentLine(page)).toContain('rotational lift ×1 → ×1.5');
    expect(await page.locator('#param-rotationalLift-scale').inputValue()).toBe('1.5');
    const entries = (await history(page)).entries;
    expect(entries).toHaveLength(2);
    const accepted = await trajectory(page);

    // Refused: a band with low ≥ high, a seed of 1.5, a scale beyond the table.
    const band = page.locator('#param-gustBand-0');
    const lo = await band.inputValue();
    await typeValue(page, 'param-gustBand-0', '3');
    expect(await message(page)).toContain('air.gust.band');
    expect(await message(page)).toContain('0 < low < high');
    expect(await band.inputValue()).toBe(lo);
    await typeValue(page, 'param-gustSeed-0', '1.5');
    expect(await message(page)).toContain('air.gust.seed');
    expect(await page.locator('#param-gustSeed-0').inputValue()).toBe('0');
    await typeValue(page, 'param-rotationalLift-scale', '1e9');
    expect(await message(page)).toMatch(
      /rotational lift scale: 1000000000 is out of range, must be in \[0, /,
    );
    expect(await page.locator('#param-rotationalLift-scale').inputValue()).toBe('1.5');
    expect((await history(page)).entries).toEqual(entries);
    expect((await trajectory(page)).frames).toEqual(accepted.frames);
    await screenshot(page, 'aero-02-refused-band');

    // A steady wind with the gusts: the indicator at two moments of the fall.
    await typeValue(page, 'param-wind-0', '1.5');
    await typeValue(page, 'param-gustIntensity-1', '0.5');
    expect(await currentLine(page)).toContain('gust intensity σv 0 → 0.5 m/s');
    await seek(page, 0.5);
    await screenshot(page, 'aero-03-gusts-t0.5');
    await seek(page, 1.5);
    await screenshot(page, 'aero-04-gusts-t1.5');
    expect(errors).toEqual([]);
  });
});

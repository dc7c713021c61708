// Every preset of the menu opens in the editor: both hedgehogs and the fall are drawn, no
// message, no console error; a screenshot of each is kept.
import type { Browser, Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, inject, it } from 'vitest';
import { PRESET_NAMES } from '../../web/engine/preset-library.js';
import { launchChromium, openEditor, screenshot, settle } from './harness.js';

let browser: Browser;
let page: Page;
let errors: string[];

beforeAll(async () => {
  browser = await launchChromium();
  ({ page, errors } = await openEditor(browser, inject('editorUrl')));
});

afterAll(async () => {
  await browser?.close();
});

describe.each(PRESET_NAMES)('preset %s', (name) => {
  it('opens, draws its hedgehogs and falls', async () => {
    await page.evaluate(() => document.getElementById('message-close')!.click());
    await page.selectOption('#preset', name);
    await settle(page);
    await page.evaluate(() => window.__hedgehog!.pause());
    await settle(page);
    expect(await page.evaluate(() => window.__hedgehog!.message())).toBe('');
    const trajectory = await page.evaluate(() => window.__hedgehog!.trajectory());
    expect(trajectory.frameCount).toBeGreaterThan(10);
    expect(trajectory.end).not.toBe('diverged');
    // An undrawn view reads 0. The preview frames the whole fall: framed around the sphere's
    // 20 m drop, its ground, trail and body cover about 2% of the view (1.99% measured once).
    const least = { force: 0.02, torque: 0.02, preview: 0.01 };
    for (const view of ['force', 'torque', 'preview'] as const) {
      const stats = await page.evaluate((v) => window.__hedgehog!.pixels(v), view);
      expect(stats.drawn / (stats.width * stats.height), `${view} drawn`).toBeGreaterThan(
        least[view],
      );
    }
    await screenshot(page, `preset-${name}`);
    expect(errors).toEqual([]);
  });
});

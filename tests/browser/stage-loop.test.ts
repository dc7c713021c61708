// The stage's one animation loop sleeps when nothing moves: with the fall paused and the views
// drawn it asks for no frames; playing wakes it and the playhead moves; an orbit of the
// preview (a view changed) is drawn although the fall stays paused, and the loop sleeps again.
import type { Browser, Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, inject, it } from 'vitest';
import { launchChromium, openEditor, settle } from './harness.js';

let browser: Browser;
let page: Page;
let errors: string[];

beforeAll(async () => {
  browser = await launchChromium();
  ({ page, errors } = await openEditor(browser, inject('editorUrl')));
  await settle(page);
});

afterAll(async () => {
  await browser?.close();
});

const asleep = () => page.waitForFunction(() => window.__hedgehog!.loopAsleep());

describe('the animation loop', () => {
  it('sleeps while paused, wakes to play and to draw a changed view', async () => {
    await page.evaluate(() => window.__hedgehog!.pause());
    await asleep();

    await page.evaluate(() => window.__hedgehog!.playFrom(0));
    expect(await page.evaluate(() => window.__hedgehog!.loopAsleep())).toBe(false);
    await page.waitForFunction(() => window.__hedgehog!.playhead() > 0.05);
    await page.evaluate(() => window.__hedgehog!.pause());
    await asleep();

    // An orbit of the preview: the view changes, the loop wakes and draws it (the canvas
    // shows the new view), then sleeps again.
    const box = (await page.locator('#preview-view').boundingBox())!;
    const before = await page.screenshot({ clip: box });
    await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
    await page.mouse.down();
    await page.mouse.move(box.x + box.width / 2 + 120, box.y + box.height / 2, { steps: 6 });
    await page.mouse.up();
    await asleep();
    const after = await page.screenshot({ clip: box });
    expect(after.equals(before)).toBe(false);
    expect(errors).toEqual([]);
  });
});

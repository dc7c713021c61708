// What the scene mode's browser tests share: its state through the test hook, waiting for a
// run of n objects to finish, and a mouse drag in small steps.
import type { Page } from 'playwright-core';
import { settle } from './harness.js';

export type SceneState =
  NonNullable<Window['__hedgehogScene']> extends { state(): infer S } ? S : never;

export const sceneState = (page: Page) =>
  page.evaluate(() => window.__hedgehogScene!.state()) as Promise<SceneState>;

/** Waits until the scene has been simulated with `objects` objects, the run over. */
export async function simulated(page: Page, objects: number): Promise<void> {
  await page.waitForFunction(
    (n) => {
      const s = window.__hedgehogScene!.state();
      return !s.running && s.objects === n;
    },
    objects,
    { timeout: 90_000 },
  );
  await settle(page);
}

/**
 * A mouse drag from `from` by (dx, dy) in 12 moves; `whileDown` runs with the button still
 * down (what the scene shows before the release).
 */
export async function dragFrom(
  page: Page,
  from: { x: number; y: number },
  dx: number,
  dy: number,
  whileDown?: () => Promise<void>,
): Promise<void> {
  await page.mouse.move(from.x, from.y);
  await page.mouse.down();
  for (let i = 1; i <= 12; i++)
    await page.mouse.move(from.x + (dx * i) / 12, from.y + (dy * i) / 12);
  await whileDown?.();
  await page.mouse.up();
}

// What the scene mode's browser tests share: its state through the test hook, waiting for a
// run of n objects to finish, its autosave, and a mouse drag in small steps.
import type { Page } from 'playwright-core';
import { expect } from 'vitest';
import type { SceneLinkContent } from '../../web/share/scene-link.js';
import { decodeSceneLink } from '../../web/share/scene-link.js';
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

/** The scene mode's autosave (web/scene-mode/scene-mode.ts SCENE_AUTOSAVE_KEY). */
const SCENE_AUTOSAVE_KEY = 'hedgehog.scene.v1';

/** Waits until the autosaved scene (a scene link in localStorage) is one `holds` accepts. */
export async function waitForSceneAutosave(
  page: Page,
  holds: (scene: SceneLinkContent) => boolean,
): Promise<void> {
  const saved = async () => {
    const raw = await page.evaluate((key) => localStorage.getItem(key), SCENE_AUTOSAVE_KEY);
    const scene = raw === null ? null : decodeSceneLink(raw);
    return scene !== null && scene.ok && holds(scene.content);
  };
  await expect.poll(saved, { timeout: 30_000, interval: 50 }).toBe(true);
}

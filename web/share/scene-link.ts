// Scene share links: `#s=h1.<base64url(deflate-raw(JSON))>`, the scene's settings and each of
// its designs as its own design link (link.ts: its history, its origin named by preset
// where it is today's preset's), so a link holds what the designs' edits were rather than
// their coefficients. Untrusted text in: never throws (a message instead), sizes bounded, the
// settings checked as the scene reader checks them (key paths), each design link decoded by
// decodeLink when the designs are restored (in a worker, which replays their histories).
import { InputError } from '../design/errors.js';
import { isJsonObject } from '../design/readers.js';
import type { SceneFile } from '../scene/scene-document.js';
import { parseScene } from '../scene/validate.js';
import type { PresetOrigin } from '../design/presets.js';
import { encodeLink, linkFromFragment, linkUrl, packLink, unpackLink } from './link.js';

/** The URL fragment key: `#s=h1.…`. */
export const SCENE_FRAGMENT_KEY = 's';

/** What a scene link holds: the settings (designs still as design links) and the designs. */
export interface SceneLinkContent {
  /** The scene file without its designs. */
  settings: Omit<SceneFile, 'designs'>;
  designs: { link: string; weight: number; material?: 'thin' | 'solid' }[];
}

export type SceneLinkResult =
  { ok: true; content: SceneLinkContent } | { ok: false; message: string };

/**
 * The link text (`h1.…`) of a scene; `presetOrigins[j]`: design j's origin is today's preset
 * (link.ts PresetOrigin), or null.
 */
export function encodeSceneLink(
  file: SceneFile,
  presetOrigins: readonly (PresetOrigin | null)[] = [],
): string {
  const { designs, ...settings } = file;
  const payload = {
    scene: settings,
    designs: designs.map((d, j) => ({
      link: encodeLink(d.design, { presetOrigin: presetOrigins[j] ?? undefined }),
      weight: d.weight,
      ...(d.material ? { material: d.material } : {}),
    })),
  };
  return packLink(payload);
}

/** `base` with the scene link in its fragment: `…#s=h1.…`. */
export function sceneLinkUrl(base: string, link: string): string {
  return linkUrl(base, link, SCENE_FRAGMENT_KEY);
}

/** The scene link in a URL fragment (`#s=h1.…`), or null. */
export function sceneLinkFromFragment(fragment: string): string | null {
  return linkFromFragment(fragment, SCENE_FRAGMENT_KEY);
}

/** What a scene link holds, or why it cannot be opened. */
export function decodeSceneLink(input: unknown): SceneLinkResult {
  try {
    return { ok: true, content: decodeOrThrow(input) };
  } catch (error) {
    const reason = error instanceof InputError ? error.message : 'the link is corrupt';
    return { ok: false, message: `This scene link cannot be opened: ${reason}.` };
  }
}

function decodeOrThrow(input: unknown): SceneLinkContent {
  const payload = unpackLink(input, SCENE_FRAGMENT_KEY, 'scene');
  if (!isJsonObject(payload) || !isJsonObject(payload.scene) || !Array.isArray(payload.designs)) {
    throw new InputError('it holds no scene');
  }
  const designs = payload.designs.map((d: unknown, j) => {
    if (!isJsonObject(d) || typeof d.link !== 'string') {
      throw InputError.at(`designs[${j}]`, 'expected a design link');
    }
    return { link: d.link, weight: d.weight, material: d.material };
  });
  if (designs.length === 0) throw InputError.at('designs', 'expected at least one design');
  const settings = payload.scene as Record<string, unknown>;
  if (typeof settings.name === 'string' && /[<>\p{Cc}]/u.test(settings.name)) {
    throw InputError.at('name', 'markup or control characters');
  }
  // The settings as the scene reader takes them (each design checked once restored).
  const { scene } = parseScene({
    ...settings,
    designs: designs.map((d) => ({ design: {}, weight: d.weight, material: d.material })),
  });
  // contact and set are left to the scene file for now: the editor's scene (scene-document.ts)
  // does not carry them yet, so a link opens with the reader's defaults (settling, no set).
  const { designs: checked, ...read } = scene;
  const rest: Omit<typeof read, 'contact' | 'set'> & Partial<typeof read> = { ...read };
  delete rest.contact;
  delete rest.set;
  return {
    settings: { ...rest, format: 'hedgehog-scene', version: 1 },
    designs: designs.map((d, j) => ({
      link: d.link,
      weight: checked[j].weight,
      ...(checked[j].material ? { material: checked[j].material } : {}),
    })),
  };
}

// The messages between the editor and its scene workers (scene-worker.ts): each request an id
// and a type, each reply the same id. Plain data: the prepared scene crosses as it is, each
// object's frames as a transferred buffer.
import type { Design } from '../design/types.js';
import type { ObjectFall, PreparedScene } from '../scene/run.js';
import type { SceneFile } from '../scene/scene-document.js';

export interface SceneCalls {
  /** Reads the scene file (its designs opened, histories replayed), draws its objects. */
  prepare: { args: { file: SceneFile }; result: PreparedScene };
  /** Keeps a scene another worker prepared, to run its objects. */
  load: { args: { prepared: PreparedScene }; result: null };
  /** One object's fall (its frames in the core's packed layout). */
  run: { args: { index: number }; result: ObjectFall };
  /** A preset's design (history empty), to add to the scene. */
  preset: { args: { name: string }; result: Design };
  /** The designs a scene link holds, each restored with its history (share/scene-link.ts). */
  openLinks: { args: { links: string[] }; result: Design[] };
  /** The preset-origin fingerprints of designs whose origin is today's preset's (null: none). */
  presetOrigins: {
    args: { designs: Design[] };
    result: ({ name: string; fingerprint: string } | null)[];
  };
}

export type SceneCallType = keyof SceneCalls;

export type SceneRequest = {
  [K in SceneCallType]: { id: number; type: K } & SceneCalls[K]['args'];
}[SceneCallType];

export type SceneReply =
  | { id: number; ok: true; result: unknown }
  | { id: number; ok: false; error: { name: string; message: string } };

export type SceneWorkerMessage = SceneReply | { type: 'ready'; ok: boolean; error?: string };

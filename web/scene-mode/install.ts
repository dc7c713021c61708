// The scene mode put into the editor (start-editor.ts calls this once the first design is
// open), with the tests' window on it in the test build (window.__hedgehogScene).
import type { EditorHost } from '../host/editor-host.js';
import { SceneMode } from './scene-mode.js';

export interface SceneTestHook {
  state(): {
    active: boolean;
    designs: number;
    count: number;
    emitter: unknown;
    running: boolean;
    objects: number;
    drawCalls: number;
    playing: boolean;
    time: number;
    selected: number | null;
    undo: boolean;
    lastRunMs: number;
    runs: number;
    /** The last scene history step's words. */
    step: string;
    /** The scene history's cursor: the steps kept before it (0: the starting scene). */
    cursor: number;
    status: string;
  };
  handleScreen(name: 'centre' | 'size'): { x: number; y: number };
  objectScreen(i: number): { x: number; y: number } | null;
  measurePlayFps(frames: number): number;
  pause(): void;
  seek(t: number): void;
  link(): Promise<string>;
  camera(): { position: number[]; target: number[] };
  /** Puts the camera at `position` looking at `target` (the README's picture). */
  aim(position: number[], target: number[]): void;
}

declare global {
  interface Window {
    __hedgehogScene?: SceneTestHook;
  }
}

export function installSceneMode(host: EditorHost): SceneMode {
  const mode = new SceneMode(host);
  if (__HEDGEHOG_TEST_HOOKS__) {
    const page = (p: { x: number; y: number } | null) => {
      if (!p) return null;
      const r = mode.view.container.getBoundingClientRect();
      return { x: p.x + r.left, y: p.y + r.top };
    };
    window.__hedgehogScene = {
      state: () => ({
        active: mode.active,
        designs: mode.doc.committed.designs.length,
        count: mode.doc.committed.count,
        emitter: structuredClone(mode.doc.committed.emitter),
        running: mode.running,
        objects: mode.run?.objects.length ?? 0,
        drawCalls: mode.view.bodyDrawCalls,
        playing: mode.playback.playing,
        time: mode.playback.time,
        selected: mode.selected,
        undo: mode.doc.canUndo,
        lastRunMs: mode.lastRunMs,
        runs: mode.runs,
        step: mode.doc.history().labels[mode.doc.history().cursor],
        cursor: mode.doc.history().cursor,
        status: document.getElementById('scene-status')?.textContent ?? '',
      }),
      handleScreen: (name) => page(mode.view.handleScreen(name))!,
      objectScreen: (i) => page(mode.view.objectScreen(i)),
      measurePlayFps: (frames) => mode.measurePlayFps(frames),
      pause: () => {
        mode.playback.playing = false;
      },
      seek: (t) => mode.playback.seek(t),
      link: () => mode.linkText(),
      aim: (position, target) => {
        mode.view.view.camera.position.fromArray(position);
        mode.view.controls.target.fromArray(target);
        mode.view.controls.update();
      },
      camera: () => ({
        position: mode.view.view.camera.position.toArray(),
        target: mode.view.controls.target.toArray(),
      }),
    };
  }
  void mode.start();
  return mode;
}

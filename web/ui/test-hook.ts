// A small window on the editor for the browser tests (window.__hedgehog): the arrows, the
// fall, the history, screen positions of samples and pixel counts of each view, and the
// calls that break the worker on purpose. Only in the test build (__HEDGEHOG_TEST_HOOKS__).
import type { FieldName, HistoryEntry } from '../design/types.js';
import type { App } from './app.js';

export interface TestHook {
  ready: boolean;
  busy(): number;
  revision(): number;
  arrows(field: FieldName): number[];
  trajectory(): { frameCount: number; end: string; frames: number[] };
  history(): { entries: unknown[]; cursor: number };
  lastCommitted(): unknown;
  selection(field: FieldName): { indices: number[]; weights: number[] };
  screenOf(field: FieldName, index: number): { x: number; y: number; front: boolean };
  footprintAt(field: FieldName, x: number, y: number): { indices: number[]; weights: number[] };
  pixels(view: FieldName | 'preview'): {
    width: number;
    height: number;
    drawn: number;
    colours: number;
  };
  message(): string;
  playing(): boolean;
  pause(): void;
  /** Plays the fall from `time` (s). */
  playFrom(time: number): void;
  /** The playhead, s. */
  playhead(): number;
  /** Whether the stage's animation loop sleeps (nothing moves, no view waits for a draw). */
  loopAsleep(): boolean;
  /** Stops the worker as a crash would; the app restarts it. */
  killWorker(): void;
  restarts(): number;
  /** Makes the worker spin for ever (a hang); with `timeoutMs`, the watchdog's limit first. */
  hangWorker(timeoutMs?: number): void;
  /** The mirror option, the body's mirror plane and the mirror image of every sample. */
  mirror(): boolean;
  setMirror(on: boolean): void;
  symmetry(): { normal: number[]; error: number; name: string; map: number[] } | null;
  /** ms of each stroke preview from the pointer event to its arrows and fall applied. */
  roundTrips(): number[];
  /** ms from the page's time origin to the first frame with every view drawn (null: not yet). */
  startupMs(): number | null;
  /** Commits an edit as a finished stroke would (to check how a refused edit is shown). */
  commit(entry: unknown): void;
}

declare global {
  interface Window {
    __hedgehog?: TestHook;
  }
}

export function installTestHook(app: App): TestHook {
  const hook: TestHook = {
    ready: false,
    busy: () => (app.client.alive ? app.client.busy : 1),
    revision: () => app.snapshot?.revision ?? 0,
    arrows: (field) => Array.from(app.snapshot?.arrows[field] ?? []),
    trajectory: () => {
      const t = app.snapshot?.trajectory;
      return {
        frameCount: t?.frameCount ?? 0,
        end: t?.end ?? '',
        frames: Array.from(t?.frames ?? []),
      };
    },
    history: () => structuredClone(app.snapshot?.history ?? { entries: [], cursor: 0 }),
    lastCommitted: () => structuredClone(app.lastCommitted),
    selection: (field) => app.panels[field].selection.toEntry(),
    screenOf: (field, index) => app.panels[field].screenOf(index),
    footprintAt: (field, x, y) => {
      const rect = app.panels[field].view.container.getBoundingClientRect();
      return app.panels[field].footprintAt({ x: x - rect.left, y: y - rect.top });
    },
    pixels: (view) =>
      app.stage.pixelStats(view === 'preview' ? app.preview.view : app.panels[view].view),
    message: () => app.messages.current,
    playing: () => app.playback.playing,
    pause: () => {
      app.playback.playing = false;
    },
    playFrom: (time) => {
      app.playback.seek(time);
      app.playback.playing = true;
    },
    playhead: () => app.playback.time,
    loopAsleep: () => app.stage.asleep,
    commit: (entry) => app.commitEdit(entry as HistoryEntry),
    killWorker: () => app.client.kill('killed by a test'),
    restarts: () => app.restarts,
    hangWorker: (timeoutMs) => {
      if (timeoutMs !== undefined) app.client.hangTimeoutMs = timeoutMs;
      app.client.call('hang', {}).catch(() => undefined);
    },
    mirror: () => app.mirror,
    setMirror: (on) => app.setMirror(on),
    symmetry: () => app.symmetryView(),
    roundTrips: () =>
      performance.getEntriesByName('hedgehog:edit-roundtrip').map((e) => e.duration),
    startupMs: () => app.startupMs,
  };
  window.__hedgehog = hook;
  return hook;
}

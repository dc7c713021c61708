// The tests' window on the explore views (window.__hedgehogExplore; start-editor.ts installs
// it in the test build only).
import { Vector3 } from 'three';
import type { Explore } from './explore.js';
import type { PathRow } from './path-sketch.js';
import type { FollowAnswer } from './solve-protocol.js';
import type { LastLand } from './steering.js';

/** The tests' window on these views (test build only). */
export interface ExploreHook {
  setVariations(on: boolean): void;
  ensemble(): {
    count: number;
    landings: ({ x: number; z: number; t: number } | null)[];
    radius_50: number | null;
    radius_90: number | null;
    ms: number;
    starts: unknown[];
  } | null;
  busy(): number;
  landingOnScreen(i: number): { x: number; y: number } | null;
  highlighted(): number;
  plotPixels(quantity: string): { width: number; height: number; current: number; band: number };
  lastLand(): LastLand | null;
  /** CSS px of the page of a world point in the preview. */
  screenOf(x: number, y: number, z: number): { x: number; y: number };
  lastFollow(): Omit<FollowAnswer, 't' | 'position'> | null;
  /** Whether "Draw path" is on, and the points of the target path drawn in the preview. */
  drawArmed(): boolean;
  pathPoints(): number;
  /** The rows of the last drawn path handed to the follow solve. */
  lastSketch(): PathRow[] | null;
  /** The preview camera's position (an orbit moves it). */
  cameraPosition(): [number, number, number];
}

declare global {
  interface Window {
    __hedgehogExplore?: ExploreHook;
  }
}

export function installExploreHook(explore: Explore): void {
  window.__hedgehogExplore = {
    setVariations: (on) => explore.setVariations(on),
    ensemble: () => {
      const a = explore.variations.ensemble?.answer;
      return a
        ? {
            count: a.count,
            landings: a.landings,
            radius_50: a.spread.radius_50,
            radius_90: a.spread.radius_90,
            ms: a.ms,
            starts: a.starts,
          }
        : null;
    },
    busy: () => explore.solver.busy,
    landingOnScreen: (i) => explore.overlay.landingOnScreen(i),
    highlighted: () => explore.overlay.highlighted,
    plotPixels: (quantity) => {
      const canvas = explore.plots.canvasOf(quantity as never);
      if (!canvas) return { width: 0, height: 0, current: 0, band: 0 };
      const ctx = canvas.getContext('2d') as CanvasRenderingContext2D;
      const { data } = ctx.getImageData(0, 0, canvas.width, canvas.height);
      let current = 0;
      let band = 0;
      for (let i = 0; i < data.length; i += 4) {
        const [r, g, b, a] = [data[i], data[i + 1], data[i + 2], data[i + 3]];
        if (a > 0 && r > 150 && g < 110 && b < 90) current++;
        else if (a > 0 && b > r + 25 && b > 60) band++;
      }
      return { width: canvas.width, height: canvas.height, current, band };
    },
    lastLand: () => explore.steering.lastLand,
    screenOf: (x, y, z) => {
      const view = explore.overlay.viewOf();
      const r = view.container.getBoundingClientRect();
      const s = view.toScreen(new Vector3(x, y, z));
      return { x: r.left + s.x, y: r.top + s.y };
    },
    lastFollow: () => {
      const f = explore.steering.lastFollow;
      if (!f) return null;
      return {
        rmsBefore: f.rmsBefore,
        rmsAfter: f.rmsAfter,
        evaluations: f.evaluations,
        entries: f.entries,
        ms: f.ms,
      };
    },
    drawArmed: () => explore.isDrawArmed,
    pathPoints: () => explore.marks.pathPoints,
    lastSketch: () => explore.drawing.lastSketch,
    cameraPosition: () => {
      const p = explore.overlay.viewOf().camera.position;
      return [p.x, p.y, p.z];
    },
  };
}

// The editing tools: each turns a drag (from the press to the pointer now) into the
// parameters of one edit of model.md, so that a whole stroke is one history entry.
import * as THREE from 'three';
import type { EditOp, FieldEdit, FieldName, Vec3 } from '../design/types.js';
import type { ScreenPoint } from './brush.js';
import type { WeightedIndices } from './selection.js';

export type ToolName = EditOp;

/** What a tool knows of its stroke. */
export interface StrokeContext {
  field: FieldName;
  targets: WeightedIndices;
  start: ScreenPoint;
  /** The camera's orientation at the press (its axes in the body frame). */
  cameraQuaternion: THREE.Quaternion;
  /** Weighted mean length of the targeted arrows at the press. */
  meanMagnitude: number;
  /** The unit direction (body frame) of the sphere point under a screen point. */
  directionAt(point: ScreenPoint): THREE.Vector3;
}

export type EditParams = Pick<
  FieldEdit,
  'op' | 'factor' | 'axis' | 'angle' | 'vector' | 'strength'
>;

export interface Tool {
  name: ToolName;
  label: string;
  key: string;
  tooltip: string;
  /** Whether a click without a drag is already an edit. */
  clickEdits: boolean;
  /** The edit for the pointer at `now`, or null while the drag is too small to mean one. */
  params(context: StrokeContext, now: ScreenPoint): EditParams | null;
}

/** Pixels of vertical drag that double (or halve) the arrows. */
const PIXELS_PER_DOUBLING = 100;
/** Degrees of rotation per pixel of drag. */
const DEGREES_PER_PIXEL = 0.6;

const scale: Tool = {
  name: 'scale',
  label: 'Scale',
  key: 's',
  tooltip: 'Scale (S): drag up to lengthen the brushed arrows, down to shorten them',
  clickEdits: false,
  params(c, now) {
    const dy = c.start.y - now.y;
    if (Math.abs(dy) < 1) return null;
    return { op: 'scale', factor: round(2 ** (dy / PIXELS_PER_DOUBLING), 1e6) };
  },
};

const rotate: Tool = {
  name: 'rotate',
  label: 'Rotate',
  key: 'r',
  tooltip: 'Rotate (R): drag to turn the brushed arrows like a trackball',
  clickEdits: false,
  params(c, now) {
    const dx = now.x - c.start.x;
    const dy = now.y - c.start.y;
    const length = Math.hypot(dx, dy);
    if (length < 1) return null;
    // Screen right is camera +x, screen down is camera −y: a drag turns the front of the
    // sphere toward it, about the camera axis (dy, dx, 0) / |d|.
    const axis = new THREE.Vector3(dy / length, dx / length, 0).applyQuaternion(c.cameraQuaternion);
    return {
      op: 'rotate',
      axis: unit(axis),
      angle: round((length * DEGREES_PER_PIXEL * Math.PI) / 180, 1e9),
    };
  },
};

const setDirection: Tool = {
  name: 'set',
  label: 'Direction',
  key: 'd',
  tooltip: 'Set direction (D): drag toward where the brushed arrows should point',
  clickEdits: false,
  params(c, now) {
    if (Math.hypot(now.x - c.start.x, now.y - c.start.y) < 2) return null;
    const d = c.directionAt(now).multiplyScalar(c.meanMagnitude);
    return { op: 'set', vector: [d.x, d.y, d.z].map((v) => round(v, 1e12)) as Vec3 };
  },
};

const smooth: Tool = {
  name: 'smooth',
  label: 'Smooth',
  key: 'm',
  tooltip: 'Smooth (M): click or drag over arrows to blend them with their neighbours',
  clickEdits: true,
  params(c, now) {
    const drag = Math.hypot(now.x - c.start.x, now.y - c.start.y);
    return { op: 'smooth', strength: round(Math.min(1, 0.3 + drag / 150), 1e4) };
  },
};

const reset: Tool = {
  name: 'reset',
  label: 'Reset',
  key: 'x',
  tooltip: "Reset (X): click to bring the brushed arrows back to the preset's",
  clickEdits: true,
  params() {
    return { op: 'reset' };
  },
};

export const TOOLS: readonly Tool[] = [scale, rotate, setDirection, smooth, reset];

export function toolNamed(name: ToolName): Tool {
  return TOOLS.find((t) => t.name === name) ?? scale;
}

function round(value: number, precision: number): number {
  return Math.round(value * precision) / precision;
}

function unit(v: THREE.Vector3): Vec3 {
  v.normalize();
  return [v.x, v.y, v.z];
}

// Arrow colour by magnitude: a blue → teal → yellow ramp over [0, the panel's fixed scale],
// readable on a dark background, and the same ramp as a CSS gradient for the legend.
import * as THREE from 'three';

const STOPS: [number, string][] = [
  [0, '#3a4fd6'],
  [0.3, '#1f9bd8'],
  [0.55, '#22c4a6'],
  [0.8, '#9fe05a'],
  [1, '#fff06a'],
];

const stopColours = STOPS.map(([t, hex]) => [t, new THREE.Color(hex)] as const);

/** The colour of magnitude `t` in [0, 1] (clamped), written into `out`. */
export function rampColour(t: number, out: THREE.Color): THREE.Color {
  const x = Math.max(0, Math.min(1, t));
  for (let i = 1; i < stopColours.length; i++) {
    const [t1, c1] = stopColours[i];
    if (x <= t1) {
      const [t0, c0] = stopColours[i - 1];
      return out.copy(c0).lerp(c1, (x - t0) / (t1 - t0));
    }
  }
  return out.copy(stopColours[stopColours.length - 1][1]);
}

export function rampGradientCss(): string {
  return `linear-gradient(to right, ${STOPS.map(([t, c]) => `${c} ${t * 100}%`).join(', ')})`;
}

/** A magnitude with its unit, 3 significant digits, scientific where small. */
export function formatMagnitude(value: number, unit: string): string {
  if (value === 0) return `0 ${unit}`;
  const text = Math.abs(value) < 1e-2 ? value.toExponential(2) : value.toPrecision(3);
  return `${text} ${unit}`;
}

// The numbers under the preview: the current fall's motion statistics (design/stats.ts, the
// same function as `hedgehog stats`): descent speed, sideways travel, swings, tilt, spin and
// the regime, refreshed with every trajectory the worker sends (previews included).
import { motionStats } from '../design/stats.js';
import type { FlowKeys, MotionStats } from '../design/stats.js';
import type { Design } from '../design/types.js';
import { framesFromFlat } from '../design/trajectory.js';
import type { PackedTrajectory } from '../worker/protocol.js';

/** A length for reading: centimetres under a metre, metres above. */
function distance(m: number): string {
  return Math.abs(m) < 1 ? `${(m * 100).toFixed(1)} cm` : `${m.toFixed(2)} m`;
}

/** One readout item: its label, what it shows, and the tooltip saying what it measures. */
const ITEMS: { key: string; label: string; title: string; show: (s: MotionStats) => string }[] = [
  {
    key: 'descent',
    label: 'Descent',
    title: 'Mean descent speed: drop over duration',
    show: (s) => `${s.descent_speed.toFixed(2)} m/s`,
  },
  {
    key: 'sideways',
    label: 'Sideways',
    title: 'Largest horizontal distance from the start (path length in brackets)',
    show: (s) => `${distance(s.lateral_max)} (${distance(s.lateral_path)})`,
  },
  {
    key: 'swings',
    label: 'Swings',
    title: 'Reversals of the sideways motion after the first 0.2 s',
    show: (s) => String(s.swings),
  },
  {
    key: 'tilt',
    label: 'Tilt',
    title: "Largest angle between the body's y axis and the vertical",
    show: (s) => `${s.tilt_max.toFixed(0)}°`,
  },
  {
    key: 'spin',
    label: 'Spin',
    title: 'Mean spin about the vertical over the last half of the fall',
    show: (s) => `${s.spin_rate.toFixed(1)} rev/s`,
  },
  {
    key: 'regime',
    label: 'Regime',
    title: 'steady, flutter, tumble, autorotate or chaotic (docs/stats.md)',
    show: (s) => s.regime,
  },
  {
    key: 'reynolds',
    label: 'Re',
    title: 'Reynolds number of the fall: mean path speed × size / kinematic viscosity',
    show: (s) => (s.reynolds === null ? '–' : s.reynolds.toPrecision(2)),
  },
  {
    key: 'inertia',
    label: 'I*',
    title: "Dimensionless moment of inertia (a disk's πσ / 64ρd, Field et al. 1997)",
    show: (s) => (s.inertia_ratio === null ? '–' : s.inertia_ratio.toPrecision(2)),
  },
];

export class StatsReadout {
  readonly element: HTMLElement;
  private readonly values = new Map<string, HTMLElement>();
  /** Where the fall leaves the range the model was checked over (hidden inside it). */
  private readonly note: HTMLElement;
  /** The statistics shown last (null before the first trajectory). */
  stats: MotionStats | null = null;

  /** Placed right after `anchor` (the preview's playback bar). */
  constructor(anchor: HTMLElement) {
    this.element = document.createElement('dl');
    this.element.className = 'stats-readout';
    this.element.id = 'stats-readout';
    for (const item of ITEMS) {
      const wrap = document.createElement('div');
      wrap.title = item.title;
      const label = document.createElement('dt');
      label.textContent = item.label;
      const value = document.createElement('dd');
      value.dataset.key = item.key;
      value.textContent = '–';
      wrap.append(label, value);
      this.element.append(wrap);
      this.values.set(item.key, value);
    }
    this.note = document.createElement('p');
    this.note.className = 'stats-model-note';
    this.note.id = 'stats-model-note';
    this.note.hidden = true;
    anchor.after(this.element, this.note);
  }

  /**
   * Shows the statistics of a trajectory as the worker sends it, with the flow numbers of the
   * body and air that made it; a note where they leave the range the model was checked over.
   */
  update(trajectory: PackedTrajectory, keys: FlowKeys & Pick<Design, 'initial'>): void {
    const frames = framesFromFlat(trajectory.frames, trajectory.frameCount);
    const stats = motionStats({ end: trajectory.end, frames }, keys);
    this.stats = stats;
    for (const item of ITEMS) this.values.get(item.key)!.textContent = item.show(stats);
    this.element.dataset.regime = stats.regime;
    this.note.textContent = stats.model_note ?? '';
    this.note.hidden = stats.model_note === null;
  }
}

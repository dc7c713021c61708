// The scene card's selection: a clicked body's object number, its design, its size and
// release, and its motion statistics (design/stats.ts), with "Edit this design".
import { motionStats } from '../design/stats.js';
import { button, element } from '../dom/dom.js';
import type { SceneRun } from '../scene/run.js';

/** The card's content for object `object` of `run`, or its hint where none is selected. */
export function selectionCard(
  run: SceneRun | null,
  object: number | null,
  edit: (design: number) => void,
): (Node | string)[] {
  const o = object === null ? undefined : run?.objects[object];
  if (!o || !run) return [run ? 'Click a body to see its design and how it falls.' : ''];
  const design = run.prepared.scene.designs[o.draw.design].design;
  const stats = motionStats(o.trajectory, { initial: o.keys.initial });
  const rows: [string, string][] = [
    ['design', `${o.draw.design + 1} · ${design.name}`],
    ['size', `×${o.draw.size.toFixed(3)}`],
    ['released', `${o.draw.release.toFixed(2)} s`],
    ['descent', `${stats.descent_speed.toFixed(2)} m/s`],
    ['sideways', `${stats.lateral_max.toFixed(2)} m`],
    ['swings', String(stats.swings)],
    ['tilt max', `${stats.tilt_max.toFixed(0)}°`],
    ['spin', `${stats.spin_rate.toFixed(2)} rev/s`],
    ['regime', stats.regime],
    [
      'landed',
      stats.landing ? `(${stats.landing.x.toFixed(2)}, ${stats.landing.z.toFixed(2)}) m` : 'no',
    ],
  ];
  const dl = element('dl');
  for (const [k, v] of rows) {
    dl.append(element('dt', { textContent: k }), element('dd', { textContent: v }));
  }
  return [
    element('strong', { textContent: `Object #${o.draw.index}` }),
    dl,
    button('scene-edit-selected', 'Edit this design', '', () => edit(o.draw.design)),
  ];
}

// The explore bar under the preview (Variations, Land here with its time, Follow path…, Draw
// path, the status, progress and Cancel) and the Variations controls (the spread sliders, the
// seed, the gust seed box, the readout). Builds the elements and keeps the spread they set;
// what the buttons do is explore.ts's.
import { button, element, fileInput } from '../dom/dom.js';
import type { HostMessages } from '../host/editor-host.js';

export const ENSEMBLE_COUNT = 32;

const SPREAD_SLIDERS = [
  { key: 'tilt', label: 'Tilt', unit: '°', min: 0, max: 45, step: 0.5, value: 15 },
  { key: 'spin', label: 'Spin', unit: 'rad/s', min: 0, max: 5, step: 0.1, value: 1 },
  { key: 'throw', label: 'Throw', unit: 'm/s', min: 0, max: 2, step: 0.05, value: 0.3 },
] as const;

type SpreadKey = (typeof SPREAD_SLIDERS)[number]['key'];

/** The spread of the Variations' starts, as the controls set it. */
export type Spread = Record<SpreadKey, number> & { seed: number; gusts: boolean };

/** The bar's and the controls' elements explore.ts updates. */
export interface ExploreUi {
  variations: HTMLButtonElement;
  controls: HTMLDivElement;
  readout: HTMLSpanElement;
  land: HTMLButtonElement;
  draw: HTMLButtonElement;
  landTime: HTMLInputElement;
  status: HTMLSpanElement;
  progress: HTMLProgressElement;
  cancel: HTMLButtonElement;
  fileInput: HTMLInputElement;
}

export interface ToolbarActions {
  messages: HostMessages;
  /** A slider, the seed or the gust box changed the spread. */
  spreadChanged(): void;
  /** A target path CSV was picked. */
  followFile(file: File): void;
}

/**
 * Builds the bar and the controls after the preview's readout (or `container`) in `panel`.
 * `spread` is set by the controls as they change.
 */
export function buildExploreToolbar(
  panel: HTMLElement,
  container: HTMLElement,
  actions: ToolbarActions,
): { ui: ExploreUi; spread: Spread } {
  const spread: Spread = {
    ...(Object.fromEntries(SPREAD_SLIDERS.map((s) => [s.key, s.value])) as Record<
      SpreadKey,
      number
    >),
    seed: 1,
    gusts: true,
  };
  const bar = element('div', { className: 'explore-bar', id: 'explore-bar' });
  const variations = element('button', {
    id: 'variations-toggle',
    className: 'toggle',
    textContent: 'Variations',
    title: `Show ${ENSEMBLE_COUNT} falls from slightly different starts (hover one, click to adopt its start)`,
  });
  variations.setAttribute('aria-pressed', 'false');
  const land = element('button', {
    id: 'land-here',
    className: 'toggle',
    textContent: 'Land here',
    title:
      'Then click on the ground: the start (tilt, spin, throw, gust seed; never the release point) is changed so the fall lands there',
  });
  land.setAttribute('aria-pressed', 'false');
  const landTime = element('input', {
    id: 'land-time',
    type: 'number',
    min: '0.05',
    step: '0.1',
    placeholder: 'any',
    title: 'Optional: the time after release at which it should land (s, within 0.1 s)',
  });
  const follow = button(
    'follow-path',
    'Follow path…',
    'A target path as CSV (t,px,py,pz[,qx,qy,qz,qw]); or drop the file on the preview',
    () => input.click(),
  );
  const draw = element('button', {
    id: 'draw-path',
    className: 'toggle',
    textContent: 'Draw path',
    title:
      'Then drag down over the preview from where the fall starts: the path is drawn on the upright plane through the start facing you, timed by the current fall’s heights, and followed (Esc: stop)',
  });
  draw.setAttribute('aria-pressed', 'false');
  const status = element('span', { className: 'explore-status', id: 'explore-status' });
  const progress = element('progress', { id: 'explore-progress', max: 1, value: 0 });
  progress.hidden = true;
  const cancel = element('button', { id: 'explore-cancel', textContent: 'Cancel' });
  cancel.hidden = true;
  const input = fileInput('follow-path-input', '.csv,text/csv', ([file]) => {
    actions.followFile(file);
  });
  const at = element(
    'label',
    { className: 'explore-time', title: landTime.title },
    'at',
    landTime,
    's',
  );
  bar.append(variations, land, at, follow, draw, status, progress, cancel, input);

  const controls = element('div', { className: 'explore-variations', id: 'variations-controls' });
  controls.hidden = true;
  for (const s of SPREAD_SLIDERS) {
    const slider = element('input', {
      type: 'range',
      min: String(s.min),
      max: String(s.max),
      step: String(s.step),
      value: String(s.value),
    });
    slider.dataset.spread = s.key;
    const out = element('output', { textContent: `±${s.value} ${s.unit}` });
    slider.addEventListener('input', () => {
      spread[s.key] = Number(slider.value);
      out.textContent = `±${slider.value} ${s.unit}`;
      actions.spreadChanged();
    });
    controls.append(
      element(
        'label',
        { title: `Spread of the starts' ${s.label.toLowerCase()}` },
        s.label,
        slider,
        out,
      ),
    );
  }
  const seed = element('input', {
    type: 'number',
    min: '0',
    step: '1',
    value: '1',
    id: 'variations-seed',
    title: 'Another seed draws other starts',
  });
  seed.addEventListener('change', () => {
    const v = Number(seed.value);
    if (!Number.isInteger(v) || v < 0 || v >= 2 ** 32) {
      seed.value = String(spread.seed);
      actions.messages.error('The seed must be a whole number from 0 to 4294967295.');
      return;
    }
    spread.seed = v;
    actions.spreadChanged();
  });
  const gusts = element('input', { type: 'checkbox', checked: true, id: 'variations-gusts' });
  gusts.addEventListener('change', () => {
    spread.gusts = gusts.checked;
    actions.spreadChanged();
  });
  const seedLabel = element('label', { title: seed.title }, 'Seed', seed);
  const gustLabel = element(
    'label',
    { title: 'Each variation also gets its own gust seed (only where the design has gusts)' },
    gusts,
    'gust seed',
  );
  const readout = element('span', { className: 'explore-readout', id: 'variations-readout' });
  controls.append(seedLabel, gustLabel, readout);

  const playback = panel.querySelector('.stats-readout') ?? panel.querySelector('#playback');
  (playback ?? container).after(bar, controls);
  const ui = { variations, controls, readout, land, draw, landTime, status, progress, cancel };
  return { ui: { ...ui, fileInput: input }, spread };
}

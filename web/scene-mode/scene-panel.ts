// The scene's settings in the sidebar: the designs with their weights, the emitter, count,
// release window, seed, the variation sliders, wind and gusts, duration and fps. Each input
// carries the scene reader's limits (web/scene/validate.ts) and, when changed, asks for one
// scene change; a refused value is put back (the caller shows why).
import type { SceneFile } from '../scene/scene-document.js';
import { MAX_SCENE_COUNT } from '../scene/scene.js';
import { VARIATION_LIMITS } from '../scene/validate.js';
import { element as el, fileInput } from '../dom/dom.js';
import { DESIGN_COLOURS } from './scene-view.js';

/** A setting's key path in the scene file (`emitter.center.1`) and its new value. */
export type SettingChange = (
  path: string,
  value: unknown,
  label: string,
  preview?: boolean,
) => void;

export interface PanelActions {
  change: SettingChange;
  addCurrent(): void;
  addPreset(name: string): void;
  addFile(file: File): void;
  removeDesign(j: number): void;
  editDesign(j: number): void;
  simulate(): void;
  cancel(): void;
  undo(): void;
  redo(): void;
}

interface NumberField {
  path: string;
  label: string;
  min: number;
  max: number;
  step: number;
  unit?: string;
  slider?: boolean;
}

/** The value at a key path of the scene file. */
export function valueAtPath(file: SceneFile, path: string): unknown {
  let v: unknown = file;
  for (const key of path.split('.')) v = (v as Record<string, unknown> | undefined)?.[key];
  return v;
}

const POSITION = { min: -1e4, max: 1e4, step: 0.1, unit: 'm' };

const SETTINGS: { title: string; fields: NumberField[] }[] = [
  {
    title: 'Objects',
    fields: [
      { path: 'count', label: 'count', min: 1, max: MAX_SCENE_COUNT, step: 1 },
      { path: 'release.0', label: 'release from', min: 0, max: 1e6, step: 0.1, unit: 's' },
      { path: 'release.1', label: 'release to', min: 0, max: 1e6, step: 0.1, unit: 's' },
      { path: 'seed', label: 'seed', min: 0, max: 2 ** 32 - 1, step: 1 },
    ],
  },
  {
    title: 'Variation',
    fields: [
      {
        path: 'variation.tilt',
        label: 'tilt',
        min: 0,
        max: VARIATION_LIMITS.tilt,
        step: 1,
        unit: '°',
        slider: true,
      },
      {
        path: 'variation.yaw',
        label: 'yaw',
        min: 0,
        max: VARIATION_LIMITS.yaw,
        step: 1,
        unit: '°',
        slider: true,
      },
      {
        path: 'variation.spin',
        label: 'spin',
        min: 0,
        max: VARIATION_LIMITS.spin,
        step: 0.1,
        unit: 'rad/s',
        slider: true,
      },
      {
        path: 'variation.throw',
        label: 'throw',
        min: 0,
        max: VARIATION_LIMITS.throw,
        step: 0.05,
        unit: 'm/s',
        slider: true,
      },
      {
        path: 'variation.size',
        label: 'size ±',
        min: 0,
        max: VARIATION_LIMITS.size,
        step: 0.01,
        slider: true,
      },
    ],
  },
  {
    title: 'Air',
    fields: [
      { path: 'air.wind.0', label: 'wind x', min: -100, max: 100, step: 0.1, unit: 'm/s' },
      { path: 'air.wind.1', label: 'wind y', min: -100, max: 100, step: 0.1, unit: 'm/s' },
      { path: 'air.wind.2', label: 'wind z', min: -100, max: 100, step: 0.1, unit: 'm/s' },
      { path: 'air.gust.intensity.0', label: 'gusts σh', min: 0, max: 50, step: 0.05, unit: 'm/s' },
      { path: 'air.gust.intensity.1', label: 'gusts σv', min: 0, max: 50, step: 0.05, unit: 'm/s' },
      { path: 'air.gust.band.0', label: 'gust band from', min: 0, max: 50, step: 0.01, unit: 'Hz' },
      { path: 'air.gust.band.1', label: 'gust band to', min: 0, max: 50, step: 0.01, unit: 'Hz' },
      { path: 'air.gust.seed', label: 'gust seed', min: 0, max: 2 ** 32 - 1, step: 1 },
    ],
  },
  {
    title: 'Time',
    fields: [
      { path: 'duration', label: 'duration', min: 0.01, max: 600, step: 0.5, unit: 's' },
      { path: 'fps', label: 'fps', min: 1, max: 1000, step: 1 },
    ],
  },
];

const EMITTER_FIELDS: Record<'box' | 'disk' | 'point', NumberField[]> = {
  box: [
    { path: 'emitter.center.0', label: 'centre x', ...POSITION },
    { path: 'emitter.center.1', label: 'centre y', ...POSITION },
    { path: 'emitter.center.2', label: 'centre z', ...POSITION },
    { path: 'emitter.size.0', label: 'size x', min: 0, max: 1e4, step: 0.1, unit: 'm' },
    { path: 'emitter.size.1', label: 'size y', min: 0, max: 1e4, step: 0.1, unit: 'm' },
    { path: 'emitter.size.2', label: 'size z', min: 0, max: 1e4, step: 0.1, unit: 'm' },
  ],
  disk: [
    { path: 'emitter.center.0', label: 'centre x', ...POSITION },
    { path: 'emitter.center.1', label: 'centre y', ...POSITION },
    { path: 'emitter.center.2', label: 'centre z', ...POSITION },
    { path: 'emitter.radius', label: 'radius', min: 0, max: 1e4, step: 0.1, unit: 'm' },
  ],
  point: [
    { path: 'emitter.center.0', label: 'centre x', ...POSITION },
    { path: 'emitter.center.1', label: 'centre y', ...POSITION },
    { path: 'emitter.center.2', label: 'centre z', ...POSITION },
  ],
};

export class ScenePanel {
  readonly root: HTMLElement;
  private readonly designs: HTMLElement;
  private readonly emitter: HTMLElement;
  private readonly inputs = new Map<string, HTMLInputElement[]>();
  private readonly shape: HTMLSelectElement;
  private readonly horizontal: HTMLInputElement;
  private readonly progress: HTMLProgressElement;
  private readonly status: HTMLElement;
  private readonly simulateButton: HTMLButtonElement;
  private readonly cancelButton: HTMLButtonElement;
  readonly undoButton: HTMLButtonElement;
  readonly redoButton: HTMLButtonElement;
  readonly selection: HTMLElement;
  private emitterShape = '';

  constructor(
    private readonly actions: PanelActions,
    presets: readonly string[],
  ) {
    this.root = el('section', { className: 'card scene-card', id: 'scene-panel' });
    this.root.hidden = true;
    this.undoButton = el(
      'button',
      { id: 'scene-undo', title: 'Undo the last scene change (Ctrl/⌘+Z in scene mode)' },
      '↶',
    );
    this.redoButton = el(
      'button',
      { id: 'scene-redo', title: 'Redo the scene change (Ctrl/⌘+Shift+Z in scene mode)' },
      '↷',
    );
    this.undoButton.addEventListener('click', () => actions.undo());
    this.redoButton.addEventListener('click', () => actions.redo());
    this.root.append(el('h2', {}, 'Scene ', this.undoButton, this.redoButton));

    this.designs = el('ul', { className: 'scene-designs', id: 'scene-designs' });
    const addCurrent = el(
      'button',
      { id: 'scene-add-current', title: 'Add the design being edited (with its history)' },
      '+ Current design',
    );
    addCurrent.addEventListener('click', () => actions.addCurrent());
    const addPreset = el('select', { id: 'scene-add-preset', title: 'Add a shipped preset' });
    addPreset.add(new Option('+ Preset…', ''));
    for (const name of presets) addPreset.add(new Option(name, name));
    addPreset.addEventListener('change', () => {
      if (addPreset.value) actions.addPreset(addPreset.value);
      addPreset.value = '';
    });
    const input = fileInput('scene-add-file-input', '.json,application/json', ([file]) =>
      actions.addFile(file),
    );
    const addFile = el('button', { id: 'scene-add-file', title: 'Add a design file' }, '+ File…');
    addFile.addEventListener('click', () => input.click());
    this.root.append(
      el('h3', {}, 'Designs'),
      this.designs,
      el('div', { className: 'scene-row' }, addCurrent, addPreset, addFile, input),
    );

    this.shape = el('select', { id: 'scene-emitter-shape' });
    for (const s of ['box', 'disk', 'point']) this.shape.add(new Option(s, s));
    this.shape.addEventListener('change', () =>
      actions.change('emitter.shape', this.shape.value, 'emitter shape'),
    );
    this.horizontal = el('input', { type: 'checkbox', id: 'scene-emitter-horizontal' });
    this.horizontal.addEventListener('change', () =>
      actions.change('emitter.horizontal', this.horizontal.checked, 'disk horizontal'),
    );
    this.emitter = el('div', { className: 'scene-fields' });
    this.root.append(el('h3', {}, 'Emitter ', this.shape), this.emitter);
    for (const group of SETTINGS) {
      const box = el('div', { className: 'scene-fields' });
      for (const field of group.fields) box.append(this.numberRow(field));
      this.root.append(el('h3', {}, group.title), box);
    }

    this.simulateButton = el(
      'button',
      { id: 'scene-simulate', title: 'Simulate every object (on the scene workers)' },
      'Simulate',
    );
    this.simulateButton.addEventListener('click', () => actions.simulate());
    this.cancelButton = el(
      'button',
      { id: 'scene-cancel', title: 'Stop the simulation', disabled: true },
      'Cancel',
    );
    this.cancelButton.addEventListener('click', () => actions.cancel());
    this.progress = el('progress', { id: 'scene-progress', max: 1, value: 0 });
    this.status = el('div', { className: 'scene-status', id: 'scene-status' });
    this.selection = el('div', { className: 'scene-selection', id: 'scene-selection' });
    this.root.append(
      el('div', { className: 'scene-row' }, this.simulateButton, this.cancelButton, this.progress),
      this.status,
      this.selection,
    );
  }

  private numberRow(field: NumberField): HTMLElement {
    const number = el('input', {
      type: 'number',
      min: String(field.min),
      max: String(field.max),
      step: String(field.step),
      title: `${field.label}: ${field.min} … ${field.max}${field.unit ? ` ${field.unit}` : ''}`,
    });
    number.dataset.path = field.path;
    number.id = `scene-${field.path.replace(/\./g, '-')}`;
    const inputs = [number];
    const commit = (value: number, preview = false) =>
      this.actions.change(field.path, value, field.label, preview);
    number.addEventListener('change', () =>
      commit(number.value === '' ? NaN : Number(number.value)),
    );
    const row = el('label', { className: 'scene-field' }, el('span', {}, field.label));
    if (field.slider) {
      const range = el('input', {
        type: 'range',
        min: String(field.min),
        max: String(field.max),
        step: String(field.step),
      });
      range.dataset.path = field.path;
      range.addEventListener('input', () => {
        number.value = range.value;
      });
      range.addEventListener('change', () => commit(Number(range.value)));
      inputs.push(range);
      row.append(range);
    }
    row.append(number, el('small', {}, field.unit ?? ''));
    this.inputs.set(field.path, [...(this.inputs.get(field.path) ?? []), ...inputs]);
    return row;
  }

  /** Shows the scene's values (inputs being typed in are left alone). */
  show(file: SceneFile, history: { canUndo: boolean; canRedo: boolean }): void {
    const shape = file.emitter.shape;
    if (shape !== this.emitterShape) {
      this.emitterShape = shape;
      for (const f of Object.values(EMITTER_FIELDS).flat()) this.inputs.delete(f.path);
      this.emitter.replaceChildren(...EMITTER_FIELDS[shape].map((f) => this.numberRow(f)));
      if (shape === 'disk') {
        this.emitter.append(
          el('label', { className: 'scene-field' }, el('span', {}, 'horizontal'), this.horizontal),
        );
      }
    }
    this.shape.value = shape;
    if (file.emitter.shape === 'disk') this.horizontal.checked = file.emitter.horizontal;
    for (const [path, inputs] of this.inputs) {
      const value = valueAtPath(file, path);
      for (const input of inputs) {
        if (document.activeElement !== input) input.value = String(value);
      }
    }
    const total = file.designs.reduce((s, d) => s + d.weight, 0);
    this.designs.replaceChildren(
      ...file.designs.map((d, j) => {
        const swatch = el('span', { className: 'swatch' });
        swatch.style.background = `#${DESIGN_COLOURS[j % DESIGN_COLOURS.length].toString(16).padStart(6, '0')}`;
        const weight = el('input', {
          type: 'number',
          min: '0.001',
          max: '1000000',
          step: 'any',
          value: String(d.weight),
          title: 'Weight: how often objects draw this design',
        });
        weight.className = 'scene-weight';
        weight.addEventListener('change', () =>
          this.actions.change(
            `designs.${j}.weight`,
            Number(weight.value),
            `design ${j + 1} weight`,
          ),
        );
        const edit = el(
          'button',
          { title: 'Edit this design in the hedgehogs (the scene follows its edits)' },
          'Edit',
        );
        edit.addEventListener('click', () => this.actions.editDesign(j));
        const remove = el('button', { title: 'Remove it from the scene' }, '×');
        remove.addEventListener('click', () => this.actions.removeDesign(j));
        const share = total > 0 ? Math.round((100 * d.weight) / total) : 0;
        const history = d.design.history?.length ?? 0;
        return el(
          'li',
          {},
          swatch,
          el(
            'span',
            { className: 'scene-design-name', title: `${history} edits` },
            `${d.design.name ?? 'design'}`,
          ),
          weight,
          el('small', {}, `${share}%`),
          edit,
          remove,
        );
      }),
    );
    if (file.designs.length === 0) {
      this.designs.append(
        el('li', { className: 'scene-empty' }, 'No design yet: add the current design.'),
      );
    }
    this.undoButton.disabled = !history.canUndo;
    this.redoButton.disabled = !history.canRedo;
  }

  /** The run's state: progress 0 … 1 while running. */
  running(done: number, total: number): void {
    this.progress.max = Math.max(1, total);
    this.progress.value = done;
    this.cancelButton.disabled = false;
    this.status.textContent = `Simulating: ${done}/${total} objects…`;
  }

  idle(text: string): void {
    this.cancelButton.disabled = true;
    this.status.textContent = text;
  }
}

// The mesh import dialog: what the dropped file holds (from the worker's checks) and the few
// choices an import needs: scale to metres, up axis and material. Resolves with the options,
// or null when cancelled. Every text from the file is set with textContent.
import {
  DEFAULT_AREAL_DENSITY,
  DEFAULT_DENSITY,
  type ImportOptions,
} from '../engine/mesh-import.js';
import { element } from '../dom/dom.js';
import type { MeshSummary } from '../design/view-model.js';

function size(x: number): string {
  return String(+x.toPrecision(3));
}

export function askMeshImportOptions(summary: MeshSummary): Promise<ImportOptions | null> {
  const dialog = element('dialog', { id: 'mesh-import', className: 'mesh-import' });
  const [ex, ey, ez] = summary.extent;
  const facts = [
    `${summary.triangles.toLocaleString('en')} triangles, ${summary.vertices.toLocaleString('en')} vertices`,
    `${size(ex)} × ${size(ey)} × ${size(ez)} (file units)`,
    summary.closed
      ? 'closed surface: can be a solid'
      : summary.nonManifoldEdges > 0
        ? `non-manifold (${summary.nonManifoldEdges} edges in 3+ triangles): a thin shell`
        : `open surface (${summary.openEdges} open edges): a thin shell`,
    ...summary.notes,
  ];
  const scale = element('input', {
    id: 'mesh-scale',
    type: 'number',
    min: '0',
    step: 'any',
    value: String(summary.suggestedScale ?? 1),
    title: 'File units to metres: 1 for metres, 0.01 for centimetres, 0.001 for millimetres',
  });
  const up = element(
    'select',
    { id: 'mesh-up', title: 'Body +y is up (the usual wind direction of a falling body)' },
    element('option', { value: 'y', textContent: 'Y up (glTF, most OBJ)' }),
    element('option', { value: 'z', textContent: 'Z up (CAD, most STL)' }),
  );
  if (summary.format === 'stl') up.value = 'z';
  const material = element(
    'select',
    { id: 'mesh-material' },
    element('option', {
      value: 'thin',
      textContent: 'Thin shell (a leaf, paper)',
    }),
    element('option', {
      value: 'solid',
      textContent: 'Solid (closed meshes only)',
      disabled: !summary.closed,
    }),
  );
  material.value = summary.closed ? 'solid' : 'thin';
  const density = element('input', { id: 'mesh-density', type: 'number', min: '0', step: 'any' });
  const unit = element('span');
  const showDensity = () => {
    const solid = material.value === 'solid';
    density.value = String(solid ? DEFAULT_DENSITY : DEFAULT_AREAL_DENSITY);
    unit.textContent = solid ? 'kg/m³ (30: foam)' : 'kg/m² (0.15: a leaf)';
  };
  material.addEventListener('change', showDensity);
  showDensity();
  const row = (label: string, ...input: Node[]) =>
    element('label', {}, element('span', { textContent: label }), ...input);
  const importButton = element('button', {
    id: 'mesh-import-ok',
    type: 'submit',
    textContent: 'Import',
  });
  const cancel = element('button', {
    id: 'mesh-import-cancel',
    type: 'button',
    textContent: 'Cancel',
  });
  const suggestion =
    summary.suggestedScale !== null
      ? element('p', {
          className: 'note',
          textContent: `The object is ${size(Math.max(ex, ey, ez))} units across: the scale is set to ${summary.suggestedScale}.`,
        })
      : '';
  const form = element(
    'form',
    { method: 'dialog' },
    element('h2', { textContent: `Import ${summary.fileName}` }),
    element('ul', {}, ...facts.map((f) => element('li', { textContent: f }))),
    suggestion,
    row('Scale to metres', scale),
    row('Up axis', up),
    row('Material', material),
    row('Density', density, unit),
    element(
      'p',
      { className: 'note' },
      'Mass, inertia and both fields come from the geometry, as for the presets. ' +
        'The mesh is kept in saved designs and exports; a link names it only.',
    ),
    element('div', { className: 'buttons' }, cancel, importButton),
  );
  dialog.append(form);
  document.body.append(dialog);
  return new Promise((resolve) => {
    let result: ImportOptions | null = null;
    form.addEventListener('submit', () => {
      const solid = material.value === 'solid';
      const value = Number(density.value);
      result = {
        scale: Number(scale.value),
        upAxis: up.value === 'z' ? 'z' : 'y',
        material: solid ? 'solid' : 'thin',
        ...(solid ? { density: value } : { arealDensity: value }),
      };
    });
    cancel.addEventListener('click', () => dialog.close());
    dialog.addEventListener('close', () => {
      dialog.remove();
      resolve(result);
    });
    dialog.showModal();
    importButton.focus();
  });
}

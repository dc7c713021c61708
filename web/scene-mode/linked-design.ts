// The scene design the hedgehogs edit: "Edit this design" (or "add the current design")
// links one of the scene's designs to the editor's, and every finished edit there (the
// host's saved event) comes back to the scene as one step. Opening another design in the
// editor (its origin differs) ends the link.
import type { Design } from '../design/types.js';
import { describeError } from '../design/errors.js';
import { originFingerprint } from '../design/presets.js';
import type { EditorHost } from '../host/editor-host.js';
import type { SceneDocument, SceneFile } from '../scene/scene-document.js';

/** A design as the scene keeps it: at its cursor (undone entries dropped). */
function atCursor(design: Design, cursor: number): Design {
  return cursor >= design.history.length
    ? design
    : { ...design, history: design.history.slice(0, cursor) };
}

/** What identifies a design's edits (not its coefficients, which a replay may round). */
function editsKey(design: Design): string {
  return JSON.stringify({ ...design, force: null, torque: null, origin: null });
}

export class LinkedDesign {
  private linked: { index: number; origin: string } | null = null;

  constructor(
    private readonly host: EditorHost,
    private readonly doc: SceneDocument,
    /** A scene change (false where refused, with a message). */
    private readonly change: (label: string, next: (file: SceneFile) => SceneFile) => boolean,
  ) {
    host.onSaved((design, cursor) => this.saved(atCursor(design, cursor)));
  }

  /** Scene design `index` is the editor's `design` from now on. */
  link(index: number, design: Design): void {
    this.linked = { index, origin: originFingerprint(design.origin) };
  }

  unlink(): void {
    this.linked = null;
  }

  /** Opens scene design j in the hedgehogs; its edits come back to the scene. */
  async edit(j: number): Promise<void> {
    const entry = this.doc.committed.designs[j];
    if (!entry) return;
    try {
      const loaded = await this.host.client.openDesign(entry.design);
      this.host.open(loaded);
      this.host.showPresetOf(entry.design);
      this.link(j, entry.design);
      this.host.messages.info(
        `Editing design ${j + 1} (${entry.design.name}) of the scene: each finished edit re-simulates the scene.`,
      );
    } catch (error) {
      this.host.messages.error(`The design could not be opened: ${describeError(error)}`);
    }
  }

  /** Every finished edit of the hedgehogs: the linked scene design follows it. */
  private saved(design: Design): void {
    const linked = this.linked;
    if (!linked) return;
    const entry = this.doc.committed.designs[linked.index];
    if (!entry || originFingerprint(design.origin) !== linked.origin) {
      this.linked = null; // another design was opened in the editor
      return;
    }
    if (editsKey(entry.design) === editsKey(design)) return;
    this.change(`edited design ${linked.index + 1}`, (f) => ({
      ...f,
      designs: f.designs.map((d, i) => (i === linked.index ? { ...d, design } : d)),
    }));
  }
}

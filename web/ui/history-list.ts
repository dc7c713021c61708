// The history list: the origin and every change (field edits and parameters), the current state marked, undone edits
// greyed; a click jumps to that state.
import { describeEntry } from '../design/history-text.js';
import { stepBoundaries } from '../design/history-steps.js';
import { termEstimates } from '../design/term-scales.js';
import { isParamsEntry } from '../design/types.js';
import type { HistoryView } from '../design/view-model.js';

export { describeEntry };

export class HistoryList {
  constructor(
    private readonly list: HTMLOListElement,
    private readonly onJump: (index: number) => void,
  ) {}

  /** `ground`: the ground height (m) a drop height is measured from. */
  show(history: HistoryView, presetTitle: string, ground = 0): void {
    const items: HTMLLIElement[] = [];
    const item = (index: number, text: string) => {
      const li = document.createElement('li');
      li.dataset.index = String(index);
      li.title =
        index === 0
          ? 'The preset as loaded: click to go back to it'
          : 'Click to go back to this state';
      const n = document.createElement('span');
      n.className = 'n';
      n.textContent = String(items.length);
      const label = document.createElement('span');
      label.textContent = text;
      li.append(n, label);
      if (index === history.cursor) li.classList.add('current');
      if (index > history.cursor) li.classList.add('undone');
      li.addEventListener('click', () => this.onJump(index));
      items.push(li);
    };
    item(0, `${presetTitle} (origin)`);
    // One item per undo step: a mirrored stroke's two entries are one line.
    const bounds = stepBoundaries(history.entries);
    // Added mass, rotational lift and drag read as on/off and ×scale of the origin's values.
    const estimates = termEstimates(history.entries);
    for (let s = 1; s < bounds.length; s++) {
      const first = history.entries[bounds[s - 1]];
      const rest = history.entries.slice(bounds[s - 1] + 1, bounds[s]);
      const more = rest.reduce((n, e) => n + (isParamsEntry(e) ? 0 : e.indices.length), 0);
      const text = describeEntry(first, ground, estimates);
      // A mirrored stroke is one copy of the same op on the same field; any other group (a
      // solve's answer: web/explore's follow) is several entries taken as one step.
      const mirrored =
        rest.length === 1 &&
        !isParamsEntry(first) &&
        !isParamsEntry(rest[0]) &&
        rest[0].field === first.field &&
        rest[0].op === first.op;
      const suffix = !rest.length
        ? ''
        : mirrored
          ? ` · mirrored (+${more})`
          : ` · +${rest.length} more entries, one step`;
      item(bounds[s], text + suffix);
    }
    this.list.replaceChildren(...items);
    this.list.querySelector('.current')?.scrollIntoView({ block: 'nearest' });
  }
}

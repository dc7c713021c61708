// The history list: the origin and every edit, the current state marked, undone edits
// greyed; a click jumps to that state.
import type { HistoryEntry } from '../design/types.js';
import { stepBoundaries } from '../design/history-steps.js';
import type { HistoryView } from '../worker/protocol.js';

export function describeEntry(entry: HistoryEntry): string {
  const n = entry.indices.length;
  const what = `${entry.field} · ${n} arrow${n === 1 ? '' : 's'}`;
  switch (entry.op) {
    case 'scale':
      return `scale ×${(entry.factor ?? 1).toFixed(2)} · ${what}`;
    case 'rotate':
      return `rotate ${(((entry.angle ?? 0) * 180) / Math.PI).toFixed(0)}° · ${what}`;
    case 'set':
      return `set direction · ${what}`;
    case 'smooth':
      return `smooth ${(entry.strength ?? 0).toFixed(2)} · ${what}`;
    case 'reset':
      return `reset · ${what}`;
  }
}

export class HistoryList {
  constructor(
    private readonly list: HTMLOListElement,
    private readonly onJump: (index: number) => void,
  ) {}

  show(history: HistoryView, presetTitle: string): void {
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
    for (let s = 1; s < bounds.length; s++) {
      const first = history.entries[bounds[s - 1]];
      const rest = history.entries.slice(bounds[s - 1] + 1, bounds[s]);
      const more = rest.reduce((n, e) => n + e.indices.length, 0);
      item(bounds[s], describeEntry(first) + (rest.length ? ` · mirrored (+${more})` : ''));
    }
    this.list.replaceChildren(...items);
    this.list.querySelector('.current')?.scrollIntoView({ block: 'nearest' });
  }
}

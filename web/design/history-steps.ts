// Undo steps over a design's history: consecutive entries that carry the same `group` value
// (an extra key of formats.md's history entries, kept like any unknown key) are one step, so
// that a mirrored stroke, which is two entries, is undone, redone and listed as one.
import type { HistoryEntry } from './types.js';

/** The optional key that ties consecutive entries of one stroke together. */
export const GROUP_KEY = 'group';

function groupOf(entry: HistoryEntry): unknown {
  return entry[GROUP_KEY];
}

function sameStep(a: HistoryEntry, b: HistoryEntry): boolean {
  const g = groupOf(a);
  return g !== undefined && g !== null && g === groupOf(b);
}

/**
 * The cursor positions that end a step: 0, then after each step (the last is entries.length).
 * Entries without a group are a step each.
 */
export function stepBoundaries(entries: readonly HistoryEntry[]): number[] {
  const out = [0];
  for (let i = 0; i < entries.length; i++) {
    if (i + 1 < entries.length && sameStep(entries[i], entries[i + 1])) continue;
    out.push(i + 1);
  }
  return out;
}

/** The cursor one step back from `cursor` (0 stays 0). */
export function stepBefore(entries: readonly HistoryEntry[], cursor: number): number {
  let best = 0;
  for (const b of stepBoundaries(entries)) if (b < cursor) best = b;
  return best;
}

/** The cursor one step on from `cursor` (the end stays the end). */
export function stepAfter(entries: readonly HistoryEntry[], cursor: number): number {
  for (const b of stepBoundaries(entries)) if (b > cursor) return b;
  return entries.length;
}

/** A group value not used by any entry (for the entries of a new multi-entry step). */
export function freshGroup(entries: readonly HistoryEntry[]): number {
  let top = 0;
  for (const e of entries) {
    const g = groupOf(e);
    if (typeof g === 'number' && Number.isFinite(g)) top = Math.max(top, g);
  }
  return Math.floor(top) + 1;
}

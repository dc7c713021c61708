// Keyboard shortcuts, and the help overlay that lists them with the mouse controls.
export interface ShortcutActions {
  undo(): void;
  redo(): void;
  tool(key: string): boolean;
  brush(factor: number): void;
  playPause(): void;
  mirror(): void;
  escape(): void;
  help(): void;
}

export const HELP: [string, string][] = [
  ['drag on arrows', 'edit the arrows under the brush with the current tool'],
  ['shift + drag', 'add arrows to the selection (then drag to edit all of them)'],
  ['ctrl/⌘ + drag', 'remove arrows from the selection'],
  ['drag outside / right drag', 'orbit the camera; middle drag or alt + wheel zooms'],
  ['wheel, [ and ]', 'brush radius'],
  ['S R D M X', 'tools: scale, rotate, direction, smooth, reset'],
  ['I', 'mirror: apply edits also across the body’s symmetry plane (on / off)'],
  ['Ctrl/⌘ + Z', 'undo'],
  ['Ctrl/⌘ + Shift + Z, Ctrl + Y', 'redo'],
  ['Space', 'play / pause the fall'],
  ['Esc', 'cancel a stroke, clear the selection'],
  ['?', 'this help'],
];

export function installShortcuts(actions: ShortcutActions): void {
  window.addEventListener('keydown', (e) => {
    const target = e.target as HTMLElement | null;
    if (
      target &&
      (target.tagName === 'INPUT' || target.tagName === 'SELECT' || target.tagName === 'TEXTAREA')
    ) {
      if (e.key !== 'Escape') return;
    }
    const mod = e.ctrlKey || e.metaKey;
    const key = e.key.toLowerCase();
    let handled = true;
    if (mod && key === 'z' && !e.shiftKey) actions.undo();
    else if ((mod && key === 'z' && e.shiftKey) || (e.ctrlKey && key === 'y')) actions.redo();
    else if (mod || e.altKey) handled = false;
    else if (e.key === '[') actions.brush(1 / 1.2);
    else if (e.key === ']') actions.brush(1.2);
    else if (e.key === ' ') actions.playPause();
    else if (e.key === 'Escape') actions.escape();
    else if (e.key === '?') actions.help();
    else if (key === 'i') actions.mirror();
    else handled = actions.tool(key);
    if (handled) e.preventDefault();
  });
}

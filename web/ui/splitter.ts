// The splitter between the hedgehog column and the preview: dragging it sets the column's
// width (the --left CSS variable of the workspace), within limits that keep both usable.
const PREVIEW_MIN_PX = 440;

export function splitter(handle: HTMLElement, workspace: HTMLElement): void {
  handle.addEventListener('pointerdown', (down) => {
    handle.setPointerCapture(down.pointerId);
    const move = (e: PointerEvent) => {
      const rect = workspace.getBoundingClientRect();
      // Keep the preview at least PREVIEW_MIN_PX wide beside the 250 px sidebar.
      const most = Math.min(0.6, (rect.width - 250 - PREVIEW_MIN_PX) / rect.width);
      const fraction = Math.max(0.2, Math.min(most, (e.clientX - rect.left) / rect.width));
      workspace.style.setProperty('--left', `${(fraction * 100).toFixed(1)}%`);
    };
    const up = () => {
      handle.removeEventListener('pointermove', move);
      handle.removeEventListener('pointerup', up);
    };
    handle.addEventListener('pointermove', move);
    handle.addEventListener('pointerup', up);
  });
}

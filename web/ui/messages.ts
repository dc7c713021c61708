// Messages to the user: an error (a refused edit, a failed load, a worker failure) or a
// note, shown at the bottom of the page until dismissed or replaced; never a blocking dialog.
export class Messages {
  private timer: ReturnType<typeof setTimeout> | undefined;

  constructor(
    private readonly box: HTMLElement,
    private readonly text: HTMLElement,
    close: HTMLElement,
  ) {
    close.addEventListener('click', () => this.hide());
  }

  error(message: string): void {
    this.show(message, false);
  }

  info(message: string): void {
    this.show(message, true);
  }

  hide(): void {
    this.box.hidden = true;
  }

  /** The text shown now, '' when none (for tests). */
  get current(): string {
    return this.box.hidden ? '' : (this.text.textContent ?? '');
  }

  private show(message: string, info: boolean): void {
    this.text.textContent = message;
    this.box.classList.toggle('info', info);
    this.box.hidden = false;
    clearTimeout(this.timer);
    this.timer = setTimeout(() => this.hide(), info ? 4000 : 12000);
  }
}

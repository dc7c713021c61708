// The playhead of the preview: time within the fall, play/pause, speed and loop, advanced by
// the animation loop; a new trajectory keeps the playhead where it was (clamped). Every change
// of the time or of playing is heard by the listeners (the stage's loop wakes on them).
export class Playback {
  time = 0;
  speed = 1;
  loop = true;
  private duration = 0;
  private fps = 60;
  private listeners: (() => void)[] = [];
  private isPlaying = true;

  get playing(): boolean {
    return this.isPlaying;
  }

  set playing(on: boolean) {
    if (on === this.isPlaying) return;
    this.isPlaying = on;
    this.emit();
  }

  /** A new fall of `frameCount` frames at `fps`. */
  setTrajectory(frameCount: number, fps: number): void {
    this.fps = fps;
    this.duration = Math.max(0, (frameCount - 1) / fps);
    this.time = Math.min(this.time, this.duration);
    this.emit();
  }

  get length(): number {
    return this.duration;
  }

  /** The frame at the playhead. */
  get frame(): number {
    return Math.round(this.time * this.fps);
  }

  /** Advances by `seconds` of wall time; true when the playhead moved. */
  advance(seconds: number): boolean {
    if (!this.isPlaying || this.duration <= 0) return false;
    let t = this.time + seconds * this.speed;
    if (t > this.duration) {
      if (this.loop) t = t % (this.duration + 0.5 / this.fps);
      else {
        t = this.duration;
        this.isPlaying = false;
      }
    }
    this.time = Math.min(t, this.duration);
    this.emit();
    return true;
  }

  seek(time: number): void {
    this.time = Math.max(0, Math.min(this.duration, time));
    this.emit();
  }

  toggle(): void {
    if (!this.isPlaying && this.time >= this.duration) this.time = 0;
    this.isPlaying = !this.isPlaying;
    this.emit();
  }

  onChange(listener: () => void): void {
    this.listeners.push(listener);
  }

  private emit(): void {
    for (const l of this.listeners) l();
  }
}

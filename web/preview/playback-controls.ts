// The transport bar: play/pause, the scrub bar with the time, speed and loop, driving a
// Playback; one builder for the preview's bar (with its camera and ghost toggles) and the
// scene mode's (with its Frame button).
import type { Playback } from './playback.js';
import type { PreviewPanel } from './preview-panel.js';

export interface TransportOptions {
  /** Element ids: `${prefix}play`, `${prefix}scrub` ('' for the preview's bar). */
  prefix: string;
  /** What plays: "the fall", "the scene". */
  what: string;
  /** Controls after the loop toggle (toggles, buttons). */
  extras?: HTMLElement[];
}

/** A checkbox with its label, calling `onChange` with its state. */
export function transportToggle(
  label: string,
  title: string,
  checked: boolean,
  onChange: (on: boolean) => void,
): HTMLLabelElement {
  const box = document.createElement('input');
  box.type = 'checkbox';
  box.checked = checked;
  box.addEventListener('change', () => onChange(box.checked));
  const wrap = document.createElement('label');
  wrap.title = title;
  wrap.append(box, label);
  return wrap;
}

/** Fills `bar` with the transport of `playback`. */
export function transportBar(
  bar: HTMLElement,
  playback: Playback,
  options: TransportOptions,
): void {
  const { prefix, what } = options;
  const play = document.createElement('button');
  play.id = `${prefix}play`;
  play.title = `Play or pause ${what} (Space)`;
  const scrub = document.createElement('input');
  scrub.type = 'range';
  scrub.className = 'scrub';
  scrub.id = `${prefix}scrub`;
  scrub.min = '0';
  scrub.step = 'any';
  scrub.title = `Scrub through ${what}`;
  const time = document.createElement('output');
  const speed = document.createElement('select');
  speed.title = 'Playback speed';
  for (const s of [0.25, 0.5, 1, 2]) speed.add(new Option(`${s}×`, String(s), s === 1, s === 1));
  bar.append(
    play,
    scrub,
    time,
    speed,
    transportToggle('loop', 'Start again at the end', playback.loop, (on) => (playback.loop = on)),
    ...(options.extras ?? []),
  );
  play.addEventListener('click', () => playback.toggle());
  scrub.addEventListener('input', () => {
    playback.playing = false;
    playback.seek(Number(scrub.value));
  });
  speed.addEventListener('change', () => (playback.speed = Number(speed.value)));
  const show = () => {
    play.textContent = playback.playing ? '❚❚' : '▶';
    scrub.max = String(playback.length);
    if (document.activeElement !== scrub) scrub.value = String(playback.time);
    time.textContent = `${playback.time.toFixed(2)} / ${playback.length.toFixed(2)} s`;
  };
  playback.onChange(show);
  show(); // drawn before anything plays (a scene not yet simulated)
}

/** The preview's transport bar: the fall's, with the camera-follow and ghost toggles. */
export function playbackControls(bar: HTMLElement, playback: Playback, panel: PreviewPanel): void {
  transportBar(bar, playback, {
    prefix: '',
    what: 'the fall',
    extras: [
      transportToggle(
        'follow',
        'Camera follows the body (else it frames the whole fall)',
        panel.follow,
        (on) => panel.setFollow(on),
      ),
      transportToggle(
        'ghosts',
        'Show faint copies of the body every 0.2 s',
        panel.showGhosts,
        (on) => panel.setGhosts(on),
      ),
    ],
  });
}

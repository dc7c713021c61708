// The preview's transport bar: play/pause, the scrub bar with the time, speed, loop, and the
// camera and ghost toggles; it drives a Playback and the preview panel's options.
import type { Playback } from './playback.js';
import type { PreviewPanel } from './preview-panel.js';

export function playbackControls(bar: HTMLElement, playback: Playback, panel: PreviewPanel): void {
  const play = document.createElement('button');
  play.id = 'play';
  play.title = 'Play or pause the fall (Space)';
  const scrub = document.createElement('input');
  scrub.type = 'range';
  scrub.className = 'scrub';
  scrub.id = 'scrub';
  scrub.min = '0';
  scrub.step = 'any';
  scrub.title = 'Scrub through the fall';
  const time = document.createElement('output');
  const speed = document.createElement('select');
  speed.title = 'Playback speed';
  for (const s of [0.25, 0.5, 1, 2]) speed.add(new Option(`${s}×`, String(s), s === 1, s === 1));
  const toggle = (
    label: string,
    title: string,
    checked: boolean,
    onChange: (on: boolean) => void,
  ) => {
    const box = document.createElement('input');
    box.type = 'checkbox';
    box.checked = checked;
    box.addEventListener('change', () => onChange(box.checked));
    const wrap = document.createElement('label');
    wrap.title = title;
    wrap.append(box, label);
    return wrap;
  };
  bar.append(
    play,
    scrub,
    time,
    speed,
    toggle('loop', 'Start again at the end', playback.loop, (on) => (playback.loop = on)),
    toggle(
      'follow',
      'Camera follows the body (else it frames the whole fall)',
      panel.follow,
      (on) => panel.setFollow(on),
    ),
    toggle('ghosts', 'Show faint copies of the body every 0.2 s', panel.showGhosts, (on) =>
      panel.setGhosts(on),
    ),
  );
  play.addEventListener('click', () => playback.toggle());
  scrub.addEventListener('input', () => {
    playback.playing = false;
    playback.seek(Number(scrub.value));
  });
  speed.addEventListener('change', () => (playback.speed = Number(speed.value)));
  playback.onChange(() => {
    play.textContent = playback.playing ? '❚❚' : '▶';
    scrub.max = String(playback.length);
    if (document.activeElement !== scrub) scrub.value = String(playback.time);
    time.textContent = `${playback.time.toFixed(2)} / ${playback.length.toFixed(2)} s`;
  });
}

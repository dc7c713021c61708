// What the benchmark's figures share: medians of timed runs after a warm-up, and the rounding
// they are printed with.

export function median(values: number[]): number {
  const s = [...values].sort((a, b) => a - b);
  const mid = s.length >> 1;
  return s.length % 2 ? s[mid] : (s[mid - 1] + s[mid]) / 2;
}

/** ms of each of `runs` calls, after `warmup` untimed calls. */
export function samples(work: () => void, runs = 20, warmup = 2): number[] {
  for (let i = 0; i < warmup; i++) work();
  const out: number[] = [];
  for (let i = 0; i < runs; i++) {
    const start = performance.now();
    work();
    out.push(performance.now() - start);
  }
  return out;
}

/** Median wall time of `runs` calls in ms, after `warmup` untimed calls. */
export function time(work: () => void, runs = 20, warmup = 2): number {
  return median(samples(work, runs, warmup));
}

export const round = (x: number, digits = 4) => Number(x.toPrecision(digits));

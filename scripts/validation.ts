// The published laws of targets.md ("Falls of any shape") swept wider than the tests do, from
// the CLI's output (tests/support/law-falls.ts: import with the defaults, simulate, stats):
// disks (descent speed against areal density; regimes over I* and Re), tumbling cards (Ω
// against thickness and width) and APW's plates in water. Writes docs/images/validation-*.svg
// and docs/validation-data.json; docs/validation.md reads them. `npm run validation`.
import { mkdtempSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { spawnSync } from 'node:child_process';
import { fileURLToPath } from 'node:url';

import type { CliRunner, Fall } from '../tests/support/law-falls.js';
import {
  boxObj,
  broadsideSpeed,
  diskObj,
  drop,
  powerLaw,
  rectangleObj,
} from '../tests/support/law-falls.js';

const root = fileURLToPath(new URL('..', import.meta.url));

function runner(): CliRunner {
  const dir = mkdtempSync(join(tmpdir(), 'hh-validation-'));
  return {
    file: (name) => join(dir, name),
    hedgehog: (...args) => {
      const run = spawnSync(process.execPath, [join(root, 'bin', 'hedgehog.js'), ...args], {
        encoding: 'utf8',
        cwd: dir,
      });
      return { status: run.status, stdout: run.stdout, stderr: run.stderr };
    },
  };
}

// ---- SVG plots (hand-written: three small charts do not need a plotting library) ----

interface Series {
  label: string;
  color: string;
  points: [number, number][];
  /** Drawn as a line (a law) rather than markers. */
  line?: boolean;
}

const W = 560;
const H = 360;
const M = { left: 64, right: 150, top: 24, bottom: 48 };

function ticks(lo: number, hi: number): number[] {
  const out: number[] = [];
  for (let e = Math.floor(Math.log10(lo)); e <= Math.ceil(Math.log10(hi)); e++) {
    for (const m of [1, 2, 5]) {
      const v = m * 10 ** e;
      if (v >= lo * 0.999 && v <= hi * 1.001) out.push(v);
    }
  }
  return out;
}

function logPlot(title: string, xLabel: string, yLabel: string, series: Series[]): string {
  const all = series.flatMap((s) => s.points);
  const [x0, x1] = [
    Math.min(...all.map((p) => p[0])) / 1.3,
    Math.max(...all.map((p) => p[0])) * 1.3,
  ];
  const [y0, y1] = [
    Math.min(...all.map((p) => p[1])) / 1.3,
    Math.max(...all.map((p) => p[1])) * 1.3,
  ];
  const px = (x: number) =>
    M.left +
    ((Math.log(x) - Math.log(x0)) / (Math.log(x1) - Math.log(x0))) * (W - M.left - M.right);
  const py = (y: number) =>
    H -
    M.bottom -
    ((Math.log(y) - Math.log(y0)) / (Math.log(y1) - Math.log(y0))) * (H - M.top - M.bottom);
  const out: string[] = [
    `<svg xmlns="http://www.w3.org/2000/svg" width="${W}" height="${H}" font-family="sans-serif" font-size="12">`,
    `<rect width="${W}" height="${H}" fill="white"/>`,
    `<text x="${M.left}" y="16" font-weight="bold">${title}</text>`,
    `<rect x="${M.left}" y="${M.top}" width="${W - M.left - M.right}" height="${H - M.top - M.bottom}" fill="none" stroke="#888"/>`,
  ];
  for (const t of ticks(x0, x1)) {
    out.push(
      `<line x1="${px(t)}" x2="${px(t)}" y1="${M.top}" y2="${H - M.bottom}" stroke="#eee"/>`,
    );
    out.push(`<text x="${px(t)}" y="${H - M.bottom + 16}" text-anchor="middle">${t}</text>`);
  }
  for (const t of ticks(y0, y1)) {
    out.push(
      `<line x1="${M.left}" x2="${W - M.right}" y1="${py(t)}" y2="${py(t)}" stroke="#eee"/>`,
    );
    out.push(`<text x="${M.left - 6}" y="${py(t) + 4}" text-anchor="end">${t}</text>`);
  }
  out.push(
    `<text x="${(M.left + W - M.right) / 2}" y="${H - 10}" text-anchor="middle">${xLabel}</text>`,
  );
  out.push(
    `<text transform="translate(16 ${(M.top + H - M.bottom) / 2}) rotate(-90)" text-anchor="middle">${yLabel}</text>`,
  );
  series.forEach((s, i) => {
    if (s.line) {
      const d = s.points
        .map((p, j) => `${j ? 'L' : 'M'}${px(p[0]).toFixed(1)},${py(p[1]).toFixed(1)}`)
        .join('');
      out.push(`<path d="${d}" fill="none" stroke="${s.color}" stroke-dasharray="5 4"/>`);
    } else {
      for (const [x, y] of s.points)
        out.push(
          `<circle cx="${px(x).toFixed(1)}" cy="${py(y).toFixed(1)}" r="4" fill="${s.color}"/>`,
        );
    }
    const ly = M.top + 14 + 18 * i;
    out.push(
      s.line
        ? `<line x1="${W - M.right + 10}" x2="${W - M.right + 28}" y1="${ly - 4}" y2="${ly - 4}" stroke="${s.color}" stroke-dasharray="5 4"/>`
        : `<circle cx="${W - M.right + 19}" cy="${ly - 4}" r="4" fill="${s.color}"/>`,
    );
    out.push(`<text x="${W - M.right + 34}" y="${ly}">${s.label}</text>`);
  });
  out.push('</svg>');
  return out.join('\n') + '\n';
}

const COLORS = ['#2563eb', '#dc2626', '#16a34a', '#9333ea', '#ea580c'];
const REGIME_COLORS: Record<string, string> = {
  steady: '#6b7280',
  flutter: '#2563eb',
  chaotic: '#ea580c',
  tumble: '#dc2626',
  autorotate: '#16a34a',
};

export async function main(): Promise<void> {
  const box = runner();
  const started = Date.now();
  // Disks: 1, 2, 5 cm; tissue to card stock.
  const disks: { d: number; sigma: number; fall: Fall; vt: number }[] = [];
  for (const d of [0.01, 0.02, 0.05])
    for (const sigma of [0.005, 0.01, 0.02, 0.05, 0.1, 0.2, 0.3]) {
      const fall = drop(box, `disk${d}_${sigma}`, diskObj(d), sigma, 10);
      disks.push({ d, sigma, fall, vt: broadsideSpeed(fall.mass, Math.PI * (d / 2) ** 2) });
      process.stderr.write('.');
    }
  // Cards, length 6 × width.
  const cards: { w: number; sigma: number; fall: Fall }[] = [];
  for (const w of [0.01, 0.015, 0.02, 0.03, 0.04])
    for (const sigma of [0.2, 0.3, 0.4, 0.6, 0.8]) {
      cards.push({
        w,
        sigma,
        fall: drop(box, `card${w}_${sigma}`, rectangleObj(w, 6 * w), sigma, 20),
      });
      process.stderr.write('.');
    }
  const apw = [2.7, 1.35].map((ratio) => ({
    ratio,
    fall: drop(box, `apw${ratio}`, boxObj(0.01, 0.00125, 0.06), 1000 * ratio, 2, { ratio }),
  }));
  process.stderr.write('\n');

  const law = powerLaw(cards.map((c) => ({ a: c.sigma, b: c.w, y: c.fall.rate[2] })));
  const images = join(root, 'docs', 'images');
  // Ω against w, one series per σ, with the law's slope −1 through the middle.
  const sigmas = [...new Set(cards.map((c) => c.sigma))];
  const omegaSeries: Series[] = sigmas.map((s, i) => ({
    label: `σ ${s} kg/m²`,
    color: COLORS[i % COLORS.length],
    points: cards.filter((c) => c.sigma === s).map((c) => [c.w * 100, c.fall.rate[2]]),
  }));
  const mid = cards[Math.floor(cards.length / 2)];
  omegaSeries.push({
    label: 'Ω ∝ w⁻¹',
    color: '#111',
    line: true,
    points: [1, 4].map((w) => [w, (mid.fall.rate[2] * (mid.w * 100)) / w]),
  });
  writeFileSync(
    join(images, 'validation-cards-width.svg'),
    logPlot(
      `Tumbling cards: Ω ∝ σ^${law.p.toFixed(2)} w^${law.q.toFixed(2)} (measured: σ^0.5 w^−1)`,
      'width w (cm)',
      'Ω about the long axis (rad/s)',
      omegaSeries,
    ),
  );
  const widths = [...new Set(cards.map((c) => c.w))];
  const sigmaSeries: Series[] = widths.map((w, i) => ({
    label: `w ${w * 100} cm`,
    color: COLORS[i % COLORS.length],
    points: cards.filter((c) => c.w === w).map((c) => [c.sigma, c.fall.rate[2]]),
  }));
  sigmaSeries.push({
    label: 'Ω ∝ σ^½',
    color: '#111',
    line: true,
    points: [0.2, 0.8].map((s) => [s, mid.fall.rate[2] * Math.sqrt(s / mid.sigma)]),
  });
  writeFileSync(
    join(images, 'validation-cards-density.svg'),
    logPlot(
      'Tumbling cards: Ω against areal density σ (∝ thickness d)',
      'σ (kg/m²)',
      'Ω (rad/s)',
      sigmaSeries,
    ),
  );
  // Disks: descent against σ, and the broadside speed.
  const sizes = [...new Set(disks.map((x) => x.d))];
  const descentSeries: Series[] = sizes.map((d, i) => ({
    label: `${d * 100} cm disk`,
    color: COLORS[i % COLORS.length],
    points: disks.filter((x) => x.d === d).map((x) => [x.sigma, x.fall.descent]),
  }));
  writeFileSync(
    join(images, 'validation-disks.svg'),
    logPlot(
      'Disks: mean descent speed against areal density',
      'σ (kg/m²)',
      'descent speed (m/s)',
      descentSeries,
    ),
  );
  // The no-hover law: the mean speed along the path over the broadside speed, ≥ 0.7.
  const ratioSeries: Series[] = sizes.map((d, i) => ({
    label: `${d * 100} cm disk`,
    color: COLORS[i % COLORS.length],
    points: disks.filter((x) => x.d === d).map((x) => [x.sigma, x.fall.pathSpeed / x.vt]),
  }));
  ratioSeries.push({
    label: 'cards (w 1–4 cm)',
    color: COLORS[3],
    points: cards.map((c) => [
      c.sigma,
      c.fall.pathSpeed / broadsideSpeed(c.fall.mass, 6 * c.w * c.w),
    ]),
  });
  ratioSeries.push({
    label: 'law: ≥ 0.7',
    color: '#111',
    line: true,
    points: [
      [0.005, 0.7],
      [0.8, 0.7],
    ],
  });
  writeFileSync(
    join(images, 'validation-no-hover.svg'),
    logPlot(
      'No hover: path speed over √(2mg/(ρ·1.17·A))',
      'σ (kg/m²)',
      'path speed / broadside speed',
      ratioSeries,
    ),
  );
  // Regime map: I* against Re, coloured by regime.
  const regimes = Object.keys(REGIME_COLORS);
  const mapSeries: Series[] = regimes
    .map((r) => ({
      label: r,
      color: REGIME_COLORS[r],
      points: [...disks.map((x) => x.fall), ...cards.map((c) => c.fall), ...apw.map((a) => a.fall)]
        .filter((f) => f.stats.regime === r && f.stats.reynolds && f.stats.inertia_ratio)
        .map((f) => [f.stats.reynolds!, f.stats.inertia_ratio!] as [number, number]),
    }))
    .filter((s) => s.points.length > 0);
  writeFileSync(
    join(images, 'validation-regimes.svg'),
    logPlot('Regimes of disks, cards and APW plates over Re and I*', 'Re', 'I*', mapSeries),
  );

  const data = {
    generated: new Date().toISOString(),
    seconds: Math.round((Date.now() - started) / 1000),
    cardLaw: law,
    disks: disks.map((x) => ({
      d: x.d,
      sigma: x.sigma,
      descent: x.fall.descent,
      pathOverBroadside: x.fall.pathSpeed / x.vt,
      regime: x.fall.stats.regime,
      reynolds: x.fall.stats.reynolds,
      inertiaRatio: x.fall.stats.inertia_ratio,
    })),
    cards: cards.map((c) => ({
      w: c.w,
      sigma: c.sigma,
      omega: c.fall.rate[2],
      regime: c.fall.stats.regime,
      pathOverBroadside: c.fall.pathSpeed / broadsideSpeed(c.fall.mass, 6 * c.w * c.w),
      tipSpeedRatio: (c.fall.rate[2] * c.w) / 2 / c.fall.pathSpeed,
      reynolds: c.fall.stats.reynolds,
      inertiaRatio: c.fall.stats.inertia_ratio,
    })),
    apw: apw.map((a) => ({
      ratio: a.ratio,
      regime: a.fall.stats.regime,
      turns: a.fall.turns,
      lateral: a.fall.stats.lateral_max,
      reynolds: a.fall.stats.reynolds,
      inertiaRatio: a.fall.stats.inertia_ratio,
    })),
  };
  writeFileSync(join(root, 'docs', 'validation-data.json'), JSON.stringify(data, null, 1) + '\n');
  console.log(
    `Ω ∝ σ^${law.p.toFixed(3)} w^${law.q.toFixed(3)}; ${data.seconds} s; docs/images/validation-*.svg`,
  );
}

// The plots under the preview: height, speed, sideways offset, tilt and spin rate against
// time for the current fall (uPlot: canvas, ~50 KB, no dependencies, draws 10⁵ points in a
// few ms), the ensemble's 10–90% band behind it, the playhead, values read under the pointer
// (the charts share one cursor), and exports of the numbers (CSV) and the picture (PNG).
import uPlot from 'uplot';
import 'uplot/dist/uPlot.min.css';
import { FRAME_OFFSETS, FRAME_STRIDE } from '../design/trajectory.js';
import type { PackedTrajectory } from '../design/view-model.js';
import { button, download } from '../dom/dom.js';
import { bandOf, QUANTITIES, seriesOf } from './plot-series.js';
import type { Band, QuantityKey, Series } from './plot-series.js';
import type { EnsembleAnswer } from './solve-protocol.js';

const CURRENT = '#d1401f';
const BAND_FILL = 'rgba(74, 120, 180, 0.32)';
const BAND_EDGE = 'rgba(74, 120, 180, 0.6)';
const PLAYHEAD = 'rgba(255, 255, 255, 0.75)';
const CHART_HEIGHT = 58;
/** Playhead redraws at most this often, ms (a fall plays at 60 Hz). */
const PLAYHEAD_MS = 60;

type Data = [number[], ...(number | null)[][]];

export class PlotsPanel {
  readonly element: HTMLDetailsElement;
  private readonly charts = new Map<QuantityKey, uPlot>();
  private readonly body: HTMLDivElement;
  /** The values under the pointer (the charts share one cursor). */
  private readonly readout: HTMLSpanElement;
  private time: number[] = [];
  private current: Series | null = null;
  private band: Record<QuantityKey, Band> | null = null;
  private playhead = 0;
  private lastPlayheadDraw = 0;
  private trajectory: PackedTrajectory | null = null;
  private ensemble: EnsembleAnswer | null = null;
  private release: readonly number[] = [0, 0, 0];
  private rebuildPending = false;

  constructor(parent: HTMLElement) {
    this.element = document.createElement('details');
    this.element.className = 'explore-plots';
    this.element.id = 'explore-plots';
    this.element.open = true;
    const summary = document.createElement('summary');
    summary.textContent = 'Plots';
    summary.title = 'The fall against time (the band: 10–90% of the variations)';
    // In the summary: a click would open or close the panel as well.
    const png = button('plots-png', 'PNG', 'Export the plots as a picture', (e) => {
      e.preventDefault();
      void this.exportPng();
    });
    const csv = button('plots-csv', 'CSV', 'Export the plotted numbers (with the band)', (e) => {
      e.preventDefault();
      download('fall-plots.csv', this.csv(), 'text/csv');
    });
    this.readout = document.createElement('span');
    this.readout.className = 'explore-plots-readout';
    this.readout.id = 'plots-readout';
    this.readout.textContent = 'hover a plot to read its values';
    summary.append(png, csv, this.readout);
    this.body = document.createElement('div');
    this.body.className = 'explore-plots-body';
    this.element.append(summary, this.body);
    parent.append(this.element);
    this.element.addEventListener('toggle', () => {
      if (this.element.open) this.scheduleRebuild();
    });
    new ResizeObserver(() => this.resize()).observe(this.body);
  }

  /** The current fall (every snapshot's). */
  setTrajectory(trajectory: PackedTrajectory, release: readonly number[]): void {
    this.trajectory = trajectory;
    this.release = release;
    this.scheduleRebuild();
  }

  /** The worlds of the Variations view (null: none shown). */
  setEnsemble(ensemble: EnsembleAnswer | null): void {
    this.ensemble = ensemble;
    this.scheduleRebuild();
  }

  setPlayhead(seconds: number): void {
    this.playhead = seconds;
    const now = performance.now();
    if (now - this.lastPlayheadDraw < PLAYHEAD_MS) return;
    this.lastPlayheadDraw = now;
    for (const chart of this.charts.values()) chart.redraw(false, false);
  }

  /** The chart canvas of a quantity (the tests read its pixels). */
  canvasOf(key: QuantityKey): HTMLCanvasElement | null {
    return this.charts.get(key)?.ctx.canvas ?? null;
  }

  /**
   * Redraws the charts once in a task of their own just after the next animation frame: the
   * first design's frame is not held back by making five charts (~40 ms), and the previews
   * of a drag, which come faster than frames, are charted once a frame, not once each.
   */
  private scheduleRebuild(): void {
    if (this.rebuildPending) return;
    this.rebuildPending = true;
    requestAnimationFrame(() =>
      setTimeout(() => {
        if (this.rebuildPending) this.rebuild();
      }, 0),
    );
  }

  private rebuild(): void {
    this.rebuildPending = false;
    const t = this.trajectory;
    if (!t || !this.element.open) return;
    const n = t.frameCount;
    this.current = seriesOf(t.frames, 0, n, this.release);
    const worlds: Series[] = [];
    const e = this.ensemble;
    let length = n;
    if (e) {
      for (let w = 0; w < e.count; w++) {
        const count = e.offsets[w + 1] - e.offsets[w];
        length = Math.max(length, count);
        worlds.push(seriesOf(e.frames, e.offsets[w], count, this.release));
      }
    }
    this.band = e ? bandOf(worlds, length) : null;
    const lastT = n > 0 ? t.frames[(n - 1) * FRAME_STRIDE + FRAME_OFFSETS.t] : 0;
    this.time = Array.from({ length }, (_, i) =>
      i < n ? t.frames[i * FRAME_STRIDE + FRAME_OFFSETS.t] : lastT + (i - n + 1) / t.fps,
    );
    for (const q of QUANTITIES) {
      const data = this.dataOf(q.key, length);
      const chart = this.charts.get(q.key);
      // The width is read (a layout) only to make a chart; the ResizeObserver keeps it after.
      if (chart) chart.setData(data);
      else this.charts.set(q.key, this.makeChart(q.key, q.label, q.unit, this.chartWidth(), data));
    }
  }

  private dataOf(key: QuantityKey, length: number): Data {
    const cur = this.current?.[key] ?? new Float64Array(0);
    const current = Array.from({ length }, (_, i) => (i < cur.length ? cur[i] : null));
    const band = this.band?.[key];
    return [
      this.time,
      current,
      band?.lo ?? new Array<null>(length).fill(null),
      band?.hi ?? new Array<null>(length).fill(null),
    ];
  }

  private makeChart(key: QuantityKey, label: string, unit: string, width: number, data: Data) {
    const holder = document.createElement('div');
    holder.className = 'explore-plot';
    holder.dataset.quantity = key;
    this.body.append(holder);
    const axis = {
      stroke: '#a9afba',
      grid: { stroke: '#2a2e36', width: 1 },
      ticks: { stroke: '#2a2e36', width: 1, size: 3 },
      font: '10px sans-serif',
    };
    const options: uPlot.Options = {
      width,
      height: CHART_HEIGHT,
      cursor: {
        sync: { key: 'hedgehog-plots' },
        drag: { x: false, y: false },
        points: { size: 5 },
      },
      legend: { show: false },
      scales: { x: { time: false } },
      axes: [
        { ...axis, size: 18, space: 40 },
        { ...axis, size: 34, space: 16 },
      ],
      series: [
        {},
        { stroke: CURRENT, width: 1.5 },
        { stroke: BAND_EDGE, width: 0.5, points: { show: false } },
        { stroke: BAND_EDGE, width: 0.5, points: { show: false } },
      ],
      bands: [{ series: [3, 2], fill: BAND_FILL }],
      hooks: {
        setCursor: [(u) => this.read(u.cursor.idx)],
        draw: [
          (u) => {
            const ctx = u.ctx;
            const { left, top, height } = u.bbox;
            const x = u.valToPos(this.playhead, 'x', true);
            ctx.save();
            ctx.strokeStyle = PLAYHEAD;
            ctx.lineWidth = Math.max(1, devicePixelRatio);
            ctx.beginPath();
            ctx.moveTo(x, top);
            ctx.lineTo(x, top + height);
            ctx.stroke();
            ctx.fillStyle = '#e6e8ec';
            ctx.font = `${11 * devicePixelRatio}px sans-serif`;
            ctx.textBaseline = 'top';
            ctx.textAlign = 'left';
            ctx.fillText(`${label} (${unit})`, left + 4 * devicePixelRatio, top + 2);
            ctx.restore();
          },
        ],
      },
    };
    return new uPlot(options, data, holder);
  }

  /** Two charts a row. */
  private chartWidth(): number {
    return Math.max(140, Math.floor(this.body.clientWidth / 2) - 6);
  }

  /** The values at frame i of every quantity, in the panel's one line. */
  private read(i: number | null | undefined): void {
    if (i === null || i === undefined || i < 0 || i >= this.time.length) {
      this.readout.textContent = 'hover a plot to read its values';
      return;
    }
    const parts = [`t ${this.time[i].toFixed(2)} s`];
    for (const q of QUANTITIES) {
      const v = this.current?.[q.key][i];
      const digits = q.key === 'tilt' ? 0 : 2;
      const lo = this.band?.[q.key].lo[i];
      const hi = this.band?.[q.key].hi[i];
      const band =
        lo !== null && lo !== undefined && hi !== null && hi !== undefined
          ? ` [${lo.toFixed(digits)}–${hi.toFixed(digits)}]`
          : '';
      const value = v === undefined || !Number.isFinite(v) ? '–' : v.toFixed(digits);
      parts.push(`${q.label.toLowerCase()} ${value}${band} ${q.unit}`);
    }
    this.readout.textContent = parts.join(' · ');
  }

  private resize(): void {
    const width = this.chartWidth();
    for (const chart of this.charts.values()) chart.setSize({ width, height: CHART_HEIGHT });
  }

  /** t and each quantity with its band, one row a frame. */
  csv(): string {
    if (this.rebuildPending) this.rebuild(); // the numbers of the latest fall, not the drawn one
    const head = ['t'];
    for (const q of QUANTITIES) head.push(q.key, `${q.key}_p10`, `${q.key}_p90`);
    const rows = [head.join(',')];
    const fmt = (v: number | null | undefined) =>
      v === null || v === undefined || !Number.isFinite(v) ? '' : String(+v.toPrecision(8));
    for (let i = 0; i < this.time.length; i++) {
      const row = [fmt(this.time[i])];
      for (const q of QUANTITIES) {
        const cur = this.current?.[q.key];
        row.push(fmt(cur && i < cur.length ? cur[i] : null));
        row.push(fmt(this.band?.[q.key].lo[i]), fmt(this.band?.[q.key].hi[i]));
      }
      rows.push(row.join(','));
    }
    return `${rows.join('\n')}\n`;
  }

  /** One picture of the charts, each under its title (their legends' first line). */
  async exportPng(): Promise<void> {
    const canvases = QUANTITIES.map((q) => this.canvasOf(q.key)).filter(
      (c): c is HTMLCanvasElement => c !== null,
    );
    if (!canvases.length) return;
    const scale = devicePixelRatio;
    const title = 16 * scale;
    const out = document.createElement('canvas');
    out.width = Math.max(...canvases.map((c) => c.width));
    out.height = canvases.reduce((s, c) => s + c.height + title, 0);
    const ctx = out.getContext('2d') as CanvasRenderingContext2D;
    ctx.fillStyle = '#16181d';
    ctx.fillRect(0, 0, out.width, out.height);
    let y = 0;
    QUANTITIES.forEach((q, i) => {
      const canvas = canvases[i];
      if (!canvas) return;
      ctx.fillStyle = '#e6e8ec';
      ctx.font = `${12 * scale}px sans-serif`;
      ctx.fillText(`${q.label} (${q.unit})`, 6 * scale, y + 12 * scale);
      ctx.drawImage(canvas, 0, y + title);
      y += canvas.height + title;
    });
    const blob = await new Promise<Blob | null>((resolve) => out.toBlob(resolve, 'image/png'));
    if (blob) download('fall-plots.png', blob);
  }
}

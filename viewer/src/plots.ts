// Live plots (uPlot) of the last seconds of trajectory rows: θ_out of the four PGs, joint
// angles, and the phase lag RH behind LH. Values are copied from the core's rows.

import uPlot from 'uplot';
import 'uplot/dist/uPlot.min.css';
import { GaitCyclePlot } from './gait-cycle-plot';

export interface PlotSpec {
  title: string;
  unit: string;
  /** Column names of the row, one series each (a name not in the row is skipped). */
  columns: string[];
  colors: string[];
  range?: [number, number];
}

/** A fixed-length ring of samples drawn by one uPlot chart. */
export class LivePlot {
  readonly plot: uPlot;
  private idx: number[];
  private cap: number;
  private t: number[] = [];
  private ys: number[][];
  private dirty = false;

  constructor(el: HTMLElement, spec: PlotSpec, columns: string[], width: number, seconds: number, sampleRate: number) {
    const present = spec.columns.map((c, i) => [c, i] as const).filter(([c]) => columns.includes(c));
    this.idx = present.map(([c]) => columns.indexOf(c));
    this.ys = present.map(() => []);
    this.cap = Math.round(seconds * sampleRate);
    const opts: uPlot.Options = {
      title: `${spec.title} (${spec.unit})`,
      width,
      height: 150,
      scales: { x: { time: false }, y: spec.range ? { range: spec.range } : { auto: true } },
      legend: { show: true, live: false },
      cursor: { show: false },
      series: [{ label: 't (s)' }, ...present.map(([c, i]) => ({ label: c, stroke: spec.colors[i % spec.colors.length], width: 1.5, points: { show: false } }))],
      axes: [{ size: 30 }, { size: 44 }],
    };
    this.plot = new uPlot(opts, [[], ...present.map(() => [])] as uPlot.AlignedData, el);
  }

  /** Adds one sample: `t` and the row it is read from (or, for a derived series, `values`). */
  add(t: number, row: ArrayLike<number>): void {
    this.t.push(t);
    for (let j = 0; j < this.idx.length; j++) this.ys[j].push(row[this.idx[j]]);
    if (this.t.length > this.cap) {
      const drop = this.t.length - this.cap;
      this.t.splice(0, drop);
      for (const y of this.ys) y.splice(0, drop);
    }
    this.dirty = true;
  }

  clear(): void {
    this.t = [];
    this.ys = this.ys.map(() => []);
    this.dirty = true;
  }

  redraw(): void {
    if (!this.dirty) return;
    this.dirty = false;
    this.plot.setData([this.t, ...this.ys] as uPlot.AlignedData);
  }

  resize(width: number): void {
    this.plot.setSize({ width, height: 150 });
  }
}

export const PG_COLORS = ['#1c7ed6', '#e8590c', '#37b24d', '#ae3ec9'];

/** The row of live plots under the stage: θ_out of the PGs, joint angles and (with two PGs or more) the phase. */
export class PlotPanel {
  plots: LivePlot[] = [];
  phasePlot: LivePlot | null = null;
  /** The gait-cycle plot (walkers only). */
  cycle: GaitCyclePlot | null = null;
  private host: HTMLElement;

  constructor(host: HTMLElement) {
    this.host = host;
  }

  /** New plots for a simulation with these columns (walker: hips and knees; network: every θ). */
  build(columns: string[], walker: boolean, sampleRate: number): void {
    const host = this.host;
    host.replaceChildren();
    for (const p of this.plots) p.plot.destroy();
    this.phasePlot?.plot.destroy();
    this.cycle?.plot.destroy();
    const cols = columns;
    const w = PlotPanel.width();
    const outs = cols.filter((c) => c.endsWith('.out')).slice(0, 4);
    const angles = walker ? ['hip_l', 'hip_r', 'knee_l', 'knee_r'] : cols.filter((c) => c.endsWith('.theta')).slice(0, 4);
    const mk = (title: string, unit: string, columns: string[], from: string[], range?: [number, number]) => {
      const d = document.createElement('div');
      host.append(d);
      return new LivePlot(d, { title, unit, columns, colors: PG_COLORS, range }, from, w, 8, sampleRate);
    };
    this.plots = [mk('θ_out of the PGs', 'rad', outs, cols), mk(walker ? 'joint angles' : 'joint angles θ', 'rad', angles, cols)];
    this.phasePlot = cols.filter((c) => c.endsWith('.out')).length >= 2 ? mk(walker ? 'phase RH behind LH' : 'phase 2nd behind 1st PG', '°', ['phase'], ['phase'], [0, 360]) : null;
    this.cycle = walker ? new GaitCyclePlot(host, w) : null;
  }

  static width(): number {
    // One plot per row on a narrow screen, three across otherwise.
    if (window.innerWidth < 760) return Math.max(200, window.innerWidth - 26);
    return Math.max(260, Math.floor((window.innerWidth - 40) / 3));
  }

  /** One sample: the row, and the phase (degrees) for the phase plot. */
  add(t: number, row: ArrayLike<number>, phase: number): void {
    for (const p of this.plots) p.add(t, row);
    this.phasePlot?.add(t, [phase]);
  }

  clear(): void {
    for (const p of this.plots) p.clear();
    this.phasePlot?.clear();
  }

  layout(): void {
    const w = PlotPanel.width();
    for (const p of this.plots) p.resize(w);
    this.phasePlot?.resize(w);
    this.cycle?.resize(w);
  }

  redraw(): void {
    for (const p of this.plots) p.redraw();
    this.phasePlot?.redraw();
  }
}

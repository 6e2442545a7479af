// The gait-cycle plot (issue 10 item 9): the left leg's hip, knee and ankle over one cycle
// (mean over the session's steady strides, from the core's `gait_cycle` through the wasm)
// against the normative band (mean ± 1 s.d., its source named in the title's tooltip).
// Only draws what the core computed.

import uPlot from 'uplot';

/** One angle over the cycle, °. */
export interface CycleCurve {
  mean: number[];
  sd: number[];
}

/** What `Sim.gaitCycle` returns (bindings/wasm/src/gait_cycle.rs). */
export interface GaitCycleData {
  cycle: { strides: number; hip: CycleCurve; knee: CycleCurve; ankle: CycleCurve | null } | null;
  band: { hip: [number, number, number][]; knee: [number, number, number][]; ankle: [number, number, number][] };
  source: string;
}

const JOINTS = [
  ['hip', '#1c7ed6'],
  ['knee', '#e8590c'],
  ['ankle', '#37b24d'],
] as const;

/** The plot's series: percent, then per joint the band's low and high and the walk's mean (NaN where missing). Pure. */
export function cycleSeries(d: GaitCycleData): number[][] {
  const pct = d.band.hip.map((r) => r[0]);
  const out: number[][] = [pct];
  for (const [j] of JOINTS) {
    const band = d.band[j];
    out.push(band.map((r) => r[1] - r[2]), band.map((r) => r[1] + r[2]));
    const c = d.cycle?.[j];
    // The walk's curve is sampled at 0…100 %; the band at its own percents.
    out.push(pct.map((p) => (c ? c.mean[Math.round(p)] ?? NaN : NaN)));
  }
  return out;
}

export class GaitCyclePlot {
  readonly plot: uPlot;
  readonly el: HTMLElement;
  /** The last data shown (for the test hook). */
  data: GaitCycleData | null = null;

  constructor(host: HTMLElement, width: number) {
    this.el = document.createElement('div');
    this.el.id = 'gait-cycle';
    host.append(this.el);
    const series: uPlot.Series[] = [{ label: '% of cycle' }];
    const bands: uPlot.Band[] = [];
    JOINTS.forEach(([j, color], i) => {
      series.push({ label: `${j} band low`, stroke: 'transparent', points: { show: false }, show: true }, { label: `${j} band high`, stroke: 'transparent', points: { show: false } }, { label: j, stroke: color, width: 2, points: { show: false } });
      bands.push({ series: [1 + 3 * i + 1, 1 + 3 * i], fill: `${color}22` });
    });
    const opts: uPlot.Options = {
      title: 'gait cycle, left leg (°) vs band',
      width,
      height: 150,
      scales: { x: { time: false, range: [0, 100] }, y: { auto: true } },
      legend: { show: true, live: false },
      cursor: { show: false },
      series,
      bands,
      axes: [{ size: 30 }, { size: 44 }],
    };
    this.plot = new uPlot(opts, [[], ...series.slice(1).map(() => [])] as uPlot.AlignedData, this.el);
    // Only the walk's curves in the legend.
    this.el.querySelectorAll('.u-legend .u-series').forEach((s) => {
      if (/band/.test(s.textContent ?? '')) (s as HTMLElement).style.display = 'none';
    });
  }

  set(d: GaitCycleData): void {
    this.data = d;
    this.el.title = `Mean over ${d.cycle?.strides ?? 0} steady strides of this session (none yet: the curves appear after the first full stride past the start). Band: ${d.source}. The ankle is flat at 0 with point feet.`;
    // uPlot draws null as a gap (a NaN would spoil the scale).
    const data = cycleSeries(d).map((ys) => ys.map((v) => (Number.isFinite(v) ? v : null)));
    this.plot.setData(data as uPlot.AlignedData);
  }

  resize(width: number): void {
    this.plot.setSize({ width, height: 150 });
  }
}

// The live session without any DOM: the loaded simulation (the core's `Sim`) and its session
// files (session.ts: the core records every accepted live change and the sample rows, nothing is
// recorded here), loading a preset, live changes (kept for the URL hash only once the core has
// accepted them), reset, and stepping sample by sample. Every call into the core that can be
// refused throws the core's message; the caller shows it.

import type { Core } from './wasm';
import { Sim } from './wasm';
import { preset } from './presets';
import { SessionRecorder } from './session';
import { styleToml, type StyleChoice } from './style';
import { randomTerrainToml, START, terrainToml, type Here, type TerrainChoice } from './terrain';

/** What changed in a session, for its listeners. */
export type SessionEvent = 'load' | 'reset' | 'change';

/** The live changes the core accepted, as the URL hash keeps them. */
export interface LiveValues {
  /** PG parameter values by `TARGET.param`, e.g. `*.c`, `LH.b`. */
  params: Record<string, number>;
  gait: Record<string, number>;
  control?: 'manual' | 'auto';
  /** The last walking style the core accepted (blended to, or the start style). */
  style?: StyleChoice;
}

/** The PG parameters a style sets (the core's style map): a style supersedes live values of these. */
export const STYLED_PARAMS = ['c', 'b', 'T1', 'T2', 'M'];

export const emptyLive = (): LiveValues => ({ params: {}, gait: {} });

export class Session {
  readonly core: Core;
  sim!: Sim;
  recorder!: SessionRecorder;
  presetId = '';
  /** Column index by name, of the current simulation's rows. */
  colIdx: Record<string, number> = {};
  headR = 0.11;
  live: LiveValues = emptyLive();
  /** Pushes the core accepted since the load or reset (shown in the test probe; the core records them for Save TOML). */
  pushes = 0;
  /** The ground outline under each foot (x0, y0, x1, y1, …). */
  terrainPts: [Float64Array, Float64Array] = [new Float64Array(), new Float64Array()];
  private listeners = new Set<(e: SessionEvent) => void>();

  constructor(core: Core) {
    this.core = core;
  }

  subscribe(l: (e: SessionEvent) => void): () => void {
    this.listeners.add(l);
    return () => this.listeners.delete(l);
  }

  private emit(e: SessionEvent): void {
    for (const l of [...this.listeners]) l(e);
  }

  get loaded(): boolean {
    return this.sim !== undefined;
  }

  /** Loads a preset (or `toml` under the preset's name). Throws, keeping the old simulation, if the core refuses it. */
  load(id: string, toml?: string): void {
    const text = toml ?? preset(id)?.toml;
    if (!text) throw new Error(`no preset ${JSON.stringify(id)}`);
    const sim = new Sim(this.core, text);
    this.sim?.free();
    this.sim = sim;
    this.presetId = id;
    this.recorder = new SessionRecorder(sim);
    this.colIdx = Object.fromEntries(sim.columns.map((c, i) => [c, i]));
    this.headR = sim.headRadius || 0.11;
    this.live = emptyLive();
    this.restarted();
    this.emit('load');
  }

  reset(): void {
    this.sim.reset();
    // The core drops the session's style blends with it.
    delete this.live.style;
    this.restarted();
    this.emit('reset');
  }

  /** After a load or reset (the core starts its session record again itself). */
  private restarted(): void {
    this.pushes = 0;
    this.readTerrain();
  }

  readTerrain(): void {
    if (this.sim.walker) this.terrainPts = [this.sim.terrain(0), this.sim.terrain(1)];
    else this.terrainPts = [new Float64Array(), new Float64Array()];
  }

  /** The PGs' names in column order (the core's layout, `Sim.pgNames`): LH, RH, LS, RS for the walker. */
  pgNames(): string[] {
    return this.sim.pgNames;
  }

  /** The PG whose values stand for "all PGs" in the controls and the keys (LH on a walker). */
  firstPg(): string {
    const names = this.pgNames();
    return names.includes('LH') ? 'LH' : names[0];
  }

  /** Where the walker is now, for placing new terrain ahead of it. */
  here(): Here {
    if (this.sim.steps === 0) return START;
    const r = this.sim.row(), c = this.colIdx;
    return { x: Math.max(r[c.toe_l_x], r[c.toe_r_x]), groundL: r[c.ground_l], groundR: r[c.ground_r], stance: r[c.stance] };
  }

  set(target: string, param: string, value: number): void {
    this.sim.set(target, param, value);
    // A change to all PGs supersedes per-PG values of that parameter.
    if (target === '*') for (const k of Object.keys(this.live.params)) if (k.endsWith(`.${param}`)) delete this.live.params[k];
    this.live.params[`${target}.${param}`] = value;
    this.emit('change');
  }

  push(target: string, value: number, duration: number): void {
    this.sim.push(target, value, duration);
    this.pushes++;
  }

  setGait(key: string, value: number): void {
    this.sim.setGait(key, value);
    this.live.gait[key] = value;
    this.emit('change');
  }

  setControl(c: 'manual' | 'auto'): void {
    this.sim.setControl(c);
    this.live.control = c;
    this.emit('change');
  }

  /**
   * Blends the walk to a style over `ch.ramp` s (before the first step: sets it as the walk's
   * start style, knee and gait rules included). Throws the core's message if refused.
   */
  blendStyle(ch: StyleChoice): void {
    if (!this.sim.walker) throw new Error(`style: this is a network scenario (${this.presetId}); styles belong to a walker`);
    if (this.sim.steps === 0) this.sim.startStyle(styleToml(ch));
    else this.sim.blendStyle(styleToml(ch), ch.ramp);
    for (const k of Object.keys(this.live.params)) if (STYLED_PARAMS.includes(k.slice(k.lastIndexOf('.') + 1))) delete this.live.params[k];
    this.live.style = { ...ch, knobs: { ...ch.knobs } };
    this.emit('change');
  }

  /**
   * Starts the walk again on a random course (a whole course from x = 0): the walk restarts,
   * keeping the accepted live values (style, parameters; gait rules and control stay in the
   * core), and the course is laid before the first step, so the session stays exact.
   */
  private layRandom(seed: number): void {
    const keep = { ...this.live, params: { ...this.live.params } };
    this.sim.reset();
    this.sim.setTerrain(randomTerrainToml(seed));
    if (keep.style) this.sim.startStyle(styleToml(keep.style));
    for (const [k, v] of Object.entries(keep.params)) {
      const dot = k.lastIndexOf('.');
      this.sim.set(k.slice(0, dot), k.slice(dot + 1), v);
    }
    this.live = keep;
    this.restarted();
  }

  /** Lays a terrain choice (not 'preset') ahead of the walker (a random course: from the start). Throws the core's message if refused. */
  layTerrain(ch: TerrainChoice, bundled: { rough: string; mixed: string }): void {
    if (!this.sim.walker) throw new Error(`terrain: this is a network scenario (${this.presetId}); terrain belongs to a walker`);
    if (ch.kind === 'random') this.checkSeed(ch.seed);
    if (ch.kind === 'random') this.layRandom(ch.seed);
    else this.sim.setTerrain(terrainToml(ch, this.here(), bundled));
    this.readTerrain();
    this.emit('change');
  }

  /** A random course's seed is tried on a scratch walker first, so a refused seed restarts nothing. */
  private checkSeed(seed: number): void {
    const probe = new Sim(this.core, `duration = 1.0\n[walker]\n${randomTerrainToml(seed)}`);
    probe.free();
  }

  /**
   * Steps n steps, visiting every sample time: the row (which the core keeps for Save CSV) is passed to `onSample`.
   * Returns the core's fault message if the state became non-finite ('' if not).
   */
  advance(n: number, onSample: (row: Float64Array) => void = () => undefined): string {
    const se = this.sim.sampleEvery;
    let steps = this.sim.steps;
    while (n > 0) {
      const k = Math.min(n, se - (steps % se));
      const faulted = this.sim.step(k);
      steps += k;
      n -= k;
      if (faulted) return this.sim.fault() || 'the simulation stopped';
      if (steps % se === 0) {
        onSample(this.sim.row());
      }
    }
    return '';
  }
}

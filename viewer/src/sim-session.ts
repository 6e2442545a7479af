// The live session without any DOM: the loaded simulation (the core's `Sim`) and its recorder
// (session.ts), loading a preset, live changes (recorded for Save TOML, and kept for the URL
// hash only once the core has accepted them), reset, and stepping sample by sample. Every call
// into the core that can be refused throws the core's message; the caller shows it.

import type { Core } from './wasm';
import { Sim } from './wasm';
import { preset } from './presets';
import { SessionRecorder } from './session';
import { START, terrainToml, type Here, type TerrainChoice } from './terrain';

/** What changed in a session, for its listeners. */
export type SessionEvent = 'load' | 'reset' | 'change';

/** The live changes the core accepted, as the URL hash keeps them. */
export interface LiveValues {
  /** PG parameter values by `TARGET.param`, e.g. `*.c`, `LH.b`. */
  params: Record<string, number>;
  gait: Record<string, number>;
  control?: 'manual' | 'auto';
}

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
    this.recorder = new SessionRecorder(sim.dt, sim.columns);
    this.colIdx = Object.fromEntries(sim.columns.map((c, i) => [c, i]));
    this.headR = sim.headRadius || 0.11;
    this.live = emptyLive();
    this.restarted();
    this.emit('load');
  }

  reset(): void {
    this.sim.reset();
    this.restarted();
    this.emit('reset');
  }

  private restarted(): void {
    this.recorder.clear();
    this.readTerrain();
    this.recorder.recordRow(this.sim.row());
  }

  readTerrain(): void {
    if (this.sim.walker) this.terrainPts = [this.sim.terrain(0), this.sim.terrain(1)];
    else this.terrainPts = [new Float64Array(), new Float64Array()];
  }

  /** The PGs' names (from the `NAME.theta` columns): LH, RH, LS, RS for the walker. */
  pgNames(): string[] {
    return this.sim.columns.filter((c) => c.endsWith('.theta')).map((c) => c.slice(0, -'.theta'.length));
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
    const step = this.sim.steps;
    this.sim.set(target, param, value);
    this.recorder.recordSet(step, target, param, value);
    // A change to all PGs supersedes per-PG values of that parameter.
    if (target === '*') for (const k of Object.keys(this.live.params)) if (k.endsWith(`.${param}`)) delete this.live.params[k];
    this.live.params[`${target}.${param}`] = value;
    this.emit('change');
  }

  push(target: string, value: number, duration: number): void {
    const step = this.sim.steps;
    this.sim.push(target, value, duration);
    this.recorder.recordPush(step, target, value, duration);
  }

  setGait(key: string, value: number): void {
    const step = this.sim.steps;
    this.sim.setGait(key, value);
    this.recorder.recordWhole(step, `walker.gait.${key}`);
    this.live.gait[key] = value;
    this.emit('change');
  }

  setControl(c: 'manual' | 'auto'): void {
    const step = this.sim.steps;
    this.sim.setControl(c);
    this.recorder.recordWhole(step, 'walker.control');
    this.live.control = c;
    this.emit('change');
  }

  /** Lays a terrain choice (not 'preset') ahead of the walker. Throws the core's message if refused. */
  layTerrain(ch: TerrainChoice, bundled: { rough: string; mixed: string }): void {
    if (!this.sim.walker) throw new Error(`terrain: this is a network scenario (${this.presetId}); terrain belongs to a walker`);
    const step = this.sim.steps;
    this.sim.setTerrain(terrainToml(ch, this.here(), bundled));
    this.recorder.recordWhole(step, 'terrain');
    this.readTerrain();
    this.emit('change');
  }

  /**
   * Steps n steps, visiting every sample time: the row is recorded and passed to `onSample`.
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
        const row = this.sim.row();
        this.recorder.recordRow(row);
        onSample(row);
      }
    }
    return '';
  }
}

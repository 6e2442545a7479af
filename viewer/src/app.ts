// The app: the loaded simulation and everything about the session — loading a preset, live
// changes (the core records them for Save TOML), the fixed-step loop — and the view state the other modules
// draw and edit (bar.ts, controls.ts, keys.ts, scene.ts, hud.ts, hash-sync.ts, crowd-mode.ts,
// save.ts). Every simulated number comes from the core; this only routes them.

import { Core, Sim } from './wasm';
import type { CrowdClient } from './crowd-client';
import { Renderer, poseOffsets, type Look } from './render';
import { PlotPanel } from './plots';
import { DEFAULT_PRESET, preset } from './presets';
import { SessionRecorder } from './session';
import { DEFAULT_TERRAIN, START, terrainToml, type Here, type TerrainChoice } from './terrain';
import { decodeHash, encodeHash, emptyState, type ViewState } from './urlstate';
import { mean } from './dom';
import type { Slider } from './sliders';
import { buildBar } from './bar';
import { buildControls, syncControls } from './controls';
import { key } from './keys';
import { draw } from './scene';
import { restore, updateHash } from './hash-sync';
import { startCrowd, stopCrowd } from './crowd-mode';
import { sessionCsv, sessionToml } from './save';

/** Ghost poses kept in strobe mode (one every strobeDt, 0.1 s by default: the last 1.6 s). */
const STROBE_POSES = 16;

export interface Ghost {
  pose: Float64Array;
  t: number;
}

export class App {
  core: Core;
  r: Renderer;
  sim!: Sim;
  presetId = DEFAULT_PRESET;
  recorder!: SessionRecorder;
  crowd: CrowdClient | null = null;
  crowdN = 100;
  crowdC: [number, number] = [0.8, 1.6];
  crowdK: [number, number] = [4, 7];
  /** Workers for the crowd (0: chosen from the crowd size and the cores; `#workers=N` in the URL sets it). */
  crowdWorkers = 0;
  paused = false;
  speed = 1;
  acc = 0;
  last = 0;
  look: Look = 'wire';
  strobe = false;
  strobeDt = 0.1;
  ghosts: Ghost[] = [];
  marks: { x: number; y: number; foot: number }[] = [];
  lastStance = -1;
  terrainChoice: TerrainChoice = { ...DEFAULT_TERRAIN };
  terrainPts: [Float64Array, Float64Array] = [new Float64Array(), new Float64Array()];
  plots = new PlotPanel(document.getElementById('plots')!);
  errors: string[] = [];
  frameMs: number[] = [];
  simMs: number[] = [];
  drawMs: number[] = [];
  frames = 0;
  hashTimer = 0;
  note = '';
  noteUntil = 0;
  hashWritten = -Infinity;
  state: ViewState = emptyState();
  inputs = new Map<string, { input: HTMLInputElement; out: HTMLOutputElement; s: Slider }>();
  headR = 0.11;
  /** Column index by name, of the current simulation's rows. */
  colIdx: Record<string, number> = {};

  constructor(core: Core) {
    this.core = core;
    this.r = new Renderer(document.getElementById('view') as HTMLCanvasElement, poseOffsets(core.walkerLayout.pose));
    buildBar(this);
    buildControls(this);
    window.addEventListener('keydown', (e) => key(this, e));
    window.addEventListener('resize', () => this.plots.layout());
    window.addEventListener('hashchange', () => {
      if (location.hash !== encodeHash(this.state)) this.restore(decodeHash(location.hash));
    });
  }

  // -------------------------------------------------------------- errors

  showError(msg: string): void {
    const e = document.getElementById('error')!;
    e.textContent = msg;
    e.hidden = msg === '';
    if (msg) this.errors.push(msg);
  }

  /** Runs a core call; its error message goes to the error bar. Returns whether it worked. */
  attempt(f: () => void): boolean {
    try {
      f();
      this.showError('');
      return true;
    } catch (err) {
      this.showError(err instanceof Error ? err.message : String(err));
      return false;
    }
  }

  // -------------------------------------------------------------- loading

  load(id: string, toml?: string): void {
    const p = preset(id);
    const text = toml ?? p?.toml;
    if (!text) {
      this.showError(`no preset ${id}`);
      return;
    }
    const sim = new Sim(this.core, text);
    this.sim?.free();
    this.sim = sim;
    this.presetId = id;
    this.recorder = new SessionRecorder(sim);
    this.colIdx = Object.fromEntries(sim.columns.map((c, i) => [c, i]));
    this.headR = sim.headRadius || 0.11;
    this.terrainChoice = { ...this.terrainChoice, kind: 'preset' };
    this.afterRestart();
    (document.getElementById('preset') as HTMLSelectElement).value = id;
    this.syncControls();
    this.plots.build(sim.columns, sim.walker, 1 / (sim.dt * sim.sampleEvery));
    this.updateHash();
  }

  /** Clears what belongs to the walk so far (after load or reset). */
  afterRestart(): void {
    this.ghosts = [];
    this.marks = [];
    this.lastStance = -1;
    this.acc = 0;
    this.readTerrain();
    this.plots.clear();
    const row = this.sim.row(), c = this.colIdx;
    this.r.cam.x = this.sim.walker ? row[c.hip_x] : 0;
    this.r.cam.y = this.sim.walker ? row[c.hip_y] - 0.2 : 0;
  }

  readTerrain(): void {
    if (this.sim.walker) this.terrainPts = [this.sim.terrain(0), this.sim.terrain(1)];
  }

  reset(): void {
    if (this.crowd) return this.startCrowd();
    this.sim.reset();
    this.afterRestart();
    this.syncControls();
  }

  /** Where the walker is now, for placing new terrain ahead of it. */
  here(): Here {
    if (this.sim.steps === 0) return START;
    const r = this.sim.row(), c = this.colIdx;
    return { x: Math.max(r[c.toe_l_x], r[c.toe_r_x]), groundL: r[c.ground_l], groundR: r[c.ground_r], stance: r[c.stance] };
  }

  // -------------------------------------------------------------- live changes (recorded)

  set(target: string, param: string, value: number): boolean {
    const ok = this.attempt(() => this.sim.set(target, param, value));
    if (ok) {
      const k = `${target}.${param}`;
      for (const key of Object.keys(this.state.params)) {
        // A change to all PGs supersedes per-PG values of that parameter.
        if (target === '*' && key.endsWith(`.${param}`)) delete this.state.params[key];
      }
      this.state.params[k] = value;
      this.updateHash();
    }
    this.syncControls();
    return ok;
  }

  push(target: string, value: number, duration: number): boolean {
    return this.attempt(() => this.sim.push(target, value, duration));
  }

  setGait(key: string, value: number): boolean {
    const ok = this.attempt(() => this.sim.setGait(key, value));
    if (ok) {
      this.state.gait[key] = value;
      this.updateHash();
    }
    this.syncControls();
    return ok;
  }

  setControl(c: 'manual' | 'auto'): boolean {
    const ok = this.attempt(() => this.sim.setControl(c));
    if (ok) {
      this.state.control = c;
      this.updateHash();
    }
    this.syncControls();
    return ok;
  }

  setTerrain(ch: TerrainChoice): boolean {
    this.terrainChoice = { ...ch };
    if (this.crowd) {
      this.startCrowd();
      this.updateHash();
      return true;
    }
    if (ch.kind === 'preset') {
      // Back to the preset's own ground: restart the preset.
      this.load(this.presetId);
      return true;
    }
    const ok = this.attempt(() => this.sim.setTerrain(terrainToml(ch, this.here(), this.bundled())));
    if (ok) {
      this.readTerrain();
      this.updateHash();
    }
    return ok;
  }

  bundled(): { rough: string; mixed: string } {
    return { rough: preset('terrain/rough')?.toml ?? '', mixed: preset('terrain/mixed_course')?.toml ?? '' };
  }

  // -------------------------------------------------------------- session files

  sessionSteps(): number {
    return this.sim.steps;
  }

  // -------------------------------------------------------------- stepping

  /** Steps the single walker n steps, visiting every sample time (rows for the session, plots, strobe). */
  advance(n: number): void {
    const se = this.sim.sampleEvery;
    let steps = this.sim.steps;
    while (n > 0) {
      const k = Math.min(n, se - (steps % se));
      const faulted = this.sim.step(k);
      steps += k;
      n -= k;
      if (faulted) {
        this.paused = true;
        this.showError(this.sim.fault());
        this.syncControls();
        return;
      }
      if (steps % se === 0) this.sample(this.sim.row());
    }
  }

  sample(row: Float64Array): void {
    const t = row[this.colIdx.t];
    this.plots.add(t, row, this.sim.phase());
    if (!this.sim.walker) return;
    const c = this.colIdx;
    const stance = row[c.stance];
    if (stance !== this.lastStance && this.lastStance >= 0) {
      const foot = stance;
      this.marks.push({ x: row[foot === 0 ? c.toe_l_x : c.toe_r_x], y: row[foot === 0 ? c.toe_l_y : c.toe_r_y], foot });
      if (this.marks.length > 40) this.marks.shift();
    }
    this.lastStance = stance;
    const lastGhost = this.ghosts[this.ghosts.length - 1];
    if (!lastGhost || t - lastGhost.t >= this.strobeDt - 1e-9) {
      this.ghosts.push({ pose: this.sim.pose(row), t });
      if (this.ghosts.length > STROBE_POSES) this.ghosts.shift();
    }
  }

  frame(now: number): void {
    const frameDt = this.last ? Math.min(0.1, (now - this.last) / 1000) : 0;
    if (this.last) {
      this.frameMs.push(now - this.last);
      if (this.frameMs.length > 240) this.frameMs.shift();
    }
    this.last = now;
    this.frames++;
    const t0 = performance.now();
    if (!this.paused) {
      // Fixed-step accumulator: wall time × speed in, whole time steps out (never the frame time as dt).
      const dt = this.sim.dt;
      this.acc += frameDt * this.speed;
      const n = Math.floor(this.acc / dt + 1e-9);
      this.acc -= n * dt;
      if (n > 0) {
        if (this.crowd) this.crowd.step(n);
        else this.advance(n);
      }
    }
    const t1 = performance.now();
    draw(this, frameDt);
    const t2 = performance.now();
    this.simMs.push(t1 - t0);
    this.drawMs.push(t2 - t1);
    if (this.simMs.length > 240) {
      this.simMs.shift();
      this.drawMs.shift();
    }
    requestAnimationFrame((t) => this.frame(t));
  }

  /** Frames per second drawn, over the last 240 frames. */
  fps(): number {
    const m = mean(this.frameMs);
    return m > 0 ? 1000 / m : NaN;
  }

  // -------------------------------------------------------------- speed, pause, single step

  setSpeed(v: number): void {
    this.speed = Math.min(4, Math.max(0.1, Math.round(v * 100) / 100));
    const s = document.getElementById('speed') as HTMLInputElement;
    s.value = String(this.speed);
    (document.getElementById('speed-out') as HTMLOutputElement).value = `${this.speed}×`;
    this.updateHash();
  }

  togglePause(): void {
    this.paused = !this.paused;
    this.syncControls();
  }

  singleStep(): void {
    this.paused = true;
    if (this.crowd) this.crowd.step(this.sim.sampleEvery);
    else this.advance(this.sim.sampleEvery);
    this.syncControls();
  }


  // -------------------------------------------------------------- in other modules

  syncControls(): void {
    syncControls(this);
  }

  updateHash(): void {
    updateHash(this);
  }

  restore(s: ViewState): void {
    restore(this, s);
  }

  startCrowd(): void {
    startCrowd(this);
  }

  stopCrowd(hash = true): void {
    stopCrowd(this, hash);
  }

  sessionToml(): string {
    return sessionToml(this);
  }

  sessionCsv(): string {
    return sessionCsv(this);
  }
}

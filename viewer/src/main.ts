// The viewer: loads the core (wasm), steps it with a fixed-step accumulator, draws, and wires
// the controls. Every simulated number comes from the core; this file only routes them.

import './style.css';
import { Core, POSE_LEN, Sim } from './wasm';
import { CrowdClient, workersFor } from './crowd-client';
import { Renderer, strobeColor, type Look } from './render';
import { LivePlot, PG_COLORS } from './plots';
import { PRESETS, DEFAULT_PRESET, preset } from './presets';
import { SessionRecorder } from './session';
import { DEFAULT_TERRAIN, START, TERRAIN_KINDS, terrainToml, replaceTerrain, type Here, type TerrainChoice, type TerrainKind } from './terrain';
import { decodeHash, encodeHash, emptyState, type ViewState } from './urlstate';
import { exportControls } from './exporters';
import { button, download, el, fmt, mean } from './dom';

// ------------------------------------------------------------------ control definitions

interface Slider {
  id: string;
  target: string;
  key: string;
  label: string;
  unit: string;
  min: number;
  max: number;
  step: number;
  tip: string;
  kind: 'pg' | 'gait';
  /** Owned by auto control (disabled then). */
  auto?: boolean;
  walkerOnly?: boolean;
}

const PG_SLIDERS: Slider[] = [
  { id: 'c', target: '*', key: 'c', label: 'c', unit: '', min: 0, max: 3, step: 0.01, kind: 'pg', auto: true, tip: 'Excitation c of all four PGs: scales the rhythm\'s amplitude (longer steps), not its frequency. Shortcut ←/→ (±0.05).' },
  { id: 'k', target: '*', key: 'k', label: 'k', unit: 'N·m/rad', min: 0.5, max: 20, step: 0.1, kind: 'pg', auto: true, tip: 'Joint stiffness k of all PGs (M·α = k(θ_out − θ) − b·ω): higher = faster rhythm, higher cadence. Shortcut ↑/↓ (±0.5).' },
  { id: 'b', target: '*', key: 'b', label: 'b', unit: 'N·m·s/rad', min: 0, max: 5, step: 0.05, kind: 'pg', auto: true, tip: 'Joint damping b of all PGs.' },
  { id: 'M', target: '*', key: 'M', label: 'M', unit: 'kg·m²', min: 0.05, max: 2, step: 0.01, kind: 'pg', tip: 'Joint inertia M of all PGs: heavier = slower rhythm.' },
  { id: 'T1', target: '*', key: 'T1', label: 'T1', unit: 's', min: 0.01, max: 0.3, step: 0.005, kind: 'pg', tip: 'Rise time constant T1 of the neurons.' },
  { id: 'T2', target: '*', key: 'T2', label: 'T2', unit: 's', min: 0.1, max: 2, step: 0.01, kind: 'pg', tip: 'Adaptation (fatigue) time constant T2 of the neurons.' },
  { id: 'B', target: '*', key: 'B', label: 'B', unit: '', min: 0, max: 6, step: 0.05, kind: 'pg', tip: 'Adaptation gain B.' },
  { id: 'W', target: '*', key: 'W', label: 'W', unit: '', min: 0, max: 6, step: 0.05, kind: 'pg', tip: 'Mutual inhibition W between the two neurons of a PG.' },
];

const HIP_SLIDERS: Slider[] = [
  { id: 'LH.c', target: 'LH', key: 'c', label: 'left hip c', unit: '', min: 0, max: 3, step: 0.01, kind: 'pg', auto: true, walkerOnly: true, tip: 'Excitation of the left hip PG only.' },
  { id: 'RH.c', target: 'RH', key: 'c', label: 'right hip c', unit: '', min: 0, max: 3, step: 0.01, kind: 'pg', auto: true, walkerOnly: true, tip: 'Excitation of the right hip PG only.' },
  { id: 'LH.b', target: 'LH', key: 'b', label: 'left hip b', unit: 'N·m·s/rad', min: 0, max: 5, step: 0.05, kind: 'pg', auto: true, walkerOnly: true, tip: 'Damping of the left hip: lower on the higher footing (paper Fig. 13: 0.4 / 1.0).' },
  { id: 'RH.b', target: 'RH', key: 'b', label: 'right hip b', unit: 'N·m·s/rad', min: 0, max: 5, step: 0.05, kind: 'pg', auto: true, walkerOnly: true, tip: 'Damping of the right hip.' },
  { id: 'LH.k', target: 'LH', key: 'k', label: 'left hip k', unit: 'N·m/rad', min: 0.5, max: 20, step: 0.1, kind: 'pg', auto: true, walkerOnly: true, tip: 'Stiffness of the left hip PG only.' },
  { id: 'RH.k', target: 'RH', key: 'k', label: 'right hip k', unit: 'N·m/rad', min: 0.5, max: 20, step: 0.1, kind: 'pg', auto: true, walkerOnly: true, tip: 'Stiffness of the right hip PG only.' },
];

const GAIT_DEFAULTS: Record<string, number> = { k_f: 0.35, a_f: 0.3, hip_offset: 0.25 };
const GAIT_SLIDERS: Slider[] = [
  { id: 'k_f', target: '', key: 'k_f', label: 'k_f', unit: 's', min: 0, max: 1, step: 0.01, kind: 'gait', walkerOnly: true, tip: 'Knee rule gain: knee flexion target k_f·(ω_hip + a_f).' },
  { id: 'a_f', target: '', key: 'a_f', label: 'a_f', unit: 'rad/s', min: -2, max: 2, step: 0.05, kind: 'gait', walkerOnly: true, tip: 'Knee rule bias a_f.' },
  { id: 'hip_offset', target: '', key: 'hip_offset', label: 'hip offset', unit: '', min: 0, max: 1, step: 0.01, kind: 'gait', walkerOnly: true, tip: 'Hip angle = θ + hip_offset·max(θ_out) over the recent window: leans the stride forward.' },
];


// ------------------------------------------------------------------ the app

/** Ghost poses kept in strobe mode (one every strobeDt, 0.1 s by default: the last 1.6 s). */
const STROBE_POSES = 16;

interface Ghost {
  pose: Float64Array;
  t: number;
}

class App {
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
  plots: LivePlot[] = [];
  phasePlot: LivePlot | null = null;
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
  private colIdx: Record<string, number> = {};

  constructor(core: Core) {
    this.core = core;
    this.r = new Renderer(document.getElementById('view') as HTMLCanvasElement);
    this.buildBar();
    this.buildControls();
    window.addEventListener('keydown', (e) => this.key(e));
    window.addEventListener('resize', () => this.layoutPlots());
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
    this.recorder = new SessionRecorder(sim.dt, sim.columns);
    this.colIdx = Object.fromEntries(sim.columns.map((c, i) => [c, i]));
    this.headR = sim.headRadius || 0.11;
    this.terrainChoice = { ...this.terrainChoice, kind: 'preset' };
    this.afterRestart();
    (document.getElementById('preset') as HTMLSelectElement).value = id;
    this.syncControls();
    this.buildPlots();
    this.updateHash();
  }

  /** Clears what belongs to the walk so far (after load or reset). */
  afterRestart(): void {
    this.recorder.clear();
    this.ghosts = [];
    this.marks = [];
    this.lastStance = -1;
    this.acc = 0;
    this.readTerrain();
    for (const p of this.plots) p.clear();
    this.phasePlot?.clear();
    const row = this.sim.row();
    this.recorder.recordRow(row);
    this.r.cam.x = this.sim.walker ? row[1] : 0;
    this.r.cam.y = this.sim.walker ? row[2] - 0.2 : 0;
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
    const step = this.sim.steps;
    const ok = this.attempt(() => this.sim.set(target, param, value));
    if (ok) {
      this.recorder.recordSet(step, target, param, value);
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
    const step = this.sim.steps;
    const ok = this.attempt(() => this.sim.push(target, value, duration));
    if (ok) this.recorder.recordPush(step, target, value, duration);
    return ok;
  }

  setGait(key: string, value: number): boolean {
    const step = this.sim.steps;
    const ok = this.attempt(() => this.sim.setGait(key, value));
    if (ok) {
      this.recorder.recordWhole(step, `walker.gait.${key}`);
      this.state.gait[key] = value;
      this.updateHash();
    }
    this.syncControls();
    return ok;
  }

  setControl(c: 'manual' | 'auto'): boolean {
    const step = this.sim.steps;
    const ok = this.attempt(() => this.sim.setControl(c));
    if (ok) {
      this.recorder.recordWhole(step, 'walker.control');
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
    const step = this.sim.steps;
    const ok = this.attempt(() => this.sim.setTerrain(terrainToml(ch, this.here(), this.bundled())));
    if (ok) {
      this.recorder.recordWhole(step, 'terrain');
      this.readTerrain();
      this.updateHash();
    }
    return ok;
  }

  bundled(): { rough: string; mixed: string } {
    return { rough: preset('terrain/rough')?.toml ?? '', mixed: preset('terrain/mixed_course')?.toml ?? '' };
  }

  // -------------------------------------------------------------- session files

  sessionToml(): string {
    const steps = this.sim.steps;
    return this.recorder.toToml(this.sim.specToml(steps * this.sim.dt), steps);
  }

  sessionSteps(): number {
    return this.sim.steps;
  }

  sessionCsv(): string {
    return this.recorder.toCsv();
  }

  // -------------------------------------------------------------- URL hash

  updateHash(): void {
    this.state.preset = this.presetId;
    this.state.terrain = this.terrainChoice.kind === 'preset' ? undefined : { ...this.terrainChoice };
    this.state.speed = this.speed === 1 ? undefined : this.speed;
    this.state.look = this.look === 'wire' ? undefined : this.look;
    this.state.strobe = this.strobe || undefined;
    this.state.crowd = this.crowd ? this.crowdN : undefined;
    this.writeHash();
  }

  /** Writes the hash at most every 200 ms (browsers throttle frequent history updates, and a slider sends many). */
  private writeHash(): void {
    const now = performance.now();
    if (now - this.hashWritten < 200) {
      if (!this.hashTimer) this.hashTimer = window.setTimeout(() => {
        this.hashTimer = 0;
        this.writeHash();
      }, 200);
      return;
    }
    this.hashWritten = now;
    const h = encodeHash(this.state);
    if (location.hash !== h) history.replaceState(null, '', h);
  }

  /** Restores a shared state: preset, terrain, control, parameters, gait, view. */
  restore(s: ViewState): void {
    this.stopCrowd(false);
    this.load(s.preset && preset(s.preset) ? s.preset : DEFAULT_PRESET);
    this.state = { ...emptyState(), preset: this.presetId };
    if (s.terrain) this.setTerrain(s.terrain);
    if (s.control) this.setControl(s.control);
    for (const [k, v] of Object.entries(s.params)) {
      const dot = k.lastIndexOf('.');
      this.set(k.slice(0, dot), k.slice(dot + 1), v);
    }
    for (const [k, v] of Object.entries(s.gait)) this.setGait(k, v);
    if (s.speed !== undefined) this.setSpeed(s.speed);
    if (s.look) this.look = s.look;
    this.strobe = !!s.strobe;
    if (s.crowd !== undefined) {
      this.crowdN = s.crowd;
      this.startCrowd();
    }
    this.syncControls();
    this.updateHash();
  }

  // -------------------------------------------------------------- crowd

  startCrowd(): void {
    const base = preset(this.presetId)?.toml ?? '';
    const text = this.terrainChoice.kind === 'preset' ? base : replaceTerrain(base, terrainToml(this.terrainChoice, START, this.bundled()));
    const client = new CrowdClient(this.core.module, text, this.crowdN, this.crowdC, this.crowdK, this.crowdWorkers || workersFor(this.crowdN, navigator.hardwareConcurrency || 2));
    client.onError = (m) => {
      this.showError(m);
      if (!client.ready && this.crowd === client) this.stopCrowd();
    };
    client.onReady = () => {
      this.showError('');
      this.syncControls();
      this.updateHash();
    };
    this.crowd?.free();
    this.crowd = client;
    this.acc = 0;
    const probe = new Sim(this.core, text);
    this.terrainPts = [probe.terrain(0), probe.terrain(1)];
    probe.free();
    this.r.cam.scale = 60;
    document.getElementById('plots')!.hidden = true;
    this.syncControls();
    this.updateHash();
  }

  stopCrowd(hash = true): void {
    this.crowd?.free();
    this.crowd = null;
    this.r.cam.scale = 150;
    document.getElementById('plots')!.hidden = false;
    if (this.sim) this.readTerrain();
    if (hash) this.updateHash();
    this.syncControls();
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
    this.recorder.recordRow(row);
    const t = row[0];
    for (const p of this.plots) p.add(t, row);
    this.phasePlot?.add(t, [this.sim.phase()]);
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
      this.ghosts.push({ pose: row.slice(1, 23), t });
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
    this.draw(frameDt);
    const t2 = performance.now();
    this.simMs.push(t1 - t0);
    this.drawMs.push(t2 - t1);
    if (this.simMs.length > 240) {
      this.simMs.shift();
      this.drawMs.shift();
    }
    requestAnimationFrame((t) => this.frame(t));
  }

  // -------------------------------------------------------------- drawing

  draw(frameDt: number): void {
    const r = this.r;
    r.resize();
    r.clear();
    if (this.crowd) return this.drawCrowd(frameDt);
    const row = this.sim.row();
    if (!this.sim.walker) {
      r.grid();
      const names = this.sim.columns.filter((c) => c.endsWith('.theta')).map((c) => c.slice(0, -6));
      r.network(names, names.map((n) => row[this.colIdx[`${n}.theta`]]), names.map((n) => row[this.colIdx[`${n}.out`]]));
      this.hud(row);
      if (this.frames % 3 === 0) this.redrawPlots();
      return;
    }
    r.follow(row[1], row[2] - 0.2, frameDt);
    r.grid();
    const [L, R] = this.terrainPts;
    const same = L.length === R.length && L.every((v, i) => v === R[i]);
    if (!same) r.terrain(R, '', '#8a9a6a');
    r.terrain(L, same ? '#e4e0cf' : '', '#6b5b3e');
    r.marks(this.marks);
    if (this.strobe) {
      const n = this.ghosts.length;
      this.ghosts.forEach((g, i) => r.figure(g.pose, 0, 'wire', this.headR, strobeColor(n > 1 ? i / (n - 1) : 1), true, 0.55));
    }
    r.figure(row, 1, this.look, this.headR, '#1d3b57', true);
    r.contacts(row, 1, this.colIdx.contact_l);
    this.hud(row);
    if (this.frames % 3 === 0) this.redrawPlots();
    // Under auto control c, k and b move by themselves: keep their (disabled) sliders current.
    if (this.frames % 15 === 0 && this.sim.auto) this.syncControls();
  }

  drawCrowd(frameDt: number): void {
    const r = this.r, crowd = this.crowd!;
    const hips = crowd.hips();
    if (!crowd.ready || hips.length === 0) {
      r.grid();
      document.getElementById('hud')!.textContent = `starting a crowd of ${this.crowdN} walkers…`;
      return;
    }
    let sum = 0;
    for (let i = 0; i < crowd.n; i++) sum += hips[i];
    const poses = crowd.poses();
    r.follow(sum / crowd.n, poses[1] + 1.2, frameDt);
    r.grid();
    const [L, R] = this.terrainPts;
    r.terrain(R, '', '#8a9a6a');
    r.terrain(L, '#e4e0cf', '#6b5b3e');
    const buckets = 8;
    const colors = Array.from({ length: buckets }, (_, b) => strobeColor(b / (buckets - 1)));
    const laneDy = Math.min(1.9, 4 / crowd.n);
    r.crowd(poses, crowd.n, POSE_LEN, laneDy, (i) => Math.min(buckets - 1, Math.floor((i / crowd.n) * buckets)), colors);
    let lo = Infinity, hi = -Infinity;
    for (let i = 0; i < crowd.n; i++) {
      lo = Math.min(lo, hips[i]);
      hi = Math.max(hi, hips[i]);
    }
    const fps = this.fps();
    document.getElementById('hud')!.textContent =
      `crowd: ${crowd.n} walkers   t = ${fmt(crowd.steps * this.sim.dt, 2)} s${crowd.dropped ? `  (${fmt(crowd.dropped * this.sim.dt, 1)} s behind real time)` : ''}\n` +
      `c ${this.crowdC[0]}–${this.crowdC[1]} (blue → red), k ${this.crowdK[0]}–${this.crowdK[1]}\n` +
      `hips from x = ${fmt(lo, 2)} to ${fmt(hi, 2)} m\n` +
      `${fmt(fps, 0)} fps   step (${crowd.workers.length} worker${crowd.workers.length > 1 ? 's' : ''}) ${fmt(mean(crowd.workerMs), 1)} ms   draw ${fmt(mean(this.drawMs), 1)} ms`;
  }

  hud(row: Float64Array): void {
    const s = this.sim.stats(), c = this.colIdx;
    const lines = [`t = ${fmt(row[0], 2)} s   ${this.paused ? 'paused' : `${this.speed}×`}   ${this.sim.walker ? (this.sim.auto ? 'auto' : 'manual') : 'network'}`];
    if (this.sim.walker) {
      lines.push(`speed ${fmt(s.speed, 2)} m/s   cadence ${fmt(s.cadence, 0)} steps/min`);
      lines.push(`step length ${fmt(s.stepLength, 3)} m   steps ${s.steps}`);
      for (const pg of ['LH', 'RH', 'LS', 'RS']) lines.push(`${pg}  c ${fmt(row[c[`${pg}.c`]], 2)}  k ${fmt(row[c[`${pg}.k`]], 2)}  b ${fmt(row[c[`${pg}.b`]], 2)}`);
    }
    if (this.recorder.truncated) lines.push('session CSV full (10 min): later rows are not kept');
    if (this.note && performance.now() < this.noteUntil) lines.push(this.note);
    lines.push(`phase ${this.sim.columns[1]?.split('.')[0] === 'hip_x' ? 'LH–RH' : '2nd–1st'} ${fmt(this.sim.phase(), 1)}°   ${fmt(this.fps(), 0)} fps`);
    document.getElementById('hud')!.textContent = lines.join('\n');
  }

  fps(): number {
    const m = mean(this.frameMs);
    return m > 0 ? 1000 / m : NaN;
  }

  // -------------------------------------------------------------- plots

  buildPlots(): void {
    const host = document.getElementById('plots')!;
    host.replaceChildren();
    for (const p of this.plots) p.plot.destroy();
    this.phasePlot?.plot.destroy();
    const cols = this.sim.columns;
    const rate = 1 / (this.sim.dt * this.sim.sampleEvery);
    const w = this.plotWidth();
    const outs = cols.filter((c) => c.endsWith('.out')).slice(0, 4);
    const angles = this.sim.walker ? ['hip_l', 'hip_r', 'knee_l', 'knee_r'] : cols.filter((c) => c.endsWith('.theta')).slice(0, 4);
    const mk = (title: string, unit: string, columns: string[], from: string[], range?: [number, number]) => {
      const d = el('div');
      host.append(d);
      return new LivePlot(d, { title, unit, columns, colors: PG_COLORS, range }, from, w, 8, rate);
    };
    this.plots = [mk('θ_out of the PGs', 'rad', outs, cols), mk(this.sim.walker ? 'joint angles' : 'joint angles θ', 'rad', angles, cols)];
    this.phasePlot = cols.filter((c) => c.endsWith('.out')).length >= 2 ? mk(this.sim.walker ? 'phase RH behind LH' : 'phase 2nd behind 1st PG', '°', ['phase'], ['phase'], [0, 360]) : null;
  }

  plotWidth(): number {
    return Math.max(260, Math.floor((window.innerWidth - 40) / 3));
  }

  layoutPlots(): void {
    const w = this.plotWidth();
    for (const p of this.plots) p.resize(w);
    this.phasePlot?.resize(w);
  }

  redrawPlots(): void {
    for (const p of this.plots) p.redraw();
    this.phasePlot?.redraw();
  }

  // -------------------------------------------------------------- controls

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

  nudge(key: 'c' | 'k', delta: number): void {
    if (this.crowd) return;
    const v = this.sim.get('LH', key) + delta;
    this.set('*', key, Math.round(v * 1000) / 1000);
  }

  key(e: KeyboardEvent): void {
    const t = e.target as HTMLElement;
    if (t && (t.tagName === 'INPUT' && (t as HTMLInputElement).type !== 'range' && (t as HTMLInputElement).type !== 'checkbox')) return;
    if (t && (t.tagName === 'SELECT' || t.tagName === 'TEXTAREA')) return;
    const k = e.key;
    const act: Record<string, () => void> = {
      ' ': () => this.togglePause(),
      ArrowRight: () => this.nudge('c', 0.05),
      ArrowLeft: () => this.nudge('c', -0.05),
      ArrowUp: () => this.nudge('k', 0.5),
      ArrowDown: () => this.nudge('k', -0.5),
      '.': () => this.singleStep(),
      r: () => this.reset(),
      p: () => this.pushButton(1),
      s: () => {
        this.strobe = !this.strobe;
        this.syncControls();
        this.updateHash();
      },
      w: () => {
        this.look = this.look === 'wire' ? 'filled' : 'wire';
        this.syncControls();
        this.updateHash();
      },
      ']': () => this.setSpeed(this.speed * 2),
      '[': () => this.setSpeed(this.speed / 2),
    };
    const f = act[k];
    if (f) {
      e.preventDefault();
      f();
    }
  }

  pushButton(sign: number): void {
    const v = Number((document.getElementById('push-value') as HTMLInputElement).value) * sign;
    const d = Number((document.getElementById('push-duration') as HTMLInputElement).value);
    const target = (document.getElementById('push-target') as HTMLSelectElement).value;
    this.push(this.sim.walker ? target : '*', v, d);
  }

  buildBar(): void {
    const bar = document.getElementById('bar')!;
    const sel = el('select', { id: 'preset', title: 'Preset: every scenario of scenarios/paper and scenarios/terrain, the same files the command line runs' });
    for (const p of PRESETS) sel.append(el('option', { value: p.id, text: `${p.id} — ${p.name}` }));
    sel.addEventListener('change', () => {
      this.stopCrowd(false);
      this.state = emptyState();
      this.attempt(() => this.load(sel.value));
    });
    const speed = el('input', { id: 'speed', type: 'range', min: '0.1', max: '4', step: '0.1', value: '1', title: 'Simulation speed, 0.1× to 4× real time (shortcut [ and ]: halve, double)' });
    speed.addEventListener('input', () => this.setSpeed(Number(speed.value)));
    const look = el('select', { id: 'look', title: 'Look: the paper\'s wireframe or a filled figure (shortcut w)' }, el('option', { value: 'wire', text: 'wireframe' }), el('option', { value: 'filled', text: 'filled' }));
    look.addEventListener('change', () => {
      this.look = look.value as Look;
      this.updateHash();
    });
    const strobe = el('input', { id: 'strobe', type: 'checkbox', title: 'Strobe: ghost poses every 0.1 s, blue (old) to red (new), like the paper\'s figures (shortcut s)' });
    strobe.addEventListener('change', () => {
      this.strobe = strobe.checked;
      this.ghosts = [];
      this.updateHash();
    });
    const sdt = el('input', { id: 'strobe-dt', class: 'num', type: 'number', min: '0.02', max: '2', step: '0.05', value: String(this.strobeDt), title: 'Strobe interval Δt: time between ghost poses, s' });
    sdt.addEventListener('change', () => {
      const v = Number(sdt.value);
      if (Number.isFinite(v) && v >= 0.02 && v <= 2) this.strobeDt = v;
      sdt.value = String(this.strobeDt);
      this.ghosts = [];
    });
    bar.append(
      el('h1', { text: 'cpgwalk' }),
      sel,
      button('Pause', 'Pause / run (shortcut space)', () => this.togglePause(), 'pause'),
      button('Step', 'Single step: advance one trajectory sample (5 ms at the presets\' 200 Hz; shortcut .)', () => this.singleStep(), 'step'),
      button('Reset', 'Restart the walk from its start (live parameter changes and pushes are dropped; terrain, gait and control stay; shortcut r)', () => this.reset(), 'reset'),
      el('label', { title: speed.title }, 'speed', speed, el('output', { id: 'speed-out', text: '1×' })),
      look,
      el('label', { title: strobe.title }, strobe, 'strobe'),
      el('label', { title: sdt.title }, 'Δt', sdt, 's'),
      button('Share', 'Copy a link whose #hash holds the preset, parameters, terrain and view', () => this.share(), 'share'),
      button('Save TOML', 'Download this session as a scenario: `cpgwalk run session.toml --out DIR` replays the walk (slider changes become its [[schedule]], pushes its [[disturbance]])', () => download('session.toml', this.sessionToml(), 'application/toml'), 'save-toml'),
      button('Save CSV', 'Download this session\'s trajectory (the columns of trajectory.csv, every 5 ms)', () => download('session.csv', this.sessionCsv(), 'text/csv'), 'save-csv'),
      exportControls(this),
    );
  }

  share(): void {
    this.updateHash();
    const url = location.href;
    navigator.clipboard?.writeText(url).catch(() => undefined);
    this.showError('');
    this.note = `link: ${url}`;
    this.noteUntil = performance.now() + 4000;
  }

  buildControls(): void {
    const box = document.getElementById('controls')!;
    const slider = (s: Slider) => {
      const input = el('input', { type: 'range', min: String(s.min), max: String(s.max), step: String(s.step), id: `in-${s.id}`, title: `${s.tip}${s.unit ? ` Unit: ${s.unit}.` : ''}` });
      const out = el('output', { id: `out-${s.id}` });
      input.addEventListener('input', () => {
        const v = Number(input.value);
        if (s.kind === 'pg') this.set(s.target, s.key, v);
        else this.setGait(s.key, v);
      });
      this.inputs.set(s.id, { input, out, s });
      const label = el('label', { for: input.id, text: s.label });
      if (s.unit) label.append(el('span', { class: 'unit', text: s.unit }));
      return el('div', { class: 'row', title: input.title }, label, input, out);
    };
    const section = (title: string, tip: string, ...kids: Node[]) => box.append(el('h2', { text: title, title: tip }), ...kids);

    section('Pattern generators (all four)', 'Parameters of every PG; changes apply from the next step, live', ...PG_SLIDERS.map(slider));
    section('Per hip (uneven ground)', 'The hip PGs one at a time: e.g. lower b on the higher footing (paper Fig. 13)', ...HIP_SLIDERS.map(slider));
    section('Gait rules', 'The walker\'s knee rule and hip offset (walker.gait in the scenario format)', ...GAIT_SLIDERS.map(slider));

    const manual = el('input', { type: 'radio', name: 'control', id: 'control-manual', value: 'manual', title: 'Manual: c, k and b are yours' });
    const auto = el('input', { type: 'radio', name: 'control', id: 'control-auto', value: 'auto', title: 'Auto: the terrain-adaptive controller sets c, k and b from the ground ahead' });
    manual.addEventListener('change', () => this.setControl('manual'));
    auto.addEventListener('change', () => this.setControl('auto'));
    section('Control', 'Who sets c, k and b', el('div', { class: 'buttons' }, el('label', { title: manual.title }, manual, 'manual'), el('label', { title: auto.title }, auto, 'auto')));

    const target = el('select', { id: 'push-target', title: 'Which PGs the push goes into' }, ...['hips', 'LH', 'RH', '*'].map((t) => el('option', { value: t, text: t === '*' ? 'all PGs' : t })));
    const pv = el('input', { id: 'push-value', class: 'num', type: 'number', value: '0.6', step: '0.1', title: 'Push size: added to the feedback f of the PGs, rad' });
    const pd = el('input', { id: 'push-duration', class: 'num', type: 'number', value: '0.2', step: '0.05', min: '0', title: 'Push duration, s' });
    section('Push (disturbance, paper Fig. 4)', 'Adds a value to the PGs\' feedback for a moment: watch the rhythm recover',
      el('div', { class: 'buttons' }, target, pv, el('span', { text: 'rad' }), pd, el('span', { text: 's' })),
      el('div', { class: 'buttons' }, button('Push +', 'Push forward (shortcut p)', () => this.pushButton(1), 'push-plus'), button('Push −', 'Push backward', () => this.pushButton(-1), 'push-minus')));

    const kind = el('select', { id: 'terrain-kind', title: 'Ground ahead: the new ground starts just ahead of the walker, which adapts while walking' }, ...TERRAIN_KINDS.map((k) => el('option', { value: k, text: k === 'preset' ? "preset's own" : k.replace('_', ' ') })));
    const num = (id: string, label: string, unit: string, v: number, step: number, tip: string) => {
      const i = el('input', { id: `terrain-${id}`, class: 'num', type: 'number', value: String(v), step: String(step), title: `${tip} (${unit})` });
      return { i, row: el('div', { class: 'row', title: i.title }, el('label', { text: `${label} (${unit})` }), i, el('span')) };
    };
    const fields = {
      slope: num('slope', 'slope', '°', 5, 1, 'Slope angle, + uphill'),
      rise: num('rise', 'stair rise', 'm', 0.15, 0.01, 'Height of each stair'),
      run: num('run', 'stair run', 'm', 0.3, 0.01, 'Depth of each tread'),
      count: num('count', 'stairs', 'count', 15, 1, 'Number of stairs'),
      left: num('left', 'left height', 'm', 0.3, 0.05, 'Footing height under the left foot (uneven)'),
      right: num('right', 'right height', 'm', 0, 0.05, 'Footing height under the right foot (uneven)'),
    };
    const apply = () => {
      const ch: TerrainChoice = { ...this.terrainChoice, kind: kind.value as TerrainKind };
      for (const [k, f] of Object.entries(fields)) (ch as unknown as Record<string, number>)[k] = Number(f.i.value);
      this.setTerrain(ch);
    };
    kind.addEventListener('change', apply);
    section('Terrain', 'Pick and edit the ground', el('div', { class: 'buttons' }, kind, button('Apply', 'Lay the edited ground ahead of the walker', apply, 'terrain-apply')), ...Object.values(fields).map((f) => f.row));

    const n = el('input', { id: 'crowd-n', class: 'num', type: 'number', min: '1', max: '2000', value: String(this.crowdN), title: 'Number of walkers, 1–2000' });
    const range = (id: string, v: [number, number], tip: string) => [0, 1].map((j) => el('input', { id: `crowd-${id}${j}`, class: 'num', type: 'number', step: '0.1', value: String(v[j]), title: tip }));
    const cr = range('c', this.crowdC, 'Spread of c across the crowd (from, to)');
    const kr = range('k', this.crowdK, 'Spread of k across the crowd (from, to)');
    const start = () => {
      this.crowdN = Math.min(2000, Math.max(1, Math.round(Number(n.value))));
      this.crowdC = [Number(cr[0].value), Number(cr[1].value)];
      this.crowdK = [Number(kr[0].value), Number(kr[1].value)];
      this.startCrowd();
    };
    section('Crowd', 'Many walkers on the same ground with a spread of c and k, all stepped by one wasm call per frame',
      el('div', { class: 'buttons' }, el('span', { text: 'walkers' }), n, button('Start crowd', 'Start N walkers of the current preset and terrain', start, 'crowd-start'), button('Single walker', 'Back to one walker', () => this.stopCrowd(), 'crowd-stop')),
      el('div', { class: 'buttons' }, el('span', { text: 'c' }), ...cr, el('span', { text: 'k' }), ...kr));

    section('Keys', 'Keyboard shortcuts',
      el('div', { class: 'note', text: '' }, el('kbd', { text: 'space' }), ' pause  ', el('kbd', { text: '← →' }), ' c ∓0.05  ', el('kbd', { text: '↑ ↓' }), ' k ±0.5  ', el('kbd', { text: '.' }), ' step  ', el('kbd', { text: 'r' }), ' reset  ', el('kbd', { text: 'p' }), ' push  ', el('kbd', { text: 's' }), ' strobe  ', el('kbd', { text: 'w' }), ' look  ', el('kbd', { text: '[ ]' }), ' speed'),
      el('div', { class: 'note', text: 'Save TOML writes the session as a scenario; live gait, terrain and control changes are saved as whole-walk settings (a schedule cannot express them), so the replay matches up to the first such change.' }));
  }

  /** Shows the core's current values in the controls. */
  syncControls(): void {
    if (!this.sim) return;
    const walker = this.sim?.walker ?? true;
    const auto = walker && this.sim?.auto;
    for (const { input, out, s } of this.inputs.values()) {
      let v: number;
      if (s.kind === 'pg') v = this.sim.get(s.target === '*' ? (walker ? 'LH' : this.sim.columns[1].split('.')[0]) : s.target, s.key);
      else {
        v = walker ? this.sim.gait(s.key) : NaN;
        if (Number.isNaN(v)) v = GAIT_DEFAULTS[s.key];
      }
      if (document.activeElement !== input) input.value = String(v);
      out.value = fmt(v, s.step < 0.01 ? 3 : 2);
      input.disabled = !!this.crowd || (s.walkerOnly && !walker) || (s.auto && auto) || false;
    }
    const m = document.getElementById('control-manual') as HTMLInputElement, a = document.getElementById('control-auto') as HTMLInputElement;
    m.checked = !auto;
    a.checked = !!auto;
    m.disabled = a.disabled = !walker || !!this.crowd;
    (document.getElementById('pause') as HTMLButtonElement).textContent = this.paused ? 'Run' : 'Pause';
    (document.getElementById('look') as HTMLSelectElement).value = this.look;
    (document.getElementById('strobe') as HTMLInputElement).checked = this.strobe;
    (document.getElementById('terrain-kind') as HTMLSelectElement).value = this.terrainChoice.kind;
  }
}

// ------------------------------------------------------------------ start, and the test hook

declare global {
  interface Window {
    cpgwalk: unknown;
  }
}

async function main(): Promise<void> {
  const errors: string[] = [];
  try {
    const core = await Core.load(fetch(new URL('cpgwalk.wasm', document.baseURI)));
    const app = new App(core);
    app.crowdWorkers = Math.max(0, Math.min(8, Number(new URLSearchParams(location.hash.slice(1)).get('workers')) || 0));
    const s = decodeHash(location.hash);
    if (location.hash.length > 1) app.restore(s);
    else app.load(DEFAULT_PRESET);
    window.cpgwalk = {
      app,
      ready: true,
      errors: app.errors,
      state: () => {
        const sim = app.sim, row = sim.row();
        const c = Object.fromEntries(sim.columns.map((n, i) => [n, row[i]]));
        return { t: sim.t, steps: sim.steps, walker: sim.walker, row: c, stats: sim.stats(), phase: sim.phase(), fault: sim.fault(), paused: app.paused, speed: app.speed, crowd: app.crowd?.n ?? 0, preset: app.presetId, fps: app.fps(), exact: app.recorder.exact, auto: sim.walker && sim.auto };
      },
      perf: () => ({ fps: app.fps(), frameMs: mean(app.frameMs), simMs: mean(app.simMs), drawMs: mean(app.drawMs), frames: app.frames }),
      /** Steps synchronously (as the frame loop does, sample by sample). */
      advance: (n: number) => app.advance(n),
      pause: (p: boolean) => {
        app.paused = p;
        app.syncControls();
      },
      set: (t: string, p: string, v: number) => app.set(t, p, v),
      push: (t: string, v: number, d: number) => app.push(t, v, d),
      sessionToml: () => app.sessionToml(),
      sessionCsv: () => app.sessionCsv(),
    };
    requestAnimationFrame((t) => app.frame(t));
  } catch (err) {
    errors.push(String(err));
    const e = document.getElementById('error')!;
    e.hidden = false;
    e.textContent = `The viewer could not start: ${err instanceof Error ? err.message : String(err)}`;
    window.cpgwalk = { ready: false, errors };
  }
}

void main();

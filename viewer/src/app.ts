// The app: implements the actions (actions.ts) over the session (sim-session.ts, no DOM) and
// the view store (store.ts), and runs the fixed-step loop. Modules never import this file: they
// get the narrow interface they need from main.ts, which builds and wires everything.

import type { Core } from './wasm';
import type { ControlActions, KeyActions, Messages } from './actions';
import type { Controls } from './controls';
import { CrowdMode } from './crowd-mode';
import { mean } from './dom';
import type { ErrorBar } from './errors';
import { HashSync, hashStateOf, restoreLive } from './hash-sync';
import type { Hud } from './hud';
import type { PlotPanel } from './plots';
import { DEFAULT_PRESET, preset } from './presets';
import type { Look, Renderer } from './render';
import { draw, type CrowdLayout } from './scene';
import type { Session } from './sim-session';
import { STROBE_DT_MAX, STROBE_DT_MIN, type ViewStore } from './store';
import { replaceTerrain, START, terrainToml, type TerrainChoice } from './terrain';
import { Trail, type TrailColumns } from './trail';
import { sessionToml, type SaveSource } from './save';
import type { StyleChoice } from './style';
import { decodeHash, ignoredKeys, type ViewState } from './urlstate';

export interface AppParts {
  core: Core;
  session: Session;
  store: ViewStore;
  errors: ErrorBar;
  r: Renderer;
  plots: PlotPanel;
  /** The plots' box (hidden in crowd mode). */
  plotsEl: HTMLElement;
  hud: Hud;
}

export class App implements KeyActions, ControlActions, Messages, SaveSource {
  readonly core: Core;
  readonly session: Session;
  readonly store: ViewStore;
  readonly errors: ErrorBar;
  readonly r: Renderer;
  readonly plots: PlotPanel;
  readonly plotsEl: HTMLElement;
  readonly hud: Hud;
  readonly trail = new Trail();
  readonly crowdMode = new CrowdMode();
  readonly hash: HashSync;
  controls!: Controls;
  acc = 0;
  last = 0;
  frames = 0;
  frameMs: number[] = [];
  simMs: number[] = [];
  drawMs: number[] = [];
  note = '';
  noteUntil = 0;
  /** Where the crowd was drawn last (null: no crowd drawn). */
  crowdLayout: CrowdLayout | null = null;

  constructor(p: AppParts) {
    this.core = p.core;
    this.session = p.session;
    this.store = p.store;
    this.errors = p.errors;
    this.r = p.r;
    this.plots = p.plots;
    this.plotsEl = p.plotsEl;
    this.hud = p.hud;
    this.hash = new HashSync(() => hashStateOf(this.session.presetId, this.session.live, this.store.view));
  }

  /** The single walker's simulation (for the test hook and the benchmark). */
  get sim() {
    return this.session.sim;
  }

  /** The running crowd, or null. */
  get crowd() {
    return this.crowdMode.client;
  }

  get paused(): boolean {
    return this.store.view.paused;
  }

  // -------------------------------------------------------------- errors

  showError(msg: string): void {
    this.errors.showError(msg);
  }

  /** Runs a core call; its error message goes to the error bar. Returns whether it worked. */
  attempt(f: () => void, what = ''): boolean {
    try {
      f();
      this.showError('');
      return true;
    } catch (err) {
      this.showError(`${what}${err instanceof Error ? err.message : String(err)}`);
      return false;
    }
  }

  // -------------------------------------------------------------- loading

  loadPreset(id: string): void {
    this.stopCrowd();
    this.load(id);
  }

  load(id: string, toml?: string): boolean {
    const ok = this.attempt(() => this.session.load(id, toml));
    if (ok) {
      this.afterRestart();
      this.store.update({ terrain: { ...this.store.view.terrain, kind: 'preset' } });
      this.plots.build(this.session.sim.columns, this.session.sim.walker, 1 / (this.session.sim.dt * this.session.sim.sampleEvery));
    }
    this.changed();
    return ok;
  }

  /** Clears what belongs to the walk so far (after load or reset). */
  private afterRestart(): void {
    const sim = this.session.sim, c = this.session.colIdx;
    this.trail.clear(sim.t);
    this.acc = 0;
    this.plots.clear();
    const row = sim.row();
    this.r.cam.x = sim.walker ? row[c.hip_x] : 0;
    this.r.cam.y = sim.walker ? row[c.hip_y] - 0.2 : 0;
  }

  reset(): void {
    if (this.crowd) {
      this.restartCrowd();
      return;
    }
    this.session.reset();
    this.afterRestart();
    this.changed();
  }

  /** The controls and the hash show the session and view as they are now. */
  changed(): void {
    this.controls?.sync(this.session, this.store.view);
    this.hash.update();
  }

  // -------------------------------------------------------------- live changes (the core records them)

  set(target: string, param: string, value: number): boolean {
    const ok = this.attempt(() => this.session.set(target, param, value));
    if (!ok) this.changed();
    return ok;
  }

  nudge(param: 'c' | 'k', delta: number): void {
    if (this.crowd) return this.tell('c and k belong to the crowd\'s spread in crowd mode');
    const v = this.session.sim.get(this.session.firstPg(), param) + delta;
    this.set('*', param, Math.round(v * 1000) / 1000);
  }

  pushFromPanel(sign: 1 | -1): boolean {
    if (this.crowd) {
      this.showError('push: pushes act on the single walker; press "Single walker" to push (the crowd is not pushed)');
      return false;
    }
    const p = this.controls.pushFields(sign);
    return this.push(this.session.sim.walker ? p.target : '*', p.value, p.duration);
  }

  push(target: string, value: number, duration: number): boolean {
    if (this.crowd) return false;
    const t = this.session.sim.t;
    const ok = this.attempt(() => this.session.push(target, value, duration));
    if (ok) this.trail.push = { start: t, end: t + duration, sign: Math.sign(value) || 1 };
    return ok;
  }

  setGait(key: string, value: number): boolean {
    const ok = this.attempt(() => this.session.setGait(key, value));
    if (!ok) this.changed();
    return ok;
  }

  setControl(c: 'manual' | 'auto'): boolean {
    const ok = this.attempt(() => this.session.setControl(c));
    if (!ok) this.changed();
    return ok;
  }

  /** Lays a terrain; only one the core accepts becomes the view's terrain (and reaches the hash). */
  setTerrain(ch: TerrainChoice): boolean {
    let ok: boolean;
    if (this.crowd) {
      ok = this.attempt(() => this.startCrowdOn(this.crowdText(ch)), 'terrain: ');
    } else if (ch.kind === 'preset') {
      // Back to the preset's own ground: restart the preset.
      ok = this.load(this.session.presetId);
    } else {
      ok = this.attempt(() => this.session.layTerrain(ch, this.bundled()), 'terrain: ');
      // A random course is a whole course: the walk started again on it.
      if (ok && ch.kind === 'random') this.afterRestart();
    }
    if (ok) this.store.update({ terrain: { ...ch } });
    this.changed();
    return ok;
  }

  /** Blends to a walking style (the Style panel, a shared link); only an accepted one reaches the hash. */
  blendStyle(ch: StyleChoice): boolean {
    if (this.crowd) {
      this.showError('style: styles act on the single walker; press "Single walker" first');
      return false;
    }
    const ok = this.attempt(() => this.session.blendStyle(ch), 'style: ');
    if (!ok) this.changed();
    return ok;
  }

  bundled(): { rough: string; mixed: string } {
    return { rough: preset('terrain/rough')?.toml ?? '', mixed: preset('terrain/mixed_course')?.toml ?? '' };
  }

  // -------------------------------------------------------------- crowd

  private crowdText(ch: TerrainChoice): string {
    const base = preset(this.session.presetId)?.toml ?? '';
    return ch.kind === 'preset' ? base : replaceTerrain(base, terrainToml(ch, START, this.bundled()));
  }

  startCrowd(s: { n: number; c: [number, number]; k: [number, number] }): void {
    const before = this.store.view.crowd;
    this.store.update({ crowd: { ...before, ...s } });
    if (!this.restartCrowd()) this.store.update({ crowd: { ...before, on: !!this.crowd } });
  }

  /** (Re)starts the crowd with the store's settings and terrain; an error leaves the single walker. */
  restartCrowd(): boolean {
    return this.attempt(() => this.startCrowdOn(this.crowdText(this.store.view.terrain)), 'crowd: ');
  }

  private startCrowdOn(text: string): void {
    const settings = { ...this.store.view.crowd, on: true };
    this.crowdMode.start(this.core, text, settings, (m) => {
      this.showError(m);
      if (this.crowd && !this.crowd.ready) this.stopCrowd();
    }, () => this.changed());
    this.acc = 0;
    this.plotsEl.hidden = true;
    this.store.update({ crowd: settings });
    this.changed();
  }

  stopCrowd(): void {
    if (!this.crowd && !this.store.view.crowd.on) return;
    this.crowdMode.stop();
    this.r.cam.scale = 150;
    this.plotsEl.hidden = false;
    this.store.update({ crowd: { ...this.store.view.crowd, on: false } });
    this.changed();
  }

  // -------------------------------------------------------------- view

  togglePause(): void {
    this.store.update({ paused: !this.store.view.paused });
  }

  pause(p: boolean): void {
    this.store.update({ paused: p });
  }

  setSpeed(v: number): void {
    this.store.update({ speed: v });
  }

  scaleSpeed(f: number): void {
    this.store.update({ speed: this.store.view.speed * f });
  }

  setLook(l: Look): void {
    this.store.update({ look: l });
  }

  toggleLook(): void {
    this.setLook(this.store.view.look === 'wire' ? 'filled' : 'wire');
  }

  setStrobe(on: boolean): void {
    this.trail.ghosts = [];
    this.store.update({ strobe: on });
  }

  toggleStrobe(): void {
    this.setStrobe(!this.store.view.strobe);
  }

  setStrobeDt(v: number): void {
    if (Number.isFinite(v) && v >= STROBE_DT_MIN && v <= STROBE_DT_MAX) {
      this.trail.ghosts = [];
      this.store.update({ strobeDt: v });
    } else this.showError(`strobe Δt = ${v}: must be a number from ${STROBE_DT_MIN} to ${STROBE_DT_MAX} s`);
    this.changed();
  }

  share(): void {
    this.hash.flush();
    const url = location.href;
    navigator.clipboard?.writeText(url).catch(() => undefined);
    this.showError('');
    this.tell(`link: ${url}`);
  }

  /** A note in the HUD for 4 s. */
  tell(note: string): void {
    this.note = note;
    this.noteUntil = performance.now() + 4000;
  }

  /** Restores a shared state: preset, terrain, control, parameters, gait, view. Every refused value is listed. */
  restore(s: ViewState, ignored: string[] = []): void {
    this.stopCrowd();
    this.hash.holding = true;
    this.errors.batch(() => {
      if (ignored.length) this.showError(`link: ignored ${ignored.join(', ')} (not a preset name, number or choice this viewer knows)${s.preset ? '' : `; showing ${DEFAULT_PRESET}`}`);
      restoreLive(this, s, (id) => preset(id) !== undefined, DEFAULT_PRESET);
      this.store.update({ speed: s.speed ?? 1, look: s.look ?? 'wire', strobe: !!s.strobe, strobeDt: s.strobeDt ?? 0.1 });
      if (s.terrain) this.controls.showTerrain(s.terrain);
      if (s.crowd !== undefined) this.startCrowd({ ...this.store.view.crowd, n: s.crowd });
    });
    this.hash.holding = false;
    this.changed();
    this.hash.flush();
  }

  restoreHash(hash: string): void {
    if (hash !== this.hash.hash()) this.restore(decodeHash(hash), ignoredKeys(hash));
  }

  // -------------------------------------------------------------- stepping

  /** Steps the single walker n steps, visiting every sample time (rows for the session, plots, strobe). */
  advance(n: number): void {
    const sim = this.session.sim, c = this.session.colIdx;
    const walker = sim.walker;
    const strobeDt = this.store.view.strobeDt;
    const pose = (row: Float64Array) => () => sim.pose(row);
    const fault = this.session.advance(n, (row) => {
      this.plots.add(row[c.t], row, sim.phase());
      if (walker) this.trail.sample(row, c as unknown as TrailColumns, pose(row), strobeDt);
    });
    if (fault) {
      this.store.update({ paused: true });
      this.showError(fault);
    }
  }

  singleStep(): void {
    this.store.update({ paused: true });
    if (this.crowd) this.crowd.step(this.session.sim.sampleEvery);
    else this.advance(this.session.sim.sampleEvery);
    this.controls.sync(this.session, this.store.view);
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
    const v = this.store.view;
    if (!v.paused) {
      // Fixed-step accumulator: wall time × speed in, whole time steps out (never the frame time as dt).
      const dt = this.session.sim.dt;
      this.acc += frameDt * v.speed;
      const n = Math.floor(this.acc / dt + 1e-9);
      this.acc -= n * dt;
      if (n > 0) {
        if (this.crowd) this.crowd.step(n);
        else this.advance(n);
      }
    }
    const t1 = performance.now();
    this.drawFrame(frameDt);
    const t2 = performance.now();
    this.simMs.push(t1 - t0);
    this.drawMs.push(t2 - t1);
    if (this.simMs.length > 240) {
      this.simMs.shift();
      this.drawMs.shift();
    }
    // Scheduled changes and auto control move c, k, b by themselves: keep the sliders current.
    if (this.frames % 10 === 0) this.controls.sync(this.session, this.store.view);
    if (this.frames % 60 === 0) this.updateCycle();
  }

  /** The gait-cycle plot from the session's rows so far (about once a second). */
  updateCycle(): void {
    if (this.crowd || !this.plots.cycle) return;
    const d = this.session.sim.gaitCycle();
    if (d) this.plots.cycle.set(d);
  }

  drawFrame(frameDt: number): void {
    const notes: string[] = [];
    if (this.session.recorder.truncated) notes.push('session CSV full (10 min): later rows are not kept');
    if (this.note && performance.now() < this.noteUntil) notes.push(this.note);
    this.crowdLayout = draw({ r: this.r, session: this.session, view: this.store.view, trail: this.trail, crowd: this.crowdMode, hud: this.hud, plots: this.plots, frames: this.frames, fps: this.fps(), drawMs: this.drawMs, notes }, frameDt);
  }

  /** Frames per second drawn, over the last 240 frames. */
  fps(): number {
    const m = mean(this.frameMs);
    return m > 0 ? 1000 / m : NaN;
  }

  // -------------------------------------------------------------- session files (save.ts, exporters.ts)

  get recorder() {
    return this.session.recorder;
  }

  /** The session as a scenario (what Save TOML downloads). */
  sessionToml(): string {
    return sessionToml(this);
  }

  sessionSteps(): number {
    return this.session.sim.steps;
  }
}

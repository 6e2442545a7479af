// The cpgwalk core (bindings/wasm) loaded as plain WebAssembly: typed wrappers over its
// `extern "C"` exports. No simulation logic here — every number comes from Rust.

import type { GaitCycleData } from './gait-cycle-plot';
import type { StyleInfo } from './style';

interface Exports {
  memory: WebAssembly.Memory;
  cw_alloc(len: number): number;
  cw_free(ptr: number, len: number): void;
  cw_out_ptr(): number;
  cw_out_len(): number;
  cw_sim_new(ptr: number, len: number): number;
  cw_sim_free(h: number): void;
  cw_sim_is_walker(h: number): number;
  cw_sim_step(h: number, n: number): number;
  cw_sim_reset(h: number): void;
  cw_sim_t(h: number): number;
  cw_sim_steps(h: number): number;
  cw_sim_dt(h: number): number;
  cw_sim_sample_every(h: number): number;
  cw_sim_columns(h: number): number;
  cw_sim_row(h: number): number;
  cw_sim_row_len(h: number): number;
  cw_sim_stats(h: number): number;
  cw_sim_phase(h: number): number;
  cw_sim_head_radius(h: number): number;
  cw_sim_terrain(h: number, foot: number): number;
  cw_sim_points_ptr(h: number): number;
  cw_sim_set(h: number, tp: number, tl: number, pp: number, pl: number, v: number): number;
  cw_sim_get(h: number, tp: number, tl: number, pp: number, pl: number): number;
  cw_sim_push(h: number, tp: number, tl: number, v: number, d: number): number;
  cw_sim_set_gait(h: number, kp: number, kl: number, v: number): number;
  cw_sim_gait(h: number, kp: number, kl: number): number;
  cw_sim_set_control(h: number, cp: number, cl: number): number;
  cw_sim_is_auto(h: number): number;
  cw_sim_set_terrain(h: number, tp: number, tl: number): number;
  cw_sim_blend_style(h: number, tp: number, tl: number, ramp: number): number;
  cw_sim_start_style(h: number, tp: number, tl: number): number;
  cw_style_info(): number;
  cw_sim_gait_cycle(h: number): number;
  cw_sim_fault(h: number): number;
  cw_sim_session_toml(h: number): number;
  cw_sim_session_exact(h: number): number;
  cw_sim_csv(h: number): number;
  cw_sim_csv_truncated(h: number): number;
  cw_sim_layout(h: number): number;
  cw_walker_layout(): number;
  cw_pose_len(): number;
  cw_crowd_new(p: number, l: number, n: number, c0: number, c1: number, k0: number, k1: number): number;
  cw_crowd_new_part(p: number, l: number, n: number, first: number, count: number, c0: number, c1: number, k0: number, k1: number): number;
  cw_crowd_free(h: number): void;
  cw_crowd_step(h: number, n: number): number;
  cw_crowd_poses(h: number): number;
  cw_crowd_hips(h: number): number;
  cw_crowd_len(h: number): number;
  cw_crowd_set_terrain(h: number, tp: number, tl: number): number;
  cw_export_bvh(p: number, l: number, fps: number, inPlace: number): number;
  cw_export_glb(p: number, l: number, fps: number, inPlace: number): number;
}

/** The animation formats of `cpgwalk run --bvh/--glb`. */
export type AnimFormat = 'bvh' | 'glb';

/** One column of a row: the core's `cpgwalk::layout::Column`. */
export interface Column {
  name: string;
  unit: string;
  /** time, points, angles, contacts, ground, pg_states or pg_params. */
  group: string;
  /** Labels the CSV writes instead of the value v (labels[v]), e.g. the stance foot. */
  labels?: string[];
}

/** The row layout: the core's `cpgwalk::Layout` (crates/cpgwalk/src/layout.rs). */
export interface Layout {
  columns: Column[];
  /** Column names of a walker's pose (body points as NAME_x, NAME_y, then contact_l, contact_r); empty for a network. */
  pose: string[];
}

/** The loaded module: strings in and out of linear memory, typed-array views. */
export class Core {
  readonly x: Exports;
  private enc = new TextEncoder();
  private dec = new TextDecoder();

  /** The walker's row layout and pose, read from the core once at startup. */
  readonly walkerLayout: Layout;

  private constructor(instance: WebAssembly.Instance, module: WebAssembly.Module) {
    this.x = instance.exports as unknown as Exports;
    this.module = module;
    this.walkerLayout = JSON.parse(this.out(this.x.cw_walker_layout())) as Layout;
  }

  /** The core's walking styles: presets, knobs (ranges, units), target bounds (`cw_style_info`). */
  styleInfo(): StyleInfo {
    return JSON.parse(this.out(this.x.cw_style_info())) as StyleInfo;
  }

  /** Values per walker in a crowd's pose buffer (the walker layout's pose). */
  get poseLen(): number {
    return this.x.cw_pose_len();
  }

  /** Instantiates the module from its bytes (Node, tests), a fetch response (browser) or a compiled module (a worker). */
  static async load(source: BufferSource | Response | Promise<Response> | WebAssembly.Module): Promise<Core> {
    const src = await source;
    const module = src instanceof WebAssembly.Module ? src : await WebAssembly.compile(src instanceof Response ? await src.arrayBuffer() : src);
    const instance = await WebAssembly.instantiate(module, {});
    return new Core(instance, module);
  }

  /** The compiled module (to start more instances, e.g. in a worker). */
  readonly module: WebAssembly.Module;

  /** Calls `f` with a UTF-8 copy of `s` in linear memory, then frees it. */
  str<T>(s: string, f: (ptr: number, len: number) => T): T {
    const b = this.enc.encode(s);
    const p = this.x.cw_alloc(b.length);
    new Uint8Array(this.x.memory.buffer, p, b.length).set(b);
    try {
      return f(p, b.length);
    } finally {
      this.x.cw_free(p, b.length);
    }
  }

  /** The string the last call left in the output buffer. */
  out(len = this.x.cw_out_len()): string {
    return this.dec.decode(new Uint8Array(this.x.memory.buffer, this.x.cw_out_ptr(), len).slice());
  }

  /** A fresh view (views detach when memory grows, so never keep one across calls). */
  f64(ptr: number, len: number): Float64Array {
    return new Float64Array(this.x.memory.buffer, ptr, len);
  }

  f32(ptr: number, len: number): Float32Array {
    return new Float32Array(this.x.memory.buffer, ptr, len);
  }

  /** A copy of the bytes the last call left in the output buffer. */
  bytes(): Uint8Array<ArrayBuffer> {
    return new Uint8Array(this.x.memory.buffer, this.x.cw_out_ptr(), this.x.cw_out_len()).slice();
  }

  /**
   * The walk of walker scenario `toml` as a BVH (text) or binary glTF file at `fps`, written by
   * cpgwalk-export from a run of the scenario from its start (bindings/wasm/src/export.rs): the
   * bytes `cpgwalk run toml --bvh F --glb F --fps N [--in-place]` writes. Throws the core's message.
   */
  animation(toml: string, format: AnimFormat, fps: number, inPlace: boolean): Uint8Array<ArrayBuffer> {
    const x = this.x;
    const rc = this.str(toml, (p, l) => (format === 'bvh' ? x.cw_export_bvh(p, l, fps, inPlace ? 1 : 0) : x.cw_export_glb(p, l, fps, inPlace ? 1 : 0)));
    this.check(rc);
    return this.bytes();
  }

  /** Throws the output buffer's message if `rc` is 1. */
  check(rc: number): void {
    if (rc !== 0) throw new Error(this.out());
  }
}

/** Gait numbers over the last few touchdowns (Rust's `Sim::gait_stats`). */
export interface GaitStats {
  steps: number;
  stepLength: number;
  cadence: number;
  speed: number;
}

/** One `cpgwalk::Sim`: a walker or a network, stepped and steered live. */
export class Sim {
  readonly core: Core;
  readonly h: number;
  /** The row layout, from the core. */
  readonly layout: Layout;
  readonly columns: string[];
  readonly walker: boolean;
  readonly dt: number;
  readonly sampleEvery: number;
  private freed = false;
  private readonly poseIdx: number[];

  /** Compiles scenario TOML; throws the core's message (with line numbers) on error. */
  constructor(core: Core, toml: string) {
    this.core = core;
    const h = core.str(toml, (p, l) => core.x.cw_sim_new(p, l));
    if (h === 0) throw new Error(core.out());
    this.h = h;
    this.layout = JSON.parse(core.out(core.x.cw_sim_layout(h))) as Layout;
    this.columns = this.layout.columns.map((c) => c.name);
    this.poseIdx = this.layout.pose.map((n) => this.col(n));
    this.walker = core.x.cw_sim_is_walker(h) === 1;
    this.dt = core.x.cw_sim_dt(h);
    this.sampleEvery = core.x.cw_sim_sample_every(h);
  }

  free(): void {
    if (!this.freed) this.core.x.cw_sim_free(this.h);
    this.freed = true;
  }

  /** Advances n steps; returns true if the state has become non-finite. */
  step(n: number): boolean {
    return this.core.x.cw_sim_step(this.h, n) === 1;
  }

  reset(): void {
    this.core.x.cw_sim_reset(this.h);
  }

  get t(): number {
    return this.core.x.cw_sim_t(this.h);
  }

  /** Steps taken since the start. */
  get steps(): number {
    return this.core.x.cw_sim_steps(this.h);
  }

  /** The current trajectory.csv row (a view: copy it to keep it). */
  row(): Float64Array {
    const p = this.core.x.cw_sim_row(this.h);
    return this.core.f64(p, this.columns.length);
  }

  /** PG names, in column order (from the layout's PG columns). */
  get pgNames(): string[] {
    return this.layout.columns.filter((c) => c.group === 'pg_states' && c.name.endsWith('.x1')).map((c) => c.name.slice(0, -3));
  }

  /** The pose of a row (the current one by default): the layout's pose values, a copy (empty for a network). */
  pose(row: ArrayLike<number> = this.row()): Float64Array {
    const p = new Float64Array(this.poseIdx.length);
    for (let i = 0; i < p.length; i++) p[i] = row[this.poseIdx[i]];
    return p;
  }

  col(name: string): number {
    const i = this.columns.indexOf(name);
    if (i < 0) throw new Error(`no column ${name}`);
    return i;
  }

  stats(): GaitStats {
    const s = this.core.f64(this.core.x.cw_sim_stats(this.h), 4);
    return { steps: s[0], stepLength: s[1], cadence: s[2], speed: s[3] };
  }

  /** Phase lag of RH behind LH, degrees (NaN until measured). */
  phase(): number {
    return this.core.x.cw_sim_phase(this.h);
  }

  get headRadius(): number {
    return this.core.x.cw_sim_head_radius(this.h);
  }

  /** The ground outline under a foot (0 left, 1 right): x0, y0, x1, y1, … (a copy). */
  terrain(foot: 0 | 1): Float64Array {
    const n = this.core.x.cw_sim_terrain(this.h, foot);
    return this.core.f64(this.core.x.cw_sim_points_ptr(this.h), 2 * n).slice();
  }

  set(target: string, param: string, value: number): void {
    const c = this.core;
    c.check(c.str(target, (tp, tl) => c.str(param, (pp, pl) => c.x.cw_sim_set(this.h, tp, tl, pp, pl, value))));
  }

  get(pg: string, param: string): number {
    const c = this.core;
    return c.str(pg, (tp, tl) => c.str(param, (pp, pl) => c.x.cw_sim_get(this.h, tp, tl, pp, pl)));
  }

  push(target: string, value: number, duration: number): void {
    const c = this.core;
    c.check(c.str(target, (p, l) => c.x.cw_sim_push(this.h, p, l, value, duration)));
  }

  setGait(key: string, value: number): void {
    const c = this.core;
    c.check(c.str(key, (p, l) => c.x.cw_sim_set_gait(this.h, p, l, value)));
  }

  /** A gait rule as the scenario states it, or NaN when left at its default. */
  gait(key: string): number {
    const c = this.core;
    return c.str(key, (p, l) => c.x.cw_sim_gait(this.h, p, l));
  }

  setControl(control: 'manual' | 'auto'): void {
    const c = this.core;
    c.check(c.str(control, (p, l) => c.x.cw_sim_set_control(this.h, p, l)));
  }

  get auto(): boolean {
    return this.core.x.cw_sim_is_auto(this.h) === 1;
  }

  setTerrain(toml: string): void {
    const c = this.core;
    c.check(c.str(toml, (p, l) => c.x.cw_sim_set_terrain(this.h, p, l)));
  }

  /** Blends to a style (the TOML of `styleToml`) over `ramp` s from the next step (the core's `Sim::blend_style_toml`). Throws the core's message. */
  blendStyle(toml: string, ramp: number): void {
    const c = this.core;
    c.check(c.str(toml, (p, l) => c.x.cw_sim_blend_style(this.h, p, l, ramp)));
  }

  /** Sets a style at once; before the first step the walk starts as with `[walker] style` (the core's `Sim::start_style_toml`). Throws the core's message. */
  startStyle(toml: string): void {
    const c = this.core;
    c.check(c.str(toml, (p, l) => c.x.cw_sim_start_style(this.h, p, l)));
  }

  /** The session's gait cycle (the core's `gait_cycle` over the rows so far) and the normative band; null for a network. */
  gaitCycle(): GaitCycleData | null {
    const text = this.core.out(this.core.x.cw_sim_gait_cycle(this.h));
    return text ? (JSON.parse(text) as GaitCycleData) : null;
  }

  /** Why it stopped, or '' if it did not. */
  fault(): string {
    return this.core.out(this.core.x.cw_sim_fault(this.h));
  }

  /** The session so far as a scenario that replays it (the core's `Sim::session_toml`): what Save TOML downloads. */
  sessionToml(): string {
    return this.core.out(this.core.x.cw_sim_session_toml(this.h));
  }

  /** Whether sessionToml replays the whole session (no gait, control or terrain change after the start). */
  get sessionExact(): boolean {
    return this.core.x.cw_sim_session_exact(this.h) === 1;
  }

  /** The session's rows at every sample time as trajectory.csv, written by the core's CSV writer: what Save CSV downloads. */
  sessionCsv(): string {
    return this.core.out(this.core.x.cw_sim_csv(this.h));
  }

  /** Whether the session outgrew what the core keeps for Save CSV (later rows are missing). */
  get csvTruncated(): boolean {
    return this.core.x.cw_sim_csv_truncated(this.h) === 1;
  }
}

/** A batch of walkers stepped by one wasm call (crowd mode). */
export class Crowd {
  readonly core: Core;
  readonly h: number;
  readonly n: number;

  /** Walkers `first .. first + count` of a crowd of n (all of it by default) with c and k spread across it. */
  constructor(core: Core, toml: string, n: number, c: [number, number], k: [number, number], first = 0, count = n) {
    this.core = core;
    const h = core.str(toml, (p, l) => core.x.cw_crowd_new_part(p, l, n, first, count, c[0], c[1], k[0], k[1]));
    if (h === 0) throw new Error(core.out());
    this.h = h;
    this.n = core.x.cw_crowd_len(h);
  }

  /** Steps every walker n times; returns how many have faulted. */
  step(n: number): number {
    return this.core.x.cw_crowd_step(this.h, n);
  }

  /** core.poseLen f32 per walker (a view: valid until the next call into the module). */
  poses(): Float32Array {
    return this.core.f32(this.core.x.cw_crowd_poses(this.h), this.n * this.core.poseLen);
  }

  hips(): Float64Array {
    return this.core.f64(this.core.x.cw_crowd_hips(this.h), this.n);
  }

  free(): void {
    this.core.x.cw_crowd_free(this.h);
  }
}

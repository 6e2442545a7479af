// The cpgwalk core (bindings/wasm) loaded as plain WebAssembly: typed wrappers over its
// `extern "C"` exports. No simulation logic here — every number comes from Rust.

import type { GaitCycleData } from './gait-cycle-plot';
import type { StyleInfo } from './style';

// Pointers and size_t are 32-bit numbers in wasm32 (read as signed: `>>> 0` for addresses);
// uint64_t comes back as a BigInt.
interface Exports {
  memory: WebAssembly.Memory;
  // The C ABI of bindings/c (include/cpgwalk.h), shared with C and C#: a simulation is a
  // `CpgwalkSim *` (a number here).
  cpgwalk_sim_new(toml: number, err: number, errLen: number): number;
  cpgwalk_sim_free(sim: number): void;
  cpgwalk_sim_step(sim: number, steps: number): number;
  cpgwalk_sim_reset(sim: number): number;
  cpgwalk_sim_time(sim: number): number;
  cpgwalk_sim_steps_taken(sim: number): bigint;
  cpgwalk_sim_dt(sim: number): number;
  cpgwalk_sim_sample_every(sim: number): bigint;
  cpgwalk_sim_is_walker(sim: number): number;
  cpgwalk_sim_columns(sim: number): number;
  cpgwalk_sim_row(sim: number, out: number, len: number): number;
  cpgwalk_sim_set(sim: number, target: number, param: number, value: number, err: number, errLen: number): number;
  cpgwalk_sim_get(sim: number, pg: number, param: number, out: number, err: number, errLen: number): number;
  cpgwalk_sim_push(sim: number, target: number, value: number, duration: number, err: number, errLen: number): number;
  cpgwalk_sim_set_gait(sim: number, key: number, value: number, err: number, errLen: number): number;
  cpgwalk_sim_set_control(sim: number, control: number, err: number, errLen: number): number;
  cpgwalk_sim_set_terrain(sim: number, terrain: number, err: number, errLen: number): number;
  cpgwalk_sim_gait_stats(sim: number, out: number): number;
  cpgwalk_sim_gait(sim: number, key: number, out: number, err: number, errLen: number): number;
  cpgwalk_sim_is_auto(sim: number): number;
  cpgwalk_sim_blend_style(sim: number, style: number, ramp: number, err: number, errLen: number): number;
  cpgwalk_sim_start_style(sim: number, style: number, err: number, errLen: number): number;
  // The module's extras (bindings/wasm): what only the browser needs, on the same handle.
  cw_alloc(len: number): number;
  cw_free(ptr: number, len: number): void;
  cw_out_ptr(): number;
  cw_out_len(): number;
  cw_sim_record(sim: number): void;
  cw_sim_phase(sim: number): number;
  cw_sim_head_radius(sim: number): number;
  cw_sim_terrain(sim: number, foot: number): number;
  cw_points_ptr(): number;
  cw_style_info(): number;
  cw_sim_gait_cycle(sim: number): number;
  cw_sim_fault(sim: number): number;
  cw_sim_session_toml(sim: number): number;
  cw_sim_session_exact(sim: number): number;
  cw_sim_csv(sim: number): number;
  cw_sim_csv_truncated(sim: number): number;
  cw_sim_layout(sim: number): number;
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
  cw_crowd_row(h: number, i: number): number;
  cw_crowd_set_lanes(h: number, lanes: number): void;
  cw_simd128(): number;
  cw_export_bvh(p: number, l: number, fps: number, inPlace: number): number;
  cw_export_glb(p: number, l: number, fps: number, inPlace: number): number;
}

/** Bytes of the error buffer passed to the C ABI (longer messages are cut there). */
const ERR_LEN = 16384;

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
    this.err = this.x.cw_alloc(ERR_LEN) >>> 0;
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

  /** Whether this build runs the crowd's batch lanes as SIMD128 vector instructions. */
  get simd128(): boolean {
    return this.x.cw_simd128() === 1;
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

  /** Calls `f` with a NUL-terminated UTF-8 copy of `s` in linear memory (for the C ABI), then frees it. */
  cstr<T>(s: string, f: (ptr: number) => T): T {
    const b = this.enc.encode(s);
    const p = this.x.cw_alloc(b.length + 1);
    const m = new Uint8Array(this.x.memory.buffer, p, b.length + 1);
    m.set(b);
    m[b.length] = 0;
    try {
      return f(p);
    } finally {
      this.x.cw_free(p, b.length + 1);
    }
  }

  /** The error buffer handed to the C ABI's fallible calls (allocated once). */
  readonly err: number;

  /** The NUL-terminated string at `ptr` (e.g. the C ABI's error buffer). */
  cstrAt(ptr: number): string {
    const m = new Uint8Array(this.x.memory.buffer, ptr >>> 0);
    const end = m.indexOf(0);
    return this.dec.decode(m.slice(0, end < 0 ? 0 : end));
  }

  /** Throws the C ABI's message (in the error buffer) if `rc` is not CPGWALK_OK (0). */
  checkC(rc: number): void {
    if (rc !== 0) throw new Error(this.cstrAt(this.err));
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

/** One `cpgwalk::Sim`: a walker or a network, stepped and steered live through the C ABI (a `CpgwalkSim *`). */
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
  /** The row's buffer in linear memory (8-byte aligned, from cw_alloc). */
  private readonly rowBuf: number;
  /** 32 bytes for the C ABI's out-parameters (a double, the gait numbers). */
  private readonly scratch: number;

  /** Compiles scenario TOML; throws the core's message (with line numbers) on error. */
  constructor(core: Core, toml: string) {
    this.core = core;
    const h = core.cstr(toml, (p) => core.x.cpgwalk_sim_new(p, core.err, ERR_LEN)) >>> 0;
    if (h === 0) throw new Error(core.cstrAt(core.err));
    this.h = h;
    core.x.cw_sim_record(h); // keep the session's rows for Save CSV and the gait cycle
    this.layout = JSON.parse(core.out(core.x.cw_sim_layout(h))) as Layout;
    this.columns = this.layout.columns.map((c) => c.name);
    this.poseIdx = this.layout.pose.map((n) => this.col(n));
    this.walker = core.x.cpgwalk_sim_is_walker(h) === 1;
    this.dt = core.x.cpgwalk_sim_dt(h);
    this.sampleEvery = Number(core.x.cpgwalk_sim_sample_every(h));
    this.rowBuf = core.x.cw_alloc(8 * this.columns.length) >>> 0;
    this.scratch = core.x.cw_alloc(32) >>> 0;
  }

  free(): void {
    if (!this.freed) {
      this.core.x.cpgwalk_sim_free(this.h);
      this.core.x.cw_free(this.rowBuf, 8 * this.columns.length);
      this.core.x.cw_free(this.scratch, 32);
    }
    this.freed = true;
  }

  /** Advances n steps; returns true if the state has become non-finite. */
  step(n: number): boolean {
    return this.core.x.cpgwalk_sim_step(this.h, n) !== 0;
  }

  reset(): void {
    this.core.x.cpgwalk_sim_reset(this.h);
  }

  get t(): number {
    return this.core.x.cpgwalk_sim_time(this.h);
  }

  /** Steps taken since the start. */
  get steps(): number {
    return Number(this.core.x.cpgwalk_sim_steps_taken(this.h));
  }

  /** The current trajectory.csv row (a view: copy it to keep it). */
  row(): Float64Array {
    this.core.x.cpgwalk_sim_row(this.h, this.rowBuf, this.columns.length);
    return this.core.f64(this.rowBuf, this.columns.length);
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

  /** The C ABI's `CpgwalkGaitStats` (wasm32: `size_t steps` at 0, then three doubles from 8). */
  stats(): GaitStats {
    const x = this.core.x;
    x.cpgwalk_sim_gait_stats(this.h, this.scratch);
    const steps = new Uint32Array(x.memory.buffer, this.scratch, 1)[0];
    const s = this.core.f64(this.scratch + 8, 3);
    return { steps, stepLength: s[0], cadence: s[1], speed: s[2] };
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
    return this.core.f64(this.core.x.cw_points_ptr(), 2 * n).slice();
  }

  set(target: string, param: string, value: number): void {
    const c = this.core;
    c.checkC(c.cstr(target, (tp) => c.cstr(param, (pp) => c.x.cpgwalk_sim_set(this.h, tp, pp, value, c.err, ERR_LEN))));
  }

  /** A PG parameter's value, or NaN if there is no such PG or parameter. */
  get(pg: string, param: string): number {
    const c = this.core;
    const rc = c.cstr(pg, (tp) => c.cstr(param, (pp) => c.x.cpgwalk_sim_get(this.h, tp, pp, this.scratch, c.err, ERR_LEN)));
    return rc === 0 ? c.f64(this.scratch, 1)[0] : NaN;
  }

  push(target: string, value: number, duration: number): void {
    const c = this.core;
    c.checkC(c.cstr(target, (p) => c.x.cpgwalk_sim_push(this.h, p, value, duration, c.err, ERR_LEN)));
  }

  setGait(key: string, value: number): void {
    const c = this.core;
    c.checkC(c.cstr(key, (p) => c.x.cpgwalk_sim_set_gait(this.h, p, value, c.err, ERR_LEN)));
  }

  /** A gait rule as the scenario states it, or NaN when left at its default. */
  gait(key: string): number {
    const c = this.core;
    const rc = c.cstr(key, (p) => c.x.cpgwalk_sim_gait(this.h, p, this.scratch, c.err, ERR_LEN));
    return rc === 0 ? c.f64(this.scratch, 1)[0] : NaN;
  }

  setControl(control: 'manual' | 'auto'): void {
    const c = this.core;
    c.checkC(c.cstr(control, (p) => c.x.cpgwalk_sim_set_control(this.h, p, c.err, ERR_LEN)));
  }

  get auto(): boolean {
    return this.core.x.cpgwalk_sim_is_auto(this.h) === 1;
  }

  setTerrain(toml: string): void {
    const c = this.core;
    c.checkC(c.cstr(toml, (p) => c.x.cpgwalk_sim_set_terrain(this.h, p, c.err, ERR_LEN)));
  }

  /** Blends to a style (the TOML of `styleToml`) over `ramp` s from the next step (the core's `Sim::blend_style_toml`). Throws the core's message. */
  blendStyle(toml: string, ramp: number): void {
    const c = this.core;
    c.checkC(c.cstr(toml, (p) => c.x.cpgwalk_sim_blend_style(this.h, p, ramp, c.err, ERR_LEN)));
  }

  /** Sets a style at once; before the first step the walk starts as with `[walker] style` (the core's `Sim::start_style_toml`). Throws the core's message. */
  startStyle(toml: string): void {
    const c = this.core;
    c.checkC(c.cstr(toml, (p) => c.x.cpgwalk_sim_start_style(this.h, p, c.err, ERR_LEN)));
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

  /** Walker i's whole row (the walker layout, as `Sim.row`; a view: valid until the next call). */
  row(i: number): Float64Array {
    const p = this.core.x.cw_crowd_row(this.h, i);
    if (p === 0) throw new Error(`crowd walker ${i}: no such walker (the crowd has ${this.n})`);
    return this.core.f64(p, this.core.walkerLayout.columns.length);
  }

  /** Steps the networks in SIMD lanes (true, the default) or each walker alone: the same results. */
  setLanes(on: boolean): void {
    this.core.x.cw_crowd_set_lanes(this.h, on ? 1 : 0);
  }

  free(): void {
    this.core.x.cw_crowd_free(this.h);
  }
}

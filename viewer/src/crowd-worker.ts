// Crowd mode off the main thread: a worker with its own instance of the core steps its part of
// the crowd (one wasm call per request, through the core's SIMD batch) while the page draws the
// poses it sent last. On this machine's two cores, stepping and drawing then overlap instead of
// adding up.
//
// Poses travel in buffers that go back and forth (transferred, never copied by postMessage):
// each request brings the buffers the page is done with, the answer returns them filled. After
// the first answer nothing is allocated per request; the one copy is out of the wasm memory.

import { Core, Crowd } from './wasm';

/** One part's poses (the core's pose layout, `poseLen` values a walker) and hip x (m). */
export interface PartBuffers {
  poses: Float32Array;
  hips: Float64Array;
}

export type ToWorker =
  | { kind: 'start'; module: WebAssembly.Module; toml: string; n: number; first: number; count: number; c: [number, number]; k: [number, number] }
  /** n more steps; `buf` (transferred) is filled with the poses after them and sent back. */
  | { kind: 'step'; n: number; buf: PartBuffers };

export type FromWorker =
  | { kind: 'started'; n: number; buf: PartBuffers; simd128: boolean }
  | { kind: 'stepped'; steps: number; buf: PartBuffers; ms: number }
  | { kind: 'error'; message: string };

let core: Core | null = null;
let crowd: Crowd | null = null;
let steps = 0;

const post = (m: FromWorker, buf?: PartBuffers) => (self as unknown as Worker).postMessage(m, buf ? [buf.poses.buffer, buf.hips.buffer] : []);

/** The crowd's poses after its last step, into `buf` (which must be its size). */
function fill(c: Crowd, buf: PartBuffers): PartBuffers {
  buf.poses.set(c.poses());
  buf.hips.set(c.hips());
  return buf;
}

self.onmessage = async (e: MessageEvent<ToWorker>) => {
  const m = e.data;
  try {
    if (m.kind === 'start') {
      core ??= await Core.load(m.module);
      crowd?.free();
      crowd = new Crowd(core, m.toml, m.n, m.c, m.k, m.first, m.count);
      steps = 0;
      crowd.step(0);
      const buf = fill(crowd, { poses: new Float32Array(crowd.n * core.poseLen), hips: new Float64Array(crowd.n) });
      post({ kind: 'started', n: crowd.n, buf, simd128: core.simd128 }, buf);
    } else if (m.kind === 'step' && crowd) {
      const t0 = performance.now();
      crowd.step(m.n);
      steps += m.n;
      const buf = fill(crowd, m.buf);
      post({ kind: 'stepped', steps, buf, ms: performance.now() - t0 }, buf);
    }
  } catch (err) {
    post({ kind: 'error', message: err instanceof Error ? err.message : String(err) });
  }
};

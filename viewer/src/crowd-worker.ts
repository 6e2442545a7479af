// Crowd mode off the main thread: a worker with its own instance of the core steps the whole
// crowd (one wasm call per request) while the page draws the poses it sent last. On this
// machine's two cores, stepping and drawing then overlap instead of adding up.

import { Core, Crowd } from './wasm';

export type ToWorker =
  | { kind: 'start'; module: WebAssembly.Module; toml: string; n: number; first: number; count: number; c: [number, number]; k: [number, number] }
  | { kind: 'step'; n: number };

export type FromWorker =
  | { kind: 'started'; n: number; poses: Float32Array; hips: Float64Array }
  | { kind: 'stepped'; steps: number; poses: Float32Array; hips: Float64Array; ms: number }
  | { kind: 'error'; message: string };

let core: Core | null = null;
let crowd: Crowd | null = null;
let steps = 0;

const post = (m: FromWorker, transfer: Transferable[] = []) => (self as unknown as Worker).postMessage(m, transfer);

self.onmessage = async (e: MessageEvent<ToWorker>) => {
  const m = e.data;
  try {
    if (m.kind === 'start') {
      core ??= await Core.load(m.module);
      crowd?.free();
      crowd = new Crowd(core, m.toml, m.n, m.c, m.k, m.first, m.count);
      steps = 0;
      crowd.step(0);
      const poses = crowd.poses().slice(), hips = crowd.hips().slice();
      post({ kind: 'started', n: crowd.n, poses, hips }, [poses.buffer, hips.buffer]);
    } else if (m.kind === 'step' && crowd) {
      const t0 = performance.now();
      crowd.step(m.n);
      steps += m.n;
      const poses = crowd.poses().slice(), hips = crowd.hips().slice();
      post({ kind: 'stepped', steps, poses, hips, ms: performance.now() - t0 }, [poses.buffer, hips.buffer]);
    }
  } catch (err) {
    post({ kind: 'error', message: err instanceof Error ? err.message : String(err) });
  }
};

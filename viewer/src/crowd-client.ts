// The page's side of crowd mode: the crowd is split over one or more workers (crowd-worker.ts),
// each stepping its part with one wasm call per request while the page draws the poses they sent
// last. While a worker is busy, steps accumulate (up to `maxBehind`; beyond that the crowd runs
// slower than real time, and `dropped` says by how much). All parts always advance by the same
// steps: a new request goes out only when every part has answered the last one.

import type { FromWorker, ToWorker } from './crowd-worker';

/** Workers for a crowd of n: one per 500 walkers, at most one fewer than the cores (at least one). */
export function workersFor(n: number, cores: number): number {
  return Math.max(1, Math.min(Math.ceil(n / 500), cores - 1, 4));
}

export class CrowdClient {
  readonly workers: Worker[] = [];
  readonly parts: { first: number; count: number }[] = [];
  n = 0;
  ready = false;
  private started = 0;
  private waiting = 0;
  pending = 0;
  /** Steps every part has completed. */
  steps = 0;
  /** Steps requested but dropped because the workers fell behind. */
  dropped = 0;
  /** Wall time of each request, from sending it to the last part's answer, ms. */
  workerMs: number[] = [];
  private sentAt = 0;
  /** Every walker's pose (the core's pose layout: `poseLen` values each), filled as the parts answer. */
  private posesBuf = new Float32Array(0);
  /** Values per walker in posesBuf, from the workers' first answer (the core's pose length). */
  poseLen = 0;
  private hipsBuf: Float64Array;
  onError: (msg: string) => void = () => undefined;
  onReady: () => void = () => undefined;

  constructor(module: WebAssembly.Module, toml: string, n: number, c: [number, number], k: [number, number], workers = 1, readonly maxBehind = 200) {
    const w = Math.max(1, Math.min(workers, n));
    this.hipsBuf = new Float64Array(n);
    for (let i = 0; i < w; i++) {
      const first = Math.floor((i * n) / w), count = Math.floor(((i + 1) * n) / w) - first;
      const worker = new Worker(new URL('./crowd-worker.ts', import.meta.url), { type: 'module' });
      worker.onmessage = (e: MessageEvent<FromWorker>) => this.receive(i, e.data);
      worker.onerror = (e) => this.onError(`crowd worker: ${e.message}`);
      this.workers.push(worker);
      this.parts.push({ first, count });
      const m: ToWorker = { kind: 'start', module, toml, n, first, count, c, k };
      worker.postMessage(m);
    }
  }

  private receive(i: number, m: FromWorker): void {
    if (m.kind === 'error') {
      this.onError(m.message);
      return;
    }
    const { first, count } = this.parts[i];
    if (m.kind === 'started' && this.poseLen === 0) {
      this.poseLen = m.poses.length / count;
      this.posesBuf = new Float32Array(this.hipsBuf.length * this.poseLen);
    }
    this.posesBuf.set(m.poses, first * this.poseLen);
    this.hipsBuf.set(m.hips, first);
    if (m.kind === 'started') {
      if (++this.started === this.workers.length) {
        this.n = this.hipsBuf.length;
        this.ready = true;
        this.onReady();
      }
    } else if (--this.waiting === 0) {
      this.steps = m.steps;
      this.workerMs.push(performance.now() - this.sentAt);
      if (this.workerMs.length > 240) this.workerMs.shift();
    }
    this.flush();
  }

  /** Asks for n more steps (sent now if the workers are idle, else when they have all answered). */
  step(n: number): void {
    this.pending += n;
    if (this.pending > this.maxBehind) {
      this.dropped += this.pending - this.maxBehind;
      this.pending = this.maxBehind;
    }
    this.flush();
  }

  private flush(): void {
    if (!this.ready || this.waiting > 0 || this.pending <= 0) return;
    this.waiting = this.workers.length;
    this.sentAt = performance.now();
    const m: ToWorker = { kind: 'step', n: this.pending };
    for (const w of this.workers) w.postMessage(m);
    this.pending = 0;
  }

  poses(): Float32Array {
    return this.posesBuf;
  }

  hips(): Float64Array {
    return this.hipsBuf;
  }

  free(): void {
    for (const w of this.workers) w.terminate();
  }
}

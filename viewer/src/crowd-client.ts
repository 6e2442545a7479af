// The page's side of crowd mode: the crowd is split over one or more workers (crowd-worker.ts),
// each stepping its part with one wasm call per request while the page draws the poses they sent
// last. While a worker is busy, steps accumulate (up to `maxBehind`; beyond that the crowd runs
// slower than real time, and `dropped` says by how much). All parts always advance by the same
// steps: a new request goes out only when every part has answered the last one. A request asks
// for no more steps than the workers take about REQUEST_MS to step (from the last answers), so
// that a crowd too big for real time still shows new poses several times a second.
//
// Each part has two pose buffers that take turns: the page draws from the one last answered
// (`front`) while the other travels to the worker with the next request and comes back filled.
// They are transferred, not copied, and allocated once per crowd.

import type { FromWorker, PartBuffers, ToWorker } from './crowd-worker';

/**
 * Workers for a crowd of n: one per 500 walkers, at most one per core (so that a crowd of
 * 1000 or more steps on every core; the page's drawing, 1–2 ms a frame for 1000, takes its
 * turn between), at most 4, at least one. A crowd small enough for one worker leaves the
 * other cores to the page. (Measured on 2 idle cores: 1000 walkers on 1 worker 0.94× real
 * time, on 2 workers 1.00× at 60 frames/s.)
 */
export function workersFor(n: number, cores: number): number {
  return Math.max(1, Math.min(Math.ceil(n / 500), n >= 1000 ? cores : cores - 1, 4));
}

/** About how long one request may keep the workers busy, ms. */
export const REQUEST_MS = 100;

/** The walkers `first .. first + count` of a crowd, stepped by one worker. */
export interface CrowdPart {
  first: number;
  count: number;
  /** The poses last answered (null until the worker's first answer). */
  front: PartBuffers | null;
  /** The buffers to send with the next request (null while they are at the worker). */
  spare: PartBuffers | null;
}

/** The parts' ranges: n walkers over w workers, as even as whole walkers allow. Pure. */
export function splitCrowd(n: number, w: number): { first: number; count: number }[] {
  return Array.from({ length: w }, (_, i) => {
    const first = Math.floor((i * n) / w);
    return { first, count: Math.floor(((i + 1) * n) / w) - first };
  });
}

export class CrowdClient {
  readonly workers: Worker[] = [];
  readonly parts: CrowdPart[] = [];
  n = 0;
  ready = false;
  /** Whether the workers' core runs the batch lanes as SIMD128 (from their first answer). */
  simd128 = false;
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
  /** Steps of the request out, and the longest stepping time of its answers so far, ms. */
  private sentSteps = 0;
  private slowest = 0;
  /** The workers' stepping time per step in the last request (the slowest part), ms; 0 until measured. */
  msPerStep = 0;
  /** Values per walker in a pose buffer, from the workers' first answer (the core's pose length). */
  poseLen = 0;
  onError: (msg: string) => void = () => undefined;
  onReady: () => void = () => undefined;

  constructor(module: WebAssembly.Module, toml: string, n: number, c: [number, number], k: [number, number], workers = 1, readonly maxBehind = 200) {
    const split = splitCrowd(n, Math.max(1, Math.min(workers, n)));
    split.forEach(({ first, count }, i) => {
      const worker = new Worker(new URL('./crowd-worker.ts', import.meta.url), { type: 'module' });
      worker.onmessage = (e: MessageEvent<FromWorker>) => this.receive(i, e.data);
      worker.onerror = (e) => this.onError(`crowd worker: ${e.message}`);
      this.workers.push(worker);
      this.parts.push({ first, count, front: null, spare: null });
      const m: ToWorker = { kind: 'start', module, toml, n, first, count, c, k };
      worker.postMessage(m);
    });
  }

  private receive(i: number, m: FromWorker): void {
    if (m.kind === 'error') {
      this.onError(m.message);
      return;
    }
    const part = this.parts[i];
    if (m.kind === 'started') {
      this.poseLen = m.buf.poses.length / part.count;
      this.simd128 = m.simd128;
      // The second buffer of the pair: the one allocation besides the worker's first answer.
      part.spare = { poses: new Float32Array(m.buf.poses.length), hips: new Float64Array(m.buf.hips.length) };
      part.front = m.buf;
      if (++this.started === this.workers.length) {
        this.n = this.parts.reduce((a, p) => a + p.count, 0);
        this.ready = true;
        this.onReady();
      }
    } else {
      part.spare = part.front;
      part.front = m.buf;
      this.slowest = Math.max(this.slowest, m.ms);
      if (--this.waiting === 0) {
        this.msPerStep = this.slowest / this.sentSteps;
        this.steps = m.steps;
        this.workerMs.push(performance.now() - this.sentAt);
        if (this.workerMs.length > 240) this.workerMs.shift();
      }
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

  /** Most steps the next request asks for: what the workers step in about REQUEST_MS. */
  perRequest(): number {
    return this.msPerStep > 0 ? Math.max(1, Math.floor(REQUEST_MS / this.msPerStep)) : this.maxBehind;
  }

  private flush(): void {
    if (!this.ready || this.waiting > 0 || this.pending <= 0) return;
    const n = Math.min(this.pending, this.perRequest());
    this.waiting = this.workers.length;
    this.sentAt = performance.now();
    this.sentSteps = n;
    this.slowest = 0;
    this.parts.forEach((p, i) => {
      const buf = p.spare!;
      p.spare = null;
      const m: ToWorker = { kind: 'step', n, buf };
      this.workers[i].postMessage(m, [buf.poses.buffer, buf.hips.buffer]);
    });
    this.pending -= n;
  }

  free(): void {
    for (const w of this.workers) w.terminate();
  }
}

// The page's side of crowd mode: sends step requests to the crowd worker and keeps the last
// poses it returned. While the worker is busy, steps accumulate (up to `maxBehind`; beyond that
// the crowd runs slower than real time, and `steps` shows by how much).

import type { FromWorker, ToWorker } from './crowd-worker';
import { POSE_LEN } from './wasm';

export class CrowdClient {
  readonly worker: Worker;
  n = 0;
  ready = false;
  busy = false;
  pending = 0;
  /** Steps the worker has completed. */
  steps = 0;
  /** Steps requested but dropped because the worker fell behind. */
  dropped = 0;
  workerMs: number[] = [];
  private posesBuf: Float32Array = new Float32Array(0);
  private hipsBuf: Float64Array = new Float64Array(0);
  onError: (msg: string) => void = () => undefined;
  onReady: () => void = () => undefined;

  constructor(module: WebAssembly.Module, toml: string, n: number, c: [number, number], k: [number, number], readonly maxBehind = 200) {
    this.worker = new Worker(new URL('./crowd-worker.ts', import.meta.url), { type: 'module' });
    this.worker.onmessage = (e: MessageEvent<FromWorker>) => this.receive(e.data);
    this.worker.onerror = (e) => this.onError(`crowd worker: ${e.message}`);
    this.send({ kind: 'start', module, toml, n, c, k });
  }

  private send(m: ToWorker): void {
    this.worker.postMessage(m);
  }

  private receive(m: FromWorker): void {
    if (m.kind === 'error') {
      this.busy = false;
      this.onError(m.message);
      return;
    }
    this.posesBuf = m.poses;
    this.hipsBuf = m.hips;
    this.busy = false;
    if (m.kind === 'started') {
      this.n = m.n;
      this.ready = true;
      this.onReady();
    } else {
      this.steps = m.steps;
      this.workerMs.push(m.ms);
      if (this.workerMs.length > 240) this.workerMs.shift();
    }
    this.flush();
  }

  /** Asks for n more steps (sent now if the worker is idle, else when it answers). */
  step(n: number): void {
    this.pending += n;
    if (this.pending > this.maxBehind) {
      this.dropped += this.pending - this.maxBehind;
      this.pending = this.maxBehind;
    }
    this.flush();
  }

  private flush(): void {
    if (!this.ready || this.busy || this.pending <= 0) return;
    this.busy = true;
    this.send({ kind: 'step', n: this.pending });
    this.pending = 0;
  }

  poses(): Float32Array {
    return this.posesBuf;
  }

  hips(): Float64Array {
    return this.hipsBuf;
  }

  get poseLen(): number {
    return POSE_LEN;
  }

  free(): void {
    this.worker.terminate();
  }
}

import { expect, test } from 'vitest';
import { workersFor } from '../../src/crowd-client';

test('a crowd gets a worker per 500 walkers, at most one per core and 4, leaving a core to the page below 1000', () => {
  // [walkers, cores, workers]
  const cases = [[1, 8, 1], [500, 2, 1], [999, 2, 1], [1000, 2, 2], [1000, 8, 2], [1999, 2, 2], [2000, 2, 2], [2000, 8, 4], [2000, 1, 1], [5000, 2, 2], [5000, 16, 4]];
  for (const [n, cores, w] of cases) expect(workersFor(n, cores), `${n} walkers on ${cores} cores`).toBe(w);
});

// ---------------------------------------------------------------- splitting, buffers, drawing

import { describe, vi } from 'vitest';
import { CrowdClient, REQUEST_MS, splitCrowd } from '../../src/crowd-client';
import type { FromWorker, ToWorker } from '../../src/crowd-worker';
import { bucketStarts, figurePath, strokeCrowd, type ScreenMap } from '../../src/crowd-draw';
import { laneOf, LANES } from '../../src/crowd-mode';
import { poseOffsets } from '../../src/render';

test('the parts cover the crowd once, in order, as evenly as whole walkers allow', () => {
  for (const [n, w] of [[1, 1], [9, 2], [5000, 2], [7, 3], [10000, 4]]) {
    const parts = splitCrowd(n, w);
    expect(parts.length).toBe(w);
    let next = 0;
    for (const p of parts) {
      expect(p.first).toBe(next);
      expect(p.count === Math.floor(n / w) || p.count === Math.ceil(n / w)).toBe(true);
      next += p.count;
    }
    expect(next).toBe(n);
  }
});

/** A stand-in for a crowd worker: answers like crowd-worker.ts when `answer()` is called, and notes what it got. */
class FakeWorker {
  static all: FakeWorker[] = [];
  onmessage: ((e: MessageEvent<FromWorker>) => void) | null = null;
  onerror: ((e: ErrorEvent) => void) | null = null;
  inbox: ToWorker[] = [];
  steps = 0;
  count = 0;
  constructor() {
    FakeWorker.all.push(this);
  }
  postMessage(m: ToWorker): void {
    this.inbox.push(m);
  }
  /** Stepping time the next answers report, ms a step. */
  msPerStep = 0.01;
  /** Answers the oldest message. */
  answer(): void {
    const m = this.inbox.shift()!;
    if (m.kind === 'start') {
      this.count = m.count;
      this.onmessage!({ data: { kind: 'started', n: m.count, buf: { poses: new Float32Array(m.count * 3), hips: new Float64Array(m.count) }, simd128: true } } as MessageEvent<FromWorker>);
    } else {
      this.steps += m.n;
      m.buf.hips.fill(this.steps);
      this.onmessage!({ data: { kind: 'stepped', steps: this.steps, buf: m.buf, ms: m.n * this.msPerStep } } as MessageEvent<FromWorker>);
    }
  }
  terminate(): void {}
}

describe('the crowd client', () => {
  test('pose buffers take turns: each request carries the buffers drawn before, nothing new is allocated', () => {
    FakeWorker.all = [];
    vi.stubGlobal('Worker', FakeWorker);
    try {
      const client = new CrowdClient({} as WebAssembly.Module, '', 9, [1, 1], [5, 5], 2);
      const [a, b] = FakeWorker.all;
      expect(client.parts.map((p) => [p.first, p.count])).toEqual([[0, 4], [4, 5]]);
      a.answer();
      client.step(3);
      expect(a.inbox.length + b.inbox.length).toBe(1); // no request before every part started
      b.answer();
      expect(client.ready).toBe(true);
      expect(client.simd128).toBe(true);
      expect(client.poseLen).toBe(3);
      // Both parts got the 3 steps at once, each with its second pair of buffers.
      expect(a.inbox.map((m) => m.kind === 'step' && m.n)).toEqual([3]);
      expect(b.inbox.map((m) => m.kind === 'step' && m.n)).toEqual([3]);
      const sent = (w: FakeWorker) => (w.inbox[0].kind === 'step' ? w.inbox[0].buf : null);
      const pair = [[client.parts[0].front, sent(a)], [client.parts[1].front, sent(b)]];
      expect(pair.flat().every((x) => x !== null)).toBe(true);
      expect(pair[0][0]).not.toBe(pair[0][1]);
      expect(client.parts[0].spare).toBe(null);
      // Steps asked for while the workers are busy wait, then go out together.
      client.step(2);
      client.step(4);
      a.answer();
      expect(client.steps).toBe(0); // not until every part answered
      expect(client.parts[0].front).toBe(pair[0][1]);
      b.answer();
      expect(client.steps).toBe(3);
      expect(a.inbox.map((m) => m.kind === 'step' && m.n)).toEqual([6]);
      expect(b.inbox.map((m) => m.kind === 'step' && m.n)).toEqual([6]);
      // ... carrying the buffers drawn before: the two of each part, in turn.
      expect(sent(a)).toBe(pair[0][0]);
      expect(sent(b)).toBe(pair[1][0]);
      a.answer();
      b.answer();
      expect(client.steps).toBe(9);
      expect(client.parts.map((p) => p.front)).toEqual(pair.map((p) => p[0]));
      expect(Array.from(client.parts[1].front!.hips)).toEqual([9, 9, 9, 9, 9]);
      // Beyond maxBehind, steps are dropped and counted.
      client.step(500);
      expect(client.dropped).toBe(300);
    } finally {
      vi.unstubAllGlobals();
    }
  });

  test('a request asks for no more steps than the workers take about REQUEST_MS to step', () => {
    FakeWorker.all = [];
    vi.stubGlobal('Worker', FakeWorker);
    try {
      const client = new CrowdClient({} as WebAssembly.Module, '', 8, [1, 1], [5, 5], 2);
      const [a, b] = FakeWorker.all;
      a.answer();
      b.answer();
      // Unmeasured: all that is pending. Part b is slow (5 ms a step): it sets the pace.
      b.msPerStep = 5;
      client.step(150);
      expect(a.inbox.map((m) => m.kind === 'step' && m.n)).toEqual([150]);
      client.step(180);
      a.answer();
      b.answer();
      expect(client.msPerStep).toBe(5);
      expect(client.perRequest()).toBe(REQUEST_MS / 5);
      expect(b.inbox.map((m) => m.kind === 'step' && m.n)).toEqual([REQUEST_MS / 5]);
      expect(client.pending).toBe(180 - REQUEST_MS / 5);
      // The rest waits (what exceeds maxBehind is dropped): the crowd runs slower than real time.
      client.step(100);
      expect(client.pending).toBe(200);
      expect(client.dropped).toBe(180 - REQUEST_MS / 5 + 100 - 200);
    } finally {
      vi.unstubAllGlobals();
    }
  });
});

/** A canvas context that records the path calls. */
function recorder() {
  const calls: [string, ...number[]][] = [];
  const strokes: { style: string; calls: number }[] = [];
  const ctx = {
    strokeStyle: '',
    beginPath: () => calls.splice(0),
    moveTo: (x: number, y: number) => calls.push(['M', x, y]),
    lineTo: (x: number, y: number) => calls.push(['L', x, y]),
    stroke: () => strokes.push({ style: ctx.strokeStyle, calls: calls.length }),
  };
  return { ctx, calls, strokes };
}

const NAMES = ['hip', 'knee_l', 'knee_r', 'toe_l', 'toe_r', 'neck', 'head', 'elbow_l', 'elbow_r', 'hand_l', 'hand_r', 'heel_l', 'heel_r', 'ankle_l', 'ankle_r'].flatMap((p) => [`${p}_x`, `${p}_y`]).concat(['contact_l', 'contact_r']);
const Q = poseOffsets(NAMES);
const LEN = NAMES.length;

/** A pose with every point at (x + i·0.01, 1 + i·0.01) for point i (so that points differ). */
function pose(x: number): Float32Array {
  const p = new Float32Array(LEN);
  for (let i = 0; i < 15; i++) [p[2 * i], p[2 * i + 1]] = [x + i * 0.01, 1 + i * 0.01];
  return p;
}

describe('drawing the crowd', () => {
  test('lanes: every walker in its lane\'s range, empty lanes when there are fewer walkers than lanes', () => {
    for (const n of [1, 3, 8, 9, 5000]) {
      const s = bucketStarts(n, LANES, (i) => laneOf(i, n));
      expect(s.length).toBe(LANES + 1);
      expect(s[0]).toBe(0);
      expect(s[LANES]).toBe(n);
      for (let b = 0; b < LANES; b++) for (let i = s[b]; i < s[b + 1]; i++) expect(laneOf(i, n)).toBe(b);
    }
  });

  test('a figure is its points on screen: legs toe to toe, then hip to head, lifted by its lane', () => {
    const { ctx, calls } = recorder();
    const m: ScreenMap = { cx: 2, cy: 1, scale: 100, ox: 400, oy: 300, left: -10, right: 10 };
    const p = pose(2);
    expect(figurePath(ctx, p, 0, Q, m, 0.5)).toBe(7);
    const at = (k: number) => [(p[k] - 2) * 100 + 400, 300 - (p[k + 1] + 0.5 - 1) * 100];
    expect(calls).toEqual([
      ['M', ...at(Q.toeL)], ['L', ...at(Q.ankleL)], ['L', ...at(Q.kneeL)], ['L', ...at(Q.hip)], ['L', ...at(Q.kneeR)], ['L', ...at(Q.ankleR)], ['L', ...at(Q.toeR)],
      ['M', ...at(Q.hip)], ['L', ...at(Q.head)],
    ]);
    calls.splice(0);
    expect(figurePath(ctx, p, 0, Q, m, 0, true)).toBe(13);
    expect(calls.length).toBe(9 + 9);
  });

  test('one stroke per lane colour, over every part, skipping walkers out of view', () => {
    const n = 10, starts = bucketStarts(n, 2, (i) => (i < 5 ? 0 : 1));
    // Walkers 0..10 in two parts (4 + 6); walker 7 stands far off screen.
    const all = Array.from({ length: n }, (_, i) => pose(i === 7 ? 99 : i * 0.1));
    const run = (first: number, count: number) => {
      const poses = new Float32Array(count * LEN);
      for (let i = 0; i < count; i++) poses.set(all[first + i], i * LEN);
      return { first, count, poses };
    };
    const { ctx, strokes } = recorder();
    const m: ScreenMap = { cx: 0, cy: 1, scale: 50, ox: 100, oy: 100, left: -2, right: 3 };
    const drawn = strokeCrowd(ctx as unknown as CanvasRenderingContext2D, [run(0, 4), run(4, 6)], LEN, Q, m, starts, (b) => b * 2, ['blue', 'red']);
    expect(drawn).toBe(9);
    // 9 path calls a figure: lane 0 has walkers 0..5, lane 1 has 5, 6, 8, 9 (7 is out of view).
    expect(strokes).toEqual([{ style: 'blue', calls: 5 * 9 }, { style: 'red', calls: 4 * 9 }]);
    // Two walkers a stroke (a dense crowd, drawn translucent): 3 + 2 strokes, none empty.
    strokes.splice(0);
    expect(strokeCrowd(ctx as unknown as CanvasRenderingContext2D, [run(0, 4), run(4, 6)], LEN, Q, m, starts, (b) => b * 2, ['blue', 'red'], false, 2)).toBe(9);
    expect(strokes).toEqual([{ style: 'blue', calls: 18 }, { style: 'blue', calls: 18 }, { style: 'blue', calls: 9 }, { style: 'red', calls: 18 }, { style: 'red', calls: 18 }]);
  });
});

// Drawing a crowd: every walker as a simplified stick figure, all the walkers of one colour in
// one path (one stroke per colour for the whole crowd). Nothing is allocated per walker or per
// frame: the figure's points are read by offset from the pose buffers the workers sent.

import type { PoseOffsets } from './render';

/** A run of walkers' poses: walkers `first .. first + count`, `len` values each. */
export interface PoseRun {
  first: number;
  count: number;
  poses: Float32Array;
}

/** The screen mapping: x ↦ (x − cx)·scale + ox, y ↦ oy − (y − cy)·scale (the renderer's camera). */
export interface ScreenMap {
  cx: number;
  cy: number;
  scale: number;
  ox: number;
  oy: number;
  /** Visible x range (m); walkers whose hip is outside are skipped. */
  left: number;
  right: number;
}

/**
 * The first walker of each colour, and n at the end: colour b has walkers `starts[b] ..
 * starts[b + 1]` when colours are given to walkers in order by `bucketOf` (non-decreasing in i). Pure.
 */
export function bucketStarts(n: number, buckets: number, bucketOf: (i: number) => number): number[] {
  const starts = new Array<number>(buckets + 1).fill(n);
  for (let i = n - 1; i >= 0; i--) starts[bucketOf(i)] = i;
  for (let b = buckets - 1; b >= 0; b--) starts[b] = Math.min(starts[b], starts[b + 1]);
  return starts;
}

/**
 * The path of one walker: toe–ankle–knee–hip–knee–ankle–toe (with point feet toe = ankle, so
 * the leg ends at the toe), and hip–head; with `detail` also the heels and the near arm. Lifted
 * by `dy` m. Returns the segments added.
 */
export function figurePath(c: Pick<CanvasRenderingContext2D, 'moveTo' | 'lineTo'>, p: Float32Array, o: number, q: PoseOffsets, m: ScreenMap, dy: number, detail = false): number {
  const X = (k: number) => (p[o + k] - m.cx) * m.scale + m.ox;
  const Y = (k: number) => m.oy - (p[o + k + 1] + dy - m.cy) * m.scale;
  c.moveTo(X(q.toeL), Y(q.toeL));
  c.lineTo(X(q.ankleL), Y(q.ankleL));
  c.lineTo(X(q.kneeL), Y(q.kneeL));
  c.lineTo(X(q.hip), Y(q.hip));
  c.lineTo(X(q.kneeR), Y(q.kneeR));
  c.lineTo(X(q.ankleR), Y(q.ankleR));
  c.lineTo(X(q.toeR), Y(q.toeR));
  c.moveTo(X(q.hip), Y(q.hip));
  c.lineTo(X(q.head), Y(q.head));
  if (!detail) return 7;
  for (const [ankle, heel, toe] of [[q.ankleL, q.heelL, q.toeL], [q.ankleR, q.heelR, q.toeR]]) {
    c.moveTo(X(ankle), Y(ankle));
    c.lineTo(X(heel), Y(heel));
    c.lineTo(X(toe), Y(toe));
  }
  c.moveTo(X(q.neck), Y(q.neck));
  c.lineTo(X(q.elbL), Y(q.elbL));
  c.lineTo(X(q.handL), Y(q.handL));
  return 13;
}

/**
 * Strokes the walkers of `runs` (which together hold walkers 0..n in order), colour by colour:
 * the walkers of colour b (`starts[b] .. starts[b + 1]`) lifted by `laneY(b)` m, one stroke per
 * `perStroke` walkers (with a translucent colour, where many walkers overlap the strokes add up,
 * so a dense crowd shows its density and the walkers at its edges show one by one). Returns the
 * walkers drawn.
 */
export function strokeCrowd(
  c: CanvasRenderingContext2D,
  runs: readonly PoseRun[],
  len: number,
  q: PoseOffsets,
  m: ScreenMap,
  starts: readonly number[],
  laneY: (b: number) => number,
  colors: readonly string[],
  detail = false,
  perStroke = Infinity,
): number {
  let drawn = 0;
  const hipX = q.hip;
  for (let b = 0; b < colors.length; b++) {
    const dy = laneY(b);
    let inPath = 0;
    c.strokeStyle = colors[b];
    c.beginPath();
    for (const r of runs) {
      const lo = Math.max(starts[b], r.first), hi = Math.min(starts[b + 1], r.first + r.count);
      for (let i = lo; i < hi; i++) {
        const o = (i - r.first) * len, x = r.poses[o + hipX];
        if (x < m.left || x > m.right) continue;
        figurePath(c, r.poses, o, q, m, dy, detail);
        drawn++;
        if (++inPath >= perStroke) {
          c.stroke();
          c.beginPath();
          inPath = 0;
        }
      }
    }
    if (inPath > 0) c.stroke();
  }
  return drawn;
}

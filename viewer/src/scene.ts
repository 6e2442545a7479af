// Drawing a frame: the walker (or a network's pendulums) with terrain, touchdown marks, strobe
// ghosts, contacts and the push cue, or the crowd; the camera follows. Values come from the
// core's rows. It reads what it draws from a SceneInput (app.ts builds it).

import { crowdCamera, LANES, type CrowdMode } from './crowd-mode';
import { mean } from './dom';
import { crowdHudText, type Hud } from './hud';
import type { PlotPanel } from './plots';
import { strobeColor, type Renderer } from './render';
import type { Session } from './sim-session';
import type { View } from './store';
import { gaitView, type Trail } from './trail';

export interface SceneInput {
  r: Renderer;
  session: Session;
  view: Readonly<View>;
  trail: Trail;
  crowd: CrowdMode;
  hud: Hud;
  plots: PlotPanel;
  frames: number;
  fps: number;
  drawMs: number[];
  notes: string[];
}

/** Where the crowd was drawn: its span, its lowest hip, the camera, the HUD's bottom edge (px). */
export interface CrowdLayout {
  lo: number;
  hi: number;
  lowHip: number;
  laneDy: number;
  hudBottom: number;
}

/** Draws a frame; returns the crowd's layout when a crowd was drawn. */
export function draw(s: SceneInput, frameDt: number): CrowdLayout | null {
  const r = s.r;
  r.resize();
  r.clear();
  if (s.crowd.client) return drawCrowd(s, frameDt);
  const sim = s.session.sim, c = s.session.colIdx;
  const row = sim.row();
  if (!sim.walker) {
    r.grid();
    const names = s.session.pgNames();
    r.network(names, names.map((n) => row[c[`${n}.theta`]]), names.map((n) => row[c[`${n}.out`]]));
    s.hud.walker(s.session, row, null, s.fps, s.notes);
    if (s.frames % 3 === 0) s.plots.redraw();
    return null;
  }
  const pose = sim.pose(row);
  r.follow(row[c.hip_x], row[c.hip_y] - 0.2, frameDt);
  r.grid();
  const [L, R] = s.session.terrainPts;
  const same = L.length === R.length && L.every((v, i) => v === R[i]);
  if (!same) r.terrain(R, '', '#8a9a6a');
  r.terrain(L, same ? '#e4e0cf' : '', '#6b5b3e');
  r.marks(s.trail.marks);
  if (s.view.strobe) {
    const n = s.trail.ghosts.length;
    s.trail.ghosts.forEach((g, i) => r.figure(g.pose, 0, 'wire', s.session.headR, strobeColor(n > 1 ? i / (n - 1) : 1), true, 0.55));
  }
  pushCue(s, row);
  r.figure(pose, 0, s.view.look, s.session.headR, '#1d3b57', true);
  r.contacts(pose, 0);
  s.hud.walker(s.session, row, gaitView(sim.stats(), row[c.t], s.trail.lastTouchdown), s.fps, s.notes);
  if (s.frames % 3 === 0) s.plots.redraw();
  return null;
}

/** The push cue's colour (used by nothing else in the view). */
export const PUSH_CUE = '#c2255c';

/** While a push lasts (and 0.3 s after), an arrow at the hip in its direction. */
function pushCue(s: SceneInput, row: Float64Array): void {
  const c = s.session.colIdx, p = s.trail.push, t = row[c.t];
  if (!p || t < p.start || t > p.end + 0.3) return;
  const ctx = s.r.ctx, r = s.r;
  const X = r.sx(row[c.hip_x]), Y = r.sy(row[c.hip_y]);
  const len = 44 * p.sign;
  ctx.globalAlpha = t <= p.end ? 1 : 0.4;
  ctx.strokeStyle = ctx.fillStyle = PUSH_CUE;
  ctx.lineWidth = 4;
  ctx.beginPath();
  ctx.moveTo(X - len - 20 * p.sign, Y);
  ctx.lineTo(X - 20 * p.sign, Y);
  ctx.stroke();
  ctx.beginPath();
  ctx.moveTo(X - 8 * p.sign, Y);
  ctx.lineTo(X - 22 * p.sign, Y - 8);
  ctx.lineTo(X - 22 * p.sign, Y + 8);
  ctx.closePath();
  ctx.fill();
  ctx.globalAlpha = 1;
}

/**
 * Where the crowd is: the span of its hips and its lowest hip. Each run holds `len` pose values
 * per walker (the core's pose layout), the hip's height at `hipY` within each.
 */
export function crowdSpan(runs: readonly { count: number; poses: Float32Array; hips: Float64Array }[], len: number, hipY: number): { lo: number; hi: number; lowHip: number } {
  let lo = Infinity, hi = -Infinity, lowHip = Infinity;
  for (const { count, poses, hips } of runs) {
    for (let i = 0; i < count; i++) {
      lo = Math.min(lo, hips[i]);
      hi = Math.max(hi, hips[i]);
      lowHip = Math.min(lowHip, poses[i * len + hipY]);
    }
  }
  return { lo, hi, lowHip };
}

/** The lane colours, lane 0 (blue, lowest c) to the top lane (red). */
const LANE_COLORS = Array.from({ length: LANES }, (_, b) => strobeColor(b / (LANES - 1)));

export function drawCrowd(s: SceneInput, frameDt: number): CrowdLayout | null {
  const r = s.r, crowd = s.crowd.client!;
  if (!crowd.ready) {
    r.grid();
    s.hud.crowd(`starting a crowd of ${s.view.crowd.n} walkers…`);
    return null;
  }
  const runs = crowd.parts.map((p) => ({ first: p.first, count: p.count, poses: p.front!.poses, hips: p.front!.hips }));
  const len = s.session.core.poseLen;
  const { lo, hi, lowHip } = crowdSpan(runs, len, r.pose.hip + 1);
  // The part of the canvas the HUD covers (none when it sits below the canvas, on a phone).
  const hb = s.hud.el.getBoundingClientRect(), cb = r.canvas.getBoundingClientRect();
  const hudBottom = hb.top < cb.bottom && hb.bottom > cb.top ? Math.min(cb.height, hb.bottom - cb.top) : 0;
  const cam = crowdCamera({ lo, hi, ground: lowHip - 0.95, w: r.w, h: r.h, top: hudBottom, lanes: LANES });
  r.cam.scale = cam.scale;
  r.follow(cam.x, cam.y, frameDt);
  r.grid(false);
  const [L, R] = s.crowd.terrainPts;
  // Each lane walks on its own copy of the ground, so no walker floats above it.
  for (let b = LANES - 1; b >= 0; b--) {
    r.terrain(R, '', '#8a9a6a88', b * cam.laneDy * r.cam.scale);
    r.terrain(L, b === 0 ? '#e4e0cf' : '', '#6b5b3e', b * cam.laneDy * r.cam.scale);
  }
  const t0 = performance.now();
  s.crowd.drawn = r.crowdFigures(runs, crowd.n, len, cam.laneDy, LANE_COLORS, s.crowd.lanes(crowd.n));
  s.crowd.figureMs.push(performance.now() - t0);
  if (s.crowd.figureMs.length > 240) s.crowd.figureMs.shift();
  const v = s.view.crowd;
  s.hud.crowd(crowdHudText({ n: crowd.n, t: crowd.steps * s.session.sim.dt, behind: crowd.dropped * s.session.sim.dt, c: v.c, k: v.k, lo, hi, fps: s.fps, workers: crowd.workers.length, stepMs: mean(crowd.workerMs), drawMs: mean(s.drawMs) }));
  return { lo, hi, lowHip, laneDy: cam.laneDy, hudBottom };
}

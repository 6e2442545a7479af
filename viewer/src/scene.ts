// Drawing a frame: the walker (or a network's pendulums) with terrain, touchdown marks, strobe
// ghosts, contacts and the push cue, or the crowd; the camera follows. Values come from the
// core's rows. It reads what it draws from a SceneInput (app.ts builds it).

import { crowdCamera, laneOf, LANES, type CrowdMode } from './crowd-mode';
import { mean } from './dom';
import { crowdHudText, type Hud } from './hud';
import type { PlotPanel } from './plots';
import { strobeColor, type Renderer } from './render';
import type { Session } from './sim-session';
import type { View } from './store';
import { gaitView, type Trail } from './trail';
import { POSE_LEN } from './wasm';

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
  r.figure(row, c.hip_x, s.view.look, s.session.headR, '#1d3b57', true);
  r.contacts(row, c.hip_x, c.contact_l);
  s.hud.walker(s.session, row, gaitView(sim.stats(), row[0], s.trail.lastTouchdown), s.fps, s.notes);
  if (s.frames % 3 === 0) s.plots.redraw();
  return null;
}

/** The push cue's colour (used by nothing else in the view). */
export const PUSH_CUE = '#c2255c';

/** While a push lasts (and 0.3 s after), an arrow at the hip in its direction. */
function pushCue(s: SceneInput, row: Float64Array): void {
  const p = s.trail.push, t = row[0];
  if (!p || t < p.start || t > p.end + 0.3) return;
  const c = s.session.colIdx, ctx = s.r.ctx, r = s.r;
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

/** Where the crowd is: the span of its hips and its lowest hip. */
export function crowdSpan(hips: Float64Array, poses: Float32Array, n: number): { lo: number; hi: number; lowHip: number } {
  let lo = Infinity, hi = -Infinity, lowHip = Infinity;
  for (let i = 0; i < n; i++) {
    lo = Math.min(lo, hips[i]);
    hi = Math.max(hi, hips[i]);
    lowHip = Math.min(lowHip, poses[i * POSE_LEN + 1]);
  }
  return { lo, hi, lowHip };
}

export function drawCrowd(s: SceneInput, frameDt: number): CrowdLayout | null {
  const r = s.r, crowd = s.crowd.client!;
  const hips = crowd.hips();
  if (!crowd.ready || hips.length === 0) {
    r.grid();
    s.hud.crowd(`starting a crowd of ${s.view.crowd.n} walkers…`);
    return null;
  }
  const poses = crowd.poses();
  const { lo, hi, lowHip } = crowdSpan(hips, poses, crowd.n);
  // The part of the canvas the HUD covers (none when it sits below the canvas, on a phone).
  const hb = s.hud.el.getBoundingClientRect(), cb = r.canvas.getBoundingClientRect();
  const hudBottom = hb.top < cb.bottom && hb.bottom > cb.top ? Math.min(cb.height, hb.bottom - cb.top) : 0;
  const cam = crowdCamera({ lo, hi, ground: lowHip - 0.95, w: r.w, h: r.h, top: hudBottom, lanes: LANES });
  r.cam.scale = cam.scale;
  r.follow(cam.x, cam.y, frameDt);
  r.grid(false);
  const [L, R] = s.crowd.terrainPts;
  const buckets = LANES;
  const colors = Array.from({ length: buckets }, (_, b) => strobeColor(b / (buckets - 1)));
  // Each lane walks on its own copy of the ground, so no walker floats above it.
  for (let b = buckets - 1; b >= 0; b--) {
    r.terrain(R, '', '#8a9a6a88', b * cam.laneDy * r.cam.scale);
    r.terrain(L, b === 0 ? '#e4e0cf' : '', '#6b5b3e', b * cam.laneDy * r.cam.scale);
  }
  r.crowd(poses, crowd.n, POSE_LEN, (i) => laneOf(i, crowd.n) * cam.laneDy, (i) => laneOf(i, crowd.n), colors);
  const v = s.view.crowd;
  s.hud.crowd(crowdHudText({ n: crowd.n, t: crowd.steps * s.session.sim.dt, behind: crowd.dropped * s.session.sim.dt, c: v.c, k: v.k, lo, hi, fps: s.fps, workers: crowd.workers.length, stepMs: mean(crowd.workerMs), drawMs: mean(s.drawMs) }));
  return { lo, hi, lowHip, laneDy: cam.laneDy, hudBottom };
}

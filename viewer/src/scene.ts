// Drawing a frame: the walker (or a network's pendulums) with terrain, touchdown marks, strobe
// ghosts and contacts, or the crowd; the camera follows. Values come from the core's rows.

import type { App } from './app';
import { crowdHud, hud } from './hud';
import { strobeColor } from './render';

export function draw(app: App, frameDt: number): void {
  const r = app.r;
  r.resize();
  r.clear();
  if (app.crowd) return drawCrowd(app, frameDt);
  const row = app.sim.row();
  if (!app.sim.walker) {
    r.grid();
    const names = app.sim.columns.filter((c) => c.endsWith('.theta')).map((c) => c.slice(0, -6));
    r.network(names, names.map((n) => row[app.colIdx[`${n}.theta`]]), names.map((n) => row[app.colIdx[`${n}.out`]]));
    hud(app, row);
    if (app.frames % 3 === 0) app.plots.redraw();
    return;
  }
  const pose = app.sim.pose(row), hip = r.pose.hip;
  r.follow(pose[hip], pose[hip + 1] - 0.2, frameDt);
  r.grid();
  const [L, R] = app.terrainPts;
  const same = L.length === R.length && L.every((v, i) => v === R[i]);
  if (!same) r.terrain(R, '', '#8a9a6a');
  r.terrain(L, same ? '#e4e0cf' : '', '#6b5b3e');
  r.marks(app.marks);
  if (app.strobe) {
    const n = app.ghosts.length;
    app.ghosts.forEach((g, i) => r.figure(g.pose, 0, 'wire', app.headR, strobeColor(n > 1 ? i / (n - 1) : 1), true, 0.55));
  }
  r.figure(pose, 0, app.look, app.headR, '#1d3b57', true);
  r.contacts(pose, 0);
  hud(app, row);
  if (app.frames % 3 === 0) app.plots.redraw();
  // Under auto control c, k and b move by themselves: keep their (disabled) sliders current.
  if (app.frames % 15 === 0 && app.sim.auto) app.syncControls();
}

export function drawCrowd(app: App, frameDt: number): void {
  const r = app.r, crowd = app.crowd!;
  const hips = crowd.hips();
  if (!crowd.ready || hips.length === 0) {
    r.grid();
    document.getElementById('hud')!.textContent = `starting a crowd of ${app.crowdN} walkers…`;
    return;
  }
  let sum = 0;
  for (let i = 0; i < crowd.n; i++) sum += hips[i];
  const poses = crowd.poses();
  r.follow(sum / crowd.n, poses[r.pose.hip + 1] + 1.2, frameDt);
  r.grid();
  const [L, R] = app.terrainPts;
  r.terrain(R, '', '#8a9a6a');
  r.terrain(L, '#e4e0cf', '#6b5b3e');
  const buckets = 8;
  const colors = Array.from({ length: buckets }, (_, b) => strobeColor(b / (buckets - 1)));
  const laneDy = Math.min(1.9, 4 / crowd.n);
  r.crowd(poses, crowd.n, app.core.poseLen, laneDy, (i) => Math.min(buckets - 1, Math.floor((i / crowd.n) * buckets)), colors);
  let lo = Infinity, hi = -Infinity;
  for (let i = 0; i < crowd.n; i++) {
    lo = Math.min(lo, hips[i]);
    hi = Math.max(hi, hips[i]);
  }
  crowdHud(app, lo, hi);
}

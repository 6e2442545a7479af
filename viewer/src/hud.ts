// The heads-up display: time, speed, cadence, step length, c/k/b of every PG, phase, frames per
// second (or the crowd's numbers).

import type { App } from './app';
import { fmt, mean } from './dom';

export function hud(app: App, row: Float64Array): void {
  const s = app.sim.stats(), c = app.colIdx;
  const lines = [`t = ${fmt(row[c.t], 2)} s   ${app.paused ? 'paused' : `${app.speed}×`}   ${app.sim.walker ? (app.sim.auto ? 'auto' : 'manual') : 'network'}`];
  if (app.sim.walker) {
    lines.push(`speed ${fmt(s.speed, 2)} m/s   cadence ${fmt(s.cadence, 0)} steps/min`);
    lines.push(`step length ${fmt(s.stepLength, 3)} m   steps ${s.steps}`);
    for (const pg of ['LH', 'RH', 'LS', 'RS']) lines.push(`${pg}  c ${fmt(row[c[`${pg}.c`]], 2)}  k ${fmt(row[c[`${pg}.k`]], 2)}  b ${fmt(row[c[`${pg}.b`]], 2)}`);
  }
  if (app.recorder.truncated) lines.push('session CSV full (10 min): later rows are not kept');
  if (app.note && performance.now() < app.noteUntil) lines.push(app.note);
  lines.push(`phase ${app.sim.columns[1]?.split('.')[0] === 'hip_x' ? 'LH–RH' : '2nd–1st'} ${fmt(app.sim.phase(), 1)}°   ${fmt(app.fps(), 0)} fps`);
  document.getElementById('hud')!.textContent = lines.join('\n');
}

/** The HUD in crowd mode: size, time, spreads, positions, frame and step times. */
export function crowdHud(app: App, lo: number, hi: number): void {
  const crowd = app.crowd!;
  const fps = app.fps();
  document.getElementById('hud')!.textContent =
    `crowd: ${crowd.n} walkers   t = ${fmt(crowd.steps * app.sim.dt, 2)} s${crowd.dropped ? `  (${fmt(crowd.dropped * app.sim.dt, 1)} s behind real time)` : ''}\n` +
    `c ${app.crowdC[0]}–${app.crowdC[1]} (blue → red), k ${app.crowdK[0]}–${app.crowdK[1]}\n` +
    `hips from x = ${fmt(lo, 2)} to ${fmt(hi, 2)} m\n` +
    `${fmt(fps, 0)} fps   step (${crowd.workers.length} worker${crowd.workers.length > 1 ? 's' : ''}) ${fmt(mean(crowd.workerMs), 1)} ms   draw ${fmt(mean(app.drawMs), 1)} ms`;
}

// The heads-up display: time, speed, cadence, step length, c/k/b of every PG, phase, frames per
// second (or the crowd's numbers). It follows the view store (pause, speed) through `onView`,
// which main.ts subscribes, and the session's numbers when a frame is drawn.

import { fmt } from './dom';
import type { Session } from './sim-session';
import type { View } from './store';
import type { GaitView } from './trail';

/** The HUD's lines for a walker or a network. Pure: every number is passed in. */
export function hudLines(p: {
  t: number;
  paused: boolean;
  speed: number;
  mode: 'auto' | 'manual' | 'network';
  gait: GaitView | null;
  pgs: { name: string; c: number; k: number; b: number }[];
  phase: { label: string; deg: number } | null;
  fps: number;
  notes: string[];
  /** contact_l, contact_r of the row (walkers). */
  contacts?: [number, number];
}): string[] {
  const lines = [`t = ${fmt(p.t, 2)} s   ${p.paused ? 'paused' : `${p.speed}×`}   ${p.mode}`];
  const g = p.gait;
  if (g) {
    const steps = Math.max(0, g.touchdowns - 1);
    if (steps === 0) lines.push('speed –   cadence –   last step –   (measured from the second touchdown)');
    else {
      lines.push(`speed ${fmt(g.speed, 2)} m/s   cadence ${fmt(g.cadence, 0)} steps/min`);
      lines.push(`last step ${fmt(g.stepLength, 3)} m   (speed, cadence: mean of the last ${steps} step${steps === 1 ? '' : 's'})`);
    }
    if (p.contacts) lines.push(supportLine(p.contacts));
    if (g.stalledFor > 0) {
      lines.push(`STALLED: no step for ${fmt(g.stalledFor, 1)} s (speed and cadence fade).`);
      lines.push(p.mode === 'auto' ? '  Try a larger c or a smaller k; lower the ground.' : '  Try auto control, or a larger c (→ key).');
    }
  }
  for (const pg of p.pgs) lines.push(`${pg.name}  c ${fmt(pg.c, 2)}  k ${fmt(pg.k, 2)}  b ${fmt(pg.b, 2)}`);
  lines.push(...p.notes);
  lines.push(`${p.phase ? `phase ${p.phase.label} ${fmt(p.phase.deg, 1)}°   ` : ''}${fmt(p.fps, 0)} fps`);
  return lines;
}

/** Which feet are on the ground: `DOUBLE SUPPORT` when both contacts are 1 (a foot model gives it; point feet never do). Pure. */
export function supportLine([l, r]: [number, number]): string {
  if (l === 1 && r === 1) return 'support: DOUBLE SUPPORT (both feet down)';
  if (l === 1) return 'support: left foot';
  if (r === 1) return 'support: right foot';
  return 'support: none (both feet off the ground)';
}

export class Hud {
  private view: Readonly<View> | null = null;

  constructor(readonly el: HTMLElement) {}

  onView(v: Readonly<View>): void {
    this.view = v;
  }

  walker(session: Session, row: Float64Array, gait: GaitView | null, fps: number, notes: string[]): void {
    const sim = session.sim, c = session.colIdx, names = session.pgNames();
    const get = (pg: string, k: string) => (c[`${pg}.${k}`] !== undefined ? row[c[`${pg}.${k}`]] : sim.get(pg, k));
    const pgs = sim.walker ? names.map((name) => ({ name, c: get(name, 'c'), k: get(name, 'k'), b: get(name, 'b') })) : [];
    const phase = names.length >= 2 ? { label: sim.walker ? 'RH behind LH' : `${names[1]} behind ${names[0]}`, deg: sim.phase() } : null;
    const lines = hudLines({ t: row[c.t], paused: this.view?.paused ?? false, speed: this.view?.speed ?? 1, mode: sim.walker ? (sim.auto ? 'auto' : 'manual') : 'network', gait, pgs, phase, fps, notes, contacts: sim.walker ? [row[c.contact_l], row[c.contact_r]] : undefined });
    this.el.textContent = lines.join('\n');
  }

  crowd(text: string): void {
    this.el.textContent = text;
  }
}

/** The HUD in crowd mode: size, time, spreads, positions, frame and step times. Pure. */
export function crowdHudText(p: { n: number; t: number; behind: number; c: [number, number]; k: [number, number]; lo: number; hi: number; fps: number; workers: number; stepMs: number; drawMs: number }): string {
  return (
    `crowd: ${p.n} walkers   t = ${fmt(p.t, 2)} s${p.behind ? `  (${fmt(p.behind, 1)} s behind real time)` : ''}\n` +
    `c ${p.c[0]}–${p.c[1]} (blue → red), k ${p.k[0]}–${p.k[1]}\n` +
    `hips from x = ${fmt(p.lo, 2)} to ${fmt(p.hi, 2)} m\n` +
    `${fmt(p.fps, 0)} fps   step (${p.workers} worker${p.workers > 1 ? 's' : ''}) ${fmt(p.stepMs, 1)} ms   draw ${fmt(p.drawMs, 1)} ms`
  );
}

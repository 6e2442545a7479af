// What the view keeps of the walk so far, from the core's rows at sample times: strobe ghosts,
// touchdown marks, the last touchdown (to tell when the walker has stalled) and the last push
// (drawn as a cue). Pure: no DOM, no core calls.

/** Ghost poses kept in strobe mode (one every strobeDt, 0.1 s by default: the last 1.6 s). */
export const STROBE_POSES = 16;
/** Touchdown marks kept. */
export const MARKS = 40;

export interface Ghost {
  pose: Float64Array;
  t: number;
}

export interface Mark {
  x: number;
  y: number;
  foot: number;
}

/** The columns a trail reads, by index (from the session's column schema). */
export interface TrailColumns {
  stance: number;
  toe_l_x: number;
  toe_l_y: number;
  toe_r_x: number;
  toe_r_y: number;
}

export class Trail {
  ghosts: Ghost[] = [];
  marks: Mark[] = [];
  private lastStance = -1;
  /** Time of the last touchdown seen, s (the walk's start until one is seen). */
  lastTouchdown = 0;
  /** The last push: when it started and ends, s, and its sign. */
  push: { start: number; end: number; sign: number } | null = null;

  clear(t = 0): void {
    this.ghosts = [];
    this.marks = [];
    this.lastStance = -1;
    this.lastTouchdown = t;
    this.push = null;
  }

  /** Takes one sample row of a walker: `pose` is the row's body points (hip x first). */
  sample(row: ArrayLike<number>, c: TrailColumns, pose: () => Float64Array, strobeDt: number): void {
    const t = row[0];
    const stance = row[c.stance];
    if (stance !== this.lastStance && this.lastStance >= 0) {
      this.marks.push({ x: row[stance === 0 ? c.toe_l_x : c.toe_r_x], y: row[stance === 0 ? c.toe_l_y : c.toe_r_y], foot: stance });
      if (this.marks.length > MARKS) this.marks.shift();
      this.lastTouchdown = t;
    }
    this.lastStance = stance;
    const lastGhost = this.ghosts[this.ghosts.length - 1];
    if (!lastGhost || t - lastGhost.t >= strobeDt - 1e-9) {
      this.ghosts.push({ pose: pose(), t });
      if (this.ghosts.length > STROBE_POSES) this.ghosts.shift();
    }
  }
}

/** The HUD's gait numbers: the core's stats, or what is left of them while no touchdown comes. */
export interface GaitView {
  speed: number;
  cadence: number;
  stepLength: number;
  /** Touchdowns in the core's window (n touchdowns span n − 1 steps). */
  touchdowns: number;
  /** Seconds since the last touchdown when that is longer than a stride should take, else 0. */
  stalledFor: number;
}

/** No touchdown for this long (s) means stalled, whatever the cadence was. */
export const STALL_AFTER = 2;

/**
 * The gait numbers to show at time t. The core updates its stats only at a touchdown, so a
 * walker that stops stepping would keep its last speed for ever. Once no touchdown has come for
 * longer than two step periods (and at least STALL_AFTER s), it is stalled: speed and cadence
 * decay as 1 / (time since the last touchdown), i.e. they are the most the walk could still
 * have (one step in all that time), and the HUD says so.
 */
export function gaitView(stats: { steps: number; stepLength: number; cadence: number; speed: number }, t: number, lastTouchdown: number): GaitView {
  const since = Math.max(0, t - lastTouchdown);
  const period = stats.cadence > 0 ? 60 / stats.cadence : 0;
  const limit = Math.max(STALL_AFTER, 2 * period);
  const base = { speed: stats.speed, cadence: stats.cadence, stepLength: stats.stepLength, touchdowns: stats.steps, stalledFor: 0 };
  if (since <= limit) return base;
  const f = limit / since;
  return { ...base, speed: stats.speed * f, cadence: stats.cadence * f, stalledFor: since };
}

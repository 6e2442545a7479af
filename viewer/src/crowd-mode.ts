// Crowd mode from the page's side: start a crowd of the current preset and terrain (stepped in
// workers by crowd-client.ts) or stop it, and where to look: every walker in view, on the
// ground of its lane, below the HUD.

import type { Core } from './wasm';
import { Sim } from './wasm';
import { CrowdClient, workersFor } from './crowd-client';
import { bucketStarts } from './crowd-draw';
import type { CrowdSettings } from './store';

/** Lanes the crowd is drawn in: one per colour (a band of c), each on its own ground line. */
export const LANES = 8;
/** Lane spacing in metres of the figure's scale: a 1.8 m figure and a gap. */
export const LANE_DY = 2.2;

export interface CrowdCamera {
  /** World point at the canvas centre and pixels per metre (the renderer's camera). */
  x: number;
  y: number;
  scale: number;
  /** Lane spacing, m. */
  laneDy: number;
}

/**
 * The camera for a crowd whose hips span x = lo..hi with its lowest ground at `ground`, on a
 * w × h canvas whose top `top` px are under the HUD: all lanes fit between the HUD and the
 * bottom edge, and all walkers fit across (down to 2 px/m; beyond that the ends are cut). Pure.
 * The renderer maps y to h·0.55 − (y − cam.y)·scale.
 */
export function crowdCamera(p: { lo: number; hi: number; ground: number; w: number; h: number; top: number; lanes: number }): CrowdCamera {
  const bottom = 18;
  const spanX = Math.max(2, p.hi - p.lo + 1.6);
  const spanY = (p.lanes - 1) * LANE_DY + 2.0;
  const scale = Math.max(2, Math.min(60, (0.94 * p.w) / spanX, Math.max(1, p.h - p.top - bottom - 6) / spanY));
  return { x: (p.lo + p.hi) / 2, y: p.ground + (0.45 * p.h - bottom) / scale, scale, laneDy: LANE_DY };
}

/** The lane of walker i of n (walkers are ordered by their c: lane 0 has the lowest c). */
export function laneOf(i: number, n: number, lanes = LANES): number {
  return Math.min(lanes - 1, Math.floor((i / n) * lanes));
}

/** A running crowd: its client, and the ground it walks on. */
export class CrowdMode {
  client: CrowdClient | null = null;
  terrainPts: [Float64Array, Float64Array] = [new Float64Array(), new Float64Array()];
  /** Walkers drawn in the last frame (those in view). */
  drawn = 0;
  /** Time to draw the walkers' figures (the lanes' paths), ms, of the recent frames. */
  figureMs: number[] = [];
  private starts: { n: number; starts: number[] } = { n: 0, starts: [] };

  /** The first walker of each lane of a crowd of n, and n (computed once per crowd size). */
  lanes(n: number): number[] {
    if (this.starts.n !== n) this.starts = { n, starts: bucketStarts(n, LANES, (i) => laneOf(i, n)) };
    return this.starts.starts;
  }

  /**
   * Starts a crowd of scenario `text`. Throws (nothing started, the old crowd kept) if the core
   * refuses the scenario or it is not a walker's.
   */
  start(core: Core, text: string, s: CrowdSettings, onError: (m: string) => void, onReady: () => void): void {
    const probe = new Sim(core, text);
    try {
      if (!probe.walker) throw new Error('crowd: this is a network scenario; a crowd needs a walker preset');
      this.terrainPts = [probe.terrain(0), probe.terrain(1)];
    } finally {
      probe.free();
    }
    const client = new CrowdClient(core.module, text, s.n, s.c, s.k, s.workers || workersFor(s.n, navigator.hardwareConcurrency || 2));
    client.onError = (m) => onError(m);
    client.onReady = onReady;
    this.client?.free();
    this.client = client;
    this.figureMs.length = 0;
  }

  stop(): void {
    this.client?.free();
    this.client = null;
  }
}

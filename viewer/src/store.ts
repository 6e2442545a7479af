// The view's state, observable: how the walk is shown (look, strobe), how fast it runs (speed,
// pause), the ground laid (terrain) and the crowd settings. The controls, the URL hash and the
// HUD subscribe to it; actions (app.ts) write it with `update`. No DOM here.

import type { Look } from './render';
import { DEFAULT_TERRAIN, type TerrainChoice } from './terrain';

/** Most walkers in a crowd (the core's limit, `MAX_CROWD` of bindings/wasm). */
export const MAX_CROWD = 10000;

/** Crowd mode's settings (the running crowd itself is crowd-mode.ts's). */
export interface CrowdSettings {
  /** Whether crowd mode is on. */
  on: boolean;
  /** Number of walkers, 1–MAX_CROWD. */
  n: number;
  /** Spread of c and k across the crowd (from, to). */
  c: [number, number];
  k: [number, number];
  /** Workers (0: chosen from the crowd size and the cores; `#workers=N` in the URL sets it). */
  workers: number;
}

export interface View {
  look: Look;
  strobe: boolean;
  /** Strobe interval, s (0.02–2). */
  strobeDt: number;
  /** Simulation speed, × real time (0.1–4). */
  speed: number;
  paused: boolean;
  /** The ground the walk is on now: 'preset' (the scenario's own) or the last terrain the core accepted. */
  terrain: TerrainChoice;
  crowd: CrowdSettings;
}

export type ViewKey = keyof View;
export type Listener = (view: Readonly<View>, changed: ReadonlySet<ViewKey>) => void;

export const SPEED_MIN = 0.1;
export const SPEED_MAX = 4;
export const STROBE_DT_MIN = 0.02;
export const STROBE_DT_MAX = 2;

export function defaultView(): View {
  return {
    look: 'wire',
    strobe: false,
    strobeDt: 0.1,
    speed: 1,
    paused: false,
    terrain: { ...DEFAULT_TERRAIN },
    crowd: { on: false, n: 100, c: [0.8, 1.6], k: [4, 7], workers: 0 },
  };
}

/** A speed as the store keeps it: rounded to 0.01 and clamped to 0.1–4. */
export function clampSpeed(v: number): number {
  if (!Number.isFinite(v)) return 1;
  return Math.min(SPEED_MAX, Math.max(SPEED_MIN, Math.round(v * 100) / 100));
}

const same = (a: unknown, b: unknown): boolean => JSON.stringify(a) === JSON.stringify(b);

export class ViewStore {
  private v: View;
  private listeners = new Set<Listener>();

  constructor(initial: View = defaultView()) {
    this.v = initial;
  }

  get view(): Readonly<View> {
    return this.v;
  }

  /** Applies a change and tells every listener which keys changed (none told if nothing did). */
  update(patch: Partial<View>): void {
    const changed = new Set<ViewKey>();
    const next = { ...this.v };
    for (const k of Object.keys(patch) as ViewKey[]) {
      let val = patch[k];
      if (k === 'speed') val = clampSpeed(val as number);
      if (!same(this.v[k], val)) {
        (next as Record<ViewKey, unknown>)[k] = val;
        changed.add(k);
      }
    }
    if (changed.size === 0) return;
    this.v = next;
    for (const l of [...this.listeners]) l(this.v, changed);
  }

  /** Calls `l` after every change; returns the function that unsubscribes it. */
  subscribe(l: Listener): () => void {
    this.listeners.add(l);
    return () => this.listeners.delete(l);
  }
}

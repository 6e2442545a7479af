// The URL's #hash kept in step with the view: it subscribes to the view store and the session,
// and writes what they hold now — the preset, the live values the core accepted, the terrain
// the core accepted, the view and the crowd. A refused value never reaches it, so Share copies
// only a link that works. `restoreHash` applies a shared hash through the actions.

import type { LiveValues } from './sim-session';
import type { View } from './store';
import { emptyState, encodeHash, type ViewState } from './urlstate';

/** The hash state for a preset, the accepted live values and the view. Pure. */
export function hashStateOf(presetId: string, live: LiveValues, v: Readonly<View>): ViewState {
  return {
    ...emptyState(),
    preset: presetId,
    params: { ...live.params },
    gait: { ...live.gait },
    control: live.control,
    style: live.style ? { ...live.style, knobs: { ...live.style.knobs } } : undefined,
    terrain: v.terrain.kind === 'preset' ? undefined : { ...v.terrain },
    speed: v.speed === 1 ? undefined : v.speed,
    look: v.look === 'wire' ? undefined : v.look,
    strobe: v.strobe || undefined,
    strobeDt: v.strobeDt === 0.1 ? undefined : v.strobeDt,
    crowd: v.crowd.on ? v.crowd.n : undefined,
  };
}

/** Writes the hash at most every 200 ms (browsers throttle frequent history updates, and a slider sends many). */
export class HashSync {
  private written = -Infinity;
  private timer = 0;
  /** While restoring a shared hash: no writes until it is done. */
  holding = false;

  constructor(private readonly current: () => ViewState) {}

  /** The hash the view stands for now. */
  hash(): string {
    return encodeHash(this.current());
  }

  update(): void {
    if (this.holding) return;
    const now = performance.now();
    if (now - this.written < 200) {
      if (!this.timer)
        this.timer = window.setTimeout(() => {
          this.timer = 0;
          this.update();
        }, 200);
      return;
    }
    this.written = now;
    this.flush();
  }

  /** Writes the hash now. */
  flush(): void {
    const h = this.hash();
    if (location.hash !== h) history.replaceState(null, '', h);
  }
}

/** What restoring a hash needs (app.ts implements it). */
export interface RestoreTarget {
  loadPreset(id: string): void;
  setTerrain(ch: NonNullable<ViewState['terrain']>): boolean;
  setControl(c: 'manual' | 'auto'): boolean;
  blendStyle(ch: NonNullable<ViewState['style']>): boolean;
  set(target: string, param: string, value: number): boolean;
  setGait(key: string, value: number): boolean;
  showError(msg: string): void;
}

/** Applies a shared state: preset, terrain, control, style, parameters, gait (the view part is the caller's). */
export function restoreLive(t: RestoreTarget, s: ViewState, known: (id: string) => boolean, fallback: string): void {
  if (s.preset && !known(s.preset)) t.showError(`#preset=${s.preset}: no such preset; showing ${fallback} (the presets are the files of scenarios/paper, scenarios/terrain and scenarios/styles)`);
  t.loadPreset(s.preset && known(s.preset) ? s.preset : fallback);
  if (s.terrain) t.setTerrain(s.terrain);
  if (s.control) t.setControl(s.control);
  // Before the first step: the walk's start style (the parameters after it are set on top).
  if (s.style) t.blendStyle(s.style);
  for (const [k, v] of Object.entries(s.params)) {
    const dot = k.lastIndexOf('.');
    t.set(k.slice(0, dot), k.slice(dot + 1), v);
  }
  for (const [k, v] of Object.entries(s.gait)) t.setGait(k, v);
}

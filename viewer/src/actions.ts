// The narrow interfaces the top bar, the keys and the side panel act through. app.ts implements
// them; main.ts hands each module only the one it needs. Types only.

import type { Look } from './render';
import type { StyleActions } from './style-panel';
import type { TerrainChoice } from './terrain';

/** What the top bar and the keys can do. */
export interface ViewActions {
  loadPreset(id: string): void;
  togglePause(): void;
  singleStep(): void;
  reset(): void;
  setSpeed(v: number): void;
  /** Multiplies the speed (the keys [ and ]). */
  scaleSpeed(f: number): void;
  setLook(l: Look): void;
  toggleLook(): void;
  setStrobe(on: boolean): void;
  toggleStrobe(): void;
  setStrobeDt(v: number): void;
  share(): void;
}

/** What the side panel can do. */
export interface ControlActions extends StyleActions {
  set(target: string, param: string, value: number): boolean;
  setGait(key: string, value: number): boolean;
  setControl(c: 'manual' | 'auto'): boolean;
  /** A push read from the panel's push fields, forward (+1) or backward (−1). */
  pushFromPanel(sign: 1 | -1): boolean;
  setTerrain(ch: TerrainChoice): boolean;
  startCrowd(settings: { n: number; c: [number, number]; k: [number, number] }): void;
  stopCrowd(): void;
}

/** What the keys can do beyond the bar: nudge c or k of all PGs, push. */
export interface KeyActions extends ViewActions {
  nudge(param: 'c' | 'k', delta: number): void;
  pushFromPanel(sign: 1 | -1): boolean;
}

/** Where messages go (the error bar). */
export interface Messages {
  /** Shows a message ('' clears the bar). */
  showError(msg: string): void;
}

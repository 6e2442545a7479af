// The URL's #hash kept in step with the view (preset, parameters, gait, control, terrain, view,
// crowd), and a shared hash restored.

import type { App } from './app';
import { DEFAULT_PRESET, preset } from './presets';
import { emptyState, encodeHash, type ViewState } from './urlstate';

export function updateHash(app: App): void {
  app.state.preset = app.presetId;
  app.state.terrain = app.terrainChoice.kind === 'preset' ? undefined : { ...app.terrainChoice };
  app.state.speed = app.speed === 1 ? undefined : app.speed;
  app.state.look = app.look === 'wire' ? undefined : app.look;
  app.state.strobe = app.strobe || undefined;
  app.state.strobeDt = app.strobeDt === 0.1 ? undefined : app.strobeDt;
  app.state.crowd = app.crowd ? app.crowdN : undefined;
  writeHash(app);
}

/** Writes the hash at most every 200 ms (browsers throttle frequent history updates, and a slider sends many). */
export function writeHash(app: App): void {
  const now = performance.now();
  if (now - app.hashWritten < 200) {
    if (!app.hashTimer) app.hashTimer = window.setTimeout(() => {
      app.hashTimer = 0;
      writeHash(app);
    }, 200);
    return;
  }
  app.hashWritten = now;
  const h = encodeHash(app.state);
  if (location.hash !== h) history.replaceState(null, '', h);
}

/** Restores a shared state: preset, terrain, control, parameters, gait, view. */
export function restore(app: App, s: ViewState): void {
  app.stopCrowd(false);
  app.load(s.preset && preset(s.preset) ? s.preset : DEFAULT_PRESET);
  app.state = { ...emptyState(), preset: app.presetId };
  if (s.terrain) app.setTerrain(s.terrain);
  if (s.control) app.setControl(s.control);
  for (const [k, v] of Object.entries(s.params)) {
    const dot = k.lastIndexOf('.');
    app.set(k.slice(0, dot), k.slice(dot + 1), v);
  }
  for (const [k, v] of Object.entries(s.gait)) app.setGait(k, v);
  if (s.speed !== undefined) app.setSpeed(s.speed);
  if (s.look) app.look = s.look;
  app.strobe = !!s.strobe;
  if (s.strobeDt !== undefined) app.strobeDt = s.strobeDt;
  if (s.crowd !== undefined) {
    app.crowdN = s.crowd;
    app.startCrowd();
  }
  app.syncControls();
  app.updateHash();
}

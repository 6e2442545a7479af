// Crowd mode from the page's side: start a crowd of the current preset and terrain (stepped in
// workers by crowd-client.ts), or go back to the single walker.

import type { App } from './app';
import { CrowdClient, workersFor } from './crowd-client';
import { preset } from './presets';
import { START, replaceTerrain, terrainToml } from './terrain';
import { Sim } from './wasm';

export function startCrowd(app: App): void {
  const base = preset(app.presetId)?.toml ?? '';
  const text = app.terrainChoice.kind === 'preset' ? base : replaceTerrain(base, terrainToml(app.terrainChoice, START, app.bundled()));
  const client = new CrowdClient(app.core.module, text, app.crowdN, app.crowdC, app.crowdK, app.crowdWorkers || workersFor(app.crowdN, navigator.hardwareConcurrency || 2));
  client.onError = (m) => {
    app.showError(m);
    if (!client.ready && app.crowd === client) app.stopCrowd();
  };
  client.onReady = () => {
    app.showError('');
    app.syncControls();
    app.updateHash();
  };
  app.crowd?.free();
  app.crowd = client;
  app.acc = 0;
  const probe = new Sim(app.core, text);
  app.terrainPts = [probe.terrain(0), probe.terrain(1)];
  probe.free();
  app.r.cam.scale = 60;
  document.getElementById('plots')!.hidden = true;
  app.syncControls();
  app.updateHash();
}

export function stopCrowd(app: App, hash = true): void {
  app.crowd?.free();
  app.crowd = null;
  app.r.cam.scale = 150;
  document.getElementById('plots')!.hidden = false;
  if (app.sim) app.readTerrain();
  if (hash) app.updateHash();
  app.syncControls();
}

// Saving the session: as a scenario (`[[schedule]]`/`[[disturbance]]` from session.ts), as its
// trajectory CSV, and (exporters.ts) as BVH / glTF.

import { button, download } from './dom';
import { exportControls, type ExportSource } from './exporters';
import type { SessionRecorder } from './session';
import type { Sim } from './wasm';

/** What saving needs: the simulation, its recorder, and what an export needs. */
export interface SaveSource extends ExportSource {
  readonly sim: Sim;
  readonly recorder: SessionRecorder;
}

export function sessionToml(app: SaveSource): string {
  const steps = app.sim.steps;
  return app.recorder.toToml(app.sim.specToml(steps * app.sim.dt), steps);
}

export function sessionCsv(app: SaveSource): string {
  return app.recorder.toCsv();
}

/** The top bar's downloads: Save TOML, Save CSV, then the BVH and glTF exports (exporters.ts). */
export function saveButtons(app: SaveSource): HTMLElement[] {
  return [
    button('Save TOML', 'Download this session as a scenario: `cpgwalk run session.toml --out DIR` replays the walk (slider changes become its [[schedule]], pushes its [[disturbance]])', () => download('session.toml', sessionToml(app), 'application/toml'), 'save-toml'),
    button('Save CSV', 'Download this session\'s trajectory (the columns of trajectory.csv, every 5 ms)', () => download('session.csv', sessionCsv(app), 'text/csv'), 'save-csv'),
    exportControls(app),
  ];
}

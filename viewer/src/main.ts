// The viewer's entry point: loads the core (wasm), starts the app (app.ts) from the URL's hash
// or the default preset, and exposes the test hook `window.cpgwalk`.

import './style.css';
import { Core } from './wasm';
import { App } from './app';
import { DEFAULT_PRESET } from './presets';
import { decodeHash } from './urlstate';
import { mean } from './dom';

declare global {
  interface Window {
    cpgwalk: unknown;
  }
}

async function main(): Promise<void> {
  const errors: string[] = [];
  try {
    const core = await Core.load(fetch(new URL('cpgwalk.wasm', document.baseURI)));
    const app = new App(core);
    app.crowdWorkers = Math.max(0, Math.min(8, Number(new URLSearchParams(location.hash.slice(1)).get('workers')) || 0));
    const s = decodeHash(location.hash);
    if (location.hash.length > 1) app.restore(s);
    else app.load(DEFAULT_PRESET);
    window.cpgwalk = {
      app,
      ready: true,
      errors: app.errors,
      state: () => {
        const sim = app.sim, row = sim.row();
        const c = Object.fromEntries(sim.columns.map((n, i) => [n, row[i]]));
        return { t: sim.t, steps: sim.steps, walker: sim.walker, row: c, stats: sim.stats(), phase: sim.phase(), fault: sim.fault(), paused: app.paused, speed: app.speed, crowd: app.crowd?.n ?? 0, preset: app.presetId, fps: app.fps(), exact: app.recorder.exact, auto: sim.walker && sim.auto };
      },
      perf: () => ({ fps: app.fps(), frameMs: mean(app.frameMs), simMs: mean(app.simMs), drawMs: mean(app.drawMs), frames: app.frames }),
      /** Steps synchronously (as the frame loop does, sample by sample). */
      advance: (n: number) => app.advance(n),
      pause: (p: boolean) => {
        app.paused = p;
        app.syncControls();
      },
      set: (t: string, p: string, v: number) => app.set(t, p, v),
      push: (t: string, v: number, d: number) => app.push(t, v, d),
      sessionToml: () => app.sessionToml(),
      sessionCsv: () => app.sessionCsv(),
    };
    requestAnimationFrame((t) => app.frame(t));
  } catch (err) {
    errors.push(String(err));
    const e = document.getElementById('error')!;
    e.hidden = false;
    e.textContent = `The viewer could not start: ${err instanceof Error ? err.message : String(err)}`;
    window.cpgwalk = { ready: false, errors };
  }
}

void main();

// The viewer's entry point: loads the core (wasm), builds the session, the view store and the
// app, gives the bar, the panel and the keys their narrow action interfaces, subscribes the
// controls, the hash and the HUD to the store and the session, starts from the URL's hash or the
// default preset, and exposes the test hook `window.cpgwalk`. The only module importing app.ts.

import './style.css';
import { Core } from './wasm';
import { App } from './app';
import { Bar } from './bar';
import { Controls } from './controls';
import { mean } from './dom';
import { ErrorBar } from './errors';
import { Hud } from './hud';
import { key } from './keys';
import { PlotPanel } from './plots';
import { DEFAULT_PRESET } from './presets';
import { Renderer, poseOffsets } from './render';
import { saveButtons, sessionCsv } from './save';
import { Session } from './sim-session';
import { ViewStore, defaultView } from './store';

declare global {
  interface Window {
    cpgwalk: unknown;
  }
}

const byId = (id: string) => document.getElementById(id)!;

function build(core: Core): App {
  const session = new Session(core);
  const view = defaultView();
  view.crowd.workers = Math.max(0, Math.min(8, Number(new URLSearchParams(location.hash.slice(1)).get('workers')) || 0));
  const store = new ViewStore(view);
  const plots = new PlotPanel(byId('plots'));
  const hud = new Hud(byId('hud'));
  const app = new App({ core, session, store, errors: new ErrorBar(byId('error')), r: new Renderer(byId('view') as HTMLCanvasElement, poseOffsets(core.walkerLayout.pose)), plots, plotsEl: byId('plots'), hud });
  const bar = new Bar(app, byId('bar'), () => session.presetId, saveButtons(app));
  const controls = new Controls(app, byId('controls'), store.view.crowd, core.styleInfo());
  app.controls = controls;
  // Subscriptions: the bar, the panel, the HUD and the hash follow the store; the panel and the hash follow the session.
  store.subscribe((v) => {
    bar.sync(v, session.presetId);
    controls.sync(session, v);
    hud.onView(v);
    app.hash.update();
  });
  session.subscribe(() => {
    bar.sync(store.view, session.presetId);
    controls.sync(session, store.view);
    app.hash.update();
  });
  hud.onView(store.view);
  bar.sync(store.view, '');
  window.addEventListener('keydown', (e) => key(app, e));
  window.addEventListener('resize', () => plots.layout());
  window.addEventListener('hashchange', () => app.restoreHash(location.hash));
  return app;
}

function hook(app: App): unknown {
  return {
    app,
    ready: true,
    errors: app.errors.all,
    state: () => {
      const sim = app.sim, row = sim.row();
      const c = Object.fromEntries(sim.columns.map((n, i) => [n, row[i]]));
      const v = app.store.view;
      return { t: sim.t, steps: sim.steps, walker: sim.walker, row: c, stats: sim.stats(), phase: sim.phase(), fault: sim.fault(), paused: v.paused, speed: v.speed, look: v.look, strobe: v.strobe, crowd: app.crowd?.n ?? 0, crowdSteps: app.crowd?.steps ?? 0, preset: app.session.presetId, fps: app.fps(), exact: app.recorder.exact, auto: sim.walker && sim.auto, pushes: app.session.pushes, terrain: v.terrain.kind, hud: app.hud.el.textContent, error: app.errors.text };
    },
    perf: () => ({ fps: app.fps(), frameMs: mean(app.frameMs), simMs: mean(app.simMs), drawMs: mean(app.drawMs), frames: app.frames }),
    /** Steps synchronously (as the frame loop does, sample by sample); the panel catches up on the next frames. */
    advance: (n: number) => app.advance(n),
    /** Draws n frames of frameDt s each without stepping (the camera eases as on display frames). */
    drawFrames: (n: number, frameDt = 1 / 60) => {
      for (let i = 0; i < n; i++) app.drawFrame(frameDt);
    },
    camera: () => ({ ...app.r.cam, w: app.r.w, h: app.r.h }),
    crowdLayout: () => app.crowdLayout,
    pause: (p: boolean) => app.pause(p),
    set: (t: string, p: string, v: number) => app.set(t, p, v),
    style: () => app.session.live.style,
    gaitCycle: () => {
      app.updateCycle();
      return app.plots.cycle?.data ?? null;
    },
    pose: () => Array.from(app.sim.pose()),
    push: (t: string, v: number, d: number) => app.push(t, v, d),
    sessionToml: () => app.sessionToml(),
    sessionCsv: () => sessionCsv(app),
  };
}

async function main(): Promise<void> {
  const errors: string[] = [];
  try {
    const core = await Core.load(fetch(new URL('cpgwalk.wasm', document.baseURI)));
    const app = build(core);
    if (location.hash.length > 1) app.restoreHash(location.hash);
    else app.load(DEFAULT_PRESET);
    window.cpgwalk = hook(app);
    const loop = (t: number) => {
      app.frame(t);
      requestAnimationFrame(loop);
    };
    requestAnimationFrame(loop);
  } catch (err) {
    errors.push(String(err));
    const e = byId('error');
    e.hidden = false;
    e.textContent = `The viewer could not start: ${err instanceof Error ? err.message : String(err)}`;
    window.cpgwalk = { ready: false, errors };
  }
}

void main();

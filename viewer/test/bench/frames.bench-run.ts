// Frame-time benchmark (make bench-viewer; not a test): frames per second of the viewer in
// headless chromium with 1 walker (the full view: figure, plots, HUD) and crowds of 100, 1000,
// 2000 and 5000 walkers (stepped by one worker, or split over two), each at 1× real time, with
// the time to draw the crowd's figures and the load average. `BENCH_ONLY=5000` runs only the
// cases whose label contains it; `VIEWER_DIST=DIR` benchmarks another build of the viewer.
// Writes target/bench-viewer.json (or BENCH_OUT).

import { test } from 'vitest';
import { writeFileSync, mkdirSync } from 'node:fs';
import { join } from 'node:path';
import { loadavg } from 'node:os';
import { launch, serve, ROOT } from '../e2e/harness';

const SECONDS = Number(process.env.BENCH_SECONDS ?? 6);

test('frames per second', async () => {
  const { server, url } = await serve();
  const b = await launch();
  const results: Record<string, unknown>[] = [];
  try {
    const cases = [['1 walker', ''], ['100 walkers', '#crowd=100'], ['1000 walkers', '#crowd=1000&workers=1'], ['1000, 2 workers', '#crowd=1000&workers=2'], ['2000, 2 workers', '#crowd=2000&workers=2'], ['5000, 1 worker', '#crowd=5000&workers=1'], ['5000, 2 workers', '#crowd=5000&workers=2']] as const;
    for (const [label, hash] of cases.filter(([l]) => !process.env.BENCH_ONLY || l.includes(process.env.BENCH_ONLY))) {
      const page = await b.context.newPage();
      await page.goto(url + hash);
      await page.waitForFunction(() => (window as any).cpgwalk?.ready === true, null, { timeout: 60_000 });
      if (hash) await page.waitForFunction(() => (window as any).cpgwalk.app.crowd?.ready === true, null, { timeout: 60_000 });
      await page.waitForTimeout(2000);
      const load0 = loadavg()[0];
      const r = await page.evaluate(async (secs) => {
        const hook = (window as any).cpgwalk;
        const app = hook.app;
        app.frameMs.length = 0;
        app.simMs.length = 0;
        app.drawMs.length = 0;
        const f0 = hook.perf().frames, t0 = performance.now(), sim0 = app.crowd ? app.crowd.steps * app.sim.dt : app.sim.t;
        if (app.crowd) app.crowd.workerMs.length = 0;
        if (app.crowdMode.figureMs) app.crowdMode.figureMs.length = 0;
        const dropped0 = app.crowd ? app.crowd.dropped : 0;
        const frame: number[] = [], sim: number[] = [], draw: number[] = [];
        const until = t0 + secs * 1000;
        while (performance.now() < until) {
          await new Promise((ok) => setTimeout(ok, 200));
          frame.push(...app.frameMs.splice(0));
          sim.push(...app.simMs.splice(0));
          draw.push(...app.drawMs.splice(0));
        }
        const frames = hook.perf().frames - f0, wall = (performance.now() - t0) / 1000;
        const sorted = [...frame].sort((a, b) => a - b);
        const mean = (a: number[]) => a.reduce((x, y) => x + y, 0) / Math.max(1, a.length);
        return {
          fps: frames / wall,
          frame_ms_mean: mean(frame),
          frame_ms_p95: sorted[Math.floor(sorted.length * 0.95)] ?? NaN,
          sim_ms_mean: mean(sim),
          draw_ms_mean: mean(draw),
          figures_ms_mean: app.crowd && app.crowdMode.figureMs ? mean(app.crowdMode.figureMs) : NaN,
          drawn: app.crowd ? app.crowdMode.drawn ?? NaN : 1,
          simd128: app.crowd ? app.crowd.simd128 : null,
          dropped_s: app.crowd ? (app.crowd.dropped - dropped0) * app.sim.dt : 0,
          walkers: app.crowd ? app.crowd.n : 1,
          worker_step_ms_mean: app.crowd ? mean(app.crowd.workerMs) : NaN,
          sim_seconds_per_second: ((app.crowd ? app.crowd.steps * app.sim.dt : app.sim.t) - sim0) / wall,
        };
      }, SECONDS);
      const load = [load0, loadavg()[0]];
      results.push({ label, ...r, load });
      console.log(`${label.padEnd(16)} ${r.fps.toFixed(1).padStart(6)} fps   frame ${r.frame_ms_mean.toFixed(1)} ms (p95 ${r.frame_ms_p95.toFixed(1)})   main-thread sim ${r.sim_ms_mean.toFixed(2)} ms   request round trip ${r.worker_step_ms_mean.toFixed(1)} ms   draw ${r.draw_ms_mean.toFixed(2)} ms (figures ${r.figures_ms_mean.toFixed(2)} ms, ${r.drawn} in view)   ${r.sim_seconds_per_second.toFixed(2)} sim-s per s   load ${load.map((x) => x.toFixed(1)).join('→')}`);
      await page.close();
    }
  } finally {
    await b.close();
    server.close();
  }
  mkdirSync(join(ROOT, 'target'), { recursive: true });
  writeFileSync(process.env.BENCH_OUT ?? join(ROOT, 'target', 'bench-viewer.json'), JSON.stringify(results, null, 2));
});

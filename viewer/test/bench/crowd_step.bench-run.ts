// Crowd stepping benchmark (make bench-viewer; not a test): the served wasm build's crowd under
// Node, one thread, 16 steps a call as at 60 frames/s — ns per walker-step as CPU time
// (`process.cpuUsage`, less sensitive to other load on the machine than wall time) and as wall
// time, with the batch's lanes on and off alternating (best of 4), and what that makes one core
// step in real time. `CROWD_WASM_OLD=FILE` adds another build (lanes as it has them) for
// comparison. Writes target/bench-crowd-step.json.

import { test } from 'vitest';
import { readFileSync, writeFileSync, mkdirSync } from 'node:fs';
import { join } from 'node:path';
import { loadavg } from 'node:os';
import { Core, Crowd } from '../../src/wasm';
import { ROOT, WASM } from '../determinism/common';

const STEPS = 800, PER_CALL = 16, REPS = 4;

test('crowd ns per walker-step', async () => {
  const text = readFileSync(join(ROOT, 'scenarios/paper/fig08_flat_arms.toml'), 'utf8');
  const builds: [string, Core][] = [['served', await Core.load(readFileSync(WASM))]];
  if (process.env.CROWD_WASM_OLD) builds.push(['old', await Core.load(readFileSync(process.env.CROWD_WASM_OLD))]);
  const results: Record<string, unknown>[] = [];
  for (const n of [1000, 5000]) {
    const best: Record<string, { cpu: number; wall: number }> = {};
    for (let rep = 0; rep < REPS; rep++) {
      // (The old build takes at most 2000 walkers.)
      for (const [name, core] of builds.filter(([b]) => b === 'served' || n <= 2000)) {
        for (const lanes of name === 'served' ? [true, false] : [true]) {
          const crowd = new Crowd(core, text, n, [0.8, 1.6], [4, 7]);
          if (name === 'served') crowd.setLanes(lanes);
          crowd.step(100);
          const c0 = process.cpuUsage(), t0 = performance.now();
          for (let i = 0; i < STEPS / PER_CALL; i++) crowd.step(PER_CALL);
          const c = process.cpuUsage(c0), wall = performance.now() - t0;
          crowd.free();
          const key = `${name}${name === 'served' ? (lanes ? ', lanes' : ', no lanes') : ''}`;
          const cpu = ((c.user + c.system) * 1e3) / (n * STEPS), w = (wall * 1e6) / (n * STEPS);
          best[key] = { cpu: Math.min(best[key]?.cpu ?? Infinity, cpu), wall: Math.min(best[key]?.wall ?? Infinity, w) };
        }
      }
    }
    for (const [key, b] of Object.entries(best)) {
      const perCore = 1e9 / (b.cpu * 1000);
      results.push({ walkers: n, build: key, cpu_ns_per_walker_step: b.cpu, wall_ns_per_walker_step: b.wall, walkers_per_core_in_real_time: perCore, load: loadavg()[0] });
      console.log(`${String(n).padStart(5)} walkers, ${key.padEnd(18)} CPU ${b.cpu.toFixed(0).padStart(5)} ns/walker-step   wall ${b.wall.toFixed(0).padStart(5)} ns   one core steps ${perCore.toFixed(0)} walkers in real time (dt = 1 ms)   load ${loadavg()[0].toFixed(1)}`);
    }
  }
  mkdirSync(join(ROOT, 'target'), { recursive: true });
  writeFileSync(join(ROOT, 'target', 'bench-crowd-step.json'), JSON.stringify(results, null, 2));
});

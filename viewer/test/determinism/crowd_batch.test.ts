// The crowd's batch path in wasm (the build the viewer serves, with SIMD128): every crowd walker,
// stepped by the core's SIMD batch, equals the same walker stepped alone — the wasm `Sim` with
// the same live c and k, and the native `cpgwalk run` of that walker's scenario — bit for bit,
// every value of every row. Over flat ground, slopes up and down, stairs up and down, uneven and rough ground and a
// scheduled style blend, with the lanes on and off, a crowd and a worker's part of it.

import { describe, expect, test, beforeAll } from 'vitest';
import { execFileSync } from 'node:child_process';
import { mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { Core, Crowd, Sim } from '../../src/wasm';
import { CLI, ROOT, WASM, loadCore } from './common';

let core: Core;
beforeAll(async () => {
  core = await loadCore();
});

const SCENARIOS = ['paper/fig08_flat_arms', 'paper/fig11_slope_c10', 'paper/fig12_stairs', 'paper/fig13_uneven', 'terrain/rough', 'terrain/stairs_down', 'terrain/downhill_5deg', 'styles/blend_tired', 'styles/limp_left'];
const text = (s: string) => readFileSync(join(ROOT, 'scenarios', `${s}.toml`), 'utf8');
/** Walkers: two groups of the batch's 4 lanes and one walker alone. */
const N = 9;
const C: [number, number] = [0.9, 1.5], K: [number, number] = [4.5, 6.5];

/** Walker i's live c and k, read from its row (every PG has them). */
function valuesOf(crowd: Crowd, i: number): { c: number; k: number } {
  const names = core.walkerLayout.columns.map((c) => c.name), row = crowd.row(i);
  return { c: row[names.indexOf('LH.c')], k: row[names.indexOf('LH.k')] };
}

/** Values of a and b whose bits differ. */
function differ(a: ArrayLike<number>, b: ArrayLike<number>): number {
  let d = a.length === b.length ? 0 : Infinity;
  for (let j = 0; j < a.length; j++) if (!Object.is(a[j], b[j])) d++;
  return d;
}

describe('crowd walkers stepped by the batch equal lone walkers', () => {
  test('the served build runs the lanes as SIMD128', () => {
    expect(core.simd128).toBe(true);
    // And the compiler did emit vector arithmetic on f64 pairs (the batch's lanes): count the
    // byte sequences of f64x2.mul and f64x2.add (0xFD then LEB128 242 or 240). A build without
    // SIMD128 has none; the SIMD128 build has about 200 of each.
    const bytes = readFileSync(WASM);
    const count = (op: number) => {
      let n = 0;
      for (let i = 0; i + 2 < bytes.length; i++) if (bytes[i] === 0xfd && bytes[i + 1] === op && bytes[i + 2] === 0x01) n++;
      return n;
    };
    expect(count(0xf2)).toBeGreaterThan(50);
    expect(count(0xf0)).toBeGreaterThan(50);
  });

  for (const s of SCENARIOS) {
    test(`${s}: every walker's row, lanes on and off, equals its lone Sim`, () => {
      const t = text(s);
      const crowds = [true, false].map((on) => {
        const c = new Crowd(core, t, N, C, K);
        c.setLanes(on);
        return c;
      });
      const sims = Array.from({ length: N }, (_, i) => {
        const sim = new Sim(core, t), v = valuesOf(crowds[0], i);
        sim.set('*', 'c', v.c);
        sim.set('*', 'k', v.k);
        return sim;
      });
      // Past the blend's start (4 s) and the first stairs, slopes and uneven steps.
      for (const n of [1, 999, 2500, 2500]) {
        crowds.forEach((c) => c.step(n));
        sims.forEach((sim) => sim.step(n));
        for (let i = 0; i < N; i++) {
          const lone = sims[i].row();
          for (const c of crowds) expect(differ(c.row(i), lone), `${s}: walker ${i}`).toBe(0);
        }
      }
      crowds.forEach((c) => c.free());
      sims.forEach((sim) => sim.free());
    });
  }

  test('a worker\'s part (walkers 4..9 of 9) walks as those walkers of the whole crowd', () => {
    const t = text('paper/fig13_uneven');
    const whole = new Crowd(core, t, N, C, K), part = new Crowd(core, t, N, C, K, 4, 5);
    whole.step(3000);
    part.step(3000);
    for (let i = 0; i < 5; i++) expect(differ(part.row(i), whole.row(4 + i)), `walker ${4 + i}`).toBe(0);
    expect(differ(part.hips(), whole.hips().subarray(4))).toBe(0);
    whole.free();
    part.free();
  });
});

describe('crowd walkers equal the native cpgwalk run', () => {
  test('walker 5 of 9 on uneven ground: its scenario with c and k set at t = 0 gives its rows, sample by sample', () => {
    const t = text('paper/fig13_uneven');
    const crowd = new Crowd(core, t, N, C, K);
    const v = valuesOf(crowd, 5);
    // A live change at step 0 is a [[schedule]] step change at t = 0 (the numbers in shortest
    // round-trip form, so the CLI reads back the same f64).
    const own = `${t}\n[[schedule]]\nat = 0.0\ntarget = "*"\nset = { c = ${v.c}, k = ${v.k} }\n`;
    const dir = mkdtempSync(join(tmpdir(), 'cpgwalk-crowd-'));
    try {
      writeFileSync(join(dir, 'walker5.toml'), own);
      execFileSync(CLI, ['run', join(dir, 'walker5.toml'), '--out', dir, '--quiet'], { stdio: ['ignore', 'ignore', 'inherit'] });
      const lines = readFileSync(join(dir, 'trajectory.csv'), 'utf8').trimEnd().split('\n');
      expect(lines[0].split(',')).toEqual(core.walkerLayout.columns.map((c) => c.name));
      const rows = lines.slice(1).map((l) => l.split(',').map((x) => (x === 'l' ? 0 : x === 'r' ? 1 : Number(x))));
      const probe = new Sim(core, t), every = probe.sampleEvery;
      probe.free();
      expect(rows.length).toBeGreaterThan(1000);
      // At t = 0 the file's row still shows the scenario's c and k (its schedule acts from the
      // first step); the live values show at once. Every other value, and every later row, is equal.
      const names = core.walkerLayout.columns.map((c) => c.name);
      const live = names.map((n) => /\.(c|k)$/.test(n));
      expect(live.filter(Boolean).length).toBe(8);
      let diffs = differ(crowd.row(5).filter((_, j) => !live[j]), rows[0].filter((_, j) => !live[j]));
      for (let r = 1; r < rows.length; r++) {
        crowd.step(every);
        diffs += differ(crowd.row(5), rows[r]);
      }
      expect(diffs).toBe(0);
    } finally {
      rmSync(dir, { recursive: true, force: true });
      crowd.free();
    }
  });
});

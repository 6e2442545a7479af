// The viewer's Session (sim-session.ts: the simulation and its session files, no DOM) on the
// wasm build under Node: the core records (in the session TOML it writes) and the Session keeps
// for the hash only what the core accepted; it names the PGs of any scenario, and steps sample
// by sample as the frame loop does.

import { beforeAll, describe, expect, test } from 'vitest';
import type { Core } from '../../src/wasm';
import { Session, type SessionEvent } from '../../src/sim-session';
import { DEFAULT_TERRAIN } from '../../src/terrain';
import { loadCore } from './common';

let core: Core;
beforeAll(async () => {
  core = await loadCore();
});

const bundled = { rough: '', mixed: '' };

/** The `[[schedule]]` entries of a session TOML the core wrote, as [at, target, key, value]. */
function scheduled(toml: string): [number, string, string, number][] {
  const out: [number, string, string, number][] = [];
  for (const m of toml.matchAll(/\[\[schedule\]\]\nat = ([^\n]+)\ntarget = "([^"]*)"\n+\[schedule\.set\]\n(\w+) = ([^\n]+)\n/g)) out.push([Number(m[1]), m[2], m[3], Number(m[4])]);
  return out;
}

const count = (text: string, what: string): number => text.split(what).length - 1;

describe('Session', () => {
  test('a refused change is neither recorded (by the core) nor kept for the hash; an accepted one is, and tells the listeners', () => {
    const s = new Session(core);
    const seen: SessionEvent[] = [];
    s.subscribe((e) => seen.push(e));
    s.load('paper/fig08_flat_arms');
    s.advance(1000);
    expect(() => s.set('LH', 'b', 900)).toThrow(/unstable/);
    expect(() => s.push('LX', 0.5, 0.2)).toThrow(/LX/);
    // The core's session keeps changes made before the last step: step once to see them.
    s.advance(1);
    expect(scheduled(s.recorder.toToml())).toEqual([]);
    expect(count(s.recorder.toToml(), '\n[[disturbance]]\n')).toBe(0);
    expect(s.pushes).toBe(0);
    expect(s.live.params).toEqual({});
    s.set('*', 'c', 1.2);
    s.set('LH', 'c', 1.1);
    s.set('*', 'c', 1.3); // supersedes the per-PG value
    s.push('hips', 0.5, 0.2);
    expect(s.pushes).toBe(1);
    expect(s.live.params).toEqual({ '*.c': 1.3 });
    s.advance(1);
    const at = 1001 * s.sim.dt;
    expect(scheduled(s.recorder.toToml())).toEqual([[at, '*', 'c', 1.2], [at, 'LH', 'c', 1.1], [at, '*', 'c', 1.3]]);
    expect(count(s.recorder.toToml(), '\n[[disturbance]]\n')).toBe(1);
    expect(() => s.layTerrain({ ...DEFAULT_TERRAIN, kind: 'stairs_up', rise: 23.93 }, bundled)).toThrow(/rise/);
    s.advance(1);
    expect(s.recorder.exact).toBe(true);
    s.layTerrain({ ...DEFAULT_TERRAIN, kind: 'slope', slope: 4 }, bundled);
    s.advance(1);
    expect(s.recorder.exact).toBe(false);
    expect(s.recorder.toToml()).toMatch(/# Not exact: terrain at t = /);
    expect(seen).toEqual(['load', 'change', 'change', 'change', 'change']);
    s.reset();
    expect(s.pushes).toBe(0);
    expect(s.recorder.exact).toBe(true);
    s.sim.free();
  });

  test('names the PGs of walkers and networks; the first stands for "all"', () => {
    const s = new Session(core);
    s.load('paper/fig08_flat_arms');
    expect(s.pgNames()).toEqual(['LH', 'RH', 'LS', 'RS']);
    expect(s.firstPg()).toBe('LH');
    s.load('paper/fig02_no_feedback');
    expect(s.pgNames()).toEqual(['pg']);
    expect(s.firstPg()).toBe('pg');
    expect(() => s.layTerrain({ ...DEFAULT_TERRAIN, kind: 'slope' }, bundled)).toThrow(/network/);
    s.load('paper/fig05_excitatory');
    expect(s.pgNames()).toEqual(['a', 'b']);
    s.sim.free();
  });

  test('a preset the core refuses or that does not exist leaves the loaded one', () => {
    const s = new Session(core);
    s.load('paper/fig09_c_change');
    expect(() => s.load('paper/nope')).toThrow(/no preset "paper\/nope"/);
    expect(() => s.load('x/broken', '[walker]\nc = "no"\n')).toThrow();
    expect(s.presetId).toBe('paper/fig09_c_change');
    s.advance(10);
    expect(s.sim.steps).toBe(10);
    s.sim.free();
  });

  test('advance visits every sample time (as the frame loop does): one row per sample, in order, and the core keeps each for Save CSV', () => {
    const s = new Session(core);
    s.load('paper/fig08_flat_arms');
    const se = s.sim.sampleEvery;
    const ts: number[] = [];
    const t = s.colIdx.t;
    for (const n of [1, se - 1, 3 * se + 2, se - 2]) s.advance(n, (row) => ts.push(row[t]));
    expect(s.sim.steps).toBe(5 * se);
    expect(ts.length).toBe(5);
    for (let i = 0; i < ts.length; i++) expect(ts[i]).toBeCloseTo((i + 1) * se * s.sim.dt, 12);
    const rows = (): string[] => s.recorder.toCsv().trimEnd().split('\n').slice(1);
    expect(rows().length).toBe(6); // t = 0 and the 5 samples
    expect(rows().map((l) => Number(l.split(',')[t]))).toEqual([0, ...ts]);
    s.reset();
    expect(rows().length).toBe(1);
    expect(s.sim.steps).toBe(0);
    s.sim.free();
  });
});

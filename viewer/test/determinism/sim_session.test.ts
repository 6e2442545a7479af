// The viewer's Session (sim-session.ts: the simulation and its recorder, no DOM) on the wasm
// build under Node: it records and keeps for the hash only what the core accepted, names the
// PGs of any scenario, and steps sample by sample as the frame loop does.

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

describe('Session', () => {
  test('a refused change is neither recorded nor kept for the hash; an accepted one is, and tells the listeners', () => {
    const s = new Session(core);
    const seen: SessionEvent[] = [];
    s.subscribe((e) => seen.push(e));
    s.load('paper/fig08_flat_arms');
    s.advance(1000);
    expect(() => s.set('LH', 'b', 900)).toThrow(/unstable/);
    expect(s.recorder.sets).toEqual([]);
    expect(s.live.params).toEqual({});
    s.set('*', 'c', 1.2);
    s.set('LH', 'c', 1.1);
    s.set('*', 'c', 1.3); // supersedes the per-PG value
    expect(s.live.params).toEqual({ '*.c': 1.3 });
    expect(s.recorder.sets.map((x) => [x.step, x.target, x.value])).toEqual([[1000, '*', 1.2], [1000, 'LH', 1.1], [1000, '*', 1.3]]);
    expect(() => s.layTerrain({ ...DEFAULT_TERRAIN, kind: 'stairs_up', rise: 23.93 }, bundled)).toThrow(/rise/);
    expect(s.recorder.whole).toEqual([]);
    s.layTerrain({ ...DEFAULT_TERRAIN, kind: 'slope', slope: 4 }, bundled);
    expect(s.recorder.whole.map((w) => w.what)).toEqual(['terrain']);
    expect(seen).toEqual(['load', 'change', 'change', 'change', 'change']);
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

  test('advance visits every sample time (as the frame loop does): one row per sample, in order', () => {
    const s = new Session(core);
    s.load('paper/fig08_flat_arms');
    const se = s.sim.sampleEvery;
    const ts: number[] = [];
    for (const n of [1, se - 1, 3 * se + 2, se - 2]) s.advance(n, (row) => ts.push(row[0]));
    expect(s.sim.steps).toBe(5 * se);
    expect(ts.length).toBe(5);
    for (let i = 0; i < ts.length; i++) expect(ts[i]).toBeCloseTo((i + 1) * se * s.sim.dt, 12);
    expect(s.recorder.rows.length).toBe(6); // t = 0 and the 5 samples
    s.reset();
    expect(s.recorder.rows.length).toBe(1);
    expect(s.sim.steps).toBe(0);
    s.sim.free();
  });
});

// The viewer's BVH and glTF downloads (Core.animation over the wasm export of cpgwalk-export)
// equal, byte for byte, what `cpgwalk run SESSION.toml --bvh F --glb F --fps N [--in-place]`
// writes for the same saved session scenario. The sessions are made the way the viewer makes
// them: a Sim stepped and steered live; the core records its changes and writes the session TOML.

import { beforeAll, describe, expect, test } from 'vitest';
import { execFileSync } from 'node:child_process';
import { mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { Core, Sim } from '../../src/wasm';
import { CLI, ROOT, loadCore } from './common';


let core: Core;
beforeAll(async () => {
  core = await loadCore();
});

/** A live session on `preset`: `live` steers the sim (the core records it); returns the Save TOML text. */
function session(preset: string, steps: number, live: (sim: Sim) => void): string {
  const sim = new Sim(core, readFileSync(join(ROOT, 'scenarios', `${preset}.toml`), 'utf8'));
  live(sim);
  sim.step(steps - sim.steps);
  const toml = sim.sessionToml();
  sim.free();
  return toml;
}

/** What the command line writes for `toml` with these options. */
function native(toml: string, fps: number, inPlace: boolean): { bvh: Buffer; glb: Buffer } {
  const dir = mkdtempSync(join(tmpdir(), 'cpgwalk-export-'));
  try {
    const file = join(dir, 'session.toml');
    writeFileSync(file, toml);
    const args = ['run', file, '--out', join(dir, 'out'), '--quiet', '--bvh', join(dir, 'a.bvh'), '--glb', join(dir, 'a.glb'), '--fps', String(fps)];
    if (inPlace) args.push('--in-place');
    execFileSync(CLI, args, { stdio: ['ignore', 'ignore', 'inherit'] });
    return { bvh: readFileSync(join(dir, 'a.bvh')), glb: readFileSync(join(dir, 'a.glb')) };
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }
}

/** Index of the first byte where a and b differ (-1 if they are equal). */
function firstDiff(a: Uint8Array, b: Uint8Array): number {
  const n = Math.min(a.length, b.length);
  for (let i = 0; i < n; i++) if (a[i] !== b[i]) return i;
  return a.length === b.length ? -1 : n;
}

const CASES: { name: string; preset: string; steps: number; fps: number; inPlace: boolean; live: (sim: Sim) => void }[] = [
  {
    name: 'flat walk with arms, c raised and a push mid-walk, 30 fps',
    preset: 'paper/fig08_flat_arms',
    steps: 6000,
    fps: 30,
    inPlace: false,
    live: (sim) => {
      sim.step(2003);
      sim.set('*', 'c', 1.4);
      sim.step(1500);
      sim.push('hips', 0.6, 0.2);
    },
  },
  {
    name: 'stairs, left hip b lowered, 60 fps in place',
    preset: 'paper/fig12_stairs',
    steps: 7000,
    fps: 60,
    inPlace: true,
    live: (sim) => {
      sim.step(1234);
      sim.set('LH', 'b', 0.8);
    },
  },
  { name: 'uneven footing as the preset stands, 30 fps in place', preset: 'paper/fig13_uneven', steps: 5000, fps: 30, inPlace: true, live: () => undefined },
];

describe('Download BVH / glTF (wasm) vs cpgwalk run --bvh/--glb on the saved session', () => {
  for (const c of CASES) {
    test(c.name, () => {
      const toml = session(c.preset, c.steps, c.live);
      const n = native(toml, c.fps, c.inPlace);
      const bvh = core.animation(toml, 'bvh', c.fps, c.inPlace);
      const glb = core.animation(toml, 'glb', c.fps, c.inPlace);
      console.log(`${c.name}: BVH ${bvh.length} B (native ${n.bvh.length} B, first difference at ${firstDiff(bvh, n.bvh)}), glb ${glb.length} B (native ${n.glb.length} B, first difference at ${firstDiff(glb, n.glb)})`);
      expect(new TextDecoder().decode(bvh.slice(0, 9))).toBe('HIERARCHY');
      expect(new TextDecoder().decode(glb.slice(0, 4))).toBe('glTF');
      expect(firstDiff(bvh, n.bvh), 'first differing byte of the BVH').toBe(-1);
      expect(firstDiff(glb, n.glb), 'first differing byte of the glb').toBe(-1);
    });
  }

  test('the options matter: another frame rate or in place gives another file', () => {
    const toml = session('paper/fig08_flat_arms', 3000, () => undefined);
    const a = core.animation(toml, 'bvh', 30, false);
    expect(firstDiff(a, core.animation(toml, 'bvh', 60, false))).toBeGreaterThanOrEqual(0);
    expect(firstDiff(a, core.animation(toml, 'bvh', 30, true))).toBeGreaterThanOrEqual(0);
    expect(firstDiff(core.animation(toml, 'glb', 30, false), core.animation(toml, 'glb', 30, true))).toBeGreaterThanOrEqual(0);
  });

  test('errors are the core\'s messages', () => {
    const flat = readFileSync(join(ROOT, 'scenarios/paper/fig08_flat_arms.toml'), 'utf8');
    expect(() => core.animation(flat, 'bvh', 25, false)).toThrow(/fps = 25: must be 24, 30, 60 or 120/);
    expect(() => core.animation(readFileSync(join(ROOT, 'scenarios/networks/biped4.toml'), 'utf8'), 'glb', 30, false)).toThrow(/need a walker scenario/);
    expect(() => core.animation('duration = 1.0\n[walker]\nc = 99.0\n', 'bvh', 30, false)).toThrow(/line 3/);
  });
});

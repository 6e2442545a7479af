// The Style panel's session in the wasm build under Node: blends while walking and a random
// course are saved by Save TOML as a scenario that `cpgwalk run` replays to the same
// trajectory.csv, byte for byte; the core's style list reaches the viewer as the core has it;
// a style change while walking moves no joint by more than 3x the steady walk's largest step.

import { execFileSync } from 'node:child_process';
import { mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { beforeAll, describe, expect, test } from 'vitest';
import type { Core } from '../../src/wasm';
import { Session } from '../../src/sim-session';
import { neutralChoice } from '../../src/style';
import { DEFAULT_TERRAIN } from '../../src/terrain';
import { CLI, ROOT, loadCore } from './common';

let core: Core;
beforeAll(async () => {
  core = await loadCore();
});

/** `cpgwalk run` on a session's TOML: its trajectory.csv. */
function replay(toml: string): string {
  const dir = mkdtempSync(join(tmpdir(), 'cpgwalk-style-'));
  try {
    writeFileSync(join(dir, 'session.toml'), toml);
    execFileSync(CLI, ['run', join(dir, 'session.toml'), '--out', join(dir, 'out'), '--quiet'], { stdio: ['ignore', 'ignore', 'inherit'] });
    return readFileSync(join(dir, 'out', 'trajectory.csv'), 'utf8');
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }
}

describe('styles in the viewer session', () => {
  test('the style list is the core\'s: ten presets, the knobs with ranges and units', () => {
    const info = core.styleInfo();
    expect(info.presets.map((p) => p.name)).toEqual(['neutral', 'brisk', 'stroll', 'tired', 'elderly', 'proud', 'sneak', 'limp_left', 'limp_right', 'march']);
    const stride = info.knobs.find((k) => k.name === 'stride')!;
    expect([stride.min, stride.max, stride.default]).toEqual([0.4, 2, 1]);
    expect(info.knobs.map((k) => k.name)).toContain('knee_bend_deg');
    expect(info.presets.find((p) => p.name === 'sneak')!.knobs.knee_bend_deg).toBe(42);
    expect(info.speed[0]).toBeLessThan(0.8);
    expect(info.speed[1]).toBeGreaterThan(1.7);
  });

  test('blends while walking and a start style: Save TOML replays to the same trajectory.csv', () => {
    const s = new Session(core);
    s.load('styles/neutral');
    s.blendStyle({ preset: 'proud', knobs: { stride: 1.1 }, ramp: 1 }); // before the first step: the start style
    s.advance(2500);
    s.blendStyle({ preset: 'tired', knobs: {}, ramp: 1 });
    s.advance(1500);
    s.set('LH', 'c', 0.95); // during the ramp: takes over from it
    s.advance(1000);
    s.blendStyle({ preset: 'neutral', knobs: { limp: 0.3 }, speed: 1.3, ramp: 0.5 });
    s.advance(2000);
    s.blendStyle({ ...neutralChoice(), ramp: 2 }); // saved mid-blend: the ramp outlasts the run
    s.advance(500);
    const toml = s.sim.sessionToml();
    expect(s.sim.sessionExact).toBe(true);
    expect(toml).toMatch(/\[schedule\.style\]\npreset = "tired"/);
    expect(toml).toMatch(/ramp = 2\.0/);
    expect(s.live.style?.preset).toBe('neutral');
    expect(s.live.params).toEqual({});
    const csv = s.sim.sessionCsv();
    const native = replay(toml);
    expect(csv.split('\n').length).toBe(native.split('\n').length);
    expect(csv === native, 'Save CSV equals the native trajectory.csv of Save TOML').toBe(true);
    s.sim.free();
  });

  test('a random course restarts the walk on it, keeping the style; Save TOML replays it', () => {
    const s = new Session(core);
    s.load('styles/neutral');
    s.advance(1000);
    s.blendStyle({ preset: 'brisk', knobs: {}, ramp: 1 });
    s.set('RH', 'b', 1.1);
    s.advance(500);
    s.layTerrain({ ...DEFAULT_TERRAIN, kind: 'random', seed: 11 }, { rough: '', mixed: '' });
    expect(s.sim.steps).toBe(0);
    expect(s.live.style?.preset).toBe('brisk');
    s.advance(4000);
    const toml = s.sim.sessionToml();
    expect(toml).toMatch(/\[terrain\.random\]\nseed = 11/);
    expect(s.sim.sessionExact).toBe(true);
    expect(s.sim.sessionCsv() === replay(toml)).toBe(true);
    // A seed the core refuses changes nothing.
    expect(() => s.layTerrain({ ...DEFAULT_TERRAIN, kind: 'random', seed: -3 }, { rough: '', mixed: '' })).toThrow(/seed/);
    expect(s.sim.steps).toBe(4000);
    s.sim.free();
  });

  test('a blend while walking moves no joint by more than 3x the steady walk\'s largest step (measured from the pose)', () => {
    const s = new Session(core);
    s.load('styles/neutral');
    const o = core.walkerLayout.pose;
    // Joint angles from the points: thigh and shank directions of both legs.
    const idx = (n: string) => o.indexOf(n);
    const angle = (p: Float64Array, a: string, b: string) => Math.atan2(p[idx(`${b}_x`)] - p[idx(`${a}_x`)], -(p[idx(`${b}_y`)] - p[idx(`${a}_y`)]));
    const joints = (p: Float64Array) => [angle(p, 'hip', 'knee_l'), angle(p, 'hip', 'knee_r'), angle(p, 'knee_l', 'ankle_l'), angle(p, 'knee_r', 'ankle_r')];
    const largest = (steps: number, at: Record<number, () => void> = {}) => {
      let prev = joints(s.sim.pose()), max = 0;
      for (let i = 0; i < steps; i++) {
        at[i]?.();
        s.sim.step(1);
        const now = joints(s.sim.pose());
        for (let j = 0; j < now.length; j++) max = Math.max(max, Math.abs(now[j] - prev[j]));
        prev = now;
      }
      return max;
    };
    s.advance(2000);
    const steady = largest(3000);
    const blend = largest(6000, { 0: () => s.blendStyle({ preset: 'tired', knobs: {}, ramp: 1 }), 3000: () => s.blendStyle({ ...neutralChoice() }) });
    expect(steady).toBeGreaterThan(0);
    expect(blend, `largest joint step ${blend} rad in the blends, ${steady} rad steady`).toBeLessThanOrEqual(3 * steady);
    s.sim.free();
  });

  test('refusals name the key: an unknown preset, a knob out of range; under auto a blend is taken and the control then stays', () => {
    const s = new Session(core);
    s.load('styles/neutral');
    s.advance(100);
    expect(() => s.blendStyle({ preset: 'jog', knobs: {}, ramp: 1 })).toThrow(/style.*jog.*neutral/s);
    expect(() => s.blendStyle({ preset: 'tired', knobs: { stride: 9 }, ramp: 1 })).toThrow(/style\.stride/);
    expect(() => s.blendStyle({ preset: 'tired', knobs: {}, ramp: 100 })).toThrow(/ramp/);
    expect(s.live.style).toBeUndefined();
    s.setControl('auto');
    // Under auto the controller takes the style's values; the control cannot switch while the
    // session holds the blend (it was made under auto).
    s.blendStyle({ preset: 'tired', knobs: {}, ramp: 1 });
    expect(() => s.setControl('manual')).toThrow(/reset/);
    s.sim.free();
  });
});

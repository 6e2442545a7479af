// The Style panel's pure parts (style.ts), the random terrain's TOML, the URL hash of both,
// the foot drawn from the pose (render.ts) and the HUD's support line (hud.ts).

import { describe, expect, test } from 'vitest';
import { knobValues, neutralChoice, styleFromHash, styleToml, withKnob, type StyleInfo } from '../../src/style';
import { decodeHash, encodeHash, emptyState, ignoredKeys } from '../../src/urlstate';
import { DEFAULT_TERRAIN, randomTerrainToml, terrainToml, START } from '../../src/terrain';
import { hasFoot, legSegments, poseOffsets } from '../../src/render';
import { hudLines, supportLine } from '../../src/hud';

// A stand-in for the core's list (the determinism suite checks the real one from the wasm).
const INFO: StyleInfo = {
  knobs: [
    { name: 'stride', min: 0.4, max: 2, unit: '(multiplier)', default: 1 },
    { name: 'limp', min: -1, max: 1, unit: '(scale)', default: 0 },
  ],
  presets: [
    { name: 'neutral', knobs: { stride: 1, limp: 0 } },
    { name: 'limp_left', knobs: { stride: 0.9, limp: 0.35 } },
  ],
  speed: [0.3, 3.4],
  cadence: [77, 192],
  max_ramp: 60,
};

describe('style choice', () => {
  test('is written as the TOML the core blends to', () => {
    expect(styleToml(neutralChoice())).toBe('style = { preset = "neutral" }\n');
    expect(styleToml({ preset: 'tired', knobs: { stride: 1.1, knee_bend_deg: 10 }, speed: 1.4, cadence: 110, ramp: 2 })).toBe(
      'style = { preset = "tired", stride = 1.1, knee_bend_deg = 10.0 }\nspeed = 1.4\ncadence = 110.0\n',
    );
  });

  test('keeps only knobs that differ from the preset', () => {
    const a = withKnob(INFO, { ...neutralChoice(), preset: 'limp_left' }, 'limp', 0.5);
    expect(a.knobs).toEqual({ limp: 0.5 });
    expect(knobValues(INFO, a)).toEqual({ stride: 0.9, limp: 0.5 });
    expect(withKnob(INFO, a, 'limp', 0.35).knobs).toEqual({});
  });

  test('round-trips through the URL hash with the terrain seed', () => {
    const s = { ...emptyState(), preset: 'terrain/flat', style: { preset: 'limp_left', knobs: { stride: 1.2 }, speed: 1.3, ramp: 0.5 }, terrain: { ...DEFAULT_TERRAIN, kind: 'random' as const, seed: 42 } };
    const h = encodeHash(s);
    expect(h).toBe('#preset=terrain%2Fflat&style=limp_left&style.stride=1.2&style.speed=1.3&style.ramp=0.5&terrain=random&seed=42');
    expect(decodeHash(h)).toEqual(s);
    expect(ignoredKeys(h)).toEqual([]);
  });

  test('a hash with a malformed style or a non-number knob names what it ignored', () => {
    expect(decodeHash('#style=Not%20a%20name').style).toBeUndefined();
    expect(ignoredKeys('#style=tired&style.stride=big')).toEqual(['style.stride=big']);
    expect(ignoredKeys('#style.stride=1.1')).toEqual(['style.stride=1.1']);
    expect(styleFromHash(new URLSearchParams('style=tired&style.cadence=100'))).toEqual({ preset: 'tired', knobs: {}, cadence: 100, ramp: 1 });
  });
});

describe('random terrain', () => {
  test('is the core\'s [terrain] random table, from the start whatever the walker\'s place', () => {
    expect(randomTerrainToml(7)).toBe('[terrain]\nrandom = { seed = 7 }\n');
    const here = { x: 12, groundL: 0.3, groundR: 0.3, stance: 0 };
    expect(terrainToml({ ...DEFAULT_TERRAIN, kind: 'random', seed: 7 }, here, { rough: '', mixed: '' })).toBe(randomTerrainToml(7));
    expect(terrainToml({ ...DEFAULT_TERRAIN, kind: 'random', seed: 7 }, START, { rough: '', mixed: '' })).toBe(randomTerrainToml(7));
  });
});

describe('the foot', () => {
  const names = ['hip', 'knee_l', 'knee_r', 'toe_l', 'toe_r', 'neck', 'head', 'elbow_l', 'elbow_r', 'hand_l', 'hand_r', 'heel_l', 'heel_r', 'ankle_l', 'ankle_r'].flatMap((p) => [`${p}_x`, `${p}_y`]).concat(['contact_l', 'contact_r']);
  const q = poseOffsets(names);
  const pose = (pts: Record<string, [number, number]>) => {
    const p = new Float64Array(names.length);
    for (const [n, [x, y]] of Object.entries(pts)) {
      p[names.indexOf(`${n}_x`)] = x;
      p[names.indexOf(`${n}_y`)] = y;
    }
    return p;
  };

  test('with point feet (heel = ankle = toe) only the shank is drawn', () => {
    const p = pose({ hip: [0, 1], knee_l: [0, 0.5], toe_l: [0.1, 0], heel_l: [0.1, 0], ankle_l: [0.1, 0] });
    expect(hasFoot(p, 0, q.heelL, q.toeL)).toBe(false);
    expect(legSegments(p, 0, q, 'l')).toEqual([[q.hip, q.kneeL], [q.kneeL, q.ankleL]]);
  });

  test('with a foot, heel, ankle and toe are drawn as a triangle from the pose\'s points', () => {
    const p = pose({ hip: [0, 1], knee_r: [0, 0.5], ankle_r: [0, 0.08], heel_r: [-0.05, 0], toe_r: [0.18, 0] });
    expect(hasFoot(p, 0, q.heelR, q.toeR)).toBe(true);
    expect(legSegments(p, 0, q, 'r')).toEqual([[q.hip, q.kneeR], [q.kneeR, q.ankleR], [q.ankleR, q.heelR], [q.heelR, q.toeR], [q.toeR, q.ankleR]]);
    // The left leg of the same pose has no foot (all its points at 0).
    expect(legSegments(p, 0, q, 'l')).toHaveLength(2);
  });
});

describe('HUD support', () => {
  test('says double support when both contacts are 1', () => {
    expect(supportLine([1, 1])).toContain('DOUBLE SUPPORT');
    expect(supportLine([1, 0])).toBe('support: left foot');
    expect(supportLine([0, 1])).toBe('support: right foot');
    expect(supportLine([0, 0])).toContain('none');
    const base = { t: 1, paused: false, speed: 1, mode: 'manual' as const, pgs: [], fps: 60, notes: [], phase: null };
    const gait = { speed: 1, cadence: 100, stepLength: 0.5, touchdowns: 6, stalledFor: 0 };
    expect(hudLines({ ...base, gait, contacts: [1, 1] }).join('\n')).toContain('DOUBLE SUPPORT');
    expect(hudLines({ ...base, gait, contacts: [0, 1] }).join('\n')).not.toContain('DOUBLE');
  });
});

describe('gait-cycle plot', () => {
  test('series: percent, then per joint the band low, high and the walk\'s mean (NaN without a cycle)', async () => {
    const { cycleSeries } = await import('../../src/gait-cycle-plot');
    const band = { hip: [[0, 20, 5], [50, -10, 4], [100, 20, 5]] as [number, number, number][], knee: [[0, 5, 3], [50, 10, 3], [100, 5, 3]] as [number, number, number][], ankle: [[0, 0, 2], [50, 10, 2], [100, 0, 2]] as [number, number, number][] };
    const mean = Array.from({ length: 101 }, (_, i) => i);
    const d = { cycle: { strides: 3, hip: { mean, sd: mean }, knee: { mean, sd: mean }, ankle: null }, band, source: 'x' };
    const s = cycleSeries(d);
    expect(s[0]).toEqual([0, 50, 100]);
    expect(s[1]).toEqual([15, -14, 15]);
    expect(s[2]).toEqual([25, -6, 25]);
    expect(s[3]).toEqual([0, 50, 100]);
    expect(s[9].every(Number.isNaN)).toBe(true);
    expect(cycleSeries({ ...d, cycle: null })[3].every(Number.isNaN)).toBe(true);
  });
});

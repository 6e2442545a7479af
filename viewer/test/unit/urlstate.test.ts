import { describe, expect, test } from 'vitest';
import { decodeHash, encodeHash, emptyState, ignoredKeys, type ViewState } from '../../src/urlstate';
import { DEFAULT_TERRAIN } from '../../src/terrain';

describe('URL hash', () => {
  test('round-trips preset, parameters, gait, control, terrain and view', () => {
    const s: ViewState = {
      preset: 'paper/fig13_uneven',
      params: { '*.c': 1.25, 'LH.b': 0.4, 'RH.b': 1, 'hips.k': 7 },
      gait: { k_f: 0.4, hip_offset: 0.3 },
      control: 'manual',
      terrain: { ...DEFAULT_TERRAIN, kind: 'uneven', left: 0.2, right: 0.05 },
      speed: 0.5,
      look: 'filled',
      strobe: true,
      strobeDt: 0.25,
      crowd: 250,
    };
    const h = encodeHash(s);
    expect(h.startsWith('#preset=paper%2Ffig13_uneven&c=1.25&LH.b=0.4')).toBe(true);
    expect(decodeHash(h)).toEqual(s);
  });

  test('stairs and slope keep only their own fields', () => {
    const up = { ...DEFAULT_TERRAIN, kind: 'stairs_up' as const, rise: 0.12, run: 0.35, count: 8 };
    const h = encodeHash({ ...emptyState(), terrain: up });
    expect(h).toBe('#terrain=stairs_up&rise=0.12&run=0.35&count=8');
    expect(decodeHash(h).terrain).toEqual(up);
    expect(encodeHash({ ...emptyState(), terrain: { ...DEFAULT_TERRAIN, kind: 'slope', slope: -5 } })).toBe('#terrain=slope&slope=-5');
    expect(encodeHash({ ...emptyState(), terrain: { ...DEFAULT_TERRAIN } })).toBe('#');
  });

  test('ignores unknown keys, bad numbers and bad names; clamps speed, crowd and the strobe Δt', () => {
    const s = decodeHash('#preset=../../etc&c=abc&k=&q=1&XX.c=2&gait.kf=1&control=fast&terrain=lava&speed=99&crowd=50000&look=neon&M=0.3&all.b=2&dt=9');
    expect(s).toEqual({ params: { '*.M': 0.3, '*.b': 2 }, gait: {}, speed: 4, crowd: 10000, strobeDt: 2 });
    expect(decodeHash('')).toEqual(emptyState());
    expect(decodeHash('#crowd=0').crowd).toBe(1);
  });

  test('lists what it ignored (so the viewer can say so instead of falling back silently)', () => {
    const h = '#preset=../../etc&c=abc&k=&q=1&XX.c=2&gait.kf=1&control=fast&terrain=lava&speed=99&crowd=5000&look=neon&M=0.3&all.b=2&dt=9&rise=x&run=0.3&workers=2';
    expect(ignoredKeys(h)).toEqual(['preset=../../etc', 'c=abc', 'k=', 'q=1', 'XX.c=2', 'gait.kf=1', 'control=fast', 'terrain=lava', 'look=neon', 'rise=x']);
    expect(ignoredKeys('#preset=paper%2Ffig09_c_change&c=1.2&terrain=slope&slope=4&strobe=1')).toEqual([]);
    expect(ignoredKeys('#preset=nope')).toEqual(['preset=nope']);
  });
});

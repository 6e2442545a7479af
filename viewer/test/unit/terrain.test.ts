import { describe, expect, test } from 'vitest';
import { courseOf, coursesOf, featureSegments, replaceTerrain, terrainToml, START, DEFAULT_TERRAIN } from '../../src/terrain';
import { readFileSync } from 'node:fs';

const scen = (p: string) => readFileSync(new URL(`../../../scenarios/${p}.toml`, import.meta.url), 'utf8');
const bundled = { rough: scen('terrain/rough'), mixed: scen('terrain/mixed_course') };

describe('terrain TOML', () => {
  test('reads the courses of the bundled scenarios', () => {
    expect(courseOf(scen('terrain/stairs_up'), '[terrain]')).toBe('{ flat = 1.5 }, { stairs = 20, rise = 0.15, run = 0.30 }');
    const rough = coursesOf(bundled.rough)!;
    expect(rough.left).toMatch(/^\{ flat = 1\.0 \},\s+\{ profile = \[\[0\.0, 0\.0\], \[0\.4, 0\.03\]/);
    expect(rough.left.endsWith('}')).toBe(true);
    const mixed = coursesOf(bundled.mixed)!;
    expect(mixed.left).not.toBe(mixed.right);
    expect(coursesOf(scen('paper/fig08_flat_arms'))).toBeNull();
  });

  test('a feature ahead of the walker keeps each foot at its height, then joins the stance level', () => {
    const t = terrainToml({ ...DEFAULT_TERRAIN, kind: 'slope', slope: 5 }, { x: 3.2, groundL: 0.1, groundR: 0.25, stance: 1 }, bundled);
    expect(t).toBe(
      '[terrain.left]\ncourse = [{ profile = [[0.001, 0.1]] }, { flat = 3.4000000000000004 }, { profile = [[1.0, 0.15]] }, { slope = 5.0, length = 30.0 }, { flat = 100.0 }]\n\n' +
        '[terrain.right]\ncourse = [{ profile = [[0.001, 0.25]] }, { flat = 3.4000000000000004 }, { flat = 1.0 }, { slope = 5.0, length = 30.0 }, { flat = 100.0 }]\n',
    );
  });

  test('stairs down are negative rises; uneven gives each foot its height', () => {
    expect(featureSegments({ ...DEFAULT_TERRAIN, kind: 'stairs_down', rise: 0.15, run: 0.3, count: 4 }, bundled).left).toBe('{ stairs = 4, rise = -0.15, run = 0.3 }');
    const u = featureSegments({ ...DEFAULT_TERRAIN, kind: 'uneven', left: 0.3, right: 0 }, bundled);
    expect(u).toEqual({ left: '{ profile = [[0.4, 0.3]] }', right: '{ profile = [[0.4, 0.0]] }' });
    expect(terrainToml({ ...DEFAULT_TERRAIN, kind: 'flat' }, START, bundled)).toContain('course = [{ flat = 0.5 }, { flat = 1.0 }, { flat = 1.0 }, { flat = 100.0 }]');
  });

  test('replaceTerrain swaps the terrain tables of a scenario and keeps the rest', () => {
    const out = replaceTerrain(scen('paper/fig13_uneven'), '[terrain]\ncourse = [{ flat = 5.0 }]\n');
    expect(out).toContain('[walker.body]\n# The paper\'s point-footed body, said explicitly so it stays when feet become the default (docs/feet.md).\nfeet = false\nknee_max_deg = 110.0');
    expect(out).not.toContain('[terrain.left]');
    expect(out.trimEnd().endsWith('[terrain]\ncourse = [{ flat = 5.0 }]')).toBe(true);
    expect(replaceTerrain('duration = 1.0\n[walker]\n', 'T')).toBe('duration = 1.0\n[walker]\n\nT');
  });
});

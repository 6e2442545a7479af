// Terrain picker: the choices of the viewer written as the core's `[terrain]` TOML (the same
// keys as a scenario file). Geometry, heights and contact all stay in Rust; this only writes text.

export type TerrainKind = 'preset' | 'flat' | 'slope' | 'stairs_up' | 'stairs_down' | 'uneven' | 'rough' | 'mixed' | 'random';

export const TERRAIN_KINDS: TerrainKind[] = ['preset', 'flat', 'slope', 'stairs_up', 'stairs_down', 'uneven', 'rough', 'mixed', 'random'];

export interface TerrainChoice {
  kind: TerrainKind;
  /** Slope angle, degrees (+ uphill). */
  slope: number;
  /** Stair rise, m (always positive here; the kind says up or down). */
  rise: number;
  /** Stair run (tread depth), m. */
  run: number;
  /** Number of stairs. */
  count: number;
  /** Left and right footing heights for 'uneven', m. */
  left: number;
  right: number;
  /** Seed of a 'random' course (the core's `[terrain] random = { seed }`). */
  seed: number;
}

export const DEFAULT_TERRAIN: TerrainChoice = { kind: 'preset', slope: 5, rise: 0.15, run: 0.3, count: 15, left: 0.3, right: 0, seed: 1 };

/**
 * The `[terrain]` table of a 'random' course: the core's seeded generator (docs/scenario.md),
 * a whole course from x = 0, so the walk starts again on it. A seed that is not a whole
 * number >= 0 is written as it is, for the core to refuse.
 */
export function randomTerrainToml(seed: number): string {
  return `[terrain]\nrandom = { seed = ${seed} }\n`;
}

/** Where the walker is when the terrain changes: the new ground begins ahead of it. */
export interface Here {
  /** Frontmost toe x, m. */
  x: number;
  /** Ground height under the left and right toe, m. */
  groundL: number;
  groundR: number;
  /** Stance foot: 0 left, 1 right. */
  stance: number;
}

/** The start of a walk: level ground at 0 under both feet. */
export const START: Here = { x: 0, groundL: 0, groundR: 0, stance: 1 };

/** The inside of the first `course = [ ... ]` after `header` in a scenario's text (null if none). */
export function courseOf(toml: string, header: string): string | null {
  const lines = toml.split('\n');
  let i = lines.findIndex((l) => l.trim() === header);
  if (i < 0) return null;
  const rest = lines.slice(i + 1).join('\n');
  const m = /^\s*course\s*=\s*\[/m.exec(rest);
  if (!m) return null;
  const nextHeader = /^\s*\[/m.exec(rest);
  if (nextHeader && nextHeader.index < m.index) return null;
  let depth = 0;
  const start = m.index + m[0].length - 1;
  for (let j = start; j < rest.length; j++) {
    const ch = rest[j];
    if (ch === '[' || ch === '{') depth++;
    else if (ch === ']' || ch === '}') {
      depth--;
      if (depth === 0) return rest.slice(start + 1, j).replace(/#[^\n]*/g, '').trim().replace(/,\s*$/, '');
    }
  }
  return null;
}

/** The segments of a scenario's terrain per foot, or null for level ground (no [terrain]). */
export function coursesOf(toml: string): { left: string; right: string } | null {
  const both = courseOf(toml, '[terrain]');
  if (both !== null) return { left: both, right: both };
  const left = courseOf(toml, '[terrain.left]');
  const right = courseOf(toml, '[terrain.right]');
  if (left === null && right === null) return null;
  return { left: left ?? '{ flat = 0.0 }', right: right ?? '{ flat = 0.0 }' };
}

const f = (x: number) => (Number.isInteger(x) ? `${x}.0` : String(x));

/** The new feature's segments per foot, starting at the shared level (relative heights). */
export function featureSegments(ch: TerrainChoice, bundled: { rough: string; mixed: string }): { left: string; right: string } {
  const one = (s: string) => ({ left: s, right: s });
  switch (ch.kind) {
    case 'flat':
    case 'preset':
      return one('{ flat = 1.0 }');
    case 'slope':
      return one(`{ slope = ${f(ch.slope)}, length = 30.0 }`);
    case 'stairs_up':
      return one(`{ stairs = ${Math.round(ch.count)}, rise = ${f(Math.abs(ch.rise))}, run = ${f(ch.run)} }`);
    case 'stairs_down':
      return one(`{ stairs = ${Math.round(ch.count)}, rise = ${f(-Math.abs(ch.rise))}, run = ${f(ch.run)} }`);
    case 'uneven':
      return {
        left: `{ profile = [[0.4, ${f(ch.left)}]] }`,
        right: `{ profile = [[0.4, ${f(ch.right)}]] }`,
      };
    case 'rough':
      return coursesOf(bundled.rough) ?? one('{ flat = 1.0 }');
    case 'mixed':
      return coursesOf(bundled.mixed) ?? one('{ flat = 1.0 }');
    case 'random':
      throw new Error('a random course is a whole course (randomTerrainToml), not a feature');
  }
}

/**
 * The `[terrain.left]`/`[terrain.right]` TOML for a choice, placed ahead of the walker (a
 * 'random' course: its `[terrain]` table, from x = 0): each
 * foot's ground stays at its current height up to 0.2 m past the front toe, joins the stance
 * foot's level over 1 m, then the feature follows, then level ground.
 */
export function terrainToml(ch: TerrainChoice, here: Here, bundled: { rough: string; mixed: string }): string {
  if (ch.kind === 'random') return randomTerrainToml(ch.seed);
  const feat = featureSegments(ch, bundled);
  const x0 = Math.max(0.5, here.x + 0.2);
  const level = here.stance === 0 ? here.groundL : here.groundR;
  const foot = (g: number, segs: string) => {
    const pre: string[] = [];
    if (g !== 0) pre.push(`{ profile = [[0.001, ${f(g)}]] }`);
    pre.push(`{ flat = ${f(x0)} }`);
    pre.push(level !== g ? `{ profile = [[1.0, ${f(level - g)}]] }` : '{ flat = 1.0 }');
    return `course = [${pre.join(', ')}, ${segs}, { flat = 100.0 }]`;
  };
  return `[terrain.left]\n${foot(here.groundL, feat.left)}\n\n[terrain.right]\n${foot(here.groundR, feat.right)}\n`;
}

/** A scenario's text with its [terrain…] tables replaced by `terrain` (used to start a crowd on the picked ground). */
export function replaceTerrain(toml: string, terrain: string): string {
  const out: string[] = [];
  let skipping = false;
  for (const line of toml.split('\n')) {
    const t = line.trim();
    if (/^\[\[?[A-Za-z]/.test(t)) skipping = /^\[terrain(\.|\])/.test(t);
    if (!skipping) out.push(line);
  }
  return `${out.join('\n').trimEnd()}\n\n${terrain}`;
}

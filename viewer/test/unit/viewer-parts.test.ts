// The viewer's pure parts: the view store, the stall rule, the key routing, the error list, the
// crowd camera, the HUD wording, and package.json's scripts.

import { describe, expect, test } from 'vitest';
import { existsSync, readFileSync } from 'node:fs';
import { join } from 'node:path';
import { ViewStore, defaultView, clampSpeed, type ViewKey } from '../../src/store';
import { gaitView, STALL_AFTER, Trail } from '../../src/trail';
import { keyBelongsToControl, shortcuts } from '../../src/keys';
import { nextShown, MAX_SHOWN } from '../../src/errors';
import { crowdCamera, laneOf, LANES, LANE_DY } from '../../src/crowd-mode';
import { hudLines } from '../../src/hud';
import { pgSectionTitle } from '../../src/controls';
import { hashStateOf } from '../../src/hash-sync';
import { encodeHash } from '../../src/urlstate';
import type { KeyActions } from '../../src/actions';

describe('ViewStore', () => {
  test('tells its listeners which keys changed, and nothing when nothing did', () => {
    const s = new ViewStore();
    const seen: ViewKey[][] = [];
    const off = s.subscribe((_v, changed) => seen.push([...changed].sort()));
    s.update({ paused: true, look: 'wire' });
    s.update({ paused: true });
    s.update({ strobe: true, speed: 2 });
    s.update({ terrain: { ...s.view.terrain } });
    off();
    s.update({ look: 'filled' });
    expect(seen).toEqual([['paused'], ['speed', 'strobe']]);
    expect(s.view.look).toBe('filled');
    expect(s.view.speed).toBe(2);
  });

  test('keeps the speed within 0.1–4, rounded to 0.01', () => {
    const s = new ViewStore();
    s.update({ speed: 100 });
    expect(s.view.speed).toBe(4);
    s.update({ speed: 0.01 });
    expect(s.view.speed).toBe(0.1);
    expect(clampSpeed(1 / 3)).toBe(0.33);
    expect(clampSpeed(NaN)).toBe(1);
  });

  test('a listener sees the new view', () => {
    const s = new ViewStore(defaultView());
    let look = '';
    s.subscribe((v) => (look = v.look));
    s.update({ look: 'filled' });
    expect(look).toBe('filled');
  });
});

describe('stall rule', () => {
  const stats = { steps: 6, stepLength: 0.6, cadence: 120, speed: 1.2 };
  test('shows the core\'s stats while touchdowns come', () => {
    const g = gaitView(stats, 10, 9.5);
    expect(g).toEqual({ speed: 1.2, cadence: 120, stepLength: 0.6, touchdowns: 6, stalledFor: 0 });
  });
  test('after STALL_AFTER s (or two step periods) with no touchdown: stalled, speed and cadence fade as 1/time', () => {
    expect(gaitView(stats, 10 + STALL_AFTER - 0.01, 10).stalledFor).toBe(0);
    const g = gaitView(stats, 14, 10);
    expect(g.stalledFor).toBe(4);
    expect(g.speed).toBeCloseTo(1.2 * (STALL_AFTER / 4), 12);
    expect(g.cadence).toBeCloseTo(120 * (STALL_AFTER / 4), 12);
    const later = gaitView(stats, 50, 10);
    expect(later.speed).toBeLessThan(g.speed / 5);
    // A slow gait (cadence 20: 3 s a step) is not called stalled after 4 s.
    expect(gaitView({ ...stats, cadence: 20 }, 14, 10).stalledFor).toBe(0);
  });
  test('a trail notes touchdowns from the stance column', () => {
    const tr = new Trail();
    const c = { stance: 1, toe_l_x: 2, toe_l_y: 3, toe_r_x: 4, toe_r_y: 5 };
    const pose = () => new Float64Array(2);
    tr.sample([0.0, 1, 0, 0, 0, 0], c, pose, 0.1);
    tr.sample([0.5, 1, 0, 0, 0, 0], c, pose, 0.1);
    expect(tr.lastTouchdown).toBe(0);
    tr.sample([0.7, 0, 0.3, 0, 0.5, 0], c, pose, 0.1);
    expect(tr.lastTouchdown).toBe(0.7);
    expect(tr.marks).toEqual([{ x: 0.3, y: 0, foot: 0 }]);
    expect(tr.ghosts.length).toBe(3);
  });
});

describe('keys', () => {
  const el = (tagName: string, type?: string) => ({ tagName, type });
  test('a focused slider keeps its arrows; space still pauses', () => {
    for (const k of ['ArrowLeft', 'ArrowRight', 'ArrowUp', 'ArrowDown', 'Home', 'End']) expect(keyBelongsToControl(el('INPUT', 'range'), k)).toBe(true);
    expect(keyBelongsToControl(el('INPUT', 'range'), ' ')).toBe(false);
    expect(keyBelongsToControl(el('INPUT', 'range'), 'p')).toBe(false);
  });
  test('a focused checkbox, radio button or button keeps space', () => {
    expect(keyBelongsToControl(el('INPUT', 'checkbox'), ' ')).toBe(true);
    expect(keyBelongsToControl(el('INPUT', 'radio'), ' ')).toBe(true);
    expect(keyBelongsToControl(el('BUTTON'), ' ')).toBe(true);
    expect(keyBelongsToControl(el('INPUT', 'checkbox'), 's')).toBe(false);
  });
  test('a list or a text field keeps every key; the page none', () => {
    expect(keyBelongsToControl(el('SELECT'), 'ArrowDown')).toBe(true);
    expect(keyBelongsToControl(el('INPUT', 'number'), 'r')).toBe(true);
    expect(keyBelongsToControl(el('BODY'), ' ')).toBe(false);
    expect(keyBelongsToControl(null, 'ArrowUp')).toBe(false);
  });
  test('every listed shortcut calls its action', () => {
    const calls: string[] = [];
    const rec = (name: string) => (...a: unknown[]) => void calls.push(`${name}(${a.join(',')})`);
    const a = new Proxy({}, { get: (_t, p) => rec(String(p)) }) as unknown as KeyActions;
    const map = shortcuts(a);
    for (const k of [' ', 'ArrowRight', 'ArrowLeft', 'ArrowUp', 'ArrowDown', '.', 'r', 'p', 's', 'w', ']', '[']) map[k]();
    expect(calls).toEqual(['togglePause()', 'nudge(c,0.05)', 'nudge(c,-0.05)', 'nudge(k,0.5)', 'nudge(k,-0.5)', 'singleStep()', 'reset()', 'pushFromPanel(1)', 'toggleStrobe()', 'toggleLook()', 'scaleSpeed(2)', 'scaleSpeed(0.5)']);
  });
});

describe('error list', () => {
  test('keeps several messages, newest first, without repeats; success clears it except in a batch', () => {
    let s: string[] = [];
    s = nextShown(s, 'a', false);
    s = nextShown(s, 'b', false);
    s = nextShown(s, 'a', false);
    expect(s).toEqual(['a', 'b']);
    expect(nextShown(s, '', true)).toEqual(['a', 'b']);
    expect(nextShown(s, '', false)).toEqual([]);
    for (let i = 0; i < 20; i++) s = nextShown(s, `m${i}`, true);
    expect(s.length).toBe(MAX_SHOWN);
    expect(s[0]).toBe('m19');
  });
});

describe('crowd camera', () => {
  const sy = (cam: { y: number; scale: number }, h: number, y: number) => h * 0.55 - (y - cam.y) * cam.scale;
  const sx = (cam: { x: number; scale: number }, w: number, x: number) => (x - cam.x) * cam.scale + w / 2;
  test.each([
    [0, 2, 1280, 460, 90],
    [-5, 300, 1280, 460, 90],
    [0, 40, 400, 300, 110],
    [10, 11, 800, 460, 60],
  ])('hips %d..%d m on %dx%d with the HUD to %d px: every walker in view, every lane below the HUD', (lo, hi, w, h, top) => {
    const ground = 0.3;
    const cam = crowdCamera({ lo, hi, ground, w, h, top, lanes: LANES });
    expect(cam.laneDy).toBe(LANE_DY);
    if (cam.scale > 2) {
      expect(sx(cam, w, lo)).toBeGreaterThanOrEqual(0);
      expect(sx(cam, w, hi)).toBeLessThanOrEqual(w);
    }
    // Lane 0's ground near the bottom edge, the top lane's head (hip + 0.9 m) below the HUD.
    expect(sy(cam, h, ground)).toBeLessThanOrEqual(h);
    expect(sy(cam, h, ground)).toBeGreaterThan(h - 40);
    expect(sy(cam, h, ground + (LANES - 1) * LANE_DY + 1.9)).toBeGreaterThanOrEqual(top);
  });
  test('lanes go by c order, LANES of them', () => {
    expect(laneOf(0, 1000)).toBe(0);
    expect(laneOf(999, 1000)).toBe(LANES - 1);
    expect(new Set(Array.from({ length: 1000 }, (_, i) => laneOf(i, 1000))).size).toBe(LANES);
  });
});

describe('HUD wording', () => {
  const base = { t: 1, paused: false, speed: 1, mode: 'manual' as const, pgs: [], fps: 60, notes: [] };
  test('says what the step window is, not "steps N"', () => {
    const lines = hudLines({ ...base, gait: { speed: 1, cadence: 100, stepLength: 0.5, touchdowns: 6, stalledFor: 0 }, phase: { label: 'RH behind LH', deg: 180 } });
    expect(lines.join('\n')).toContain('mean of the last 5 steps');
    expect(lines.join('\n')).not.toMatch(/steps \d/);
  });
  test('before two touchdowns there is no step to measure: dashes, not zeros', () => {
    const text = hudLines({ ...base, gait: { speed: 0, cadence: 0, stepLength: 0, touchdowns: 1, stalledFor: 0 }, phase: null }).join('\n');
    expect(text).toContain('speed –');
    expect(text).not.toMatch(/0\.00 m\/s|last 0 steps/);
  });
  test('a single PG shows no phase; two PGs name them', () => {
    expect(hudLines({ ...base, mode: 'network', gait: null, phase: null }).join('\n')).not.toContain('phase');
    expect(hudLines({ ...base, mode: 'network', gait: null, phase: { label: 'b behind a', deg: 90 } }).join('\n')).toContain('phase b behind a 90.0°');
  });
  test('a stalled walker is called stalled, with what would help', () => {
    const g = { speed: 0.1, cadence: 10, stepLength: 0.5, touchdowns: 6, stalledFor: 5 };
    expect(hudLines({ ...base, gait: g, phase: null }).join('\n')).toMatch(/STALLED: no step for 5\.0 s[\s\S]*auto control, or a larger c/);
    expect(hudLines({ ...base, mode: 'auto', gait: g, phase: null }).join('\n')).toMatch(/STALLED[\s\S]*larger c/);
  });
  test('the PG section names as many PGs as there are', () => {
    expect(pgSectionTitle(1)).not.toMatch(/all|four/);
    expect(pgSectionTitle(2)).not.toMatch(/four/);
    expect(pgSectionTitle(4)).toContain('all four');
    expect(pgSectionTitle(6)).toContain('all 6');
  });
});

describe('hash', () => {
  test('holds only what the session and the store hold (the accepted values)', () => {
    const v = defaultView();
    const h = encodeHash(hashStateOf('paper/fig09_c_change', { params: { '*.c': 1.2 }, gait: {} }, { ...v, look: 'filled', crowd: { ...v.crowd, on: true, n: 50 } }));
    expect(h).toBe('#preset=paper%2Ffig09_c_change&c=1.2&look=filled&crowd=50');
  });
});

describe('package.json', () => {
  test('every npm script that runs a file names one that exists', () => {
    const root = new URL('../..', import.meta.url).pathname;
    const pkg = JSON.parse(readFileSync(join(root, 'package.json'), 'utf8')) as { scripts: Record<string, string> };
    for (const [name, cmd] of Object.entries(pkg.scripts)) {
      for (const word of cmd.split(/\s+/)) {
        const file = word.replace(/^--config=/, '');
        if (/\.(m?[jt]s|json)$/.test(file) || file.startsWith('test/')) expect(existsSync(join(root, file)), `npm run ${name}: ${file}`).toBe(true);
      }
    }
  });
});

// A monkey test: random actions — keys, sliders, lists, fields (with bad values too), buttons,
// crowds — from a fixed seed, for a bounded number of actions. After every action the walk is
// stepped with the hook's advance() (no wall clock): no page error, no NaN in the row, the HUD or
// the panel, and t keeps advancing.

import { describe, expect, test } from 'vitest';
import type { Page } from 'playwright-core';
import { advance, pages, state } from './pages';

const P = pages();
// MONKEY_SEED=N explores another sequence; the suite runs the fixed one.
const SEED = Number(process.env.MONKEY_SEED ?? 0x15c0ffee);
const ACTIONS = 400;

/** mulberry32: a small seeded PRNG (the same sequence on every run). */
function rng(seed: number): () => number {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

type Act = (p: Page, r: () => number) => Promise<string>;
/** Types a value into a field ('' is what a number field holds after text that is not a number). */
const setField = (p: Page, id: string, v: string) =>
  p.evaluate(([i, x]) => {
    const el = document.getElementById(i) as HTMLInputElement;
    el.value = x;
    el.dispatchEvent(new Event('input', { bubbles: true }));
    el.dispatchEvent(new Event('change', { bubbles: true }));
  }, [id, v] as const);

const pick = <T,>(r: () => number, xs: readonly T[]): T => xs[Math.floor(r() * xs.length)];

const ACTS: Act[] = [
  async (p, r) => {
    const k = pick(r, [' ', 'ArrowLeft', 'ArrowRight', 'ArrowUp', 'ArrowDown', '.', 'r', 'p', 's', 'w', '[', ']'] as const);
    await p.evaluate(() => (document.activeElement as HTMLElement | null)?.blur());
    await p.keyboard.press(k);
    return `key ${k}`;
  },
  async (p, r) => {
    const ids = await p.$$eval('#controls input[type=range]:not(:disabled)', (els) => els.map((e) => e.id));
    if (!ids.length) return 'no slider';
    const id = pick(r, ids), f = r();
    await p.evaluate(([i, q]) => {
      const el = document.getElementById(i as string) as HTMLInputElement;
      const lo = Number(el.min), hi = Number(el.max);
      el.value = String(lo + (hi - lo) * (q as number));
      el.dispatchEvent(new Event('input', { bubbles: true }));
    }, [id, f] as const);
    return `slide ${id} ${f.toFixed(2)}`;
  },
  async (p, r) => {
    const opts = await p.$$eval('#preset option', (els) => els.map((e) => (e as HTMLOptionElement).value));
    const v = pick(r, opts);
    await p.selectOption('#preset', v);
    return `preset ${v}`;
  },
  async (p, r) => {
    if (await p.locator('#terrain-kind').isDisabled()) return 'terrain disabled';
    const field = pick(r, ['rise', 'run', 'count', 'slope', 'left', 'right'] as const);
    const v = pick(r, ['0.1', '0.2', '-0.3', '23.93', '0', '3', '', '1e9', '15'] as const);
    await setField(p, `terrain-${field}`, v);
    const kind = pick(r, ['flat', 'slope', 'stairs_up', 'stairs_down', 'uneven', 'rough', 'mixed', 'preset'] as const);
    await p.selectOption('#terrain-kind', kind);
    return `terrain ${kind} ${field}=${v}`;
  },
  async (p, r) => {
    const id = pick(r, ['pause', 'step', 'reset', 'push-plus', 'push-minus', 'terrain-apply', 'share', 'crowd-stop', 'control-manual', 'control-auto', 'strobe'] as const);
    const el = p.locator(`#${id}`);
    if (await el.isDisabled()) return `${id} disabled`;
    await el.click();
    return `click ${id}`;
  },
  async (p, r) => {
    if (r() < 0.6) return 'no crowd';
    await setField(p, 'crowd-n', String(1 + Math.floor(r() * 40)));
    await p.click('#crowd-start');
    return 'crowd start';
  },
  async (p, r) => {
    const id = pick(r, ['push-value', 'push-duration', 'strobe-dt'] as const);
    const v = pick(r, ['0.6', '-2', '0', '1e3', '', '0.25', '5'] as const);
    await setField(p, id, v);
    return `fill ${id}=${v}`;
  },
  async (p, r) => {
    await p.selectOption('#look', pick(r, ['wire', 'filled'] as const));
    return 'look';
  },
];

describe('monkey', () => {
  test(`${ACTIONS} random actions (seed ${SEED.toString(16)}): no page error, no NaN, t keeps advancing`, async () => {
    const page = await P.open();
    const r = rng(SEED);
    const log: string[] = [];
    let advanced = 0, done = 0;
    // Bounded in time as well as in count (a slow shared machine runs a prefix of the same sequence).
    const stop = Date.now() + 120_000;
    for (let i = 0; i < ACTIONS && Date.now() < stop; i++, done++) {
      const what = await pick(r, ACTS)(page, r);
      log.push(`${i}: ${what}`);
      const before = await state(page);
      const ctx = () => `${log.slice(-6).join(' | ')}`;
      if (before.crowd === 0) {
        await advance(page, 20);
        const after = await state(page);
        expect(after.fault, ctx()).toBe('');
        expect(after.t, ctx()).toBeGreaterThan(before.t);
        advanced++;
        const bad = Object.entries(after.row).filter(([, v]) => !Number.isFinite(v)).map(([k]) => k);
        expect(bad, ctx()).toEqual([]);
      }
      const texts = await page.evaluate(() => [(window as any).cpgwalk.state().hud, ...[...document.querySelectorAll('#controls output')].map((o) => o.textContent)].join('\n'));
      expect(texts, ctx()).not.toMatch(/NaN|undefined/);
      expect(P.problems.join("\n"), ctx()).toBe("");
    }
    // Most actions leave the single walker: t was checked after nearly all of them.
    expect(done).toBeGreaterThanOrEqual(100);
    expect(advanced).toBeGreaterThan(done / 2);
    await page.close();
  });
});

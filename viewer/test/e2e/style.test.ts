// End to end, the Style panel, the random terrain and the HUD's support line in headless
// chromium: the panel lists the core's presets and knobs; a preset picked and a knob let go
// while walking blend without a joint jump (measured from the pose's points); the URL hash
// round-trips the style and the random course; Save TOML runs in the CLI to the same
// trajectory; the gait-cycle plot; screenshots at desktop and phone size.

import { beforeAll, describe, expect, test } from 'vitest';
import type { Page } from 'playwright-core';
import { execFileSync } from 'node:child_process';
import { mkdirSync, mkdtempSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { ROOT } from './harness';
import { advance, drawFrames, hash, pages, pause, state } from './pages';

const P = pages();
const POLL = { timeout: 30_000 };
const SHOTS = join(ROOT, 'target', 'e2e');

beforeAll(() => {
  mkdirSync(SHOTS, { recursive: true });
});

/** Picks an option of a select as a person would (a change event). */
const pick = (p: Page, id: string, value: string) => p.selectOption(`#${id}`, value);

/** Lets go of a range input at a value (an input, then a change event). */
async function release(p: Page, id: string, value: number): Promise<void> {
  await p.evaluate(([i, v]) => {
    const el = document.getElementById(i as string) as HTMLInputElement;
    el.value = String(v);
    el.dispatchEvent(new Event('input', { bubbles: true }));
    el.dispatchEvent(new Event('change', { bubbles: true }));
  }, [id, value] as const);
}

/** The largest per-step change of the leg joints (thigh and shank directions from the pose's points) over n steps. */
async function largestJointStep(p: Page, n: number): Promise<number> {
  return p.evaluate((steps) => {
    const w = (window as any).cpgwalk;
    const names: string[] = w.app.core.walkerLayout.pose;
    const at = (q: number[], n: string) => [q[names.indexOf(`${n}_x`)], q[names.indexOf(`${n}_y`)]];
    const dir = (q: number[], a: string, b: string) => {
      const [ax, ay] = at(q, a), [bx, by] = at(q, b);
      return Math.atan2(bx - ax, ay - by);
    };
    const joints = (q: number[]) => [dir(q, 'hip', 'knee_l'), dir(q, 'hip', 'knee_r'), dir(q, 'knee_l', 'ankle_l'), dir(q, 'knee_r', 'ankle_r')];
    let prev = joints(w.pose()), max = 0;
    for (let i = 0; i < steps; i++) {
      w.app.sim.step(1);
      const now = joints(w.pose());
      now.forEach((v, j) => (max = Math.max(max, Math.abs(v - prev[j]))));
      prev = now;
    }
    return max;
  }, n);
}

describe('Style panel, random terrain, support HUD', () => {
  test('lists the core\'s presets and knobs; a blend while walking has no joint jump; the hash and Save TOML keep it', async () => {
    const page = await P.open('#preset=styles%2Fneutral');
    await pause(page);
    const options = await page.$$eval('#style-preset option', (os) => os.map((o) => (o as HTMLOptionElement).value));
    expect(options).toEqual(['neutral', 'brisk', 'stroll', 'tired', 'elderly', 'proud', 'sneak', 'limp_left', 'limp_right', 'march']);
    expect(await page.getAttribute('#style-stride', 'min')).toBe('0.4');
    expect(await page.getAttribute('#style-knee_bend_deg', 'max')).toBe('60');
    expect(await page.locator('#style-ramp').inputValue()).toBe('1');
    await advance(page, 2000);
    const steady = await largestJointStep(page, 2000);
    await pick(page, 'style-preset', 'tired');
    const blend = await largestJointStep(page, 2500);
    expect(steady).toBeGreaterThan(0);
    expect(blend, `joint step ${blend} rad in the blend, ${steady} rad steady`).toBeLessThanOrEqual(3 * steady);
    expect(Number(await page.locator('#style-arm_swing').inputValue())).toBeCloseTo(0.6, 9);
    await release(page, 'style-stride', 1.2);
    await page.fill('#style-ramp', '0.5');
    await page.fill('#style-cadence', '110');
    await page.dispatchEvent('#style-cadence', 'change');
    await advance(page, 1500);
    await page.waitForFunction(() => location.hash.includes('style.cadence=110'), null, POLL);
    const h = await hash(page);
    expect(h).toContain('style=tired');
    expect(h).toContain('style.stride=1.2');
    expect(h).toContain('style.ramp=0.5');
    const s = await state(page);
    expect(s.error).toBe('');
    // Save TOML runs in the CLI to the same trajectory as Save CSV.
    const [tomlDl] = await Promise.all([page.waitForEvent('download'), page.click('#save-toml')]);
    const [csvDl] = await Promise.all([page.waitForEvent('download'), page.click('#save-csv')]);
    const dir = mkdtempSync(join(tmpdir(), 'cpgwalk-style-e2e-'));
    try {
      await tomlDl.saveAs(join(dir, 'session.toml'));
      await csvDl.saveAs(join(dir, 'session.csv'));
      const text = readFileSync(join(dir, 'session.toml'), 'utf8');
      expect(text).toMatch(/\[schedule\.style\]\npreset = "tired"/);
      expect(text).toMatch(/cadence = 110/);
      execFileSync(join(ROOT, 'target/release/cpgwalk'), ['run', join(dir, 'session.toml'), '--out', join(dir, 'out'), '--quiet'], { stdio: 'inherit' });
      expect(readFileSync(join(dir, 'session.csv'), 'utf8') === readFileSync(join(dir, 'out', 'trajectory.csv'), 'utf8')).toBe(true);
    } finally {
      rmSync(dir, { recursive: true, force: true });
    }
    // The hash restores the style (as the start style) in a new page.
    const again = await P.open(h);
    await pause(again);
    expect(await again.locator('#style-preset').inputValue()).toBe('tired');
    expect(Number(await again.locator('#style-stride').inputValue())).toBeCloseTo(1.2, 9);
    expect(await again.locator('#style-cadence').inputValue()).toBe('110');
    const r = await again.evaluate(() => (window as any).cpgwalk.style());
    expect(r).toEqual({ preset: 'tired', knobs: { stride: 1.2 }, cadence: 110, ramp: 0.5 });
    expect((await state(again)).error).toBe('');
    await again.close();
    await page.close();
    expect(P.problems).toEqual([]);
  });

  test('a refused style names the key and keeps the last one; under auto a style is taken', async () => {
    const page = await P.open('#preset=styles%2Fneutral');
    await pause(page);
    await advance(page, 500);
    await page.fill('#style-speed', '9');
    await page.dispatchEvent('#style-speed', 'change');
    await page.waitForFunction(() => (window as any).cpgwalk.state().error.includes('style.speed'), null, POLL);
    expect((await state(page)).error).toMatch(/reachable/);
    expect(await page.evaluate(() => (window as any).cpgwalk.style())).toBeUndefined();
    expect(await page.locator('#style-speed').inputValue()).toBe('');
    await page.check('#control-auto');
    await advance(page, 200);
    expect(await page.isDisabled('#style-preset')).toBe(false);
    await pick(page, 'style-preset', 'tired');
    await page.waitForFunction(() => (window as any).cpgwalk.style() !== undefined, null, POLL);
    expect((await state(page)).error ?? '').not.toMatch(/manual/);
    await page.close();
  });

  test('random terrain with its seed: the walk starts again on it; the hash round-trips it; a bad seed is refused', async () => {
    const page = await P.open('#preset=paper%2Ffig08_flat_arms');
    await pause(page);
    await advance(page, 1500);
    await page.fill('#terrain-seed', '11');
    await pick(page, 'terrain-kind', 'random');
    const s = await state(page);
    expect(s.terrain).toBe('random');
    expect(s.steps).toBe(0);
    expect(s.error).toBe('');
    await page.waitForFunction(() => location.hash.includes('terrain=random') && location.hash.includes('seed=11'), null, POLL);
    await advance(page, 3000);
    const toml = await page.evaluate(() => (window as any).cpgwalk.sessionToml());
    expect(toml).toMatch(/\[terrain\.random\]\nseed = 11/);
    expect((await state(page)).exact).toBe(true);
    // The ground drawn is the generated course: not level everywhere.
    const ground = await page.evaluate(() => Array.from((window as any).cpgwalk.app.session.terrainPts[0] as Float64Array).filter((_, i) => i % 2 === 1));
    expect(Math.max(...ground) - Math.min(...ground)).toBeGreaterThan(0.05);
    const h = await hash(page);
    const again = await P.open(h);
    expect((await state(again)).terrain).toBe('random');
    expect(await again.evaluate(() => (window as any).cpgwalk.sessionToml())).toMatch(/\[terrain\.random\]\nseed = 11/);
    await again.close();
    await page.fill('#terrain-seed', '-2');
    await page.click('#terrain-apply');
    await page.waitForFunction(() => (window as any).cpgwalk.state().error.includes('seed'), null, POLL);
    expect((await state(page)).steps).toBe(3000);
    await page.close();
  });

  test('the gait-cycle plot shows the core\'s cycle of the session against the normative band', async () => {
    const page = await P.open('#preset=styles%2Fneutral');
    await pause(page);
    const before = await page.evaluate(() => (window as any).cpgwalk.gaitCycle());
    expect(before.cycle).toBeNull();
    await advance(page, 8000);
    const d = await page.evaluate(() => (window as any).cpgwalk.gaitCycle());
    expect(d.cycle.strides).toBeGreaterThanOrEqual(3);
    expect(d.cycle.hip.mean).toHaveLength(101);
    // The thigh swings both ways over a cycle, the knee flexes; point feet have no ankle curve.
    expect(Math.max(...d.cycle.hip.mean) - Math.min(...d.cycle.hip.mean)).toBeGreaterThan(20);
    expect(Math.max(...d.cycle.knee.mean)).toBeGreaterThan(30);
    expect(d.cycle.ankle).toBeNull();
    expect(d.band.knee.length).toBeGreaterThan(20);
    expect(d.source).toMatch(/Schwartz/);
    expect(await page.locator('#gait-cycle canvas').count()).toBeGreaterThan(0);
    await drawFrames(page, 2);
    await page.locator('#gait-cycle').screenshot({ path: join(SHOTS, 'gait-cycle.png') });
    await page.close();
  });

  test('the HUD shows the support; screenshots at desktop and phone size', async () => {
    for (const [name, vp] of [['style-desktop', { width: 1280, height: 900 }], ['style-phone', { width: 390, height: 844 }]] as const) {
      const page = await P.open('#preset=styles%2Fneutral&style=proud&strobe=1&dt=0.25', vp);
      await pause(page);
      await advance(page, 2600);
      await drawFrames(page, 30);
      const hud = (await state(page)).hud;
      expect(hud).toMatch(/support: (left|right) foot|DOUBLE SUPPORT/);
      await page.screenshot({ path: join(SHOTS, `${name}.png`), fullPage: true });
      await page.locator('#style-preset').scrollIntoViewIfNeeded();
      await page.screenshot({ path: join(SHOTS, `${name}-panel.png`) });
      const wide = await page.evaluate(() => document.documentElement.scrollWidth);
      expect(wide).toBeLessThanOrEqual(vp.width);
      await page.close();
    }
    expect(P.problems).toEqual([]);
  });
});

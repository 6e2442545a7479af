// Regression tests for the viewer defects of issue 15 (item 7), each found by using the viewer as
// a new user would, and the keys of issue 16. No wall-clock expectations: the walk is stepped
// with the hook's advance(), frames are drawn with drawFrames(), and anything asynchronous (the
// crowd's workers, the hash's 200 ms throttle) is waited for by polling for its result.

import { describe, expect, test } from 'vitest';
import { advance, blur, drawFrames, hash, pages, pause, pgValue, slide, state } from './pages';

const P = pages();
/** Polls wait on the page (frames, the hash's 200 ms throttle); the bound is only for failing, not a time budget. */
const POLL = { timeout: 30_000 };

describe('viewer defects (issue 15)', () => {
  test('the sliders follow scheduled changes (Fig. 10: k = 9 from t = 6 s; Fig. 9: c = 0.9 from t = 3 s)', async () => {
    const page = await P.open('#preset=paper%2Ffig10_k_change');
    await pause(page);
    await advance(page, 6100);
    expect((await state(page)).row['LH.k']).toBe(9);
    // Nothing but the frame loop (paused, it still draws and syncs every few frames) updates the panel here.
    await expect.poll(() => page.inputValue('#in-k'), POLL).toBe('9');
    expect(await page.textContent('#out-k')).toBe('9.00');
    await page.selectOption('#preset', 'paper/fig09_c_change');
    await pause(page);
    await advance(page, 3500);
    await drawFrames(page);
    await expect.poll(() => page.inputValue('#in-c'), POLL).toBe('0.9');
    expect(await page.textContent('#out-c')).toBe('0.90');
    expect((await state(page)).hud).toContain('LH  c 0.90');
    await page.close();
  });

  test('arrow keys on the network presets (Figs. 2–5) change c and k of their PGs', async () => {
    for (const [id, pg] of [['paper/fig02_no_feedback', 'pg'], ['paper/fig04_disturbance', 'pg'], ['paper/fig05_excitatory', 'a']] as const) {
      const page = await P.open(`#preset=${encodeURIComponent(id)}`);
      await pause(page);
      await blur(page);
      const c0 = await pgValue(page, pg, 'c'), k0 = await pgValue(page, pg, 'k');
      await page.keyboard.press('ArrowRight');
      await page.keyboard.press('ArrowUp');
      expect(await pgValue(page, pg, 'c')).toBeCloseTo(c0 + 0.05, 12);
      expect(await pgValue(page, pg, 'k')).toBeCloseTo(k0 + 0.5, 12);
      const s = await state(page);
      expect(s.error).toBe('');
      expect(await page.inputValue('#in-c')).toBe(String(Math.round((c0 + 0.05) * 1000) / 1000));
      await page.close();
    }
    expect(P.problems).toEqual([]);
  });

  test('a refused terrain is not kept: the list and the hash show the ground that is laid; a crowd after it starts', async () => {
    const page = await P.open();
    await pause(page);
    await advance(page, 1000);
    await page.fill('#terrain-rise', '23.93');
    await page.selectOption('#terrain-kind', 'stairs_up');
    expect((await state(page)).error).toMatch(/terrain: .*rise/);
    expect(await page.inputValue('#terrain-kind')).toBe('preset');
    expect((await state(page)).terrain).toBe('preset');
    await page.selectOption('#terrain-kind', 'stairs_down');
    expect(await page.inputValue('#terrain-kind')).toBe('preset');
    await page.click('#share');
    expect(await hash(page)).not.toContain('terrain');
    await page.fill('#crowd-n', '20');
    await page.click('#crowd-start');
    await page.waitForFunction(() => (window as any).cpgwalk.state().crowd === 20);
    await page.click('#crowd-stop');
    expect(P.problems).toEqual([]);
    await page.close();
  });

  test('a crowd on a network preset is refused with a message, not an uncaught error', async () => {
    const page = await P.open();
    await page.selectOption('#terrain-kind', 'slope');
    expect((await state(page)).terrain).toBe('slope');
    await page.selectOption('#preset', 'paper/fig02_no_feedback');
    expect((await state(page)).terrain).toBe('preset');
    expect(await page.locator('#terrain-kind').isDisabled()).toBe(true);
    await page.click('#crowd-start');
    expect((await state(page)).error).toContain('a crowd needs a walker preset');
    expect((await state(page)).crowd).toBe(0);
    expect(await hash(page)).not.toContain('crowd');
    expect(P.problems).toEqual([]);
    await page.close();
  });

  test('a shared link with refused values: every refusal is listed, and the hash keeps only what was accepted', async () => {
    const page = await P.open('#preset=paper%2Ffig08_flat_arms&LH.b=900&c=1.2&terrain=stairs_up&rise=23.93&q=1');
    const s = await state(page);
    expect(s.row['LH.c']).toBe(1.2);
    expect(s.terrain).toBe('preset');
    expect(await page.locator('#error p').count()).toBe(3);
    expect(s.error).toContain('q=1');
    expect(s.error).toContain('unstable');
    expect(s.error).toMatch(/terrain: .*rise/);
    await expect.poll(() => hash(page), POLL).toBe('#preset=paper%2Ffig08_flat_arms&c=1.2');
    // Long messages wrap inside the bar.
    const fits = await page.$eval('#error', (e) => e.scrollWidth <= e.clientWidth + 1);
    expect(fits).toBe(true);
    await page.click('#error .close');
    expect(await page.locator('#error').isHidden()).toBe(true);
    await page.close();
  });

  test('preset=nope in the hash says so and shows the default preset', async () => {
    const page = await P.open('#preset=nope');
    const s = await state(page);
    expect(s.preset).toBe('paper/fig08_flat_arms');
    expect(s.error).toContain('preset=nope');
    await expect.poll(() => hash(page), POLL).toBe('#preset=paper%2Ffig08_flat_arms');
    const unknown = await P.open('#preset=paper%2Fnope');
    expect((await state(unknown)).error).toContain('#preset=paper/nope: no such preset');
    await page.close();
    await unknown.close();
  });

  test('push in crowd mode: refused with a message, not recorded; the push buttons are disabled', async () => {
    const page = await P.open();
    await page.fill('#crowd-n', '20');
    await page.click('#crowd-start');
    await page.waitForFunction(() => (window as any).cpgwalk.state().crowd === 20);
    expect(await page.locator('#push-plus').isDisabled()).toBe(true);
    await blur(page);
    await page.keyboard.press('p');
    const s = await state(page);
    expect(s.pushes).toBe(0);
    expect(s.error).toContain('pushes act on the single walker');
    await page.click('#crowd-stop');
    expect(await page.locator('#push-plus').isDisabled()).toBe(false);
    expect((await page.evaluate(() => (window as any).cpgwalk.sessionToml())) as string).not.toMatch(/^\[\[disturbance\]\]/m);
    await page.close();
  });

  test('a push shows a cue at the hips while it lasts', async () => {
    const page = await P.open();
    await pause(page);
    await advance(page, 2000);
    const cue = () =>
      page.evaluate(() => {
        const v = document.getElementById('view') as HTMLCanvasElement;
        const c = document.createElement('canvas');
        c.width = v.width;
        c.height = v.height;
        const x = c.getContext('2d', { willReadFrequently: true })!;
        x.drawImage(v, 0, 0);
        const d = x.getImageData(0, 0, c.width, c.height).data;
        let n = 0;
        for (let i = 0; i < d.length; i += 4) if (d[i] === 0xc2 && d[i + 1] === 0x25 && d[i + 2] === 0x5c) n++;
        return n;
      });
    await drawFrames(page);
    expect(await cue()).toBe(0);
    await page.click('#push-plus');
    await advance(page, 50);
    await drawFrames(page);
    expect(await cue()).toBeGreaterThan(50);
    await advance(page, 1000);
    await drawFrames(page);
    expect(await cue()).toBe(0);
    await page.close();
  });

  test('a walker that stalls on stairs is called stalled, its speed fades, and the HUD says what would help', async () => {
    const page = await P.open();
    await pause(page);
    await advance(page, 2000);
    await page.fill('#terrain-rise', '0.15');
    await page.selectOption('#terrain-kind', 'stairs_up');
    await advance(page, 12000);
    const a = await state(page);
    await advance(page, 4000);
    const b = await state(page);
    // Stalled indeed: the hips gain less than 10 cm in 4 s.
    expect(Math.abs(b.row.hip_x - a.row.hip_x)).toBeLessThan(0.1);
    await drawFrames(page);
    const hud = (await state(page)).hud;
    expect(hud).toMatch(/STALLED: no step for \d+\.\d s/);
    expect(hud).toContain('auto control, or a larger c');
    const speed = Number(/speed (\d+\.\d+) m\/s/.exec(hud)![1]);
    expect(speed).toBeLessThan(b.stats.speed);
    await page.click('#control-auto');
    await advance(page, 8000);
    await drawFrames(page);
    expect((await state(page)).hud).not.toContain('STALLED');
    await page.close();
  });

  test('keys on a focused control belong to it: a slider\'s arrows, a checkbox\'s space, the preset list\'s ↓', async () => {
    const page = await P.open();
    await pause(page);
    await page.focus('#in-k');
    const k0 = await pgValue(page, 'LH', 'k'), c0 = await pgValue(page, 'LH', 'c');
    await page.keyboard.press('ArrowRight');
    expect(await pgValue(page, 'LH', 'k')).toBeCloseTo(k0 + 0.1, 12);
    expect(await pgValue(page, 'LH', 'c')).toBe(c0);
    await page.focus('#strobe');
    await page.keyboard.press(' ');
    let s = await state(page);
    expect(s.strobe).toBe(true);
    expect(s.paused).toBe(true);
    await page.focus('#preset');
    await page.keyboard.press('ArrowDown');
    s = await state(page);
    expect(s.preset).toBe('paper/fig08_flat_arms');
    await page.keyboard.press('Enter');
    s = await state(page);
    expect(s.preset).toBe('paper/fig09_c_change');
    await page.close();
  });

  test('the keys ←, ↓, ., r, p, s, w, [ and ] do what the Keys list says', async () => {
    const page = await P.open();
    await pause(page);
    await advance(page, 1000);
    await blur(page);
    const c0 = await pgValue(page, 'LH', 'c'), k0 = await pgValue(page, 'LH', 'k');
    await page.keyboard.press('ArrowLeft');
    expect(await pgValue(page, 'RS', 'c')).toBeCloseTo(c0 - 0.05, 12);
    await page.keyboard.press('ArrowDown');
    expect(await pgValue(page, 'RS', 'k')).toBeCloseTo(k0 - 0.5, 12);
    const t0 = (await state(page)).t;
    await page.keyboard.press('.');
    expect((await state(page)).t).toBeCloseTo(t0 + 0.005, 12);
    await page.keyboard.press('p');
    expect((await state(page)).pushes).toBe(1);
    await page.keyboard.press('s');
    expect((await state(page)).strobe).toBe(true);
    await page.keyboard.press('w');
    expect((await state(page)).look).toBe('filled');
    expect(await page.inputValue('#look')).toBe('filled');
    await page.keyboard.press(']');
    expect((await state(page)).speed).toBe(2);
    await page.keyboard.press('[');
    await page.keyboard.press('[');
    expect((await state(page)).speed).toBe(0.5);
    expect(await page.textContent('#speed-out')).toBe('0.5×');
    await page.keyboard.press('r');
    const s = await state(page);
    expect(s.t).toBe(0);
    expect(s.pushes).toBe(0);
    await page.close();
  });

  test('HUD and panel wording on 1- and 2-PG networks; the step window is named as such', async () => {
    const one = await P.open('#preset=paper%2Ffig02_no_feedback');
    await pause(one);
    await advance(one, 500);
    await drawFrames(one);
    const hud1 = (await state(one)).hud;
    expect(hud1).not.toContain('phase');
    expect(await one.textContent('#controls h2')).not.toMatch(/four/);
    await one.selectOption('#preset', 'paper/fig05_excitatory');
    await pause(one);
    await advance(one, 500);
    await drawFrames(one);
    expect((await state(one)).hud).toContain('phase b behind a');
    expect(await one.textContent('#controls h2')).toBe('Pattern generators (both)');
    await one.selectOption('#preset', 'paper/fig08_flat_arms');
    await pause(one);
    await advance(one, 4000);
    await drawFrames(one);
    const hud = (await state(one)).hud;
    expect(hud).toMatch(/mean of the last \d+ steps/);
    expect(hud).not.toMatch(/steps \d/);
    expect(await one.textContent('#controls h2')).toBe('Pattern generators (all four)');
    await one.close();
  });

  test('every number input, list and slider of the panel has a visible label; c shows its unit', async () => {
    const page = await P.open();
    const unlabelled = await page.$$eval('#controls input, #controls select', (els) =>
      els.filter((e) => {
        const labels = (e as HTMLInputElement).labels;
        if (!labels || labels.length === 0) return true;
        return ![...labels].some((l) => l.textContent!.trim().length > 0 && l.getBoundingClientRect().width > 0);
      }).map((e) => e.id || e.outerHTML),
    );
    expect(unlabelled).toEqual([]);
    expect(await page.textContent('label[for=in-c]')).toContain('rad');
    await page.close();
  });

  test('at phone size (400 × 800) the view is full width, the page does not scroll sideways, the panel is below', async () => {
    const page = await P.open('', { width: 400, height: 800 });
    await drawFrames(page);
    const m = await page.evaluate(() => {
      const v = document.getElementById('view')!.getBoundingClientRect();
      const c = document.getElementById('controls')!.getBoundingClientRect();
      const slider = document.getElementById('in-c')!.getBoundingClientRect();
      return { viewW: v.width, viewBottom: v.bottom, controlsTop: c.top, scrollW: document.documentElement.scrollWidth, sliderH: slider.height };
    });
    expect(m.viewW).toBeGreaterThan(360);
    const wide = await page.$$eval('body *', (els) => els.filter((e) => e.getBoundingClientRect().right > 401).map((e) => `${e.tagName}#${e.id}.${e.className} ${Math.round(e.getBoundingClientRect().right)}`));
    expect(wide).toEqual([]);
    expect(m.scrollW).toBeLessThanOrEqual(400);
    expect(m.controlsTop).toBeGreaterThanOrEqual(m.viewBottom);
    expect(m.sliderH).toBeGreaterThanOrEqual(28);
    await page.close();
  });

  test('crowd view: 1000 walkers stay in view, below the HUD', async () => {
    const page = await P.open('#crowd=1000&speed=4');
    await page.waitForFunction(() => (window as any).cpgwalk.state().crowdSteps > 3000, null, { timeout: 60_000 });
    await drawFrames(page, 300, 0.05);
    const m = await page.evaluate(() => {
      const h = (window as any).cpgwalk;
      const L = h.crowdLayout(), cam = h.camera();
      const sx = (x: number) => (x - cam.x) * cam.scale + cam.w / 2;
      const sy = (y: number) => cam.h * 0.55 - (y - cam.y) * cam.scale;
      return { left: sx(L.lo), right: sx(L.hi), w: cam.w, topLaneHead: sy(L.lowHip + 7 * L.laneDy + 0.95), ground: sy(L.lowHip - 0.95), h: cam.h, hudBottom: L.hudBottom, spread: L.hi - L.lo };
    });
    expect(m.spread).toBeGreaterThan(1);
    expect(m.left).toBeGreaterThanOrEqual(0);
    expect(m.right).toBeLessThanOrEqual(m.w);
    expect(m.topLaneHead).toBeGreaterThanOrEqual(m.hudBottom);
    expect(m.ground).toBeLessThanOrEqual(m.h);
    expect(P.problems.join('\n')).toBe('');
    await page.close();
  });
});

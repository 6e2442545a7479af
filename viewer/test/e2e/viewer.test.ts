// End to end: the built viewer in Debian's chromium (headless), driven by playwright-core.
// State is read through the page's test hook `window.cpgwalk` (numbers straight from the core).

import { beforeAll, describe, expect, test } from 'vitest';
import type { Page } from 'playwright-core';
import { execFileSync } from 'node:child_process';
import { existsSync, mkdirSync, mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { ROOT } from './harness';
import { advance, drawFrames, pages, pause, slide, state } from './pages';
import { workersFor } from '../../src/crowd-client';

const P = pages();
/** Polls wait on the page (frames, the hash's 200 ms throttle); the bound is only for failing, not a time budget. */
const POLL = { timeout: 30_000 };
const problems = P.problems;
const open = (hash = '') => P.open(hash);
const SHOTS = join(ROOT, 'target', 'e2e');

beforeAll(() => {
  mkdirSync(SHOTS, { recursive: true });
});

/** Distinct colours in a PNG, counted by drawing it into a canvas in the page. */
async function colours(p: Page, png: Buffer): Promise<number> {
  return p.evaluate(async (b64) => {
    const img = new Image();
    img.src = `data:image/png;base64,${b64}`;
    await img.decode();
    const c = document.createElement('canvas');
    c.width = img.width;
    c.height = img.height;
    const x = c.getContext('2d')!;
    x.drawImage(img, 0, 0);
    const d = x.getImageData(0, 0, c.width, c.height).data;
    const seen = new Set<number>();
    for (let i = 0; i < d.length; i += 4 * 7) seen.add((d[i] << 16) | (d[i + 1] << 8) | d[i + 2]);
    return seen.size;
  }, png.toString('base64'));
}

describe('viewer in headless chromium', () => {
  test('loads without console errors, the walker advances, the screenshot is not blank', async () => {
    const page = await open();
    const a = await state(page);
    // The frame loop steps the walk: wait for it (a handshake, not a wall-clock budget).
    await page.waitForFunction(([t, x]) => {
      const s = (window as any).cpgwalk.state();
      return s.t > t + 0.5 && s.row.hip_x > x + 0.3;
    }, [a.t, a.row.hip_x] as const, { timeout: 60_000 });
    const b = await state(page);
    expect(b.t).toBeGreaterThan(a.t + 0.5);
    expect(b.row.hip_x).toBeGreaterThan(a.row.hip_x + 0.3);
    expect(b.fault).toBe('');
    const png = await page.screenshot({ path: join(SHOTS, 'viewer.png') });
    expect(png.length).toBeGreaterThan(20_000);
    const canvasPng = await page.locator('#view').screenshot();
    expect(await colours(page, canvasPng)).toBeGreaterThan(8);
    expect(await page.locator('#error').isHidden()).toBe(true);
    expect(problems).toEqual([]);
    await page.close();
  });

  test('the README picture: the paper Fig. 12 stairs preset, strobe on, after 4 s of walking', async () => {
    const page = await open('#preset=paper%2Ffig12_stairs&strobe=1');
    await pause(page);
    await advance(page, 4000);
    const s = await state(page);
    expect(s.row.hip_y).toBeGreaterThan(1.2); // well up the stairs
    await drawFrames(page, 200, 0.05); // the camera eases toward the walker on display frames
    const png = await page.screenshot({ path: join(SHOTS, 'viewer-stairs.png') });
    expect(await colours(page, png)).toBeGreaterThan(8);
    expect(problems).toEqual([]);
    await page.close();
  });

  test('raising c with the arrow keys lengthens the steps', async () => {
    const page = await open();
    await pause(page);
    await advance(page, 5000);
    const s1 = (await state(page)).stats;
    expect(s1.steps).toBeGreaterThanOrEqual(6);
    await page.evaluate(() => (document.activeElement as HTMLElement | null)?.blur());
    for (let i = 0; i < 8; i++) await page.keyboard.press('ArrowRight');
    const mid = await state(page);
    expect(mid.row['LH.c']).toBeCloseTo(1.4, 10);
    expect(mid.row['RS.c']).toBeCloseTo(1.4, 10);
    await advance(page, 5000);
    const s2 = (await state(page)).stats;
    expect(s2.stepLength).toBeGreaterThan(s1.stepLength * 1.1);
    // ↑ raises k; space pauses/resumes.
    await page.keyboard.press('ArrowUp');
    expect((await state(page)).row['LH.k']).toBeCloseTo(5.5, 10);
    await page.keyboard.press(' ');
    expect((await state(page)).paused).toBe(false);
    await page.close();
  });

  test('a push into the hips is recovered', async () => {
    const page = await open();
    await pause(page);
    await advance(page, 4000);
    const before = await state(page);
    await page.fill('#push-value', '0.6');
    await page.fill('#push-duration', '0.2');
    await page.click('#push-plus');
    await advance(page, 100);
    expect((await state(page)).row['LH.f']).not.toBeCloseTo(before.row['LH.f'], 1);
    await advance(page, 4000);
    const after = await state(page);
    expect(after.fault).toBe('');
    expect(Math.abs(after.stats.stepLength - before.stats.stepLength) / before.stats.stepLength).toBeLessThan(0.05);
    expect(Math.abs(after.phase - 180)).toBeLessThan(5);
    await page.close();
  });

  test('a preset loads from the bundled scenario files (stairs up: it climbs)', async () => {
    const page = await open();
    await page.selectOption('#preset', 'terrain/stairs_up');
    await pause(page);
    const s = await state(page);
    expect(s.preset).toBe('terrain/stairs_up');
    expect(s.row['LH.c']).toBe(2);
    await expect.poll(() => page.evaluate(() => location.hash), POLL).toContain('preset=terrain%2Fstairs_up');
    await advance(page, 8000);
    expect((await state(page)).row.hip_y).toBeGreaterThan(1.5);
    await page.close();
  });

  test('terrain picked live: the character adapts while walking', async () => {
    const page = await open();
    await pause(page);
    await advance(page, 2000);
    const y0 = (await state(page)).row.hip_y;
    // Auto control: c, k, b follow the ground ahead (at c = 1 these 12 cm stairs stall the walker).
    await page.click('#control-auto');
    await page.fill('#terrain-rise', '0.12');
    await page.selectOption('#terrain-kind', 'stairs_up');
    await advance(page, 3000);
    expect((await state(page)).row['LH.c']).toBeGreaterThan(1.5);
    await advance(page, 6000);
    const s = await state(page);
    expect(s.fault).toBe('');
    expect(s.row.hip_y).toBeGreaterThan(y0 + 1.0);
    expect(s.exact).toBe(false);
    await page.selectOption('#terrain-kind', 'uneven');
    await advance(page, 3000);
    expect((await state(page)).fault).toBe('');
    await page.screenshot({ path: join(SHOTS, 'terrain.png') });
    await page.close();
  });

  test('the URL hash round-trips parameters, terrain and view', async () => {
    const page = await open();
    await pause(page);
    await slide(page, 'in-c', 1.25);
    await slide(page, 'in-RH.b', 0.6);
    await page.fill('#terrain-slope', '4');
    await page.selectOption('#terrain-kind', 'slope');
    await page.selectOption('#look', 'filled');
    await page.fill('#strobe-dt', '0.25');
    await page.dispatchEvent('#strobe-dt', 'change');
    await expect.poll(() => page.evaluate(() => location.hash), POLL).toContain('dt=0.25');
    await expect.poll(() => page.evaluate(() => location.hash), POLL).toContain('look=filled');
    const hash = await page.evaluate(() => location.hash);
    expect(hash).toContain('c=1.25');
    expect(hash).toContain('RH.b=0.6');
    expect(hash).toContain('terrain=slope&slope=4');
    await page.close();
    const again = await open(hash);
    await pause(again);
    const s = await state(again);
    expect(s.row['LH.c']).toBe(1.25);
    expect(s.row['RH.b']).toBe(0.6);
    expect(s.row['LH.b']).toBe(1);
    expect(await again.inputValue('#terrain-kind')).toBe('slope');
    expect(await again.inputValue('#look')).toBe('filled');
    expect(await again.inputValue('#strobe-dt')).toBe('0.25');
    await expect.poll(() => again.evaluate(() => location.hash), POLL).toBe(hash);
    await advance(again, 6000);
    expect((await state(again)).row.hip_y).toBeGreaterThan(0.95);
    await again.close();
  });

  test('Download BVH / glTF give the files cpgwalk run writes for the saved session; the glb passes the Khronos validator', async () => {
    const page = await open();
    await pause(page);
    await page.click('#reset');
    await advance(page, 1200);
    await slide(page, 'in-c', 1.3);
    await advance(page, 1800);
    await page.selectOption('#export-fps', '60');
    await page.check('#export-in-place');
    const [bvhDl] = await Promise.all([page.waitForEvent('download'), page.click('#download-bvh')]);
    const [glbDl] = await Promise.all([page.waitForEvent('download'), page.click('#download-glb')]);
    const [tomlDl] = await Promise.all([page.waitForEvent('download'), page.click('#save-toml')]);
    expect([bvhDl.suggestedFilename(), glbDl.suggestedFilename()]).toEqual(['session.bvh', 'session.glb']);
    const dir = mkdtempSync(join(tmpdir(), 'cpgwalk-anim-'));
    try {
      const [bvh, glb, toml] = ['session.bvh', 'session.glb', 'session.toml'].map((f) => join(dir, f));
      await bvhDl.saveAs(bvh);
      await glbDl.saveAs(glb);
      await tomlDl.saveAs(toml);
      const b = readFileSync(bvh), g = readFileSync(glb);
      expect(b.subarray(0, 9).toString('latin1')).toBe('HIERARCHY');
      expect(g.subarray(0, 4).toString('latin1')).toBe('glTF');
      expect(g.readUInt32LE(4)).toBe(2); // glTF version
      expect(g.readUInt32LE(8)).toBe(g.length); // total length in the header
      // 3 s at 60 fps: 181 frames.
      expect(b.toString('latin1')).toMatch(/^Frames: 181$/m);
      execFileSync(join(ROOT, 'target/release/cpgwalk'), ['run', toml, '--out', join(dir, 'out'), '--quiet', '--bvh', join(dir, 'cli.bvh'), '--glb', join(dir, 'cli.glb'), '--fps', '60', '--in-place'], { stdio: 'inherit' });
      expect(b.equals(readFileSync(join(dir, 'cli.bvh'))), 'downloaded BVH = cpgwalk run --bvh').toBe(true);
      expect(g.equals(readFileSync(join(dir, 'cli.glb'))), 'downloaded glb = cpgwalk run --glb').toBe(true);
      const validator = join(ROOT, 'tests/export/validate.mjs');
      if (!existsSync(join(ROOT, 'tests/export/node_modules/gltf-validator'))) throw new Error('the Khronos glTF validator is not installed: run `npm ci` in tests/export');
      const report = execFileSync('node', [validator, glb], { encoding: 'utf8' });
      expect(report).toMatch(/^ok .*: 0 errors/);
      writeFileSync(join(SHOTS, 'validator-viewer-glb.txt'), report);
    } finally {
      rmSync(dir, { recursive: true, force: true });
    }
    // A network has no body to export: the error bar says so, nothing is downloaded.
    await page.selectOption('#preset', 'paper/fig02_no_feedback');
    await pause(page);
    await page.click('#reset');
    await page.click('#download-glb');
    await expect.poll(() => page.textContent('#error'), POLL).toMatch(/^Download glTF: the session is empty/);
    await advance(page, 100);
    await page.click('#download-bvh');
    await expect.poll(() => page.textContent('#error'), POLL).toMatch(/^Download BVH: .*need a walker scenario/);
    await page.close();
  });

  test('a saved session, replayed by cpgwalk run, is the same walk', async () => {
    const page = await open();
    await pause(page);
    await page.click('#reset');
    await advance(page, 1500);
    await slide(page, 'in-c', 1.3);
    await advance(page, 1237);
    await slide(page, 'in-LH.b', 0.7);
    await page.click('#push-plus');
    await advance(page, 1500);
    await page.keyboard.press('ArrowUp');
    await advance(page, 763);
    const [tomlDl] = await Promise.all([page.waitForEvent('download'), page.click('#save-toml')]);
    const [csvDl] = await Promise.all([page.waitForEvent('download'), page.click('#save-csv')]);
    const dir = mkdtempSync(join(tmpdir(), 'cpgwalk-session-'));
    try {
      const toml = join(dir, 'session.toml');
      await tomlDl.saveAs(toml);
      await csvDl.saveAs(join(dir, 'session.csv'));
      const text = readFileSync(toml, 'utf8');
      expect(text).toContain('duration = 5.0');
      expect(text.match(/^\[\[schedule\]\]/gm)?.length).toBe(3);
      expect(text).toContain('[[disturbance]]');
      execFileSync(join(ROOT, 'target/release/cpgwalk'), ['run', toml, '--out', join(dir, 'out'), '--quiet'], { stdio: 'inherit' });
      const parse = (f: string) => readFileSync(f, 'utf8').trimEnd().split('\n').map((l) => l.split(','));
      const cli = parse(join(dir, 'out', 'trajectory.csv'));
      const viewer = parse(join(dir, 'session.csv'));
      expect(viewer[0]).toEqual(cli[0]);
      expect(viewer.length).toBe(cli.length);
      expect(viewer.length).toBe(1002); // header, t = 0, then every 5 ms to 5 s
      let differ = 0;
      for (let i = 1; i < cli.length; i++) for (let j = 0; j < cli[i].length; j++) if (!Object.is(Number(cli[i][j]), Number(viewer[i][j])) && cli[i][j] !== viewer[i][j]) differ++;
      expect(differ).toBe(0);
      writeFileSync(join(SHOTS, 'session.toml'), text);
    } finally {
      rmSync(dir, { recursive: true, force: true });
    }
    await page.close();
  });

  test('errors from the core are shown; auto control owns c, k, b; single step and reset', async () => {
    const page = await open();
    await pause(page);
    await slide(page, 'in-b', 5);
    await page.evaluate(() => (window as any).cpgwalk.set('LH', 'b', 900));
    await expect.poll(() => page.locator('#error').textContent(), POLL).toContain('unstable');
    await page.click('#control-auto');
    expect((await state(page)).auto).toBe(true);
    expect(await page.locator('#in-c').isDisabled()).toBe(true);
    const t0 = (await state(page)).t;
    await page.click('#step');
    expect((await state(page)).t).toBeCloseTo(t0 + 0.005, 12);
    await page.click('#reset');
    expect((await state(page)).t).toBe(0);
    const tip = await page.getAttribute('#in-k', 'title');
    expect(tip).toContain('N·m/rad');
    await page.close();
  });

  test('crowd mode: many walkers stepped by one wasm call per frame', async () => {
    const page = await open();
    await page.fill('#crowd-n', '200');
    await page.click('#crowd-start');
    const f0 = (await page.evaluate(() => (window as any).cpgwalk.perf())).frames as number;
    // Handshakes: the workers have started and stepped, and the page has drawn frames since.
    await page.waitForFunction((f) => {
      const h = (window as any).cpgwalk;
      return h.state().crowd === 200 && h.state().crowdSteps > 100 && h.perf().frames > f + 20;
    }, f0, { timeout: 60_000 });
    const s = await state(page);
    expect(s.crowd).toBe(200);
    expect(s.crowdSteps).toBeGreaterThan(100);
    await expect.poll(() => page.evaluate(() => location.hash), POLL).toContain('crowd=200');
    await page.screenshot({ path: join(SHOTS, 'crowd.png') });
    await page.click('#crowd-stop');
    expect((await state(page)).crowd).toBe(0);
    expect(problems).toEqual([]);
    await page.close();
  });

  for (const [n, viewport] of [[1000, { width: 1280, height: 900 }], [5000, { width: 1280, height: 900 }], [1000, { width: 390, height: 844 }], [5000, { width: 390, height: 844 }]] as const) {
    test(`a crowd of ${n} at ${viewport.width} × ${viewport.height}: stepped by the SIMD128 build, every walker drawn`, async () => {
      const page = await open(`#crowd=${n}`, viewport);
      const f0 = (await page.evaluate(() => (window as any).cpgwalk.perf())).frames as number;
      await page.waitForFunction((f) => {
        const h = (window as any).cpgwalk;
        return h.state().crowdSteps > 200 && h.perf().frames > f + 10;
      }, f0, { timeout: 90_000 });
      const r = await page.evaluate(() => {
        const app = (window as any).cpgwalk.app, c = app.crowd;
        const hips = c.parts.flatMap((p: any) => Array.from(p.front.hips as Float64Array));
        return { n: c.n, workers: c.workers.length, simd128: c.simd128, drawn: app.crowdMode.drawn, finite: hips.every((x: number) => Number.isFinite(x)), spread: Math.max(...hips) - Math.min(...hips), cores: navigator.hardwareConcurrency };
      });
      expect(r.n).toBe(n);
      // The panel shows the size the link asked for (it showed the default 100).
      await expect.poll(() => page.inputValue('#crowd-n'), POLL).toBe(String(n));
      expect(r.simd128).toBe(true);
      // Every walker in view (the camera keeps them all across), none NaN.
      expect(r.drawn).toBe(n);
      expect(r.finite).toBe(true);
      expect(r.spread).toBeGreaterThan(0.1);
      // The page runs as many workers as the rule says (crowd.test.ts tests the rule).
      expect(r.workers).toBe(workersFor(n, r.cores));
      await page.screenshot({ path: join(SHOTS, `crowd-${n}-${viewport.width}.png`) });
      expect(problems).toEqual([]);
      await page.close();
    });
  }
});

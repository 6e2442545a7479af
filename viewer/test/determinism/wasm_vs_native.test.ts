// The same scenario stepped by the core compiled to wasm (run here under Node) and by the native
// `cpgwalk run` gives the same trajectory, bit for bit: every value of every sampled row.
// Native numbers come from trajectory.csv, written in shortest round-trip form, so parsing them
// gives back the exact f64 the native build computed.
// Also here, since they need the wasm build under Node: the wrapper (views after memory growth,
// error messages) and every terrain choice of the picker laid mid-walk.

import { describe, expect, test, beforeAll } from 'vitest';
import { execFileSync } from 'node:child_process';
import { mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { Core, Crowd, Sim } from '../../src/wasm';
import { poseOffsets } from '../../src/render';
import { CLI, ROOT, loadCore } from './common';
import { DEFAULT_TERRAIN, TERRAIN_KINDS, terrainToml } from '../../src/terrain';


let core: Core;
beforeAll(async () => {
  core = await loadCore();
});

function native(scenario: string): { columns: string[]; rows: number[][] } {
  const dir = mkdtempSync(join(tmpdir(), 'cpgwalk-native-'));
  try {
    execFileSync(CLI, ['run', scenario, '--out', dir, '--quiet'], { stdio: ['ignore', 'ignore', 'inherit'] });
    const lines = readFileSync(join(dir, 'trajectory.csv'), 'utf8').trimEnd().split('\n');
    const columns = lines[0].split(',');
    const rows = lines.slice(1).map((l) => l.split(',').map((v) => (v === 'l' ? 0 : v === 'r' ? 1 : Number(v))));
    return { columns, rows };
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }
}

/** The wasm run: the row at t = 0, then one every sample_every steps to the scenario's duration. */
function wasm(text: string, nRows: number): { columns: string[]; rows: number[][] } {
  const sim = new Sim(core, text);
  const rows = [Array.from(sim.row())];
  while (rows.length < nRows) {
    sim.step(sim.sampleEvery);
    rows.push(Array.from(sim.row()));
  }
  const columns = sim.columns;
  sim.free();
  return { columns, rows };
}

const SCENARIOS = [
  'paper/fig08_flat_arms',
  'paper/fig09_c_change',
  'paper/fig13_uneven',
  'paper/fig12_stairs',
  'terrain/rough',
  'terrain/mixed_course',
  'paper/fig04_disturbance',
  'networks/biped4',
];

describe('wasm under Node vs native cpgwalk run', () => {
  for (const s of SCENARIOS) {
    test(s, () => {
      const file = join(ROOT, 'scenarios', `${s}.toml`);
      const n = native(file);
      const w = wasm(readFileSync(file, 'utf8'), n.rows.length);
      expect(w.columns).toEqual(n.columns);
      let diffs = 0, maxAbs = 0, values = 0;
      for (let i = 0; i < n.rows.length; i++) {
        for (let j = 0; j < n.columns.length; j++) {
          const a = n.rows[i][j], b = w.rows[i][j];
          values++;
          if (!Object.is(a, b)) {
            diffs++;
            maxAbs = Math.max(maxAbs, Math.abs(a - b));
          }
        }
      }
      console.log(`${s}: ${n.rows.length} rows × ${n.columns.length} columns = ${values} values, ${diffs} differ (max |Δ| ${maxAbs})`);
      expect(diffs, `max |Δ| ${maxAbs}`).toBe(0);
    });
  }
});

/** Rows of `a` and `b` that differ in any value's bits. */
function differing(a: number[][], b: number[][]): number {
  let diffs = 0;
  a.forEach((row, i) => row.forEach((v, j) => { if (!Object.is(v, b[i][j])) diffs++; }));
  return diffs;
}

describe('a scenario too large to parse whole', () => {
  // Over 256 KiB the core parses a scenario in batches with rayon, which under wasm (no
  // threads) runs them on the calling thread: the same network, bit for bit.
  test('80 PGs all-to-all (6320 couplings) give the native rows', () => {
    let text = 'duration = 0.5\n';
    for (let i = 0; i < 80; i++) text += `[[oscillator]]\nname = "p${i}"\n`;
    for (let i = 0; i < 80; i++) for (let j = 0; j < 80; j++) if (i !== j) text += `[[coupling]]\nfrom = "p${i}"\nto = "p${j}"\nw = -0.001\n`;
    expect(text.length).toBeGreaterThan(256 * 1024);
    const dir = mkdtempSync(join(tmpdir(), 'cpgwalk-large-'));
    try {
      const file = join(dir, 'large.toml');
      writeFileSync(file, text);
      const n = native(file);
      const w = wasm(text, n.rows.length);
      expect(w.columns).toEqual(n.columns);
      expect(n.rows.length).toBeGreaterThan(10);
      expect(differing(n.rows, w.rows)).toBe(0);
    } finally {
      rmSync(dir, { recursive: true, force: true });
    }
  });
});

describe('the wasm wrapper', () => {
  test('views are made fresh after memory grows; errors come back as the core\'s messages', () => {
    const text = readFileSync(join(ROOT, 'scenarios/paper/fig08_flat_arms.toml'), 'utf8');
    const sim = new Sim(core, text);
    sim.step(1000);
    const before = Array.from(sim.row());
    const pages = core.x.memory.buffer.byteLength;
    const crowd = new Crowd(core, text, 2000, [1, 1.2], [5, 6]);
    expect(core.x.memory.buffer.byteLength).toBeGreaterThan(pages);
    expect(Array.from(sim.row())).toEqual(before);
    crowd.step(10);
    expect(crowd.poses().length).toBe(2000 * core.poseLen);
    crowd.free();
    expect(() => sim.set('LX', 'c', 1)).toThrow(/LX/);
    expect(() => sim.set('*', 'c', 11)).toThrow(/out of range/);
    expect(() => new Sim(core, 'duration = 1.0\n[walker]\nc = 99.0\n')).toThrow(/line 3/);
    expect(() => new Crowd(core, text, 0, [1, 1], [5, 5])).toThrow(/1 to 10000/);
    sim.free();
  });
});

describe('terrain choices', () => {
  test('every choice of the picker is accepted by the core mid-walk and walked without fault', () => {
    const text = readFileSync(join(ROOT, 'scenarios/paper/fig08_flat_arms.toml'), 'utf8');
    const bundled = {
      rough: readFileSync(join(ROOT, 'scenarios/terrain/rough.toml'), 'utf8'),
      mixed: readFileSync(join(ROOT, 'scenarios/terrain/mixed_course.toml'), 'utf8'),
    };
    // 'random' is a whole course from x = 0, laid from the start (style_session.test.ts).
    for (const kind of TERRAIN_KINDS.filter((k) => k !== 'preset' && k !== 'random')) {
      for (const control of ['manual', 'auto'] as const) {
        const sim = new Sim(core, text);
        sim.step(2500);
        sim.setControl(control);
        const r = sim.row(), c = (n: string) => r[sim.col(n)];
        const x0 = c('hip_x');
        const here = { x: Math.max(c('toe_l_x'), c('toe_r_x')), groundL: c('ground_l'), groundR: c('ground_r'), stance: c('stance') };
        sim.setTerrain(terrainToml({ ...DEFAULT_TERRAIN, kind }, here, bundled));
        // The ground under the feet did not move.
        const after = sim.row();
        expect([after[sim.col('ground_l')], after[sim.col('ground_r')]]).toEqual([here.groundL, here.groundR]);
        expect(sim.step(3000), `${kind}, ${control}: ${sim.fault()}`).toBe(false);
        expect(sim.row()[sim.col('hip_x')], `${kind}, ${control}`).toBeGreaterThan(x0 + 1);
        sim.free();
      }
    }
  });
});

describe('the layout and the session files come from the core', () => {
  test('the pose is the layout\'s: a crowd walker\'s pose equals the lone walker\'s Sim.pose', () => {
    const text = readFileSync(join(ROOT, 'scenarios/paper/fig08_flat_arms.toml'), 'utf8');
    const sim = new Sim(core, text);
    expect(sim.layout.pose).toEqual(core.walkerLayout.pose);
    expect(sim.pgNames).toEqual(['LH', 'RH', 'LS', 'RS']);
    expect(sim.layout.columns.find((c) => c.name === 'hip_x')?.unit).toBe('m');
    expect(sim.layout.columns.find((c) => c.name === 'stance')?.labels).toEqual(['l', 'r']);
    const o = poseOffsets(core.walkerLayout.pose);
    const crowd = new Crowd(core, text, 1, [1, 1], [5, 5]);
    sim.set('*', 'c', 1);
    sim.set('*', 'k', 5);
    sim.step(1500);
    crowd.step(1500);
    const pose = sim.pose();
    expect(Array.from(crowd.poses())).toEqual(Array.from(pose, (v) => Math.fround(v)));
    expect(pose[o.hip]).toBe(sim.row()[sim.col('hip_x')]);
    expect(pose[o.head + 1]).toBe(sim.row()[sim.col('head_y')]);
    expect(pose[o.contactL] + pose[o.contactR]).toBe(1);
    crowd.free();
    sim.free();
    const net = new Sim(core, readFileSync(join(ROOT, 'scenarios/networks/biped4.toml'), 'utf8'));
    expect(net.layout.pose).toEqual([]);
    expect(net.pose().length).toBe(0);
    net.free();
  });

  test('Save CSV is the trajectory.csv cpgwalk run writes for Save TOML, byte for byte', () => {
    const sim = new Sim(core, readFileSync(join(ROOT, 'scenarios/paper/fig08_flat_arms.toml'), 'utf8'));
    sim.step(2003);
    sim.set('*', 'c', 1.3);
    sim.step(997);
    sim.set('hips', 'k', 6);
    sim.push('hips', 0.5, 0.2);
    sim.step(1500);
    const toml = sim.sessionToml(), csv = sim.sessionCsv();
    expect(sim.sessionExact).toBe(true);
    expect(toml).toContain('\n[[schedule]]\n');
    expect(toml).toContain('\n[[disturbance]]\n');
    const dir = mkdtempSync(join(tmpdir(), 'cpgwalk-session-'));
    try {
      writeFileSync(join(dir, 'session.toml'), toml);
      execFileSync(CLI, ['run', join(dir, 'session.toml'), '--out', join(dir, 'out'), '--quiet'], { stdio: ['ignore', 'ignore', 'inherit'] });
      const native = readFileSync(join(dir, 'out', 'trajectory.csv'), 'utf8');
      expect(csv.split('\n').length).toBe(native.split('\n').length);
      expect(csv === native, 'Save CSV equals the native trajectory.csv').toBe(true);
    } finally {
      rmSync(dir, { recursive: true, force: true });
    }
    sim.setGait('k_f', 0.4);
    sim.step(10);
    expect(sim.sessionExact).toBe(false);
    expect(sim.sessionToml()).toContain('# Not exact: walker.gait.k_f');
    sim.reset();
    expect(sim.sessionCsv().trimEnd().split('\n').length).toBe(2);
    sim.free();
  });
});

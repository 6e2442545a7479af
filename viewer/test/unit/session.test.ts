import { describe, expect, test } from 'vitest';
import { SessionRecorder, tomlFloat, csvNumber } from '../../src/session';

describe('tomlFloat', () => {
  test('always a TOML float, shortest round-trip digits', () => {
    expect(tomlFloat(3)).toBe('3.0');
    expect(tomlFloat(0)).toBe('0.0');
    expect(tomlFloat(-2)).toBe('-2.0');
    expect(tomlFloat(0.1 + 0.2)).toBe('0.30000000000000004');
    expect(tomlFloat(1e-7)).toBe('1e-7');
    expect(tomlFloat(1e21)).toBe('1e+21');
    expect(Number(tomlFloat(2817 * 0.001))).toBe(2817 * 0.001);
    expect(() => tomlFloat(NaN)).toThrow();
    expect(() => tomlFloat(Infinity)).toThrow();
  });
});

describe('SessionRecorder', () => {
  const cols = ['t', 'hip_x', 'stance'];

  test('sets become [[schedule]] step changes at n·dt, pushes [[disturbance]] windows', () => {
    const r = new SessionRecorder(0.001, cols);
    r.recordSet(2817, '*', 'c', 1.4);
    r.recordSet(3000, 'LH', 'b', 0.4);
    r.recordPush(3500, 'hips', 0.6, 0.2);
    const text = r.entriesToml(5000);
    expect(text).toContain('[[schedule]]\nat = 2.817\ntarget = "*"\nset = { c = 1.4 }');
    expect(text).toContain('[[schedule]]\nat = 3.0\ntarget = "LH"\nset = { b = 0.4 }');
    expect(text).toContain(`[[disturbance]]\ntarget = "hips"\nstart = ${3500 * 0.001}\nend = ${3500 * 0.001 + 0.2}\nvalue = 0.6`);
    // Order is kept (a later change at the same time wins, as in the core's stable sort).
    expect(text.indexOf('c = 1.4')).toBeLessThan(text.indexOf('b = 0.4'));
  });

  test('entries after the end are dropped, a push is cut at the end', () => {
    const r = new SessionRecorder(0.001, cols);
    r.recordSet(5000, '*', 'c', 1.2);
    r.recordPush(4900, 'LH', -1, 0.5);
    const text = r.entriesToml(5000);
    expect(text).not.toContain('[[schedule]]');
    expect(text).toContain('start = 4.9\nend = 5.0\n');
  });

  test('toToml appends the entries to the core\'s scenario with a note', () => {
    const r = new SessionRecorder(0.001, cols);
    r.recordSet(10, '*', 'k', 7);
    const out = r.toToml('name = "x"\nduration = 2.0\n\n[walker]\nc = 1.0\n\n', 2000);
    expect(out.startsWith('# Saved by the cpgwalk viewer: 2.0 s of live session.')).toBe(true);
    expect(out).toContain('duration = 2.0\n\n[walker]\nc = 1.0\n\n[[schedule]]\nat = 0.01\ntarget = "*"\nset = { k = 7.0 }\n');
    expect(r.exact).toBe(true);
  });

  test('mid-walk gait, terrain and control changes make the save inexact and say so', () => {
    const r = new SessionRecorder(0.001, cols);
    r.recordWhole(0, 'terrain');
    expect(r.exact).toBe(true);
    r.recordWhole(1500, 'walker.gait.k_f');
    expect(r.exact).toBe(false);
    expect(r.toToml('duration = 3.0\n', 3000)).toContain('# Not exact: walker.gait.k_f at t = 1.5 s changed mid-walk');
    r.clear();
    expect(r.exact).toBe(true);
    expect(r.sets.length + r.pushes.length + r.rows.length).toBe(0);
  });

  test('rows are copied and written as trajectory.csv (stance as l/r)', () => {
    const r = new SessionRecorder(0.001, cols, 2);
    const row = new Float64Array([0.005, 1e-7, 1]);
    r.recordRow(row);
    row[0] = 99;
    r.recordRow(new Float64Array([0.01, 0.25, 0]));
    r.recordRow(new Float64Array([0.015, 0.3, 0]));
    expect(r.truncated).toBe(true);
    expect(r.toCsv()).toBe('t,hip_x,stance\n0.005,1e-7,r\n0.01,0.25,l\n');
    expect(Number(csvNumber(0.1 + 0.2))).toBe(0.1 + 0.2);
  });
});

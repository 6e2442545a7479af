// Records a live session — the parameter changes and pushes made while walking — and writes it
// as a scenario `cpgwalk run` replays to the same walk.
//
// The core guarantees (tested bit-for-bit in crates/cpgwalk/tests/live.rs): a `set` after n
// steps equals a `[[schedule]]` step change `at = n·dt`, and a `push` equals a
// `[[disturbance]]` from `start = n·dt` to `end = n·dt + duration`. So the saved file is the
// scenario as it stands (from the core, with `duration` = the session's length) plus one entry
// per live change. Live gait, terrain and control changes cannot be scheduled: they are saved as
// whole-walk settings (the core folds them into its scenario), and the replay then matches the
// live walk only up to the first such change (`exact` says whether there was one).

/** A live parameter change, after `step` steps. */
export interface LiveSet {
  step: number;
  target: string;
  param: string;
  value: number;
}

/** A live push, after `step` steps: `value` rad into f for `duration` s. */
export interface LivePush {
  step: number;
  target: string;
  value: number;
  duration: number;
}

/** A live change that is saved as a whole-walk setting (gait rule, terrain, control). */
export interface WholeWalkChange {
  step: number;
  what: string;
}

/** A number as a TOML float (shortest round-trip form, always with a '.' or an exponent). */
export function tomlFloat(x: number): string {
  if (!Number.isFinite(x)) throw new Error(`not a finite number: ${x}`);
  const s = String(x);
  return /[.eE]/.test(s) ? s : `${s}.0`;
}

/** A string as a TOML basic string. */
export function tomlString(s: string): string {
  return JSON.stringify(s);
}

/** A number as the CSV writes it (shortest round-trip form). */
export function csvNumber(x: number): string {
  return String(x);
}

export class SessionRecorder {
  readonly dt: number;
  readonly columns: string[];
  readonly maxRows: number;
  sets: LiveSet[] = [];
  pushes: LivePush[] = [];
  whole: WholeWalkChange[] = [];
  rows: Float64Array[] = [];
  /** Whether rows were dropped because the session outgrew maxRows. */
  truncated = false;

  constructor(dt: number, columns: string[], maxRows = 120_000) {
    this.dt = dt;
    this.columns = columns;
    this.maxRows = maxRows;
  }

  /** Forget everything (after a reset or a new scenario: the session starts again). */
  clear(): void {
    this.sets = [];
    this.pushes = [];
    this.whole = [];
    this.rows = [];
    this.truncated = false;
  }

  recordSet(step: number, target: string, param: string, value: number): void {
    this.sets.push({ step, target, param, value });
  }

  recordPush(step: number, target: string, value: number, duration: number): void {
    this.pushes.push({ step, target, value, duration });
  }

  recordWhole(step: number, what: string): void {
    this.whole.push({ step, what });
  }

  /** Keeps a copy of one trajectory row (the caller passes the rows of the sample times). */
  recordRow(row: ArrayLike<number>): void {
    if (this.rows.length >= this.maxRows) {
      this.truncated = true;
      return;
    }
    this.rows.push(Float64Array.from(row));
  }

  /** True when the saved scenario reproduces the whole session (no mid-walk gait, terrain or control change). */
  get exact(): boolean {
    return this.whole.every((w) => w.step === 0);
  }

  /** The session's live changes as `[[schedule]]` and `[[disturbance]]` entries, for a session of `steps` steps. */
  entriesToml(steps: number): string {
    const dur = steps * this.dt;
    let out = '';
    for (const s of this.sets) {
      if (s.step >= steps) continue;
      out += `\n[[schedule]]\nat = ${tomlFloat(s.step * this.dt)}\ntarget = ${tomlString(s.target)}\nset = { ${s.param} = ${tomlFloat(s.value)} }\n`;
    }
    for (const p of this.pushes) {
      if (p.step >= steps) continue;
      const start = p.step * this.dt;
      const end = Math.min(start + p.duration, dur);
      out += `\n[[disturbance]]\ntarget = ${tomlString(p.target)}\nstart = ${tomlFloat(start)}\nend = ${tomlFloat(end)}\nvalue = ${tomlFloat(p.value)}\n`;
    }
    return out;
  }

  /**
   * The saved scenario: `specToml` is the core's scenario for this session (`Sim.specToml(steps·dt)`),
   * to which the live changes are appended.
   */
  toToml(specToml: string, steps: number): string {
    const notes = [
      `# Saved by the cpgwalk viewer: ${tomlFloat(steps * this.dt)} s of live session.`,
      '# Live parameter changes are [[schedule]] step changes, pushes are [[disturbance]] entries;',
      '# `cpgwalk run` on this file reproduces the walk.',
    ];
    if (!this.exact) {
      const w = this.whole.filter((x) => x.step > 0).map((x) => `${x.what} at t = ${tomlFloat(x.step * this.dt)} s`);
      notes.push(`# Not exact: ${w.join(', ')} changed mid-walk; such changes are saved as whole-walk settings.`);
    }
    return `${notes.join('\n')}\n${specToml.trimEnd()}\n${this.entriesToml(steps)}`;
  }

  /** The recorded rows as trajectory.csv (same columns; `stance` as l/r). */
  toCsv(): string {
    const st = this.columns.indexOf('stance');
    const lines = [this.columns.join(',')];
    for (const r of this.rows) {
      const cells: string[] = new Array(r.length);
      for (let i = 0; i < r.length; i++) cells[i] = i === st ? (r[i] === 0 ? 'l' : 'r') : csvNumber(r[i]);
      lines.push(cells.join(','));
    }
    return lines.join('\n') + '\n';
  }
}

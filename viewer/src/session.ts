// The live session — the parameter changes and pushes made while walking — as the core records
// it: the core's `Sim` keeps every accepted live change and writes the scenario that replays the
// session (crates/cpgwalk/src/session.rs), and the wasm crate keeps the rows of every sample time
// and writes them with the Rust CSV writer (bindings/wasm/src/sim.rs). Nothing is recorded in
// TypeScript: this only asks the wasm for the session's files.
//
// The core guarantees (tested bit for bit in crates/cpgwalk/tests/live.rs and
// bindings/wasm/tests/abi.rs): a `set` after n steps equals a `[[schedule]]` step change
// `at = n·dt`, and a `push` equals a `[[disturbance]]` from `start = n·dt` to
// `end = n·dt + duration`. Live gait, terrain and control changes cannot be scheduled: they are
// saved as whole-walk settings, and the replay then matches the live walk only up to the first
// such change (`exact` says whether there was one).

import type { Sim } from './wasm';

export class SessionRecorder {
  readonly sim: Sim;

  constructor(sim: Sim) {
    this.sim = sim;
  }

  /** True when the saved scenario reproduces the whole session (no mid-walk gait, terrain or control change). */
  get exact(): boolean {
    return this.sim.sessionExact;
  }

  /** Whether the session outgrew the rows the core keeps for Save CSV (10 min at 200 Hz). */
  get truncated(): boolean {
    return this.sim.csvTruncated;
  }

  /** The session as a scenario: `cpgwalk run` on it replays the walk (Save TOML). */
  toToml(): string {
    return this.sim.sessionToml();
  }

  /** The session's rows as trajectory.csv (Save CSV), as `cpgwalk run` writes the saved scenario's. */
  toCsv(): string {
    return this.sim.sessionCsv();
  }
}

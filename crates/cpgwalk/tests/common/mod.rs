//! Shared helpers of the integration tests: scenario TOML built in code, running it,
//! metrics, phase-locking analysis on the full-rate θ_out traces, and a tiny deterministic
//! PRNG for random initial states (no dependencies).

#![allow(dead_code)]

use cpgwalk::metrics::{self, Metrics};
use cpgwalk::{Model, Run};
use std::fmt::Write as _;

/// One `[[oscillator]]` table. Unset values take the library defaults (the reference values).
#[derive(Clone, Debug, Default)]
pub struct Pg {
    pub name: String,
    /// Top-level keys: `T1`, `T2`, `B`, `W`, `c`.
    pub params: Vec<(&'static str, f64)>,
    /// Joint keys: `M`, `k`, `b`.
    pub joint: Vec<(&'static str, f64)>,
    pub feedback: Option<bool>,
    /// Initial state keys: `x1`, `x2`, `v1`, `v2`, `theta`, `omega`.
    pub init: Vec<(&'static str, f64)>,
}

impl Pg {
    pub fn new(name: &str) -> Pg {
        Pg { name: name.to_string(), ..Pg::default() }
    }
    pub fn set(mut self, key: &'static str, v: f64) -> Pg {
        self.params.retain(|(k, _)| *k != key);
        self.params.push((key, v));
        self
    }
    pub fn joint(mut self, key: &'static str, v: f64) -> Pg {
        self.joint.retain(|(k, _)| *k != key);
        self.joint.push((key, v));
        self
    }
    pub fn feedback(mut self, on: bool) -> Pg {
        self.feedback = Some(on);
        self
    }
    pub fn init(mut self, key: &'static str, v: f64) -> Pg {
        self.init.retain(|(k, _)| *k != key);
        self.init.push((key, v));
        self
    }
    /// Sets the neuron part of the initial state `x1, x2, v1, v2`.
    pub fn init4(self, s: [f64; 4]) -> Pg {
        self.init("x1", s[0]).init("x2", s[1]).init("v1", s[2]).init("v2", s[3])
    }
}

/// One `[[coupling]]` table.
#[derive(Clone, Debug)]
pub struct Coupling {
    pub from: String,
    pub to: String,
    pub w: f64,
    pub symmetric: bool,
}

pub fn coupling(from: &str, to: &str, w: f64, symmetric: bool) -> Coupling {
    Coupling { from: from.to_string(), to: to.to_string(), w, symmetric }
}

/// One `[[disturbance]]` table (a single target).
#[derive(Clone, Debug)]
pub struct Disturbance {
    pub target: String,
    pub start: f64,
    pub end: f64,
    pub value: f64,
}

/// One `[[schedule]]` table (a single target).
#[derive(Clone, Debug)]
pub struct Schedule {
    pub at: f64,
    pub target: String,
    pub set: Vec<(&'static str, f64)>,
    pub ramp: Option<f64>,
}

/// A whole scenario, rendered to TOML by [`Scenario::toml`].
#[derive(Clone, Debug)]
pub struct Scenario {
    pub duration: f64,
    pub dt: Option<f64>,
    pub sample_rate: Option<f64>,
    pub integrator: Option<&'static str>,
    pub pgs: Vec<Pg>,
    pub couplings: Vec<Coupling>,
    pub disturbances: Vec<Disturbance>,
    pub schedule: Vec<Schedule>,
    pub steady_from: Option<f64>,
}

impl Scenario {
    pub fn new(duration: f64) -> Scenario {
        Scenario {
            duration,
            dt: None,
            sample_rate: None,
            integrator: None,
            pgs: Vec::new(),
            couplings: Vec::new(),
            disturbances: Vec::new(),
            schedule: Vec::new(),
            steady_from: None,
        }
    }
    pub fn dt(mut self, dt: f64) -> Scenario {
        self.dt = Some(dt);
        self
    }
    pub fn sample_rate(mut self, hz: f64) -> Scenario {
        self.sample_rate = Some(hz);
        self
    }
    pub fn integrator(mut self, name: &'static str) -> Scenario {
        self.integrator = Some(name);
        self
    }
    pub fn pg(mut self, pg: Pg) -> Scenario {
        self.pgs.push(pg);
        self
    }
    pub fn couple(mut self, from: &str, to: &str, w: f64, symmetric: bool) -> Scenario {
        self.couplings.push(coupling(from, to, w, symmetric));
        self
    }
    pub fn couplings(mut self, cs: &[Coupling]) -> Scenario {
        self.couplings.extend_from_slice(cs);
        self
    }
    pub fn disturb(mut self, target: &str, start: f64, end: f64, value: f64) -> Scenario {
        self.disturbances.push(Disturbance { target: target.to_string(), start, end, value });
        self
    }
    pub fn steady_from(mut self, t: f64) -> Scenario {
        self.steady_from = Some(t);
        self
    }

    /// The scenario as TOML text, in the format `compile_toml` reads.
    pub fn toml(&self) -> String {
        let mut s = String::new();
        writeln!(s, "name = \"test\"").unwrap();
        writeln!(s, "duration = {}", num(self.duration)).unwrap();
        if let Some(dt) = self.dt {
            writeln!(s, "dt = {}", num(dt)).unwrap();
        }
        if let Some(r) = self.sample_rate {
            writeln!(s, "sample_rate = {}", num(r)).unwrap();
        }
        if let Some(i) = self.integrator {
            writeln!(s, "integrator = \"{i}\"").unwrap();
        }
        if let Some(t) = self.steady_from {
            writeln!(s, "[metrics]\nsteady_from = {}", num(t)).unwrap();
        }
        for pg in &self.pgs {
            writeln!(s, "\n[[oscillator]]\nname = \"{}\"", pg.name).unwrap();
            for (k, v) in &pg.params {
                writeln!(s, "{k} = {}", num(*v)).unwrap();
            }
            if let Some(fb) = pg.feedback {
                writeln!(s, "feedback = {fb}").unwrap();
            }
            if !pg.joint.is_empty() {
                writeln!(s, "joint = {{ {} }}", inline(&pg.joint)).unwrap();
            }
            if !pg.init.is_empty() {
                writeln!(s, "init = {{ {} }}", inline(&pg.init)).unwrap();
            }
        }
        for c in &self.couplings {
            writeln!(s, "\n[[coupling]]\nfrom = \"{}\"\nto = \"{}\"\nw = {}\nsymmetric = {}", c.from, c.to, num(c.w), c.symmetric).unwrap();
        }
        for d in &self.disturbances {
            writeln!(s, "\n[[disturbance]]\ntarget = \"{}\"\nstart = {}\nend = {}\nvalue = {}", d.target, num(d.start), num(d.end), num(d.value)).unwrap();
        }
        for e in &self.schedule {
            writeln!(s, "\n[[schedule]]\nat = {}\ntarget = \"{}\"\nset = {{ {} }}", num(e.at), e.target, inline(&e.set)).unwrap();
            if let Some(r) = e.ramp {
                writeln!(s, "ramp = {}", num(r)).unwrap();
            }
        }
        s
    }

    /// Compiles (panicking with the message and the text on error) and runs.
    pub fn run(&self) -> Sim {
        run_toml(&self.toml())
    }
}

/// A TOML float literal (always with a decimal point or exponent, full precision).
pub fn num(v: f64) -> String {
    let s = format!("{v:?}");
    if s.contains('.') || s.contains('e') || s.contains("inf") || s.contains("NaN") {
        s
    } else {
        format!("{s}.0")
    }
}

fn inline(kv: &[(&str, f64)]) -> String {
    kv.iter().map(|(k, v)| format!("{k} = {}", num(*v))).collect::<Vec<_>>().join(", ")
}

/// A compiled and finished run with its metrics.
pub struct Sim {
    pub model: Model,
    pub run: Run,
    pub metrics: Metrics,
}

impl Sim {
    /// Index of a PG by name.
    pub fn idx(&self, name: &str) -> usize {
        self.model.pg_index(name).unwrap_or_else(|| panic!("no PG named {name}"))
    }
}

/// Compiles and runs scenario text; panics with the error and the text if either fails.
pub fn run_toml(text: &str) -> Sim {
    let (_spec, model) = cpgwalk::compile_toml(text).unwrap_or_else(|e| panic!("compile failed: {e}\n--- scenario ---\n{text}"));
    let run = cpgwalk::run(&model, |_, _| {}).unwrap_or_else(|e| panic!("run failed: {e}\n--- scenario ---\n{text}"));
    let metrics = metrics::compute(&model, &run);
    Sim { model, run, metrics }
}

/// Relative deviation `|a/b − 1|`.
pub fn rel(a: f64, b: f64) -> f64 {
    (a / b - 1.0).abs()
}

/// Smallest absolute difference of two angles, degrees in [0, 180].
pub fn angle_dist(a: f64, b: f64) -> f64 {
    metrics::wrap180(a - b).abs()
}

/// Steady-part analysis of one full-rate θ_out trace, computed here independently of
/// `metrics::compute` (but with the library's `crossings`/`frequency`/`amplitude`).
pub struct TraceInfo {
    /// Upward zero crossings over the whole trace (hysteresis band 10 % of the steady amplitude).
    pub cross: Vec<f64>,
    /// Crossings within the steady part.
    pub steady_cross: Vec<f64>,
    /// Frequency over the steady part, Hz.
    pub freq: f64,
    /// Half peak-to-peak over the steady part.
    pub amp: f64,
}

pub fn trace_info(sim: &Sim, i: usize, steady_from: f64) -> TraceInfo {
    let dt = sim.model.dt;
    let x = sim.run.out_trace(i);
    let j0 = (steady_from / dt).ceil() as usize;
    let amp = metrics::amplitude(&x[j0..]);
    let cross = metrics::crossings(&x, 0.0, dt, 0.1 * amp);
    let steady_cross: Vec<f64> = cross.iter().copied().filter(|&t| t >= steady_from).collect();
    let freq = metrics::frequency(&steady_cross).unwrap_or(f64::NAN);
    TraceInfo { cross, steady_cross, freq, amp }
}

/// Phase locking of PG `b` to PG `a`.
#[derive(Clone, Copy, Debug)]
pub struct Lock {
    /// Circular mean of the phase lag of `b` behind `a` over the steady part, degrees [0, 360).
    pub final_deg: f64,
    /// Largest deviation from `final_deg` of any phase sample in the steady part, degrees.
    pub steady_spread_deg: f64,
    /// Lock time: when the deviation from `final_deg` last came down through `tol`,
    /// interpolated linearly between the last phase sample outside the tolerance and the
    /// next one (the phase is only known at the crossings of `b`, about a period apart).
    /// The time of the first sample if every sample is within tolerance; `None` if the last
    /// sample is outside (never locked) or there are no samples.
    pub lock_time: Option<f64>,
    /// The crossing time of `b` of the first phase sample that is within tolerance and
    /// after which every sample stays within it (an upper bound of the lock time).
    pub lock_sample_time: Option<f64>,
    /// The crossing time of `b` of the last phase sample outside the tolerance (a lower
    /// bound of the lock time); `None` if every sample is within tolerance.
    pub last_out_time: Option<f64>,
}

/// Phase lag of `b` behind `a` from the full-rate traces: crossings of both, the steady
/// period of `a`, `metrics::phase_series`; the lock time is when the phase came within
/// `tol_deg` of its final value for good (see [`Lock::lock_time`]).
pub fn lock(sim: &Sim, a: usize, b: usize, steady_from: f64, tol_deg: f64) -> Lock {
    let ia = trace_info(sim, a, steady_from);
    let ib = trace_info(sim, b, steady_from);
    let period = 1.0 / ia.freq;
    let ser = metrics::phase_series(&ia.cross, &ib.cross, period);
    let final_deg = metrics::circular_mean_deg(ser.iter().filter(|p| p.0 >= steady_from).map(|p| p.1)).unwrap_or(f64::NAN);
    let steady_spread_deg = ser.iter().filter(|p| p.0 >= steady_from).map(|p| angle_dist(p.1, final_deg)).fold(0.0, f64::max);
    let dev: Vec<(f64, f64)> = ser.iter().map(|&(t, ph)| (t, angle_dist(ph, final_deg))).collect();
    // Index of the first sample of the final run of in-tolerance samples.
    let mut first_in = dev.len();
    while first_in > 0 && dev[first_in - 1].1 <= tol_deg {
        first_in -= 1;
    }
    let (lock_time, lock_sample_time, last_out_time) = if final_deg.is_nan() || first_in == dev.len() {
        (None, None, dev.last().map(|d| d.0))
    } else if first_in == 0 {
        (Some(dev[0].0), Some(dev[0].0), None)
    } else {
        let (t0, d0) = dev[first_in - 1];
        let (t1, d1) = dev[first_in];
        let u = (d0 - tol_deg) / (d0 - d1);
        (Some(t0 + u * (t1 - t0)), Some(t1), Some(t0))
    };
    Lock { final_deg, steady_spread_deg, lock_time, lock_sample_time, last_out_time }
}

/// SplitMix64: a tiny deterministic PRNG.
pub struct Rng(u64);

impl Rng {
    pub fn new(seed: u64) -> Rng {
        Rng(seed)
    }
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
    /// Uniform in [0, 1).
    pub fn unit(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }
    /// Uniform in [lo, hi).
    pub fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.unit()
    }
    /// A random neuron state `x1, x2, v1, v2`, each in [0, 0.5).
    pub fn neuron_state(&mut self) -> [f64; 4] {
        [self.range(0.0, 0.5), self.range(0.0, 0.5), self.range(0.0, 0.5), self.range(0.0, 0.5)]
    }
}

/// The walker's usual guarantees on flat ground and gentle terrain: penetration under 2 mm,
/// no stance slip or backward travel beyond round-off, no stall.
pub fn assert_walks_clean(r: &cpgwalk::walker_run::WalkerRun, label: &str) {
    let m = &r.metrics;
    assert!(m.max_penetration_m < 0.002, "{label}: penetration {}", m.max_penetration_m);
    assert!(m.max_stance_slip_m < 1e-9, "{label}: slip {}", m.max_stance_slip_m);
    assert!(m.max_backward_travel_m_per_step < 1e-9, "{label}: backward {}", m.max_backward_travel_m_per_step);
    assert!(!m.stalled, "{label}: stalled");
}

/// The joints whose per-step change a live blend must keep small: hips, knees, shoulders,
/// elbows.
pub const JOINT_COLUMNS: [&str; 8] = ["hip_l", "hip_r", "knee_l", "knee_r", "shoulder_l", "shoulder_r", "elbow_l", "elbow_r"];

/// The largest change of any of the columns `names` (of `cols`) from row `i` to row `i + 1`,
/// over `i` in `steps`.
pub fn largest_joint_step(cols: &[String], rows: &[Vec<f64>], steps: std::ops::Range<usize>, names: &[&str]) -> f64 {
    let idx: Vec<usize> = names.iter().map(|n| cols.iter().position(|c| c == n).unwrap_or_else(|| panic!("no column {n}"))).collect();
    steps.map(|i| idx.iter().map(|&j| (rows[i + 1][j] - rows[i][j]).abs()).fold(0.0, f64::max)).fold(0.0, f64::max)
}

/// Every scenario file shipped under scenarios/paper, terrain and styles, sorted within each
/// folder, as (`folder/file.toml`, text).
pub fn shipped_scenarios() -> Vec<(String, String)> {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../scenarios");
    let mut out = Vec::new();
    for dir in ["paper", "terrain", "styles"] {
        let mut files: Vec<_> = std::fs::read_dir(root.join(dir)).unwrap().map(|e| e.unwrap().path()).collect();
        files.sort();
        for f in files {
            let text = std::fs::read_to_string(&f).unwrap();
            out.push((format!("{dir}/{}", f.file_name().unwrap().to_string_lossy()), text));
        }
    }
    out
}

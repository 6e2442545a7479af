//! The three fuzz targets of issue 16. Each takes the fuzzer's bytes and panics only on a real
//! defect: a panic inside cpgwalk, a NaN or infinity in an output of a run that did not report
//! a fault, or two runs of the same scenario that differ.

use arbitrary::{Arbitrary, Unstructured};
use cpgwalk::{Compiled, Sim};

/// Scenario bytes → checked text → spec → compiled model. Errors are fine; panics are not,
/// and every error must name a line or a key.
pub fn parse_compile(data: &[u8]) {
    let Ok(text) = cpgwalk::scenario_text(data) else { return };
    // A text over 256 KiB is parsed in pieces: on any text the pieces give the whole parse's
    // spec, or an error where it errs, or give up (None). Debug text: NaN != NaN.
    match (cpgwalk::parse_toml_whole(text), cpgwalk::parse_toml_in_pieces(text)) {
        (Ok(w), Ok(Some(p))) => assert_eq!(format!("{w:?}"), format!("{p:?}"), "pieces differ from the whole parse"),
        (Err(w), Ok(Some(_))) => panic!("the pieces accept a text the whole parse refuses: {w}"),
        (Ok(_), Err(p)) => panic!("the pieces refuse a text the whole parse accepts: {p}"),
        _ => {}
    }
    if let Err(e) = cpgwalk::compile_scenario_toml(text) {
        let msg = e.to_string();
        assert!(!msg.is_empty());
        assert!(!msg.contains("__toml_private"), "{msg}");
    }
}

/// The longest run the short-run target simulates, steps.
const SHORT_RUN_STEPS: u64 = 4000;

/// A scenario that compiles is run (when short) twice: outputs finite unless the run reports a
/// fault, and identical both times.
pub fn short_run(data: &[u8]) {
    let Ok(text) = cpgwalk::scenario_text(data) else { return };
    let Ok((_spec, compiled)) = cpgwalk::compile_scenario_toml(text) else { return };
    if compiled.net().n_steps > SHORT_RUN_STEPS {
        return;
    }
    match &compiled {
        Compiled::Network(m) => {
            let a = cpgwalk::run(m, |_, _| {});
            let b = cpgwalk::run(m, |_, _| {});
            if let (Ok(a), Ok(b)) = (&a, &b) {
                assert!(a.data.iter().all(|v| v.is_finite()), "non-finite value in a run without a fault");
                assert!(same_bits(&a.data, &b.data), "two runs differ");
                let metrics = cpgwalk::metrics::compute(m, a);
                assert_eq!(metrics, cpgwalk::metrics::compute(m, b));
            }
            assert_eq!(a.is_ok(), b.is_ok());
        }
        Compiled::Walker(w) => {
            let a = cpgwalk::walker_run::run_walker(w, |_, _| {});
            let b = cpgwalk::walker_run::run_walker(w, |_, _| {});
            if let (Ok(a), Ok(b)) = (&a, &b) {
                assert!(a.data.iter().all(|v| v.is_finite()), "non-finite value in a walk without a fault");
                assert!(same_bits(&a.data, &b.data), "two walks differ");
            }
            assert_eq!(a.is_ok(), b.is_ok());
        }
    }
}

fn same_bits(a: &[f64], b: &[f64]) -> bool {
    a.len() == b.len() && a.iter().zip(b).all(|(x, y)| x.to_bits() == y.to_bits())
}

/// The scenarios a live session starts from (the seed corpus's two kinds).
const LIVE_SCENARIOS: [&str; 3] = [
    "duration = 10.0\n[walker]\n",
    "duration = 10.0\n[walker]\ncontrol = \"auto\"\n",
    "duration = 10.0\n[[oscillator]]\nname = \"a\"\n[[oscillator]]\nname = \"b\"\n[[coupling]]\nfrom = \"a\"\nto = \"b\"\nw = -1.0\nsymmetric = true\n",
];

/// One call of the live API.
#[derive(Arbitrary, Debug)]
enum Op {
    Step(u8),
    Set { target: u8, param: u8, value: Num },
    Push { target: u8, value: Num, duration: Num },
    Terrain { kind: u8, a: Num, b: Num, c: u8 },
    Control(u8),
    Gait { key: u8, value: Num },
    Reset,
}

/// A number: often a plausible one, sometimes anything (NaN, infinities, huge, negative).
#[derive(Arbitrary, Debug)]
enum Num {
    Small(u8),
    Any(f64),
}

impl Num {
    fn get(&self) -> f64 {
        match *self {
            Num::Small(v) => v as f64 / 32.0,
            Num::Any(v) => v,
        }
    }
}

const TARGETS: [&str; 9] = ["*", "a", "b", "LH", "RS", "hips", "shoulders", "LH,RH", "zz"];
const PARAMS: [&str; 9] = ["c", "k", "b", "M", "T1", "T2", "B", "W", "q"];
const GAIT: [&str; 5] = ["kf", "offset_window", "preroll", "lift", "nothing"];

/// Random sequences of set, push, terrain and control changes on a live session: no panic, and
/// no NaN in a row while the session reports no fault.
pub fn live(data: &[u8]) {
    let mut u = Unstructured::new(data);
    let Ok(which) = u.int_in_range(0..=LIVE_SCENARIOS.len() - 1) else { return };
    let mut sim = Sim::from_toml(LIVE_SCENARIOS[which]).expect("the live seeds are valid");
    let mut row = Vec::with_capacity(sim.columns().len());
    for _ in 0..64 {
        let Ok(op) = Op::arbitrary(&mut u) else { break };
        apply(&mut sim, &op);
        sim.row(&mut row);
        if !sim.faulted() {
            assert!(row.iter().all(|v| v.is_finite()), "non-finite row without a fault after {op:?}");
        }
    }
}

fn apply(sim: &mut Sim, op: &Op) {
    let pick = |list: &[&'static str], i: u8| list[i as usize % list.len()];
    let _ = match op {
        Op::Step(n) => {
            sim.step(*n as u64 * 4);
            Ok(())
        }
        Op::Set { target, param, value } => sim.set(pick(&TARGETS, *target), pick(&PARAMS, *param), value.get()),
        Op::Push { target, value, duration } => sim.push(pick(&TARGETS, *target), value.get(), duration.get()),
        Op::Terrain { kind, a, b, c } => sim.set_terrain_toml(&terrain(*kind, a.get(), b.get(), *c)),
        Op::Control(c) => sim.set_control(pick(&["manual", "auto", "cruise"], *c)),
        Op::Gait { key, value } => sim.set_gait(pick(&GAIT, *key), value.get()),
        Op::Reset => {
            sim.reset();
            Ok(())
        }
    };
}

/// A `[terrain]` table of one of a few shapes, with fuzzed numbers (TOML cannot write NaN
/// as `NaN`, so non-finite numbers become `nan`/`inf`).
fn terrain(kind: u8, a: f64, b: f64, c: u8) -> String {
    let f = |v: f64| if v.is_nan() { "nan".to_string() } else if v.is_infinite() { if v > 0.0 { "inf".into() } else { "-inf".into() } } else { format!("{v:?}") };
    match kind % 5 {
        0 => format!("[terrain]\ncourse = [{{ flat = {} }}, {{ slope = {}, length = {} }}]\n", f(a), f(b), f(a)),
        1 => format!("[terrain]\ncourse = [{{ flat = 1.0 }}, {{ stairs = {c}, rise = {}, run = {} }}]\n", f(a), f(b)),
        2 => format!("[terrain]\ncourse = [{{ profile = [[0.0, 0.0], [{}, {}], [{}, 0.0]] }}]\n", f(a), f(b), f(a + 1.0)),
        3 => format!("[terrain.left]\ncourse = [{{ flat = {} }}]\n[terrain.right]\ncourse = [{{ slope = {}, length = 2.0 }}]\n", f(a), f(b)),
        _ => format!("[terrain]\ncourse = [{{ rough = {}, length = {}, seed = {c} }}]\n", f(a), f(b)),
    }
}

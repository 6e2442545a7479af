//! The run's last line of defence (ARCHITECTURE, "Errors"): a state that becomes non-finite
//! or runs away (beyond 1e12) sets the state's fault, and `run` / `run_walker` return
//! `RunError::NonFinite` naming the time, the PG and the variable, with no rows. No valid
//! scenario is known to get there (compile's checks exist to prevent it), so these tests
//! corrupt a compiled model through its public fields, after validation.

// `RunError` has one variant today; the `let … else` keeps these tests compiling (and failing
// clearly) if it gains others.
#![allow(irrefutable_let_patterns)]

use cpgwalk::walker_run::run_walker;
use cpgwalk::{Compiled, RunError};

const TWO: &str = "duration = 1.0\n[[oscillator]]\nname = \"a\"\n[[oscillator]]\nname = \"b\"\n[[coupling]]\nfrom = \"a\"\nto = \"b\"\nw = -1.0\nsymmetric = true\n";

#[test]
fn a_runaway_network_is_a_run_error_naming_when_and_where() {
    let (_s, mut model) = cpgwalk::compile_toml(TWO).unwrap();
    // A drive of 1e15 on PG b: x1 of b passes 1e12 within the first steps.
    model.pgs[1].params.pg.c = 1e15;
    let e = cpgwalk::run(&model, |_, _| {}).unwrap_err();
    let RunError::NonFinite { t, pg, var } = &e else { panic!("{e:?}") };
    assert_eq!(pg, "b");
    assert!(var.starts_with('x'), "{var}");
    assert!(*t > 0.0 && *t < 0.01, "t = {t}");
    let msg = e.to_string();
    assert!(msg.contains("diverged") && msg.contains("oscillator 'b'") && msg.contains("nothing was written"), "{msg}");
}

#[test]
fn a_nan_in_the_state_is_a_run_error_at_the_first_step() {
    let (_s, mut model) = cpgwalk::compile_toml(TWO).unwrap();
    model.pgs[0].init[4] = f64::NAN; // theta of a
    let e = cpgwalk::run(&model, |_, _| {}).unwrap_err();
    let RunError::NonFinite { t, pg, .. } = &e else { panic!("{e:?}") };
    assert_eq!(pg, "a");
    assert!(*t <= model.dt + 1e-12, "found only at t = {t}");
    // The uncorrupted model runs.
    let (_s, good) = cpgwalk::compile_toml(TWO).unwrap();
    assert!(cpgwalk::run(&good, |_, _| {}).is_ok());
}

#[test]
fn a_runaway_walker_is_a_run_error() {
    let (_s, c) = cpgwalk::compile_scenario_toml("duration = 2.0\n[walker]\n").unwrap();
    let Compiled::Walker(mut m) = c else { panic!("not a walker") };
    let rh = m.net.pg_index("RH").unwrap();
    m.net.pgs[rh].params.pg.c = 1e15;
    let e = run_walker(&m, |_, _| {}).unwrap_err();
    let msg = e.to_string();
    assert!(msg.contains("diverged"), "{msg}");
    let RunError::NonFinite { pg, .. } = &e else { panic!("{e:?}") };
    assert!(pg == "RH" || pg == "body", "{pg}");
}

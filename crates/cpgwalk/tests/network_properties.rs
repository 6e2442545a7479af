//! Phase locking of coupled PGs (model-notes §4–5): pairs, the 4-PG biped network, a ring
//! of three, and quadruped trot and walk networks, each from random initial states.
//!
//! Phases are measured here from the full-rate θ_out traces (`metrics::crossings` and
//! `metrics::phase_series`, see `common::lock`) and cross-checked against
//! `metrics::compute`. Each run is 10 s, RK4, dt = 1 ms; the final phase is the circular
//! mean over 5–10 s. The lock time is when the phase came within 5° of its final value for
//! good, interpolated between the phase samples (one per cycle, at the upward crossings);
//! the bracketing sample times are printed too.

mod common;

use common::*;
use cpgwalk::metrics::wrap180;

const DURATION: f64 = 10.0;
const STEADY_FROM: f64 = 5.0;
/// Required accuracy of a locked phase, degrees: how far the final lag (and the lag that
/// `metrics::compute` reports) may be from the expected one, and how far the phase samples
/// may wander over the steady part. About 10× the worst of the 10 random initial states
/// (measured, worst final / worst wander): pairs 0.0001° / 0.0006°, biped 0.019° / 0.067°,
/// trot 0.028° / 0.113°; ring 0.165° / 0.345° and walk 0.148° / 0.819°, whose phase samples
/// are quantised by the time step (the walk's 2.47 Hz rhythm moves 0.9° per step), get 6× and
/// 2.4× on the wander.
#[derive(Clone, Copy)]
struct Tol {
    final_deg: f64,
    spread_deg: f64,
}
const PAIR_TOL: Tol = Tol { final_deg: 0.01, spread_deg: 0.01 };
const BIPED_TOL: Tol = Tol { final_deg: 0.2, spread_deg: 0.7 };
const TROT_TOL: Tol = Tol { final_deg: 0.3, spread_deg: 1.2 };
const RING_TOL: Tol = Tol { final_deg: 1.0, spread_deg: 2.0 };
const WALK_TOL: Tol = Tol { final_deg: 1.5, spread_deg: 2.0 };
/// "Locked" means within this many degrees of the final phase.
const LOCK_TOL: f64 = 5.0;
/// Required lock time, s.
const LOCK_WITHIN: f64 = 3.0;
/// Random initial states per network.
const N_INITS: usize = 10;

/// A network of PGs at the reference values with random neuron states (each of x1, x2, v1,
/// v2 uniform in [0, 0.5), different for every PG), run for 10 s.
fn network(names: &[&str], couplings: &[Coupling], rng: &mut Rng) -> Sim {
    let mut sc = Scenario::new(DURATION).steady_from(STEADY_FROM).couplings(couplings);
    for n in names {
        sc = sc.pg(Pg::new(n).init4(rng.neuron_state()));
    }
    sc.run()
}

/// Phase lag of `b` behind `a` reported by `metrics::compute`: from the coupling entry
/// `a -> b` if there is one, else the difference of the lags behind the first PG.
fn metrics_phase(sim: &Sim, a: usize, b: usize) -> Option<f64> {
    let (na, nb) = (&sim.model.pgs[a].name, &sim.model.pgs[b].name);
    if let Some(c) = sim.metrics.couplings.iter().find(|c| &c.from == na && &c.to == nb) {
        return c.phase_deg;
    }
    let o = &sim.metrics.oscillators;
    Some(cpgwalk::metrics::wrap360(o[b].phase_deg? - o[a].phase_deg?))
}

/// Runs `N_INITS` random initial states of a network and checks, for each `(a, b, accept)`,
/// that the lag of `b` behind `a` ends within `tol` of one of the accepted values and
/// locks within `LOCK_WITHIN` s. Returns the measured final lags per init.
fn check_network(label: &str, names: &[&str], couplings: &[Coupling], pairs: &[(&str, &str, &[f64])], seed: u64, tol: Tol) -> Vec<Vec<f64>> {
    let mut rng = Rng::new(seed);
    let mut all = Vec::new();
    let mut failures = Vec::new();
    let (mut worst_final, mut worst_spread) = (0.0f64, 0.0f64);
    for init in 0..N_INITS {
        let sim = network(names, couplings, &mut rng);
        let f = sim.metrics.oscillators[0].frequency_hz;
        let mut finals = Vec::new();
        for &(na, nb, accept) in pairs {
            let (a, b) = (sim.idx(na), sim.idx(nb));
            let l = lock(&sim, a, b, STEADY_FROM, LOCK_TOL);
            let m = metrics_phase(&sim, a, b);
            eprintln!(
                "{label} init {init}: {na}->{nb} lag {:.3} deg (wrap180 {:+.3}; metrics {:?}), steady spread {:.3} deg, lock {:?} s (last sample off {:?} s, first sample on {:?} s), f = {:?} Hz",
                l.final_deg,
                wrap180(l.final_deg),
                m.map(|p| (p * 1000.0).round() / 1000.0),
                l.steady_spread_deg,
                l.lock_time.map(|t| (t * 1000.0).round() / 1000.0),
                l.last_out_time.map(|t| (t * 1000.0).round() / 1000.0),
                l.lock_sample_time.map(|t| (t * 1000.0).round() / 1000.0),
                f
            );
            let off = |p: f64| accept.iter().map(|&v| angle_dist(p, v)).fold(f64::INFINITY, f64::min);
            let near = |p: f64| off(p) <= tol.final_deg;
            worst_final = worst_final.max(off(l.final_deg));
            worst_spread = worst_spread.max(l.steady_spread_deg);
            if !near(l.final_deg) {
                failures.push(format!("init {init}: {na}->{nb} lag {} deg, expected one of {accept:?} ± {}", l.final_deg, tol.final_deg));
            }
            if l.steady_spread_deg > tol.spread_deg {
                failures.push(format!("init {init}: {na}->{nb} phase wanders by {} deg over the steady part", l.steady_spread_deg));
            }
            match m {
                Some(p) if near(p) => {}
                other => failures.push(format!("init {init}: {na}->{nb} metrics::compute phase {other:?}, expected one of {accept:?} ± {}", tol.final_deg)),
            }
            match l.lock_time {
                Some(t) if t < LOCK_WITHIN => {}
                other => failures.push(format!("init {init}: {na}->{nb} locked (within {LOCK_TOL} deg) at {other:?} s, required < {LOCK_WITHIN} s")),
            }
            finals.push(l.final_deg);
        }
        all.push(finals);
    }
    eprintln!("{label}: worst final lag off by {worst_final:.4} deg, worst steady spread {worst_spread:.4} deg (tolerances {} / {} deg)", tol.final_deg, tol.spread_deg);
    assert!(failures.is_empty(), "{label}:\n{}", failures.join("\n"));
    all
}

#[test]
fn two_pgs_inhibitory_lock_in_antiphase() {
    check_network("pair w=-1", &["a", "b"], &[coupling("a", "b", -1.0, true)], &[("a", "b", &[180.0])], 101, PAIR_TOL);
}

#[test]
fn two_pgs_excitatory_lock_in_phase() {
    check_network("pair w=+1", &["a", "b"], &[coupling("a", "b", 1.0, true)], &[("a", "b", &[0.0])], 102, PAIR_TOL);
}

/// The biped network of model-notes §5.
pub fn biped_couplings() -> Vec<Coupling> {
    vec![coupling("LH", "RH", -1.0, true), coupling("LS", "RS", -1.0, true), coupling("LH", "LS", -1.0, true), coupling("RH", "RS", -1.0, true)]
}

#[test]
fn biped_network_left_right_antiphase_diagonals_in_phase() {
    check_network(
        "biped",
        &["LH", "RH", "LS", "RS"],
        &biped_couplings(),
        &[("LH", "RH", &[180.0]), ("LH", "LS", &[180.0]), ("LH", "RS", &[0.0]), ("RH", "LS", &[0.0])],
        103,
        BIPED_TOL,
    );
}

/// Three PGs in a symmetric inhibitory ring (a–b, b–c, c–a, w = −1, both directions).
/// Either rotation sense occurs (a → b → c or a → c → b), depending on the initial state;
/// both are evenly spaced. (The unidirectional ring a→b→c→a is also evenly spaced, but it is
/// bistable with two different frequencies, 1.80 and 0.97 Hz, and locks more slowly.)
#[test]
fn ring_of_three_evenly_spaced() {
    let cs = [coupling("a", "b", -1.0, true), coupling("b", "c", -1.0, true), coupling("c", "a", -1.0, true)];
    let finals = check_network("ring3 symmetric", &["a", "b", "c"], &cs, &[("a", "b", &[120.0, 240.0]), ("a", "c", &[120.0, 240.0]), ("b", "c", &[120.0, 240.0])], 104, RING_TOL);
    for f in finals {
        // b and c take different slots: one at 120°, the other at 240°.
        assert!(angle_dist(f[0] + f[1], 360.0) <= 2.0 * RING_TOL.final_deg, "b and c not evenly spaced: {f:?}");
    }
}

/// Quadruped trot: left/right pairs and ipsilateral pairs all inhibitory (the biped topology
/// with fore legs in place of the shoulders).
pub fn trot_couplings() -> Vec<Coupling> {
    vec![coupling("LF", "RF", -1.0, true), coupling("LH", "RH", -1.0, true), coupling("LF", "LH", -1.0, true), coupling("RF", "RH", -1.0, true)]
}

#[test]
fn quadruped_trot() {
    check_network(
        "trot",
        &["LF", "RF", "LH", "RH"],
        &trot_couplings(),
        &[("LF", "RF", &[180.0]), ("LF", "RH", &[0.0]), ("LF", "LH", &[180.0]), ("RF", "LH", &[0.0])],
        105,
        TROT_TOL,
    );
}

/// Quadruped walk LH → LF → RH → RF (lags behind LH 0°, 90°, 180°, 270°): left/right pairs
/// inhibitory both ways, plus a one-way inhibitory ring that runs *against* the stepping
/// sequence (LF→LH, RH→LF, RF→RH, LH→RF), all with w = −2. (With w = −1 the same network
/// falls, from about 2 % of random initial states, into a slow 0.86 Hz mode stepping the
/// other way round.)
pub fn walk_couplings() -> Vec<Coupling> {
    let w = -2.0;
    vec![
        coupling("LH", "RH", w, true),
        coupling("LF", "RF", w, true),
        coupling("LF", "LH", w, false),
        coupling("RH", "LF", w, false),
        coupling("RF", "RH", w, false),
        coupling("LH", "RF", w, false),
    ]
}

#[test]
fn quadruped_walk_quarter_cycle_sequence() {
    check_network(
        "walk",
        &["LH", "LF", "RH", "RF"],
        &walk_couplings(),
        &[("LH", "LF", &[90.0]), ("LH", "RH", &[180.0]), ("LH", "RF", &[270.0]), ("LF", "RF", &[180.0])],
        106,
        WALK_TOL,
    );
}

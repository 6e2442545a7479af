//! `cpgwalk check`: validation and an analytic summary, without running.

use crate::{load, Failure};
use cpgwalk::analysis;
use std::path::Path;

pub fn check(scenario: &Path) -> Result<(), Failure> {
    let (_spec, compiled) = load(scenario)?;
    let m = compiled.net();
    let rows = m.n_steps / m.sample_every + 1;
    outln!("{}: {}", scenario.display(), if m.name.is_empty() { "(unnamed)" } else { &m.name });
    outln!("  duration {} s, dt {} s, {}, {} steps, {} rows at {} Hz", m.duration, m.dt, m.integrator.key(), m.n_steps, rows, 1.0 / (m.dt * m.sample_every as f64));
    outln!("oscillators ({}):", m.pgs.len());
    for (i, pg) in m.pgs.iter().enumerate() {
        match pg.kind {
            cpgwalk::oscillator::Kind::Matsuoka => matsuoka_summary(pg),
            cpgwalk::oscillator::Kind::Hopf(h) => hopf_summary(pg, &h),
        }
        let margin = analysis::pg_step_margin(m.integrator, pg, &pg.params, m.input_weight(i), m.dt);
        outln!("    time step: stability margin {margin:.1} (dt could be {margin:.1}x larger before {} goes unstable)", m.integrator.key());
    }
    if !m.links.is_empty() {
        outln!("couplings ({} directed links):", m.links.len());
        for l in &m.links {
            let kind = if l.w < 0.0 { "inhibitory" } else if l.w > 0.0 { "excitatory" } else { "zero" };
            outln!("  {} -> {}: w = {} ({kind})", m.pgs[l.from].name, m.pgs[l.to].name, l.w);
        }
    }
    for d in &m.disturbances {
        outln!("disturbance[{}]: {} += {} rad on f during [{}, {}) s", d.source, m.pgs[d.pg].name, d.value, d.start, d.end);
    }
    for s in &m.schedule {
        let ramp = if s.ramp_steps == 0 { "step".to_string() } else { format!("ramp over {} s", s.ramp_steps as f64 * m.dt) };
        outln!("schedule[{}]: at {} s set {}.{} = {} ({ramp})", s.source, m.time(s.at_step), m.pgs[s.pg].name, s.param.key(), s.value);
    }
    if let cpgwalk::Compiled::Walker(w) = &compiled {
        let control = match w.control {
            cpgwalk::walker::Control::Manual => "manual",
            cpgwalk::walker::Control::Auto(_) => "auto (terrain-adaptive c, k, b)",
        };
        outln!("walker: control {control}, first stance {}, terrain to x = {:.2} m (left) / {:.2} m (right)", cpgwalk::walker::FOOT_NAMES[w.first_stance], w.terrain.left.end_x(), w.terrain.right.end_x());
    }
    outln!("steady part for metrics from {} s", m.steady_from);
    outln!("OK");
    Ok(())
}

/// The parameters of a Matsuoka PG, its oscillation condition and frequency estimate.
fn matsuoka_summary(pg: &cpgwalk::model::PgModel) {
    let (p, j) = (pg.params.pg, pg.params.joint);
    outln!(
        "  {}: T1={} T2={} B={} W={} c={} | joint M={} k={} b={} | feedback {}",
        pg.name,
        p.t1,
        p.t2,
        p.b_adapt,
        p.w_mutual,
        p.c,
        j.m,
        j.k,
        j.b,
        if pg.feedback { "on" } else { "off" }
    );
    let lo = 1.0 + p.t1 / p.t2;
    let hi = 1.0 + p.b_adapt;
    let holds = analysis::oscillation_condition(&p);
    let verdict = match (holds, pg.feedback) {
        (true, _) => "holds: the PG oscillates on its own".to_string(),
        (false, false) => "does not hold: no sustained oscillation expected (feedback is off)".to_string(),
        (false, true) => "does not hold for the PG alone; with the joint feedback it may still oscillate (run it to see)".to_string(),
    };
    outln!("    Matsuoka condition {lo:.3} < W = {} < {hi:.3}: {verdict}", p.w_mutual);
    match analysis::matsuoka_frequency_hz(&p) {
        Some(f) => outln!("    predicted free frequency {f:.3} Hz (Matsuoka's estimate, without feedback; about 17 % high at the reference values)"),
        None => outln!("    predicted free frequency: undefined for these values"),
    }
    if p.c <= 0.0 {
        outln!("    c = 0: no excitation, the PG stays at rest");
    }
}

/// The parameters of a Hopf PG and its limit cycle.
fn hopf_summary(pg: &cpgwalk::model::PgModel, h: &cpgwalk::hopf::HopfParams) {
    let (c, j) = (pg.params.pg.c, pg.params.joint);
    outln!(
        "  {}: hopf, amplitude c={} frequency={} Hz rate={} | joint M={} k={} b={} | feedback {}",
        pg.name,
        c,
        h.frequency,
        h.rate,
        j.m,
        j.k,
        j.b,
        if pg.feedback { "on" } else { "off" }
    );
    outln!("    limit cycle (without inputs): theta_out = {c}·cos(2π·{} Hz·t + φ), reached at rate {:.3}/s", h.frequency, 2.0 * h.rate * c * c);
}

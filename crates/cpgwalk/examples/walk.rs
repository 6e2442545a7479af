//! Runs a walker scenario and prints its gait metrics (a development aid).
fn main() {
    let path = std::env::args().nth(1).expect("scenario path");
    let text = std::fs::read_to_string(&path).expect("readable scenario");
    let (_s, c) = cpgwalk::compile_scenario_toml(&text).unwrap_or_else(|e| {
        eprintln!("{e}");
        std::process::exit(2)
    });
    let cpgwalk::Compiled::Walker(m) = c else { panic!("not a walker scenario") };
    let r = cpgwalk::walker_run::run_walker(&m, |_, _| {}).unwrap_or_else(|e| {
        eprintln!("{e}");
        std::process::exit(1)
    });
    if let Ok(path) = std::env::var("CPGWALK_DUMP") {
        let mut out = r.columns.join(",") + "\n";
        for row in r.data.chunks_exact(r.columns.len()) {
            out += &row.iter().map(|v| format!("{v:.4}")).collect::<Vec<_>>().join(",");
            out += "\n";
        }
        std::fs::write(path, out).unwrap();
    }
    let mut mm = r.metrics.clone();
    let steps = std::mem::take(&mut mm.steps);
    for s in steps.iter().take(40) {
        println!("  td t={:.3} {} x={:.3} y={:.3}", s.t, s.foot, s.x, s.y);
    }
    println!("steps {} steady {} len {:?} cv {:?} cad {:?} speed {:.3} dist {:.3} gain {:.3} pen {:.4} slip {:.2e} back {:.4} risers {} held {} stalled {}",
        steps.len(), mm.steady_steps, mm.step_length_m, mm.step_length_cv, mm.cadence_spm, mm.speed_mps, mm.distance_m, mm.height_gain_m, mm.max_penetration_m, mm.max_stance_slip_m, mm.max_backward_travel_m_per_step, mm.riser_hits, mm.held_steps, mm.stalled);
}
// (debug) CSV dump when CPGWALK_DUMP is set
#[allow(dead_code)]
fn dump() {}

//! `make eval-auto`: the learned and the hand-rules presets of the terrain-adaptive controller
//! on held-out random courses (seeds never used in training), as a Markdown table, and how
//! many of the style presets' slope and stair checks each passes (`style_courses.rs`, the
//! checks of `every_preset_walks_slopes_and_stairs_under_auto`), with the pose bounds'
//! excess (`cpgwalk::pose_bounds`): how many courses lift the swing toe over 0.25 m, and the
//! stance knee's excess over its terrain's bound.
//!
//! `eval_auto [--first SEED] [--count N]` (default: 200 courses from `HELD_OUT_SEEDS`).

use cpgwalk_tune::courses::{self, CourseResult, HELD_OUT_SEEDS};
use cpgwalk_tune::style_courses;
use std::process::ExitCode;

fn row(name: &str, r: &[CourseResult]) -> String {
    let clean = r.iter().filter(|c| c.clean).count();
    let riser = r.iter().filter(|c| !c.clean && c.riser_hits > 0.0).count();
    let stall = r.iter().filter(|c| !c.clean && c.riser_hits == 0.0 && c.stalled).count();
    let other = r.len() - clean - riser - stall;
    let toe_over = r.iter().filter(|c| c.toe_over_m > 0.0).count();
    let knee = r.iter().map(|c| c.knee_over_deg).sum::<f64>() / r.len() as f64;
    let toe = r.iter().map(|c| c.toe_over_m).fold(0.0, f64::max);
    format!("| {name} | {clean} / {} ({:.1} %) | {riser} | {stall} | {other} | {toe_over} (worst {:.3} m) | {knee:.1}° |", r.len(), 100.0 * clean as f64 / r.len() as f64, toe)
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let get = |flag: &str, d: u64| args.iter().position(|a| a == flag).and_then(|i| args.get(i + 1)).map_or(Ok(d), |v| v.parse::<u64>().map_err(|_| format!("{flag} = {v:?}: must be a whole number")));
    let (first, count) = match (get("--first", HELD_OUT_SEEDS), get("--count", 200)) {
        (Ok(f), Ok(c)) if c > 0 => (f, c as usize),
        (Err(e), _) | (_, Err(e)) => {
            eprintln!("error: {e}");
            return ExitCode::from(2);
        }
        _ => {
            eprintln!("error: --count = 0: must be at least 1");
            return ExitCode::from(2);
        }
    };
    let (mut rows, mut styles) = (Vec::new(), Vec::new());
    for (name, auto) in [("hand rules (`preset = \"rules\"`, default)", "preset = \"rules\""), ("learned (`preset = \"learned\"`)", "preset = \"learned\"")] {
        let r = courses::walk(first, count, auto).expect("courses run");
        let failed: Vec<String> = r.iter().filter(|c| !c.clean).map(|c| c.seed.to_string()).collect();
        eprintln!("{name}: not clean: {}", failed.join(" "));
        rows.push(row(name, &r));
        let st = style_courses::walk(auto);
        let failed: Vec<String> = st.iter().filter(|s| !s.pass).map(|s| format!("{} ({:+.3} m, {} riser hits)", s.label, s.gain, s.riser_hits)).collect();
        eprintln!("{name}: style checks failed: {}", failed.join(", "));
        styles.push(format!("| {name} | {} / {} |", st.iter().filter(|s| s.pass).count(), st.len()));
    }
    println!("courses: seeds {first}..={}\n\n| controller | clean end to end | riser hit | stalled | other | swing toe over 0.25 m | stance knee over its bound (mean of the courses' worst) |\n|---|---|---|---|---|---|---|", first + count as u64 - 1);
    for r in rows {
        println!("{r}");
    }
    println!("\nstyle presets on 5 deg up and down and the paper's stairs up and down (12 s each)\n\n| controller | checks passed |\n|---|---|");
    for s in styles {
        println!("{s}");
    }
    ExitCode::SUCCESS
}

//! The style presets on the slopes and stairs of `every_preset_walks_slopes_and_stairs_under_auto`
//! under a preset of the terrain-adaptive controller: one line per style and course (clean,
//! riser hits, height gain, pass), and how many pass.
//!
//! `style_auto [--preset rules|learned] [--set "KEY = V"]...` (default: the learned preset;
//! each `--set` is a `[walker.auto]` line over it).

use cpgwalk_tune::style_courses;
use std::process::ExitCode;

fn main() -> ExitCode {
    let mut auto = String::new();
    let mut preset = "learned".to_string();
    let mut it = std::env::args().skip(1);
    while let Some(flag) = it.next() {
        match (flag.as_str(), it.next()) {
            ("--preset", Some(v)) => preset = v,
            ("--set", Some(v)) => auto += &format!("{v}\n"),
            _ => {
                eprintln!("error: {flag}: expected --preset rules|learned or --set \"KEY = V\"");
                return ExitCode::from(2);
            }
        }
    }
    let auto = format!("preset = \"{preset}\"\n{auto}");
    let r = style_courses::walk(&auto);
    for s in &r {
        println!("{:<28} {} riser hits {} gain {:+.3}", s.label, if s.pass { "pass" } else { "FAIL" }, s.riser_hits, s.gain);
    }
    println!("{} / {} pass", r.iter().filter(|s| s.pass).count(), r.len());
    ExitCode::SUCCESS
}

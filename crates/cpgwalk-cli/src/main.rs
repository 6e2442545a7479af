//! `cpgwalk`: run and check pattern-generator scenarios.
//!
//! Exit codes: 0 success, 2 bad input (nothing written), 1 internal failure.

use clap::{Parser, Subcommand};
use std::path::{Path, PathBuf};
use std::process::ExitCode;

/// Prints a line on stdout. A closed pipe (`cpgwalk check s.toml | head -1`) ends the program
/// quietly, with success, instead of panicking as `println!` does.
macro_rules! outln {
    ($($arg:tt)*) => { $crate::emit(&format!("{}\n", format_args!($($arg)*))) };
}

/// Writes `text` on stdout; see [`outln`].
pub(crate) fn emit(text: &str) {
    use std::io::Write;
    let mut out = std::io::stdout().lock();
    match out.write_all(text.as_bytes()).and_then(|_| out.flush()) {
        Ok(()) => {}
        Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => std::process::exit(0),
        Err(e) => {
            eprintln!("error: cannot write to stdout: {e}");
            std::process::exit(1);
        }
    }
}

mod anim;
mod bench;
mod check;
mod fault_hook;
mod progress;
mod run;
mod tune;

/// Real-time gait generation with neural-oscillator pattern generators.
#[derive(Parser)]
#[command(name = "cpgwalk", version, about)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Run a scenario and write trajectory.csv, metrics.json and waveforms.svg into DIR.
    Run {
        /// Scenario file (TOML, see docs/scenario.md).
        scenario: PathBuf,
        /// Output directory (created if missing; files in it are replaced only on success).
        #[arg(long, short, value_name = "DIR")]
        out: PathBuf,
        /// Print nothing but errors.
        #[arg(long, short)]
        quiet: bool,
        /// Walker scenarios: time between the poses of strobe.svg, s.
        #[arg(long, default_value_t = 0.1, value_name = "S")]
        strobe_interval: f64,
        /// Walker scenarios: draw the arms in the strobe picture.
        #[arg(long)]
        arms: bool,
        /// Walker scenarios: also write strobe.png.
        #[arg(long)]
        png: bool,
        /// Walker scenarios: write the walk as BVH motion capture (Blender, MotionBuilder, …).
        #[arg(long, value_name = "FILE")]
        bvh: Option<PathBuf>,
        /// Walker scenarios: write the walk as binary glTF 2.0 (Blender, Unity, Godot, …).
        #[arg(long, value_name = "FILE")]
        glb: Option<PathBuf>,
        /// Walker scenarios: write an animated GIF of the walk.
        #[arg(long, value_name = "FILE")]
        gif: Option<PathBuf>,
        /// Frame rate of the BVH/glTF animation (24, 30, 60 or 120), resampled from the run.
        #[arg(long, default_value_t = 30, value_name = "N")]
        fps: u32,
        /// BVH/glTF: remove the forward travel from the Root bone (the character walks on the spot).
        #[arg(long)]
        in_place: bool,
        /// BVH/glTF/contacts: one steady gait cycle whose first and last frames are the same
        /// pose (a loop for game engines), instead of the whole run.
        #[arg(long = "loop")]
        looped: bool,
        /// Walker scenarios: write the BVH/glTF clip's foot contact intervals and gait phase
        /// per frame as JSON.
        #[arg(long, value_name = "FILE")]
        contacts: Option<PathBuf>,
        /// BVH/glTF: length unit factor (1 = metres, 100 = centimetres).
        #[arg(long, default_value_t = 1.0, value_name = "S")]
        scale: f64,
    },
    /// Tune scenario keys towards goals with CMA-ES and write the tuned scenario (see docs/tune.md).
    Tune {
        /// The base scenario file (TOML); the tuned file is it with the varied keys set.
        scenario: PathBuf,
        /// A key to vary and its range, KEY=LO:HI with KEY a dotted path (walker.c, walker.pg.LH.b,
        /// walker.gait.k_f); repeat for more keys.
        #[arg(long, value_name = "KEY=LO:HI", required = true)]
        vary: Vec<String>,
        /// A goal: clean, reach_end, speed_mps=V, cadence_spm=V, step_length_m=V, KEY=V, min:KEY,
        /// max:KEY (KEY a metric of metrics.json); repeat for more (their penalties add up).
        #[arg(long, value_name = "GOAL", required = true)]
        goal: Vec<String>,
        /// Most scenario runs to spend.
        #[arg(long, default_value_t = 200, value_name = "N")]
        budget: usize,
        /// Seed of the search (the result depends only on it, not on --threads).
        #[arg(long, default_value_t = 1, value_name = "S")]
        seed: u64,
        /// Where to write the tuned scenario.
        #[arg(long, short, value_name = "FILE")]
        out: PathBuf,
        /// Also write report.json, history.csv and convergence.svg into DIR.
        #[arg(long, value_name = "DIR")]
        report: Option<PathBuf>,
        /// Threads that run candidates (default: all cores).
        #[arg(long, value_name = "N")]
        threads: Option<usize>,
        /// Print nothing but errors.
        #[arg(long, short)]
        quiet: bool,
    },
    /// Measure walker steps per second: one thread, and a batch across all cores.
    Bench {
        /// Walker scenario (default: flat walking at the reference values).
        scenario: Option<PathBuf>,
        /// Number of independent walkers in the batch.
        #[arg(long, default_value_t = 64)]
        walkers: usize,
        /// Steps for the single walker (the batch splits as many steps among its walkers).
        #[arg(long, default_value_t = 2_000_000)]
        steps: u64,
    },
    /// Validate a scenario and print a summary (oscillation conditions, predicted frequency,
    /// time-step stability margin) without running it.
    Check {
        /// Scenario file (TOML).
        scenario: PathBuf,
    },
}

/// A failure with its exit code.
pub struct Failure {
    code: u8,
    message: String,
}

impl Failure {
    /// Bad input: exit code 2.
    pub fn input(message: impl Into<String>) -> Self {
        Failure { code: 2, message: message.into() }
    }
    /// Internal failure: exit code 1.
    pub fn internal(message: impl Into<String>) -> Self {
        Failure { code: 1, message: message.into() }
    }
}

/// Reads and compiles a scenario file of either kind; errors are bad input.
pub fn load(path: &Path) -> Result<(cpgwalk::Spec, cpgwalk::Compiled), Failure> {
    let text = load_text(path)?;
    cpgwalk::compile_scenario_toml(&text).map_err(|e| Failure::input(format!("{}: {e}", path.display())))
}

/// A scenario file's text, read through the input cap and checked as UTF-8.
pub fn load_text(path: &Path) -> Result<String, Failure> {
    let bytes = read_scenario(path)?;
    let text = cpgwalk::scenario_text(&bytes).map_err(|e| Failure::input(format!("{}: {e}", path.display())))?;
    Ok(text.to_string())
}

/// Reads at most [`cpgwalk::MAX_SCENARIO_BYTES`] + 1 bytes of a scenario: a larger file is
/// refused before anything is parsed, and so is an endless stream (a pipe that never ends, or
/// `/dev/zero`) once the cap is passed. Directories and block devices are refused up front.
fn read_scenario(path: &Path) -> Result<Vec<u8>, Failure> {
    use std::io::Read;
    let cannot = |e: &dyn std::fmt::Display| Failure::input(format!("cannot read scenario {}: {e}", path.display()));
    let meta = std::fs::metadata(path).map_err(|e| cannot(&e))?;
    let cap = cpgwalk::MAX_SCENARIO_BYTES;
    let too_big = |n: String| Failure::input(format!("{}: the scenario is {n} bytes; at most {cap} bytes ({} MiB) are accepted", path.display(), cap >> 20));
    if meta.is_dir() {
        return Err(cannot(&"it is a directory, not a file"));
    }
    if is_block_device(&meta) {
        return Err(cannot(&"it is a block device, not a file"));
    }
    if meta.is_file() && meta.len() > cap as u64 {
        return Err(too_big(meta.len().to_string()));
    }
    let file = std::fs::File::open(path).map_err(|e| cannot(&e))?;
    let mut bytes = Vec::new();
    file.take(cap as u64 + 1).read_to_end(&mut bytes).map_err(|e| cannot(&e))?;
    if bytes.len() > cap {
        return Err(too_big(format!("more than {cap}")));
    }
    Ok(bytes)
}

#[cfg(unix)]
fn is_block_device(meta: &std::fs::Metadata) -> bool {
    use std::os::unix::fs::FileTypeExt;
    meta.file_type().is_block_device()
}
#[cfg(not(unix))]
fn is_block_device(_meta: &std::fs::Metadata) -> bool {
    false
}

fn main() -> ExitCode {
    let cli = match Cli::try_parse() {
        Ok(c) => c,
        Err(e) => {
            let code = if e.use_stderr() { 2 } else { 0 };
            let _ = e.print();
            return ExitCode::from(code);
        }
    };
    let result = match cli.command {
        Command::Run { scenario, out, quiet, strobe_interval, arms, png, bvh, glb, gif, fps, in_place, looped, contacts, scale } => {
            let anim = anim::AnimOptions { bvh, glb, gif, contacts, looped, fps, in_place, scale };
            run::run(&scenario, &out, &run::Options { quiet, strobe: cpgwalk_export::strobe::StrobeOptions { interval: strobe_interval, arms, ..Default::default() }, png, anim })
        }
        Command::Check { scenario } => check::check(&scenario),
        Command::Tune { scenario, vary, goal, budget, seed, out, report, threads, quiet } => tune::tune(&scenario, &tune::Options { vary, goals: goal, budget, seed, out, report, threads, quiet }),
        Command::Bench { scenario, walkers, steps } => bench::bench(scenario.as_deref(), walkers, steps),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(f) => {
            eprintln!("error: {}", f.message);
            ExitCode::from(f.code)
        }
    }
}

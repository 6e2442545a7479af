//! The progress bar of `cpgwalk run`: one line on stderr naming the phase (simulation,
//! metrics, each file), with a bar where the phase counts (steps, GIF frames) and a spinner
//! where it does not. It appears only on a terminal, and only once the run has taken more than
//! a second (`CPGWALK_PROGRESS_AFTER` seconds), whichever phase is then running: a watcher
//! thread switches it on, so a long phase that reports nothing still shows.

use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use std::io::IsTerminal;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;
use std::time::Duration;

pub struct Progress {
    bar: ProgressBar,
    done: Arc<AtomicBool>,
}

impl Progress {
    pub fn new() -> Self {
        let bar = ProgressBar::with_draw_target(None, ProgressDrawTarget::hidden());
        let done = Arc::new(AtomicBool::new(false));
        let after = std::env::var("CPGWALK_PROGRESS_AFTER").ok().and_then(|v| v.parse::<f64>().ok()).filter(|v| v.is_finite() && (0.0..=1e6).contains(v)).unwrap_or(1.0);
        if std::io::stderr().is_terminal() {
            let (bar, done) = (bar.clone(), done.clone());
            std::thread::spawn(move || {
                std::thread::sleep(Duration::from_secs_f64(after));
                if !done.load(Ordering::SeqCst) {
                    bar.set_draw_target(ProgressDrawTarget::stderr());
                }
            });
        }
        Progress { bar, done }
    }

    /// Starts a phase: `total` units (`unit` names them) for a bar, `None` for a spinner.
    pub fn phase(&self, name: &str, total: Option<u64>, unit: &str) {
        let template = match total {
            Some(_) => format!("{{msg:>16}} {{bar:40}} {{percent:>3}}% {{pos}}/{{len}} {unit}, eta {{eta}}"),
            None => "{msg:>16} {spinner} {elapsed}".to_string(),
        };
        if let Ok(style) = ProgressStyle::with_template(&template) {
            self.bar.set_style(style);
        }
        self.bar.set_message(name.to_string());
        self.bar.reset();
        match total {
            Some(n) => {
                self.bar.disable_steady_tick();
                self.bar.set_length(n);
            }
            None => self.bar.enable_steady_tick(Duration::from_millis(120)),
        }
    }

    /// Units of the current phase done so far.
    pub fn update(&self, done: u64) {
        self.bar.set_position(done);
    }
}

impl Drop for Progress {
    fn drop(&mut self) {
        self.done.store(true, Ordering::SeqCst);
        self.bar.finish_and_clear();
    }
}

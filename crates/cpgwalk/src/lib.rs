//! # cpgwalk — neural-oscillator pattern generators for real-time gait
//!
//! The core library: Matsuoka pattern generators (PGs) with spring-damper joint feedback,
//! coupled networks, fixed-step integrators, timed parameter schedules and disturbances,
//! scenario specs and their validation, and the metrics of a run. No file or network IO.
//!
//! Conventions, once for the whole project: SI units (s, m, kg, rad), angles in radians
//! from the downward vertical with positive = forward (flexion), y up, walking toward +x.
//!
//! The data flow follows MuJoCo: a serde [`Spec`] mirrors the scenario file; [`compile`]
//! validates it once into an immutable [`Model`]; a preallocated [`State`] is advanced by
//! [`step`], which never allocates and never fails (a non-finite state sets
//! [`State::fault`]).
//!
//! ```
//! let text = r#"
//! duration = 3.0
//! [[oscillator]]
//! name = "pg"
//! "#;
//! let (_spec, model) = cpgwalk::compile_toml(text).unwrap();
//! let mut state = cpgwalk::State::new(&model);
//! for _ in 0..model.n_steps {
//!     cpgwalk::step(&model, &mut state);
//! }
//! assert!(state.fault.is_none());
//! ```

#![warn(missing_docs)]
// Unsafe code only in `simd.rs` (the call of the AVX2 build of the batch kernel after the
// CPU was checked for it).
#![deny(unsafe_code)]

pub mod analysis;
pub mod arms;
pub mod auto;
pub mod speed_control;
pub mod batch;
pub mod batch_run;
mod batch_rk4;
pub mod auto_learned;
pub mod body;
mod bounce;
pub mod compile;
pub mod crowd;
mod coupling_fast;
mod compile_links;
mod limits;
mod compile_pg;
mod disturbance_index;
pub mod error;
pub mod foot;
mod foot_stance;
pub mod gait;
pub mod gait_cycle;
pub mod human;
pub mod hopf;
pub mod gait_timing;
mod init_spec;
pub mod integrator;
pub mod landing;
pub mod layout;
pub mod live;
mod live_session;
pub mod live_style;
pub mod matsuoka;
pub mod metrics;
pub mod model;
pub mod oscillator;
pub mod output;
pub mod params;
pub mod pg_state;
pub mod phase;
pub mod pose_bounds;
mod pg_lanes;
pub mod run;
pub mod scenario;
mod scenario_batches;
pub mod scenario_split;
pub mod session;
mod simd;
mod schedule;
mod set_list;
pub mod spec;
mod toml_errors;
pub mod state;
mod stairs;
mod stance;
pub mod style;
pub mod style_ramp;
pub mod style_spec;
pub mod style_toml;
pub mod style_target;
mod swing;
pub mod terrain;
pub mod terrain_random;
mod trail;
pub mod toe_lift;
pub mod vec2;
pub mod walker;
pub mod walker_compile;
pub mod walker_run;
pub mod walker_spec;

pub use compile::compile;
pub use error::ScenarioError;
pub use integrator::step;
pub use layout::Layout;
pub use live::Sim;
pub use model::{Integrator, Model};
pub use output::{Output, RunMetrics};
pub use params::{JointParams, Param, PgJointParams, PgParams};
pub use run::{run, Run, RunError};
pub use scenario::{compile_scenario, compile_scenario_toml, compile_toml, parse_toml, parse_toml_in_pieces, parse_toml_whole, scenario_text, Compiled, MAX_SCENARIO_BYTES};
pub use spec::Spec;
pub use state::State;

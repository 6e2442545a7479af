//! Plain parameter structs of one pattern generator (PG) and its joint.
//!
//! Units are SI (seconds, radians, kg·m²). Reference values are those of
//! `docs/model.md` §1–2 and are what `Default` gives.

/// Parameters of one Matsuoka oscillator (two mutually inhibiting neurons with adaptation).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PgParams {
    /// Rise time constant of the firing rates `x1, x2`, in seconds. Default 0.05 s.
    pub t1: f64,
    /// Time constant of the adaptation (self-inhibition) `v1, v2`, in seconds. Default 0.6 s.
    pub t2: f64,
    /// Adaptation gain `B` (dimensionless). Default 2.5.
    pub b_adapt: f64,
    /// Intra-PG mutual inhibition weight `W` (dimensionless, positive inhibits). Default 2.0.
    pub w_mutual: f64,
    /// Tonic excitation `c`; scales the output amplitude (rad). Default 1.0.
    pub c: f64,
}

impl Default for PgParams {
    fn default() -> Self {
        Self::REFERENCE
    }
}

impl PgParams {
    /// The reference values of `docs/model.md` §1 (Taga-like).
    pub const REFERENCE: PgParams = PgParams { t1: 0.05, t2: 0.6, b_adapt: 2.5, w_mutual: 2.0, c: 1.0 };
}

/// Parameters of the spring-damper joint `M·dω/dt = k·(θ_out − θ) − b·ω` driven by a PG.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct JointParams {
    /// Moment of inertia `M` of the driven segment, kg·m². Default 0.2.
    pub m: f64,
    /// Stiffness `k` pulling the joint toward θ_out, N·m/rad. Default 5.0.
    pub k: f64,
    /// Viscous damping `b`, N·m·s/rad. Default 1.0.
    pub b: f64,
}

impl Default for JointParams {
    fn default() -> Self {
        Self::REFERENCE
    }
}

impl JointParams {
    /// The reference values of `docs/model.md` §2.
    pub const REFERENCE: JointParams = JointParams { m: 0.2, k: 5.0, b: 1.0 };
    /// The stiff stair-climbing joint of the paper's Fig. 12 (`k = 13`).
    pub const STAIRS: JointParams = JointParams { m: 0.2, k: 13.0, b: 1.0 };
}

/// One scalar parameter of a PG or its joint, as named in scenario files.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Param {
    /// `T1`, seconds.
    T1,
    /// `T2`, seconds.
    T2,
    /// `B`, adaptation gain.
    B,
    /// `W`, intra-PG inhibition.
    W,
    /// `c`, excitation.
    C,
    /// `M`, joint inertia.
    M,
    /// `k`, joint stiffness.
    K,
    /// `b`, joint damping.
    Damping,
}

/// Allowed closed range of a parameter: `(min, max)`.
pub type Range = (f64, f64);

impl Param {
    /// Every parameter, in file order.
    pub const ALL: [Param; 8] = [Param::T1, Param::T2, Param::B, Param::W, Param::C, Param::M, Param::K, Param::Damping];

    /// The key used in scenario files.
    pub fn key(self) -> &'static str {
        match self {
            Param::T1 => "T1",
            Param::T2 => "T2",
            Param::B => "B",
            Param::W => "W",
            Param::C => "c",
            Param::M => "M",
            Param::K => "k",
            Param::Damping => "b",
        }
    }

    /// Parses a scenario-file key.
    pub fn from_key(key: &str) -> Option<Param> {
        Param::ALL.into_iter().find(|p| p.key() == key)
    }

    /// The allowed range, checked by `compile()`.
    pub fn range(self) -> Range {
        match self {
            Param::T1 => (0.005, 5.0),
            Param::T2 => (0.01, 20.0),
            Param::B => (0.0, 20.0),
            Param::W => (0.0, 20.0),
            Param::C => (0.0, 10.0),
            Param::M => (0.01, 100.0),
            Param::K => (0.0, 1000.0),
            Param::Damping => (0.0, 1000.0),
        }
    }
}

/// The parameters of one PG together with its joint: what a schedule can change.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct PgJointParams {
    /// Oscillator parameters.
    pub pg: PgParams,
    /// Joint parameters.
    pub joint: JointParams,
}

impl PgJointParams {
    /// Reads one parameter.
    pub fn get(&self, p: Param) -> f64 {
        match p {
            Param::T1 => self.pg.t1,
            Param::T2 => self.pg.t2,
            Param::B => self.pg.b_adapt,
            Param::W => self.pg.w_mutual,
            Param::C => self.pg.c,
            Param::M => self.joint.m,
            Param::K => self.joint.k,
            Param::Damping => self.joint.b,
        }
    }

    /// Writes one parameter.
    pub fn set(&mut self, p: Param, v: f64) {
        match p {
            Param::T1 => self.pg.t1 = v,
            Param::T2 => self.pg.t2 = v,
            Param::B => self.pg.b_adapt = v,
            Param::W => self.pg.w_mutual = v,
            Param::C => self.pg.c = v,
            Param::M => self.joint.m = v,
            Param::K => self.joint.k = v,
            Param::Damping => self.joint.b = v,
        }
    }
}

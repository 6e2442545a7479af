//! The state layout of one pattern generator, shared by every oscillator kind
//! ([`crate::matsuoka`], [`crate::hopf`]) and the seam above them ([`crate::oscillator`], which
//! re-exports it): the lowest layer of the network, so the kinds need not import the seam back.

/// Number of state variables of one PG (oscillator and joint).
pub const STATE_LEN: usize = 6;
/// The state of one PG.
pub type State = [f64; STATE_LEN];
/// Index of `x1` in a PG's state.
pub const X1: usize = 0;
/// Index of `x2`.
pub const X2: usize = 1;
/// Index of `v1`.
pub const V1: usize = 2;
/// Index of `v2`.
pub const V2: usize = 3;
/// Index of the joint angle `theta`.
pub const THETA: usize = 4;
/// Index of the joint angular velocity `omega`.
pub const OMEGA: usize = 5;
/// Names of the state slots, as in scenario `init` tables and CSV columns.
pub const VAR_NAMES: [&str; STATE_LEN] = ["x1", "x2", "v1", "v2", "theta", "omega"];

/// `[x]+ = max(x, 0)`, as one compare-and-select (`f64::max` also handles NaN, which costs
/// extra instructions in the hot loop; a NaN here is caught by the step's finiteness check).
#[inline(always)]
pub fn relu(x: f64) -> f64 {
    if x > 0.0 {
        x
    } else {
        0.0
    }
}

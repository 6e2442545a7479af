//! The gait cycle of the session for the viewer's plot: the core's [`cpgwalk::gait_cycle`] over
//! the session's rows (the left leg's hip, knee and ankle at each percent of the cycle, mean and
//! s.d. over the steady strides) and the export's normative band behind it, as JSON.

use crate::registry::with;
use crate::sim::on;
use cpgwalk::Sim;
use cpgwalk_c::CpgwalkSim;
use serde_json::json;

/// `{"cycle": {strides, hip: {mean, sd}, knee, ankle|null} | null, "band": {hip, knee, ankle:
/// [[percent, mean, sd], …]}, "source"}` (°) of the session's rows (kept since `cw_sim_record`)
/// from the model's `steady_from` (as `cpgwalk run` measures it), in the output buffer; returns
/// its length (0 for NULL or a network).
///
/// # Safety
/// `sim` NULL or a live handle.
#[no_mangle]
pub unsafe extern "C" fn cw_sim_gait_cycle(sim: *mut CpgwalkSim) -> usize {
    // SAFETY: forwarded.
    let text = unsafe {
        on(sim, String::new(), |h| {
            h.flush();
            let Sim::Walker { model, .. } = h.sim() else { return String::new() };
            let cycle = cpgwalk::gait_cycle::gait_cycle(&h.sim().layout(), h.kept().0, model.net.steady_from, |foot, x| model.terrain.course(foot).height(x));
            let b = cpgwalk_export::gait_cycle::normative();
            json!({"cycle": cycle, "band": {"hip": b.hip, "knee": b.knee, "ankle": b.ankle}, "source": cpgwalk_export::gait_cycle::NORMATIVE_SOURCE}).to_string()
        })
    };
    with(|r| r.say(&text))
}

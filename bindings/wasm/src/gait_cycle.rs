//! The gait cycle of the session for the viewer's plot: the core's [`cpgwalk::gait_cycle`] over
//! the session's rows (the left leg's hip, knee and ankle at each percent of the cycle, mean and
//! s.d. over the steady strides) and the export's normative band behind it, as JSON.

use crate::registry::with;
use cpgwalk::Sim;
use serde_json::json;

/// `{"cycle": {strides, hip: {mean, sd}, knee, ankle|null} | null, "band": {hip, knee, ankle:
/// [[percent, mean, sd], …]}, "source"}` (°) of the session's rows from the model's
/// `steady_from` (as `cpgwalk run` measures it), in the
/// output buffer; returns its length (0 for an unknown handle or a network).
#[no_mangle]
pub extern "C" fn cw_sim_gait_cycle(h: u32) -> usize {
    with(|r| {
        let text = match r.sim(h) {
            Some(e) => {
                e.flush();
                match &e.sim {
                    Sim::Walker { model, .. } => {
                        let cycle = cpgwalk::gait_cycle::gait_cycle(&e.sim.layout(), &e.rows, model.net.steady_from, |foot, x| model.terrain.course(foot).height(x));
                        let b = cpgwalk_export::gait_cycle::normative();
                        json!({"cycle": cycle, "band": {"hip": b.hip, "knee": b.knee, "ankle": b.ankle}, "source": cpgwalk_export::gait_cycle::NORMATIVE_SOURCE}).to_string()
                    }
                    Sim::Network { .. } => String::new(),
                }
            }
            None => String::new(),
        };
        r.say(&text)
    })
}

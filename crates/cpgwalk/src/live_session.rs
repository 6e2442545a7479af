//! A [`Sim`]'s session: its record of live changes ([`crate::session::SessionLog`]) and the
//! scenario that replays it. Apart from `live.rs` so that the record keeper does not import the
//! simulation back.

use crate::live::Sim;
use crate::session::{SessionLog, WholeWalkChange};
use crate::spec::Spec;

/// The session of a [`Sim`]: its record and the scenario that replays it.
impl Sim {
    /// The live changes made so far in this session.
    pub fn session(&self) -> &SessionLog {
        match self {
            Sim::Network { log, .. } | Sim::Walker { log, .. } => log,
        }
    }

    pub(crate) fn log_mut(&mut self) -> &mut SessionLog {
        match self {
            Sim::Network { log, .. } | Sim::Walker { log, .. } => log,
        }
    }

    /// The scenario that replays this session so far ([`SessionLog::scenario`]).
    pub fn session_scenario(&self) -> Spec {
        self.session().scenario(self.spec(), self.net_model().dt, self.steps_taken())
    }

    /// [`Sim::session_scenario`] as TOML, with comments that say what it is
    /// ([`SessionLog::toml`]): what the viewer's Save TOML downloads.
    pub fn session_toml(&self) -> String {
        self.session().toml(self.spec(), self.net_model().dt, self.steps_taken())
    }

    pub(crate) fn record_whole(&mut self, what: String) {
        let step = self.steps_taken();
        self.log_mut().whole.push(WholeWalkChange { step, what });
    }
}

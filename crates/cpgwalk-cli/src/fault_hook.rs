//! A test hook, only in debug builds (the test profile): `CPGWALK_TEST_DIVERGE=PG` sets the
//! drive `c` of oscillator `PG` to 1e15 after the scenario has been validated, so the run
//! diverges at once. No valid scenario is known to diverge (compile's stability check exists to
//! prevent it), and this is the only way to test, through the binary, that a diverged run
//! (`RunError`) exits with code 1, names where, and writes nothing. Release builds have no hook.

/// Corrupts `compiled` as `CPGWALK_TEST_DIVERGE` asks (debug builds only; otherwise a no-op).
pub fn apply(compiled: &mut cpgwalk::Compiled) {
    if !cfg!(debug_assertions) {
        return;
    }
    let Ok(name) = std::env::var("CPGWALK_TEST_DIVERGE") else { return };
    let net = match compiled {
        cpgwalk::Compiled::Network(m) => m,
        cpgwalk::Compiled::Walker(w) => &mut w.net,
    };
    if let Some(i) = net.pg_index(&name) {
        net.pgs[i].params.pg.c = 1e15;
    }
}

//! Steps a walker scenario and prints every riser contact and blocked-foot event (a
//! development aid for terrain handling).
fn main() {
    let path = std::env::args().nth(1).expect("scenario path");
    let text = std::fs::read_to_string(&path).expect("readable scenario");
    let (_s, c) = cpgwalk::compile_scenario_toml(&text).unwrap_or_else(|e| panic!("{e}"));
    let cpgwalk::Compiled::Walker(m) = c else { panic!("not a walker scenario") };
    let mut s = cpgwalk::walker::WalkerState::new(&m);
    let mut last = false;
    for _ in 0..m.net.n_steps {
        cpgwalk::walker::step(&m, &mut s);
        let e = s.events;
        if e.riser_contact && !last {
            let p = s.pose(&m);
            let sw = s.swing();
            println!(
                "t={:.3} riser contact: swing {} toe ({:.3},{:.3}) knee ({:.3},{:.3}) hip ({:.3},{:.3}) pen {:.4} swing_time {:.3} hip_ang {:.3} knee {:.3}",
                s.t(&m), sw, p.toe[sw].x, p.toe[sw].y, p.knee[sw].x, p.knee[sw].y, p.hip.x, p.hip.y, e.penetration, s.swing_time, s.angles.hip[sw], s.angles.knee[sw]
            );
        }
        last = e.riser_contact;
        if let Some(td) = e.touchdown {
            println!("t={:.3} touchdown {} at ({:.3},{:.3})", td.t, td.foot, td.at.x, td.at.y);
        }
    }
}

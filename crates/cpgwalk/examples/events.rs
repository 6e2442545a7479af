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
        if let Ok(w) = std::env::var("CPGWALK_WINDOW") {
            let (a, b) = w.split_once(':').map(|(a, b)| (a.parse::<f64>().unwrap(), b.parse::<f64>().unwrap())).unwrap();
            let t = s.t(&m);
            if t >= a && t <= b {
                let p = s.pose(&m);
                println!("  t={t:.3} st {} hip ({:.3},{:.3}) toeL ({:.3},{:.3}) toeR ({:.3},{:.3}) ang {:.3} {:.3} knee {:.3} {:.3} ev {:?}", s.stance, p.hip.x, p.hip.y, p.toe[0].x, p.toe[0].y, p.toe[1].x, p.toe[1].y, s.angles.hip[0], s.angles.hip[1], s.angles.knee[0], s.angles.knee[1], (e.held, e.reflex, e.riser_contact, e.touchdown.is_some()));
            }
        }
        // Penetration of either leg (toe, knee, shank against ground vertices).
        let p = s.pose(&m);
        for leg in 0..2 {
            let c = m.terrain.course(leg);
            let (a, b) = (p.knee[leg], p.toe[leg]);
            let pen = (c.height(b.x) - b.y).max(c.height(a.x) - a.y).max(c.depth_under_segment(a, b));
            if pen > 0.02 {
                println!("t={:.3} penetration {pen:.3} leg {leg} (stance {}) knee ({:.3},{:.3}) toe ({:.3},{:.3})", s.t(&m), s.stance, a.x, a.y, b.x, b.y);
            }
        }
        if let Some(td) = e.touchdown {
            println!("t={:.3} touchdown {} at ({:.3},{:.3})", td.t, td.foot, td.at.x, td.at.y);
        }
    }
}

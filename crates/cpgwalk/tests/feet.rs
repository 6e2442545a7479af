//! Gait timing of a walker measured from the points of its trajectory (issue 10). Today's
//! walker is point-footed (the toe is the shank's end): this measures where it stands against
//! the human values (both feet down about 20 % of the cycle, each foot about 60 %).

use cpgwalk::gait_timing::{on_ground, timing, ON_GROUND};
use cpgwalk::walker_run::run_walker;
use cpgwalk::Compiled;

fn run(path: &str) -> cpgwalk::walker_run::WalkerRun {
    let text = std::fs::read_to_string(format!("{}/../../{path}", env!("CARGO_MANIFEST_DIR"))).unwrap();
    let (_s, c) = cpgwalk::compile_scenario_toml(&text).unwrap();
    let Compiled::Walker(m) = c else { panic!("not a walker") };
    run_walker(&m, |_, _| {}).unwrap()
}

#[test]
fn timing_from_the_points_of_a_flat_walk() {
    let r = run("scenarios/paper/fig08_flat_arms.toml");
    let col = |n: &str| r.column(n).unwrap();
    let (t, toe, ground, flag) = (col("t"), [col("toe_l_y"), col("toe_r_y")], [col("ground_l"), col("ground_r")], [col("contact_l"), col("contact_r")]);
    let steady: Vec<usize> = (0..t.len()).filter(|&i| t[i] >= 2.0).collect();
    assert!(steady.len() > 1000, "{} steady samples", steady.len());
    let points: Vec<[bool; 2]> = steady.iter().map(|&i| [0, 1].map(|f| on_ground(toe[f][i], ground[f][i], ON_GROUND))).collect();
    let m = timing(points.iter().copied()).unwrap();
    // The measure reads the points: the stance foot (the model's flag) is on the ground in
    // every sample, and the two agree in nearly all (a swing toe grazing the ground is the
    // difference).
    let mut agree = 0;
    for (k, &i) in steady.iter().enumerate() {
        for f in 0..2 {
            if flag[f][i] == 1.0 {
                assert!(points[k][f], "t = {}: stance foot {f} not on the ground by its points", t[i]);
            }
            agree += (points[k][f] == (flag[f][i] == 1.0)) as usize;
        }
    }
    let agreement = agree as f64 / (2 * steady.len()) as f64;
    eprintln!("flat, point feet: double support {:.3}, stance l {:.3} r {:.3}, flight {:.3}, flag agreement {agreement:.3}", m.double_support, m.stance[0], m.stance[1], m.flight);
    assert!(agreement >= 0.9, "{agreement}");
    assert_eq!(m.flight, 0.0, "a walker always has a foot on the ground");
}

//! The crowd ([`cpgwalk::crowd::Crowd`], the viewer's crowd mode): every walker, with its own
//! live `c` and `k`, equal bit for bit (its whole row) to the same [`Sim`] given the same live
//! values and stepped alone — over every shipped manual-control walker scenario (flat, slopes,
//! stairs, uneven, rough and random ground, schedules, disturbances, styles and a scheduled style
//! blend), with the lanes on and off, and across a terrain change mid-walk.

mod common;
use cpgwalk::batch::Simd;
use cpgwalk::crowd::{Crowd, CrowdError};
use cpgwalk::Sim;
use std::path::Path;

/// Walkers per crowd: two groups of lanes and a remainder.
const WALKERS: usize = 9;

/// Every walker scenario shipped under scenarios/ that a crowd takes (manual control: a crowd
/// sets `c` and `k`), with its name.
fn scenarios() -> Vec<(String, String)> {
    let manual = |sim: &Sim| sim.is_walker() && sim.spec().walker.as_ref().is_none_or(|w| w.control.as_deref() != Some("auto"));
    common::shipped_scenarios().into_iter().filter(|(_, text)| Sim::from_toml(text).is_ok_and(|s| manual(&s))).collect()
}

/// Walker `i`'s live values: `c` and `k` spread over the crowd.
fn values(i: usize) -> (f64, f64) {
    (0.9 + 0.08 * i as f64, 4.5 + 0.3 * ((i * 5) % WALKERS) as f64)
}

fn crowd_of(text: &str, simd: Simd) -> Crowd {
    let base = Sim::from_toml(text).unwrap();
    let mut c = Crowd::new(&base, WALKERS, |i, w| {
        let (c, k) = values(i);
        w.set("*", "c", c)?;
        w.set("*", "k", k)
    })
    .unwrap();
    c.set_simd(simd);
    c
}

fn lone(text: &str, i: usize) -> Sim {
    let mut s = Sim::from_toml(text).unwrap();
    let (c, k) = values(i);
    s.set("*", "c", c).unwrap();
    s.set("*", "k", k).unwrap();
    s
}

/// Every walker's row, as bits, against the lone walkers'.
fn assert_equal(name: &str, crowd: &Crowd, sims: &[Sim], at: u64) {
    let (mut a, mut b) = (Vec::new(), Vec::new());
    for (i, s) in sims.iter().enumerate() {
        crowd.row(i, &mut a);
        s.row(&mut b);
        let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
        assert_eq!(bits(&a), bits(&b), "{name}: walker {i} differs after {at} steps");
    }
}

#[test]
fn every_walker_equals_its_lone_sim() {
    let all = scenarios();
    assert!(all.len() >= 15, "found only {} scenarios", all.len());
    assert!(all.iter().any(|(n, _)| n.contains("blend")), "no scheduled style blend among {:?}", all.iter().map(|s| &s.0).collect::<Vec<_>>());
    for (name, text) in &all {
        for simd in [Simd::Lanes, Simd::Off] {
            let mut crowd = crowd_of(text, simd);
            let mut sims: Vec<Sim> = (0..WALKERS).map(|i| lone(text, i)).collect();
            for chunk in [1, 499, 1500, 2000, 2500] {
                crowd.step(chunk);
                sims.iter_mut().for_each(|s| s.step(chunk));
            }
            assert_equal(name, &crowd, &sims, 6500);
            assert_eq!(crowd.faulted(), sims.iter().filter(|s| s.faulted()).count(), "{name}");
        }
    }
}

#[test]
fn a_terrain_change_mid_walk_is_the_lone_walkers() {
    let text = std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("../../scenarios/paper/fig08_flat_arms.toml")).unwrap();
    let terrain = "[terrain]\ncourse = [{ flat = 1.5 }, { stairs = 20, rise = 0.05, run = 0.40 }]\n";
    let mut crowd = crowd_of(&text, Simd::Lanes);
    let mut sims: Vec<Sim> = (0..WALKERS).map(|i| lone(&text, i)).collect();
    crowd.step(1000);
    sims.iter_mut().for_each(|s| s.step(1000));
    crowd.set_terrain_toml(terrain).unwrap();
    sims.iter_mut().for_each(|s| s.set_terrain_toml(terrain).unwrap());
    crowd.step(5000);
    sims.iter_mut().for_each(|s| s.step(5000));
    assert_equal("stairs laid mid-walk", &crowd, &sims, 6000);
    // The stairs are under the walkers (not a test that passes on flat ground).
    let layout = cpgwalk::Layout::walker();
    let (gl, gr) = (layout.index("ground_l").unwrap(), layout.index("ground_r").unwrap());
    let mut row = Vec::new();
    let ground: Vec<f64> = (0..WALKERS)
        .map(|i| {
            crowd.row(i, &mut row);
            row[gl].max(row[gr])
        })
        .collect();
    // (Some of the slow walkers stall at the first riser: the terrain is the lone walkers' too.)
    assert!(ground.iter().filter(|g| **g >= 0.05).count() >= WALKERS / 2, "{ground:?}");
    assert!(ground.iter().any(|g| *g >= 0.25), "{ground:?}");
    // A refused terrain changes nothing.
    assert!(crowd.set_terrain_toml("[terrain]\ncourse = [{ lava = 1.0 }]\n").is_err());
}

#[test]
fn refusals_name_the_walker_or_the_scenario() {
    let text = std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("../../scenarios/paper/fig08_flat_arms.toml")).unwrap();
    let base = Sim::from_toml(&text).unwrap();
    let e = Crowd::new(&base, 5, |i, w| w.set("*", "c", if i == 3 { -7.0 } else { 1.0 })).unwrap_err();
    assert!(matches!(e, CrowdError::Walker(3, _)), "{e:?}");
    assert!(e.to_string().starts_with("crowd walker 3: ") && e.to_string().contains("c"), "{e}");
    let net = std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("../../scenarios/networks/biped4.toml")).unwrap();
    let e = Crowd::new(&Sim::from_toml(&net).unwrap(), 5, |_, _| Ok(())).unwrap_err();
    assert_eq!(e.to_string(), "crowd mode needs a walker scenario");
}

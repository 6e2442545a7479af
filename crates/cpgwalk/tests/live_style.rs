//! Live style blends (`Sim::blend_style_toml`, the viewer's Style panel): a blend equals the
//! `[[schedule]]` style entry the session scenario records, bit for bit, also with live
//! parameter changes during and at the step of a blend; a style set before the first step
//! equals `[walker] style`; a blend neutral -> tired -> neutral moves no joint by more than 3x
//! the largest per-step change of the steady walk; bad input changes nothing.

mod common;
use cpgwalk::layout::Layout;
use cpgwalk::Sim;

const FLAT: &str = "duration = 14.0\nsample_rate = 1000.0\n[walker]\nfirst_stance = \"r\"\n";

/// The rows after each of `n` steps, `each(sim, i)` run before step `i`.
fn rows(sim: &mut Sim, n: u64, mut each: impl FnMut(&mut Sim, u64)) -> Vec<Vec<f64>> {
    let mut all = Vec::new();
    for i in 0..n {
        each(sim, i);
        sim.step(1);
        let mut row = Vec::new();
        sim.row(&mut row);
        all.push(row);
    }
    all
}

/// The session scenario, replayed for as many steps as the live walk took.
fn replay(live: &Sim, n: u64) -> Vec<Vec<f64>> {
    let text = live.session_toml();
    let mut again = Sim::from_toml(&text).unwrap_or_else(|e| panic!("the session scenario does not compile: {e}\n{text}"));
    rows(&mut again, n, |_, _| {})
}

fn first_difference(a: &[Vec<f64>], b: &[Vec<f64>]) -> Option<(usize, usize)> {
    assert_eq!(a.len(), b.len());
    a.iter().zip(b).enumerate().find_map(|(i, (x, y))| x.iter().zip(y).position(|(p, q)| p.to_bits() != q.to_bits()).map(|j| (i, j)))
}

#[test]
fn blend_equals_the_scheduled_style_of_the_session_scenario() {
    let n = 9000;
    let mut live = Sim::from_toml(FLAT).unwrap();
    let a = rows(&mut live, n, |s, i| match i {
        2500 => s.blend_style_toml("style = \"tired\"", 1.0).unwrap(),
        // A live change during the ramp takes over from it (as its schedule entry would).
        3000 => s.set("LH", "c", 0.9).unwrap(),
        // A change and a blend at one step: the blend starts from the changed value.
        5000 => {
            s.set("*", "b", 1.1).unwrap();
            s.blend_style_toml("style = { preset = \"brisk\", limp = 0.2 }\nspeed = 1.5", 0.5).unwrap();
            s.set("RH", "T1", 0.26).unwrap();
        }
        7000 => s.blend_style_toml("style = \"neutral\"", 1.0).unwrap(),
        _ => {}
    });
    let text = live.session_toml();
    assert!(text.contains("style = \"tired\"") && text.contains("ramp = 0.5"), "the blends are schedule entries:\n{text}");
    assert!(live.session().exact());
    assert_eq!(first_difference(&a, &replay(&live, n)), None, "live blend and replay differ");
    // The blends did something: the walk differs from the plain one after 2.5 s, not before.
    let mut plain = Sim::from_toml(FLAT).unwrap();
    let p = rows(&mut plain, n, |_, _| {});
    let d = first_difference(&a, &p).expect("the blends change the walk");
    assert!(d.0 >= 2500, "nothing changes before the first blend (first difference at step {})", d.0);
}

#[test]
fn style_before_the_first_step_equals_the_walker_style() {
    let n = 4000;
    let mut live = Sim::from_toml(FLAT).unwrap();
    live.start_style_toml("style = { preset = \"sneak\", stride = 1.1 }").unwrap();
    live.set("LH", "b", 0.8).unwrap();
    let a = rows(&mut live, n, |_, _| {});
    let styled = FLAT.replace("[walker]\n", "[walker]\nstyle = { preset = \"sneak\", stride = 1.1 }\n")
        + "[[schedule]]\nat = 0.0\ntarget = \"LH\"\nset = { b = 0.8 }\n";
    let mut file = Sim::from_toml(&styled).unwrap();
    let b = rows(&mut file, n, |_, _| {});
    assert_eq!(first_difference(&a, &b), None, "start style and [walker] style differ");
    assert!(live.session().exact());
    assert_eq!(first_difference(&a, &replay(&live, n)), None, "start style and its replay differ");
}

/// The largest change of any joint angle between two consecutive rows of `rows[from..to]`.
fn largest_joint_step(rows: &[Vec<f64>], from: usize, to: usize) -> f64 {
    common::largest_joint_step(&Layout::walker().names(), rows, from..to - 1, &common::JOINT_COLUMNS)
}

#[test]
fn blend_neutral_tired_neutral_has_no_joint_jump() {
    let n = 12000;
    let mut live = Sim::from_toml(FLAT).unwrap();
    let a = rows(&mut live, n, |s, i| match i {
        5000 => s.blend_style_toml("style = \"tired\"", 1.0).unwrap(),
        8000 => s.blend_style_toml("style = \"neutral\"", 1.0).unwrap(),
        _ => {}
    });
    let steady = largest_joint_step(&a, 2000, 5000);
    let blend = largest_joint_step(&a, 5000, n as usize);
    assert!(steady > 0.0);
    assert!(blend <= 3.0 * steady, "a joint moved {blend} rad in one step during the blends; steady walk at most {steady}");
}

#[test]
fn a_refused_blend_changes_nothing() {
    let mut s = Sim::from_toml(FLAT).unwrap();
    s.step(1000);
    let before = s.session_toml();
    let e = s.blend_style_toml("style = \"jog\"", 1.0).unwrap_err().to_string();
    assert!(e.contains("style") && e.contains("jog") && e.contains("neutral"), "{e}");
    let e = s.blend_style_toml("style = { stride = 9.0 }", 1.0).unwrap_err().to_string();
    assert!(e.contains("style.stride") && e.contains("0.4"), "{e}");
    let e = s.blend_style_toml("style = \"tired\"", -1.0).unwrap_err().to_string();
    assert!(e.contains("ramp"), "{e}");
    let e = s.blend_style_toml("speed = 9.0", 1.0).unwrap_err().to_string();
    assert!(e.contains("style.speed") && e.contains("reachable"), "{e}");
    let e = s.blend_style_toml("tempo = 1.0", 1.0).unwrap_err().to_string();
    assert!(e.contains("style") && e.contains("tempo"), "{e}");
    assert_eq!(s.session_toml(), before);
    assert!(s.session().styles.is_empty());
    // Under auto control a blend is taken (the controller takes the style's values), and
    // the control cannot change while it is in the session ...
    let mut auto = Sim::from_toml(&FLAT.replace("[walker]\n", "[walker]\ncontrol = \"auto\"\n")).unwrap();
    auto.step(10);
    auto.blend_style_toml("style = \"tired\"", 1.0).unwrap();
    let e = auto.set_control("manual").unwrap_err().to_string();
    assert!(e.contains("reset"), "{e}");
    // ... nor under manual control; a reset drops the blends.
    s.blend_style_toml("style = \"tired\"", 1.0).unwrap();
    let e = s.set_control("auto").unwrap_err().to_string();
    assert!(e.contains("manual") && e.contains("reset"), "{e}");
    s.reset();
    assert!(s.session().styles.is_empty());
    s.set_control("auto").unwrap();
}

#[test]
fn reset_drops_the_blends_and_walks_the_scenario_again() {
    let n = 4000;
    let mut s = Sim::from_toml(FLAT).unwrap();
    rows(&mut s, n, |s, i| {
        if i == 1000 {
            s.blend_style_toml("style = \"march\"", 0.3).unwrap();
        }
    });
    s.reset();
    let a = rows(&mut s, n, |_, _| {});
    let mut plain = Sim::from_toml(FLAT).unwrap();
    let b = rows(&mut plain, n, |_, _| {});
    assert_eq!(first_difference(&a, &b), None);
}

/// Regression: a live change of a parameter that a scheduled ramp is moving was overwritten
/// by the ramp on the next step, while its `[[schedule]]` entry in Save TOML takes over from
/// the ramp, so the replay differed. Now the live change takes over too.
#[test]
fn a_live_change_takes_over_from_a_running_ramp() {
    let n = 6000;
    let text = format!("{FLAT}[[schedule]]\nat = 2.0\ntarget = \"*\"\nset = {{ c = 1.4 }}\nramp = 3.0\n");
    let mut live = Sim::from_toml(&text).unwrap();
    let a = rows(&mut live, n, |s, i| {
        if i == 3000 {
            s.set("LH", "c", 0.9).unwrap();
        }
    });
    let c = Layout::walker().index("LH.c").unwrap();
    assert_eq!(a[n as usize - 1][c], 0.9, "the live value holds after the ramp's end");
    assert!(a[n as usize - 1][Layout::walker().index("RH.c").unwrap()] == 1.4, "the other PGs' ramps run on");
    assert_eq!(first_difference(&a, &replay(&live, n)), None);
}

/// Regression: `set_style` after the first step was not recorded, so Save TOML claimed to be
/// exact while holding the style from the start. It is now the scheduled style entry at that
/// step with no ramp (one live path for styles), so the session replays it bit for bit.
#[test]
fn a_style_set_at_once_mid_walk_is_recorded_and_replays() {
    let n = 3000;
    let mut s = Sim::from_toml(FLAT).unwrap();
    let live = rows(&mut s, n, |s, i| {
        if i == 1000 {
            s.start_style_toml("style = \"tired\"").unwrap();
        }
    });
    assert!(s.session().exact());
    assert!(s.session_toml().contains("style = \"tired\""), "{}", s.session_toml());
    assert_eq!(first_difference(&live, &replay(&s, n)), None);
}

/// Under `auto` a blend is the scheduled style under auto: the controller takes the new
/// style's values (its `c` scaled by the stride, its damping by the tempo, the arm share), so
/// the walk settles where the style under auto from the start walks, and the session replays
/// it bit for bit.
#[test]
fn under_auto_a_blend_replays_and_the_controller_takes_the_styles_values() {
    let auto = FLAT.replace("[walker]\n", "[walker]\ncontrol = \"auto\"\n");
    let n = 12_000;
    let hip = Layout::walker().index("hip_x").unwrap();
    let speed = |r: &[Vec<f64>]| (r[n as usize - 1][hip] - r[8000][hip]) / 4.0;
    let mut s = Sim::from_toml(&auto).unwrap();
    let live = rows(&mut s, n, |s, i| {
        if i == 2000 {
            s.blend_style_toml("style = \"tired\"", 1.0).unwrap();
        }
    });
    assert!(s.session().exact());
    assert_eq!(first_difference(&live, &replay(&s, n)), None);
    let mut tired = Sim::from_toml(&auto.replace("[walker]\n", "[walker]\nstyle = \"tired\"\n")).unwrap();
    let own = rows(&mut tired, n, |_, _| {});
    let mut plain = Sim::from_toml(&auto).unwrap();
    let neutral = rows(&mut plain, n, |_, _| {});
    let (v_live, v_own, v_neutral) = (speed(&live), speed(&own), speed(&neutral));
    eprintln!("auto: neutral {v_neutral:.3} m/s, tired from the start {v_own:.3}, blended to tired {v_live:.3}");
    assert!(v_own < 0.9 * v_neutral, "tired under auto is not slower: {v_own} vs {v_neutral}");
    assert!((v_live - v_own).abs() < 0.05 * v_own, "blended {v_live} vs from the start {v_own}");
}

/// A scheduled style whose controller values go out of range under `auto` is reported under
/// its entry, with the value it maps out of range named in the message.
#[test]
fn a_scheduled_style_out_of_range_under_auto_names_its_entry() {
    let text = "duration = 4.0\n[walker]\ncontrol = \"auto\"\n[walker.auto]\nc_flat = 6.0\n[[schedule]]\nat = 1.0\nstyle = { stride = 1.8 }\n";
    let e = Sim::from_toml(text).unwrap_err().to_string();
    assert!(e.contains("schedule[0].style") && e.contains("walker.auto.c_flat"), "{e}");
    // With a c_flat that the stride keeps in range, it compiles.
    let ok = text.replace("c_flat = 6.0", "c_flat = 1.2");
    Sim::from_toml(&ok).unwrap();
}

/// Under `auto` a speed target blended in live (the scheduled entry it records) is held by
/// the controller: flat ground, 1.0 m/s asked at 2 s over 1 s, within 5 % over 8–14 s.
#[test]
fn under_auto_a_live_speed_target_is_held() {
    let auto = FLAT.replace("[walker]\n", "[walker]\ncontrol = \"auto\"\n");
    let hip = Layout::walker().index("hip_x").unwrap();
    for target in [1.0, 1.5] {
        let mut s = Sim::from_toml(&auto).unwrap();
        let r = rows(&mut s, 14_000, |s, i| {
            if i == 2000 {
                s.blend_style_toml(&format!("speed = {target}"), 1.0).unwrap();
            }
        });
        let v = (r[13_999][hip] - r[8000][hip]) / 6.0;
        eprintln!("auto, live speed target {target}: {v:.3} m/s");
        assert!((v - target).abs() <= 0.05 * target, "{v} for {target}");
    }
}

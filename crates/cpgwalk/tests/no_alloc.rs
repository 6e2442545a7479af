//! `step` never allocates: counted with a global allocator wrapper over many steps of
//! networks with schedules (steps and ramps) and disturbances.

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;

struct Counting;

std::thread_local! {
    /// Allocations made by this thread (tests run in parallel threads: count per thread).
    static ALLOCS: Cell<usize> = const { Cell::new(0) };
}

fn count() {
    let _ = ALLOCS.try_with(|c| c.set(c.get() + 1));
}

fn allocs() -> usize {
    ALLOCS.with(|c| c.get())
}

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        count();
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        count();
        unsafe { System.realloc(ptr, layout, new_size) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

#[test]
fn step_does_not_allocate() {
    let text = r#"
duration = 5.0
integrator = "rk4"
[[oscillator]]
name = "a"
[[oscillator]]
name = "b"
[[oscillator]]
name = "c"
[[coupling]]
from = "a"
to = "b"
w = -1.0
symmetric = true
[[coupling]]
from = "c"
to = "a"
w = 0.5
[[disturbance]]
target = ["a", "c"]
start = 1.0
end = 1.5
value = 0.7
[[schedule]]
at = 0.5
target = "*"
set = { c = 1.4, k = 7.0 }
ramp = 1.0
[[schedule]]
at = 1.0
target = "b"
set = { c = 0.8 }
"#;
    // Matsuoka only, and with `c` a Hopf PG (the integrators' mixed-kind code).
    for (integrator, c_kind) in [("rk4", "matsuoka"), ("euler", "matsuoka"), ("rk4", "hopf"), ("euler", "hopf")] {
        let text = text.replace("\"rk4\"", &format!("\"{integrator}\"")).replace("name = \"c\"\n", &format!("name = \"c\"\nkind = \"{c_kind}\"\n"));
        assert!(text.contains(&format!("kind = \"{c_kind}\"")));
        let (_s, model) = cpgwalk::compile_toml(&text).unwrap();
        let mut state = cpgwalk::State::new(&model);
        let before = allocs();
        for _ in 0..model.n_steps {
            cpgwalk::step(&model, &mut state);
        }
        let after = allocs();
        assert!(state.fault.is_none());
        assert_eq!(after - before, 0, "{integrator}, c {c_kind}: step allocated {} times", after - before);
        // The schedule really ran: c ramped to 1.4 on a and c, then b stepped to 0.8.
        assert_eq!(state.params[0].pg.c, 1.4);
        assert_eq!(state.params[1].pg.c, 0.8);
        assert_eq!(state.params[2].joint.k, 7.0);
    }
}

#[test]
fn walker_step_does_not_allocate() {
    // The last one runs the online speed controller (a speed target under auto).
    for (control, feet, extra) in [("manual", false, ""), ("auto", false, ""), ("manual", true, ""), ("auto", true, ""), ("auto", false, "speed = 1.4\n")] {
        let text = format!(
            "duration = 6.0\n[walker]\ncontrol = \"{control}\"\n{extra}[walker.body]\nfeet = {feet}\n[[disturbance]]\ntarget = \"hips\"\nstart = 2.0\nend = 2.2\nvalue = 0.4\n[terrain]\ncourse = [{{ flat = 1.5 }}, {{ slope = 5.0, length = 1.0 }}, {{ stairs = 4, rise = 0.15, run = 0.3 }}, {{ profile = [[0.5, 0.05], [1.0, 0.0]] }}]\n"
        );
        let (_s, c) = cpgwalk::compile_scenario_toml(&text).unwrap();
        let cpgwalk::Compiled::Walker(m) = c else { unreachable!() };
        let mut s = cpgwalk::walker::WalkerState::new(&m);
        let before = allocs();
        for _ in 0..m.net.n_steps {
            cpgwalk::walker::step(&m, &mut s);
        }
        s.reset(&m);
        let after = allocs();
        assert!(!s.faulted());
        assert_eq!(after - before, 0, "{control}, feet {feet}: walker step or reset allocated {} times", after - before);
    }
}

#[test]
fn batch_step_does_not_allocate() {
    // Nine walkers (two groups of lanes and one alone), manual and automatic control.
    let text = "duration = 4.0\n[walker]\ncontrol = \"auto\"\n[terrain]\ncourse = [{ flat = 1.0 }, { stairs = 4, rise = 0.15, run = 0.3 }]\n";
    let (_s, c) = cpgwalk::compile_scenario_toml(text).unwrap();
    let cpgwalk::Compiled::Walker(auto) = c else { unreachable!() };
    let (_s, c) = cpgwalk::compile_scenario_toml("duration = 4.0\n[walker]\n").unwrap();
    let cpgwalk::Compiled::Walker(manual) = c else { unreachable!() };
    let models: Vec<_> = (0..9).map(|i| if i % 2 == 0 { (*auto).clone() } else { (*manual).clone() }).collect();
    let mut states: Vec<_> = models.iter().map(cpgwalk::walker::WalkerState::new).collect();
    let mut batch = cpgwalk::batch::Batch::with(cpgwalk::batch::Simd::Lanes);
    let before = allocs();
    let mut in_lanes = 0;
    for _ in 0..3000 {
        in_lanes += batch.step(&models, &mut states);
    }
    let after = allocs();
    assert_eq!(in_lanes, 8 * 3000);
    assert_eq!(after - before, 0, "the batch's step allocated {} times", after - before);
}

#[test]
fn live_sim_step_and_row_do_not_allocate() {
    // With a scheduled style (gait ramps) and a live style ramp under way.
    let text = "duration = 6.0\n[walker]\n[[schedule]]\nat = 0.5\nstyle = \"tired\"\nramp = 1.0\n";
    let mut sim = cpgwalk::Sim::from_toml(text).unwrap();
    let mut row = Vec::with_capacity(sim.columns().len());
    sim.push("hips", 0.5, 0.3).unwrap();
    sim.set_style_ramp(cpgwalk::style_spec::StyleSpec::Preset("sneak".into()), 2.0).unwrap();
    let before = allocs();
    for _ in 0..4000 {
        sim.step(1);
        sim.row(&mut row);
    }
    let _ = sim.gait_stats();
    let after = allocs();
    assert!(!sim.faulted() && sim.gait_stats().steps > 2);
    assert_eq!(after - before, 0, "Sim::step/row allocated {} times", after - before);
}

#[test]
fn a_crowd_step_and_its_rows_do_not_allocate() {
    // The viewer's crowd: 9 walkers (two groups of lanes and one alone) through a style blend
    // (gait ramps written into the shared model each step).
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../../scenarios/styles/blend_tired.toml");
    let base = cpgwalk::Sim::from_toml(&std::fs::read_to_string(path).unwrap()).unwrap();
    let mut crowd = cpgwalk::crowd::Crowd::new(&base, 9, |i, w| w.set("*", "c", 0.9 + 0.05 * i as f64)).unwrap();
    let mut row = Vec::with_capacity(base.layout().len());
    crowd.step(10);
    let before = allocs();
    for _ in 0..60 {
        crowd.step(100);
        for i in 0..crowd.len() {
            crowd.row(i, &mut row);
        }
    }
    assert_eq!(allocs() - before, 0, "a crowd's steps allocated");
    assert!(row[0] > 6.0, "t = {}", row[0]);
}

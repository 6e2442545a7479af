//! `step` never allocates: counted with a global allocator wrapper over many steps of
//! networks with schedules (steps and ramps) and disturbances.

use std::alloc::{GlobalAlloc, Layout, System};
use std::sync::atomic::{AtomicUsize, Ordering};

struct Counting;

static ALLOCS: AtomicUsize = AtomicUsize::new(0);

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        ALLOCS.fetch_add(1, Ordering::SeqCst);
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        ALLOCS.fetch_add(1, Ordering::SeqCst);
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
    for integrator in ["rk4", "euler"] {
        let text = text.replace("\"rk4\"", &format!("\"{integrator}\""));
        let (_s, model) = cpgwalk::compile_toml(&text).unwrap();
        let mut state = cpgwalk::State::new(&model);
        let before = ALLOCS.load(Ordering::SeqCst);
        for _ in 0..model.n_steps {
            cpgwalk::step(&model, &mut state);
        }
        let after = ALLOCS.load(Ordering::SeqCst);
        assert!(state.fault.is_none());
        assert_eq!(after - before, 0, "{integrator}: step allocated {} times", after - before);
        // The schedule really ran: c ramped to 1.4 on a and c, then b stepped to 0.8.
        assert_eq!(state.params[0].pg.c, 1.4);
        assert_eq!(state.params[1].pg.c, 0.8);
        assert_eq!(state.params[2].joint.k, 7.0);
    }
}

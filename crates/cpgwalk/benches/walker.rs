//! Criterion benchmark of one walker step (4-PG network, RK4, dt = 1 ms, body and contacts).

use criterion::{criterion_group, criterion_main, Criterion};
use std::hint::black_box;

/// The walker of a scenario, with `[walker.body] feet = true` appended if `feet`.
fn walker(rel: &str, feet: bool) -> cpgwalk::walker::WalkerModel {
    let path = format!("{}/../../scenarios/{rel}", env!("CARGO_MANIFEST_DIR"));
    let mut text = std::fs::read_to_string(path).expect("scenario file");
    if feet {
        // The paper's scenarios say `feet = false` explicitly; others get a `[walker.body]`.
        text = if text.contains("feet = false") { text.replace("feet = false", "feet = true") } else { text + "\n[walker.body]\nfeet = true\n" };
    }
    match cpgwalk::compile_scenario_toml(&text).expect("valid scenario").1 {
        cpgwalk::Compiled::Walker(m) => *m,
        cpgwalk::Compiled::Network(_) => panic!("not a walker scenario"),
    }
}

fn bench_walker(c: &mut Criterion) {
    let mut g = c.benchmark_group("walker_step");
    let cases = [("flat", "paper/fig08_flat_arms.toml", false), ("slope", "paper/fig11_slope_c10.toml", false), ("flat_feet", "paper/fig08_flat_arms.toml", true), ("slope_feet", "paper/fig11_slope_c10.toml", true)];
    for (label, rel, feet) in cases {
        let m = walker(rel, feet);
        let mut s = cpgwalk::walker::WalkerState::new(&m);
        g.bench_function(label, |b| {
            b.iter(|| {
                cpgwalk::walker::step(black_box(&m), black_box(&mut s));
                // Keep walking the same stretch of ground: restart after the scenario's duration.
                if s.net.step >= m.net.n_steps {
                    s.reset(&m);
                }
            })
        });
    }
    g.finish();
}

criterion_group!(benches, bench_walker);
criterion_main!(benches);

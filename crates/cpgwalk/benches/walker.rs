//! Criterion benchmark of one walker step (4-PG network, RK4, dt = 1 ms, body and contacts).

use criterion::{criterion_group, criterion_main, Criterion};
use std::hint::black_box;

fn walker(rel: &str) -> cpgwalk::walker::WalkerModel {
    let path = format!("{}/../../scenarios/{rel}", env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(path).expect("scenario file");
    match cpgwalk::compile_scenario_toml(&text).expect("valid scenario").1 {
        cpgwalk::Compiled::Walker(m) => *m,
        cpgwalk::Compiled::Network(_) => panic!("not a walker scenario"),
    }
}

fn bench_walker(c: &mut Criterion) {
    let mut g = c.benchmark_group("walker_step");
    for (label, rel) in [("flat", "paper/fig08_flat_arms.toml"), ("slope", "paper/fig11_slope_c10.toml")] {
        let m = walker(rel);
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

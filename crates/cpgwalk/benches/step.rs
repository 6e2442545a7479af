//! Criterion benchmarks of `step`: one PG, the 4-PG biped network and a Hopf pair (RK4 and Euler).
//! Report: time per step / number of PGs = ns per PG-step.

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion, Throughput};
use std::hint::black_box;

/// A scenario from `scenarios/`, optionally with another integrator.
fn load(rel: &str, integrator: &str) -> cpgwalk::Model {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../../scenarios/");
    let text = std::fs::read_to_string(format!("{path}{rel}")).expect("scenario file");
    let mut spec = cpgwalk::parse_toml(&text).expect("valid scenario");
    spec.integrator = Some(integrator.to_string());
    cpgwalk::compile(&spec).expect("valid scenario")
}

fn bench_step(c: &mut Criterion) {
    let mut g = c.benchmark_group("step");
    // hopf2: two Hopf PGs, the integrators' mixed-kind code (dispatch on the kind per PG and link).
    for (label, rel) in [("1pg", "paper/fig03_feedback.toml"), ("biped4", "networks/biped4.toml"), ("hopf2", "networks/hopf_pair.toml")] {
        for integ in ["rk4", "euler"] {
            let model = load(rel, integ);
            let mut state = cpgwalk::State::new(&model);
            // Start on the limit cycle, not in the start-up transient.
            for _ in 0..5000 {
                cpgwalk::step(&model, &mut state);
            }
            g.throughput(Throughput::Elements(model.pgs.len() as u64));
            g.bench_function(BenchmarkId::new(label, integ), |b| {
                b.iter(|| {
                    cpgwalk::step(black_box(&model), black_box(&mut state));
                })
            });
            assert!(state.fault.is_none());
        }
    }
    g.finish();
}

criterion_group!(benches, bench_step);
criterion_main!(benches);

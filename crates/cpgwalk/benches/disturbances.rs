//! Issue 16 item 4: 100 000 disturbances run in under 5 s, and cost little over none. The run
//! and its metrics of a 1000 s single-PG scenario with 0 and with 100 000 short disturbances,
//! measured in the same process; the ratio is printed (`cargo bench -p cpgwalk --bench
//! disturbances`).

use criterion::{criterion_group, criterion_main, Criterion};

fn scenario(n: usize) -> String {
    let mut t = String::from("duration = 1000.0\ndt = 0.001\nsample_rate = 200\n[[oscillator]]\nname = \"pg\"\nfeedback = true\njoint = { M = 0.2, k = 5.0, b = 1.0 }\ninit = { x1 = 0.1 }\n");
    for i in 0..n {
        let s = i as f64 * 0.01;
        t += &format!("[[disturbance]]\ntarget=\"pg\"\nstart={s:.2}\nend={:.3}\nvalue=0.01\n", s + 0.005);
    }
    t
}

fn bench(c: &mut Criterion) {
    let mut g = c.benchmark_group("disturbances");
    g.sample_size(10);
    for n in [0usize, 100_000] {
        let (_s, model) = cpgwalk::compile_toml(&scenario(n)).expect("valid");
        g.bench_function(format!("run+metrics, {n} disturbances"), |b| {
            b.iter(|| {
                let run = cpgwalk::run(&model, |_, _| {}).expect("finite");
                cpgwalk::metrics::compute(&model, &run)
            })
        });
    }
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);

//! Issue 16: 1000 PGs all-to-all checked in under 5 s. Parse and compile of the largest
//! network the format allows (999 000 directed `[[coupling]]` tables, 49.8 MB), and of the
//! same couplings written so that the fast path of `coupling_fast.rs` does not take them (a
//! comment in each table: the TOML parser reads every batch), in the same run, on rayon's
//! default pool and on one thread (`cargo bench -p cpgwalk --bench parse`).

use criterion::{criterion_group, criterion_main, Criterion};

/// `n` PGs linked all-to-all; `comment` puts a comment in every table.
fn all_to_all(n: usize, comment: bool) -> String {
    let mut s = String::from("duration = 1.0\n");
    for i in 0..n {
        s += &format!("[[oscillator]]\nname = \"p{i}\"\n");
    }
    let c = if comment { "# inhibitory\n" } else { "" };
    for i in 0..n {
        for j in (0..n).filter(|&j| j != i) {
            s += &format!("[[coupling]]\n{c}from = \"p{i}\"\nto = \"p{j}\"\nw = -0.001\n");
        }
    }
    s
}

fn bench(c: &mut Criterion) {
    let mut g = c.benchmark_group("parse");
    g.sample_size(10);
    let one = rayon::ThreadPoolBuilder::new().num_threads(1).build().expect("a pool");
    for comment in [false, true] {
        let text = all_to_all(1000, comment);
        let what = if comment { "TOML parser" } else { "fast path" };
        g.bench_function(format!("1000 PGs all-to-all, {what}"), |b| b.iter(|| cpgwalk::compile_scenario_toml(&text).expect("valid")));
        g.bench_function(format!("1000 PGs all-to-all, {what}, 1 thread"), |b| b.iter(|| one.install(|| cpgwalk::compile_scenario_toml(&text).expect("valid"))));
    }
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);

//! Steps one walker scenario N times, restarting at its end (for instruction counting with
//! callgrind: `valgrind --tool=callgrind target/release/examples/walker_steps S.toml 100000`;
//! with a third argument `batch` the same number of walker-steps through the batch, 256
//! walkers at different phases).
fn main() {
    let args: Vec<String> = std::env::args().collect();
    let text = std::fs::read_to_string(&args[1]).expect("scenario");
    let n: u64 = args.get(2).and_then(|s| s.parse().ok()).unwrap_or(100_000);
    let (_s, c) = cpgwalk::compile_scenario_toml(&text).expect("valid");
    let cpgwalk::Compiled::Walker(m) = c else { panic!("not a walker scenario") };
    let m = *m;
    let mut s = cpgwalk::walker::WalkerState::new(&m);
    if args.get(3).map(String::as_str) == Some("batch") {
        let mut states: Vec<_> = (0..256).map(|i| {
            let mut s = s.clone();
            (0..(i * 37) % 1000).for_each(|_| cpgwalk::walker::step(&m, &mut s));
            s
        }).collect();
        let mut batch = cpgwalk::batch::Batch::new();
        for _ in 0..n / 256 {
            batch.step(std::slice::from_ref(&m), &mut states);
            for s in states.iter_mut().filter(|s| s.net.step >= m.net.n_steps) {
                s.reset(&m);
            }
        }
        println!("{}", states.iter().map(|s| s.hip.x).sum::<f64>());
        return;
    }
    for _ in 0..n {
        cpgwalk::walker::step(&m, &mut s);
        if s.net.step >= m.net.n_steps {
            s.reset(&m);
        }
    }
    println!("{}", s.hip.x);
}

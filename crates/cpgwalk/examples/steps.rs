//! Runs N steps of a scenario (for instruction counting with callgrind).
fn main() {
    let args: Vec<String> = std::env::args().collect();
    let text = std::fs::read_to_string(&args[1]).expect("scenario");
    let n: u64 = args.get(2).and_then(|s| s.parse().ok()).unwrap_or(100_000);
    let (_s, m) = cpgwalk::compile_toml(&text).expect("valid");
    let mut st = cpgwalk::State::new(&m);
    for _ in 0..n {
        cpgwalk::step(&m, &mut st);
    }
    println!("{:?}", st.y[0]);
}

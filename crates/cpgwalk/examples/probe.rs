fn main() {
    let args: Vec<String> = std::env::args().collect();
    let text = std::fs::read_to_string(&args[1]).unwrap();
    let (_s, m) = cpgwalk::compile_toml(&text).unwrap_or_else(|e| panic!("{e}"));
    let r = cpgwalk::run(&m, |_, _| {}).unwrap();
    let met = cpgwalk::metrics::compute(&m, &r);
    println!("{met:#?}");
}

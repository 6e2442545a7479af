//! include/cpgwalk.h is what cbindgen generates from this crate now: regenerated and compared
//! byte for byte. `CPGWALK_BLESS=1 cargo test -p cpgwalk-c --test header` rewrites it (and
//! fails that run, so a blessed header is always looked at and committed).

use std::path::Path;

#[test]
fn the_committed_header_is_current() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR"));
    let config = cbindgen::Config::from_file(dir.join("cbindgen.toml")).expect("cbindgen.toml");
    let bindings = cbindgen::Builder::new().with_crate(dir).with_config(config).generate().expect("cbindgen parses the crate");
    let mut fresh = Vec::new();
    bindings.write(&mut fresh);
    let path = dir.join("include/cpgwalk.h");
    if std::env::var("CPGWALK_BLESS").as_deref() == Ok("1") {
        std::fs::write(&path, &fresh).unwrap();
        panic!("CPGWALK_BLESS=1: rewrote {}; run again without it", path.display());
    }
    let committed = std::fs::read(&path).unwrap_or_default();
    assert!(
        committed == fresh,
        "{} is not what cbindgen generates from bindings/c/src: rewrite it with CPGWALK_BLESS=1 cargo test -p cpgwalk-c --test header\n--- generated ---\n{}",
        path.display(),
        String::from_utf8_lossy(&fresh)
    );
}

/// The header declares exactly the functions the library exports (cbindgen skips what it
/// cannot parse without a word, so a missing declaration would go unnoticed by the compare).
#[test]
fn the_header_declares_exactly_the_exports() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut exports = Vec::new();
    for f in std::fs::read_dir(dir.join("src")).unwrap() {
        let text = std::fs::read_to_string(f.unwrap().path()).unwrap();
        exports.extend(text.split("extern \"C\" fn ").skip(1).map(|s| s.split('(').next().unwrap().to_string()));
    }
    let header = std::fs::read_to_string(dir.join("include/cpgwalk.h")).unwrap();
    let mut declared: Vec<String> = header
        .lines()
        .filter(|l| !l.trim_start().starts_with("//"))
        .filter_map(|l| l.split('(').next()?.rsplit([' ', '*']).next().filter(|n| n.starts_with("cpgwalk_")).map(str::to_string))
        .collect();
    exports.sort();
    declared.sort();
    assert!(exports.len() > 10, "{exports:?}");
    assert_eq!(declared, exports);
}

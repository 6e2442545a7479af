//! Parsing memory (issue 16: "parsing memory stays under 4× the input size"): a scenario over
//! 256 KiB is parsed in pieces (`scenario_split.rs`). Measured with a counting global
//! allocator: the peak of live heap bytes during `parse_toml`, the returned `Spec` included
//! (the input text is the caller's and is not counted). Also: the pieces give exactly the
//! whole parse's `Spec`, and errors name the whole text's line and the element's index.

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;

struct Counting;

std::thread_local! {
    /// Live heap bytes of this thread and their peak (tests run in parallel threads).
    static LIVE: Cell<isize> = const { Cell::new(0) };
    static PEAK: Cell<isize> = const { Cell::new(0) };
}

fn add(n: isize) {
    let _ = LIVE.try_with(|l| {
        l.set(l.get() + n);
        let _ = PEAK.try_with(|p| p.set(p.get().max(l.get())));
    });
}

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        add(layout.size() as isize);
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        add(-(layout.size() as isize));
        unsafe { System.dealloc(ptr, layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        add(new_size as isize - layout.size() as isize);
        unsafe { System.realloc(ptr, layout, new_size) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

/// Peak heap bytes above the start while `f` runs, and its result.
fn peak_of<T>(f: impl FnOnce() -> T) -> (usize, T) {
    let base = LIVE.with(|l| l.get());
    PEAK.with(|p| p.set(base));
    let out = f();
    let peak = PEAK.with(|p| p.get());
    ((peak - base).max(0) as usize, out)
}

/// Runs `f` on a rayon pool of one thread, so that the pieces, which are parsed in parallel,
/// allocate on the thread whose counters `f` reads. (With more threads each parses its own
/// batch of about 8 KiB at a time: well under 1 MB more per thread.)
fn on_one_thread<T: Send>(f: impl FnOnce() -> T + Send) -> T {
    rayon::ThreadPoolBuilder::new().num_threads(1).build().unwrap().install(f)
}

fn disturbances(n: usize) -> String {
    let mut s = String::from("duration = 1000.0\n[[oscillator]]\nname = \"a\"\n");
    for i in 0..n {
        let t = i as f64 * 0.0099;
        s += &format!("[[disturbance]]\ntarget = \"a\"\nstart = {t:.4}\nend = {:.4}\nvalue = 0.5\n", t + 0.005);
    }
    s
}

/// `n` PGs linked all-to-all by directed `[[coupling]]` tables (the largest network: 1000).
fn all_to_all(n: usize) -> String {
    let mut s = String::from("duration = 1.0\n");
    for i in 0..n {
        s += &format!("[[oscillator]]\nname = \"p{i}\"\n");
    }
    for i in 0..n {
        for j in (0..n).filter(|&j| j != i) {
            s += &format!("[[coupling]]\nfrom = \"p{i}\"\nto = \"p{j}\"\nw = -0.001\n");
        }
    }
    s
}

/// Oscillators with `[oscillator.joint]` subtables, comments and a schedule.
fn with_subtables(n: usize) -> String {
    let mut s = String::from("# many PGs\nduration = 10.0\nname = \"subtables\"\n\n[metrics]\nsteady_from = 5.0\n\n");
    for i in 0..n {
        s += &format!("[[oscillator]] # PG {i}\nname = \"p{i}\"\nc = 1.{i}\n  [oscillator.joint]\n  M = 0.{}\n\n", 1 + i % 9);
        if i % 100 == 0 {
            s += &format!("[[schedule]]\ntarget = [\n  \"p{i}\",\n]\nat = 1.0\nset = {{ c = 2.0 }}\n");
        }
    }
    s
}

/// `n` timed changes of `c` on one PG.
fn schedule(n: usize) -> String {
    let mut s = String::from("duration = 1000.0\n[[oscillator]]\nname = \"a\"\n");
    for i in 0..n {
        s += &format!("[[schedule]]\nat = {:.3}\ntarget = \"a\"\nset = {{ c = 1.{} }}\n", i as f64 * 0.009, i % 10);
    }
    s
}

/// Peak heap while parsing, the parsed `Spec` included, against the text's size: under 4× for
/// what makes a scenario large (couplings, disturbances, the schedule) and for the most PGs
/// with subtables; the parser's own overhead above the kept spec is under 1×. (The schedule
/// and the PGs were 9.4× and 4.1× while a `set` was a map and `init` inline: the kept spec is
/// now about 150 bytes per change and 230 per PG.)
#[test]
fn large_scenarios_parse_within_4x_their_size() {
    let cases = [
        ("100 000 disturbances", disturbances(100_000), [1, 0, 100_000, 0]),
        ("1000 PGs all-to-all", all_to_all(1000), [1000, 999_000, 0, 0]),
        ("100 000 schedule changes", schedule(100_000), [1, 0, 0, 100_000]),
        ("20 000 PGs with subtables", with_subtables(20_000), [20_000, 0, 0, 200]),
    ];
    for (label, text, n) in cases {
        assert!(text.len() <= cpgwalk::MAX_SCENARIO_BYTES, "{label}: {} bytes", text.len());
        let (peak, kept, spec) = on_one_thread(|| {
            let base = LIVE.with(|l| l.get());
            let (peak, spec) = peak_of(|| cpgwalk::parse_toml(&text).unwrap());
            (peak, (LIVE.with(|l| l.get()) - base) as usize, spec)
        });
        let (ratio, overhead) = (peak as f64 / text.len() as f64, (peak - kept) as f64 / text.len() as f64);
        eprintln!("{label}: {} bytes, peak {peak} bytes while parsing ({ratio:.2}x), the spec kept {kept} ({:.2}x), overhead {overhead:.2}x", text.len(), kept as f64 / text.len() as f64);
        assert_eq!([spec.oscillators.len(), spec.couplings.len(), spec.disturbances.len(), spec.schedule.len()], n, "{label}");
        assert!(ratio < 4.0, "{label}: parsing took {ratio:.2} times the text's size");
        assert!(overhead < 1.0, "{label}: the parser's overhead was {overhead:.2} times the text's size");
    }
}

/// The measurement sees the old way: a whole parse of the same text takes far more than 4×.
#[test]
fn a_whole_parse_of_a_large_text_takes_over_4x() {
    let text = disturbances(20_000);
    let (peak, spec) = peak_of(|| cpgwalk::parse_toml_whole(&text).unwrap());
    let ratio = peak as f64 / text.len() as f64;
    eprintln!("whole parse: {} bytes, peak {peak}, {ratio:.1}x", text.len());
    assert_eq!(spec.disturbances.len(), 20_000);
    assert!(ratio > 10.0, "{ratio:.1}x");
}

/// Every shipped scenario, and synthetic texts with subtables, comments, multi-line arrays
/// whose lines start with `[`, and multi-line strings holding header-like lines, give exactly
/// the whole parse's `Spec` when parsed in pieces.
#[test]
fn pieces_equal_the_whole_parse() {
    let mut texts = Vec::new();
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../scenarios");
    for dir in std::fs::read_dir(&root).unwrap() {
        for f in std::fs::read_dir(dir.unwrap().path()).unwrap() {
            let p = f.unwrap().path();
            if p.extension().is_some_and(|e| e == "toml") {
                texts.push((p.display().to_string(), std::fs::read_to_string(&p).unwrap()));
            }
        }
    }
    assert!(texts.len() >= 20, "{} scenarios", texts.len());
    texts.push(("subtables".into(), with_subtables(50)));
    // Over 40 batches of oscillators, cut by schedule entries and by the batch size.
    texts.push(("subtables, many batches".into(), with_subtables(4000)));
    texts.push(("tricky".into(), "description = '''\n[[coupling]]\nfrom = \"x\"\n'''\nduration = 2.0\n[[oscillator]]\nname = \"a\"\n[[oscillator]]\nname = \"b\"\n[[disturbance]]\ntarget = [\n[\"a\"][0],\n]\nstart = 0.5\nend = 0.6\nvalue = 1.0\n".replace("[\"a\"][0]", "\"a\"")));
    texts.push(("multiline-array".into(), "duration = 2.0\n[[oscillator]]\nname = \"a\"\n[[oscillator]]\nname = \"b\"\n[[coupling]]\nfrom = \"a\"\nto = \"b\"\nw = -1.0\n[[schedule]]\ntarget = [\n  \"a\",\n  \"b\"\n]\nat = 1.0\nset = { c = 1.5 }\n[[coupling]]\nfrom = \"b\"\nto = \"a\"\nw = -1.0\n".into()));
    // 100 PGs all-to-all (9900 couplings, 70 batches: two windows): the same on 1 and 3 threads.
    let big = all_to_all(100);
    let (one, three) = (on_one_thread(|| cpgwalk::parse_toml_in_pieces(&big)), rayon::ThreadPoolBuilder::new().num_threads(3).build().unwrap().install(|| cpgwalk::parse_toml_in_pieces(&big)));
    assert_eq!(one.unwrap().unwrap(), three.unwrap().unwrap());
    texts.push(("100 PGs all-to-all".into(), big));
    for (label, text) in &texts {
        let whole = cpgwalk::parse_toml_whole(text);
        let pieces = cpgwalk::parse_toml_in_pieces(text).unwrap_or_else(|e| panic!("{label}: {e}"));
        match (whole, pieces) {
            (Ok(w), Some(p)) => assert_eq!(w, p, "{label}"),
            (w, p) => panic!("{label}: whole {w:?}, pieces {p:?}"),
        }
    }
}

/// An error in element 700 of a text parsed in pieces names `coupling[700]` and the whole
/// text's line, for a wrong type, an unknown key, a missing key and a compile error.
/// 3000 distinct couplings among 60 PGs, element 700 written as `body` (`duration` on line 20 001).
fn with_element_700(body: &str) -> String {
    // Comments before the first table (they are in the rest) pass 256 KiB.
    let mut s = "# padding\n".repeat(20_000) + "duration = 1.0\n";
    for i in 0..60 {
        s += &format!("[[oscillator]]\nname = \"p{i}\"\n");
    }
    for i in 0..3000 {
        let b = if i == 700 { body.to_string() } else { "w = -0.001\n".to_string() };
        let (from, j) = (i / 59, i % 59);
        s += &format!("[[coupling]]\nfrom = \"p{from}\"\nto = \"p{}\"\n{b}\n", if j >= from { j + 1 } else { j });
    }
    s
}

#[test]
fn errors_in_pieces_name_the_whole_texts_line_and_index() {
    for (label, body, key, msg) in [
        ("type", "w = \"x\"\n", "coupling[700].w", "invalid type"),
        ("unknown", "w = -0.001\nweight = 1.0\n", "coupling[700].weight", "unknown field"),
        ("range", "w = -11.0\n", "coupling[700].w", "-11"),
        ("missing", "", "coupling[700].w", "missing field"),
    ] {
        let t = with_element_700(body);
        assert!(t.len() > cpgwalk::scenario_split::WHOLE_UP_TO);
        let e = cpgwalk::compile_scenario_toml(&t).unwrap_err();
        let w = match cpgwalk::parse_toml_whole(&t) {
            Err(w) => w,
            Ok(spec) => cpgwalk::compile_scenario(&spec).unwrap_err(),
        };
        // The same key and line as the whole parse (as for a small text), and the right line.
        assert_eq!(e.key(), Some(key), "{label}: {e}");
        assert_eq!((e.key(), e.line()), (w.key(), w.line().or(e.line())), "{label}: pieces {e} / whole {w}");
        assert!(e.to_string().contains(msg), "{label}: {e}");
        let at = t.match_indices("[[coupling]]").nth(700).unwrap().0;
        let header = t[..at].matches('\n').count() + 1;
        let want = if body.is_empty() { header } else { header + 3 + body.lines().count() - 1 };
        assert_eq!(e.line(), Some(want), "{label}: {e}");
    }
    // An error in the rest: its line in the whole text.
    let t = with_element_700("w = 1.0\n").replacen("duration = 1.0", "duration = \"long\"", 1);
    let e = cpgwalk::parse_toml(&t).unwrap_err();
    assert_eq!((e.key(), e.line()), (Some("duration"), Some(20_001)), "{e}");
}

/// What cannot be parsed in pieces within bounds is refused, quickly and with small memory: a
/// rest over 256 KiB (`course = [[],[],…]`, which took 66× its size), one element over 64 KiB.
#[test]
fn pathological_structure_is_refused_within_bounds() {
    let course = format!("duration = 2.0\n[walker]\n[terrain]\ncourse = [{}]\n", "[],".repeat(2_000_000));
    let (peak, r) = peak_of(|| cpgwalk::parse_toml(&course));
    let e = r.unwrap_err().to_string();
    assert!(e.contains("other than the arrays of tables") && e.contains("262144 bytes"), "{e}");
    assert!(peak < course.len(), "peak {peak} for {} bytes", course.len());
    let names: Vec<String> = (0..20_000).map(|i| format!("\"p{i}\"")).collect();
    let mut text = disturbances(5000);
    text += &format!("[[disturbance]]\ntarget = [{}]\nstart = 0.0\nend = 1.0\nvalue = 0.1\n", names.join(", "));
    let e = cpgwalk::parse_toml(&text).unwrap_err();
    assert_eq!(e.key(), Some("disturbance[5000]"), "{e}");
    assert!(e.to_string().contains("at most 65536 bytes"), "{e}");
}

/// An array given both as `[[X]]` tables and inline, or a subtable away from its element, in
/// a text up to 8 MiB: the pieces give up (`None`) and `parse_toml` parses it whole, as TOML.
#[test]
fn texts_that_cannot_be_read_apart_are_parsed_whole() {
    let base = disturbances(5000);
    let mixed = base.replacen("duration = 1000.0\n", "duration = 1000.0\ndisturbance = [{ target = \"a\", start = 0.0, end = 0.1, value = 1.0 }]\n", 1);
    assert_eq!(cpgwalk::parse_toml_in_pieces(&mixed).unwrap(), None);
    let (w, p) = (cpgwalk::parse_toml_whole(&mixed).unwrap_err(), cpgwalk::parse_toml(&mixed).unwrap_err());
    assert_eq!(w.to_string(), p.to_string());
    // Even an empty inline array: TOML refuses the two forms, so the pieces must not accept it.
    let empty = base.replacen("duration = 1000.0\n", "duration = 1000.0\ndisturbance = []\n", 1);
    assert_eq!(cpgwalk::parse_toml_in_pieces(&empty).unwrap(), None);
    assert!(cpgwalk::parse_toml(&empty).is_err() && cpgwalk::parse_toml_whole(&empty).is_err());
    let away = base.replacen("[[disturbance]]", "[metrics]\nsteady_from = 1.0\n[oscillator.joint]\nM = 0.5\n[[disturbance]]", 1);
    assert_eq!(cpgwalk::parse_toml_in_pieces(&away).unwrap(), None);
    assert_eq!(format!("{:?}", cpgwalk::parse_toml(&away)), format!("{:?}", cpgwalk::parse_toml_whole(&away)));
}

//! The network rules `compile` enforces, at the sizes the format allows: oscillator names,
//! the 1000-oscillator limit, duplicate links (found by hashing: a 1000-PG all-to-all
//! network, 999 000 links, would need about 5·10¹¹ comparisons by linear search, hours
//! even in a release build), and the keys of each oscillator kind.

use cpgwalk::spec::{CouplingSpec, OscillatorSpec, Spec};
use cpgwalk::{compile, ScenarioError};

fn net(n: usize) -> Spec {
    Spec { duration: 0.01, oscillators: (0..n).map(|i| OscillatorSpec { name: format!("p{i}"), ..Default::default() }).collect(), ..Default::default() }
}

fn link(from: usize, to: usize, w: f64) -> CouplingSpec {
    CouplingSpec { from: format!("p{from}"), to: format!("p{to}"), w, symmetric: None }
}

/// Every ordered pair of `n` PGs, once, with a small inhibitory weight.
fn all_to_all(n: usize) -> Vec<CouplingSpec> {
    let mut v = Vec::with_capacity(n * (n - 1));
    for a in 0..n {
        for b in (0..n).filter(|&b| b != a) {
            v.push(link(a, b, -0.001));
        }
    }
    v
}

fn invalid(e: ScenarioError) -> (String, String, String) {
    match e {
        ScenarioError::Invalid { key, value, allowed, .. } => (key, value, allowed),
        other => panic!("expected an invalid value, got {other}"),
    }
}

#[test]
fn all_to_all_1000_compiles_and_a_duplicate_is_named() {
    let mut spec = net(1000);
    spec.couplings = all_to_all(1000);
    let m = compile(&spec).expect("1000 PGs all-to-all is allowed");
    assert_eq!(m.links.len(), 999_000);
    // The incoming-link index keeps every link, in file order within a receiver.
    assert!((0..1000).all(|i| (m.input_weight(i) - 0.999).abs() < 1e-9));
    // One more link that repeats the 500 000th one: named, with the coupling that made it.
    let (a, b) = (m.links[500_000].from, m.links[500_000].to);
    spec.couplings.push(link(a, b, -0.5));
    let (key, value, allowed) = invalid(compile(&spec).unwrap_err());
    assert_eq!(key, "coupling[999000].to");
    assert_eq!(value, format!("\"p{b}\""));
    assert_eq!(allowed, format!("duplicate link p{a} -> p{b} (already made by coupling[500000])"));
}

#[test]
fn a_symmetric_coupling_collides_with_its_reverse() {
    let mut spec = net(3);
    spec.couplings = vec![CouplingSpec { symmetric: Some(true), ..link(0, 1, -1.0) }, link(2, 0, -1.0), link(1, 0, -1.0)];
    let (key, _, allowed) = invalid(compile(&spec).unwrap_err());
    assert_eq!(key, "coupling[2].to");
    assert_eq!(allowed, "duplicate link p1 -> p0 (already made by coupling[0])");
}

#[test]
fn excitation_into_one_pg_sums_over_all_its_links() {
    // 1000 PGs, each sending +0.001 to p0: 0.999 into p0 is allowed; one more above 1 is not,
    // and the error names the last excitatory link into p0.
    let mut spec = net(1000);
    spec.couplings = (1..1000).map(|i| link(i, 0, 0.001)).collect();
    assert!(compile(&spec).is_ok());
    spec.couplings.push(link(1, 2, 0.5));
    spec.couplings[998].w = 0.01;
    let (key, value, allowed) = invalid(compile(&spec).unwrap_err());
    assert_eq!((key.as_str(), value.as_str()), ("coupling[998].w", "0.01"));
    assert!(allowed.starts_with("excitatory input into 'p0' sums to 1.00"), "{allowed}");
}

#[test]
fn at_most_1000_oscillators() {
    assert_eq!(compile(&net(1000)).unwrap().pgs.len(), 1000);
    let (key, value, allowed) = invalid(compile(&net(1001)).unwrap_err());
    assert_eq!((key.as_str(), value.as_str(), allowed.as_str()), ("oscillator", "1001", "at most 1000 oscillators"));
    let (key, _, allowed) = invalid(compile(&net(0)).unwrap_err());
    assert_eq!(key, "oscillator");
    assert!(allowed.contains("at least one"), "{allowed}");
}

#[test]
fn oscillator_name_rules() {
    for bad in ["", "a b", "a\tb", "a\nb", "a,b", "a\"b", "*", "a*"] {
        let mut spec = net(3);
        spec.oscillators[1].name = bad.to_string();
        let (key, value, allowed) = invalid(compile(&spec).unwrap_err());
        assert_eq!(key, "oscillator[1].name", "{bad:?}");
        assert_eq!(value, format!("\"{bad}\""));
        assert_eq!(allowed, "must be non-empty, without spaces, commas, quotes or '*'");
    }
    for good in ["LH", "leg-1", "hüfte", "x.y", "a_b", "ß'"] {
        let mut spec = net(3);
        spec.oscillators[1].name = good.to_string();
        assert_eq!(compile(&spec).unwrap().pgs[1].name, good);
    }
    let mut spec = net(4);
    spec.oscillators[3].name = "p1".into();
    let (key, value, allowed) = invalid(compile(&spec).unwrap_err());
    assert_eq!((key.as_str(), value.as_str(), allowed.as_str()), ("oscillator[3].name", "\"p1\"", "duplicate: oscillator[1] has the same name"));
}

fn rejected(text: &str) -> (String, String) {
    let e = cpgwalk::compile_toml(text).unwrap_err();
    (e.key().unwrap_or("").to_string(), e.to_string())
}

#[test]
fn each_kind_takes_only_its_own_keys() {
    let hopf = "duration = 1.0\n[[oscillator]]\nname = \"h\"\nkind = \"hopf\"\n";
    assert!(cpgwalk::compile_toml(hopf).is_ok());
    let cases = [
        ("duration = 1.0\n[[oscillator]]\nname = \"h\"\nkind = \"vanderpol\"\n", "oscillator[0].kind", "must be one of \"matsuoka\", \"hopf\""),
        ("duration = 1.0\n[[oscillator]]\nname = \"h\"\nkind = \"hopf\"\nT2 = 0.5\n", "oscillator[0].T2", "not a parameter of a hopf oscillator"),
        ("duration = 1.0\n[[oscillator]]\nname = \"m\"\nfrequency = 2.0\n", "oscillator[0].frequency", "not a parameter of a matsuoka oscillator"),
        ("duration = 1.0\n[[oscillator]]\nname = \"m\"\nkind = \"matsuoka\"\nrate = 2.0\n", "oscillator[0].rate", "not a parameter of a matsuoka oscillator"),
        ("duration = 1.0\n[[oscillator]]\nname = \"h\"\nkind = \"hopf\"\nfrequency = 50.0\n", "oscillator[0].frequency", "from 0.01 to 20 Hz"),
        ("duration = 1.0\n[[oscillator]]\nname = \"h\"\nkind = \"hopf\"\nrate = 0.0\n", "oscillator[0].rate", "from 0.01 to 1000"),
        ("duration = 1.0\n[[oscillator]]\nname = \"h\"\nkind = \"hopf\"\ninit = { v1 = 0.2 }\n", "oscillator[0].init.v1", "has no v1, v2"),
        (
            "duration = 1.0\n[[oscillator]]\nname = \"m\"\n[[oscillator]]\nname = \"h\"\nkind = \"hopf\"\n[[schedule]]\nat = 0.5\ntarget = \"*\"\nset = { T1 = 0.1 }\n",
            "schedule[0].set.T1",
            "not a parameter of 'h', a hopf oscillator",
        ),
        // Amplitude 10 at α = 1000: the cubic term is far too stiff for dt = 1 ms.
        ("duration = 1.0\n[[oscillator]]\nname = \"h\"\nkind = \"hopf\"\nc = 10.0\nrate = 1000.0\n", "dt", "too large for oscillator 'h'"),
    ];
    for (text, key, needle) in cases {
        let (k, msg) = rejected(text);
        assert_eq!(k, key, "{msg}");
        assert!(msg.contains(needle), "expected {needle:?} in: {msg}");
    }
    // A Matsuoka parameter scheduled only on the Matsuoka PG of a mixed network is fine, and a
    // live change refuses it on the Hopf PG.
    let mixed = "duration = 1.0\n[[oscillator]]\nname = \"m\"\n[[oscillator]]\nname = \"h\"\nkind = \"hopf\"\n[[schedule]]\nat = 0.5\ntarget = \"m\"\nset = { T1 = 0.1, c = 0.5 }\n";
    let (_s, model) = cpgwalk::compile_toml(mixed).unwrap();
    let mut st = cpgwalk::State::new(&model);
    let err = st.set_param(&model, 1, cpgwalk::Param::W, 2.5).unwrap_err();
    assert!(err.contains("W is not a parameter of PG 'h', a hopf oscillator"), "{err}");
    st.set_param(&model, 1, cpgwalk::Param::C, 0.7).unwrap();
    assert_eq!(st.params[1].pg.c, 0.7);
}

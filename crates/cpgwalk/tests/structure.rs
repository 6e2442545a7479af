//! The core's structure (issue 15): no function in `crates/cpgwalk/src` longer than
//! [`MAX_FN_LINES`] lines, no import cycle among its modules, and the walker's modules layered
//! vec2 → body → terrain → gait → swing/stairs/auto → walker. The sources are parsed with
//! `syn`; a module depends on another when it names it by a `crate::` path (a `use` or an
//! inline path, test code included).

use std::collections::BTreeMap;
use std::path::Path;
use syn::visit::Visit;

/// Longest function allowed, in lines from `fn` to its closing brace.
const MAX_FN_LINES: usize = 80;

/// Functions allowed to be longer, and why.
const LONG_ALLOWED: &[(&str, &str, &str)] = &[(
    "integrator.rs",
    "advance",
    "the fused RK4: each stage writes the next point and the weighted sum in one pass over the network (ARCHITECTURE.md, Decisions)",
)];

/// Long functions in files other helpers own in issue 15 (the network `compile` is split with
/// the oscillator seam, `run_walker` with the one run output type). Listed so this branch
/// stays green until they land; an entry that is no longer long fails the test, so the list
/// is emptied as they do.
const NOT_YET_SPLIT: &[(&str, &str)] = &[];

/// The walker's layers, lowest first: a module may use modules of its own or a lower layer.
const LAYERS: &[&[&str]] = &[&["vec2"], &["body", "foot"], &["terrain"], &["gait"], &["swing", "stairs", "stance", "auto", "trail", "foot_stance", "arms", "toe_lift", "landing"], &["walker"]];

/// One function: where it is and how long.
#[derive(Debug)]
struct FnLen {
    /// The file, relative to `src/` (`walker.rs`, `walker/swing_phase.rs`).
    file: String,
    name: String,
    line: usize,
    lines: usize,
}

#[derive(Default)]
struct Scan {
    fns: Vec<FnLen>,
    uses: Vec<String>,
}

impl Scan {
    fn block(&mut self, name: &syn::Ident, block: &syn::Block) {
        let start = name.span().start().line;
        let end = block.brace_token.span.close().end().line;
        self.fns.push(FnLen { file: String::new(), name: name.to_string(), line: start, lines: end + 1 - start });
    }
}

impl<'a> Visit<'a> for Scan {
    fn visit_item_fn(&mut self, f: &'a syn::ItemFn) {
        self.block(&f.sig.ident, &f.block);
        syn::visit::visit_item_fn(self, f);
    }
    fn visit_impl_item_fn(&mut self, f: &'a syn::ImplItemFn) {
        self.block(&f.sig.ident, &f.block);
        syn::visit::visit_impl_item_fn(self, f);
    }
    fn visit_trait_item_fn(&mut self, f: &'a syn::TraitItemFn) {
        if let Some(b) = &f.default {
            self.block(&f.sig.ident, b);
        }
        syn::visit::visit_trait_item_fn(self, f);
    }
    fn visit_path(&mut self, p: &'a syn::Path) {
        let mut it = p.segments.iter();
        if let (Some(first), Some(second)) = (it.next(), it.next()) {
            if first.ident == "crate" {
                self.uses.push(second.ident.to_string());
            }
        }
        syn::visit::visit_path(self, p);
    }
    fn visit_item_use(&mut self, u: &'a syn::ItemUse) {
        if let syn::UseTree::Path(p) = &u.tree {
            if p.ident == "crate" {
                use_targets(&p.tree, &mut self.uses);
            }
        }
    }
}

/// The modules a `use crate::…` tree names (its first segments after `crate`).
fn use_targets(t: &syn::UseTree, out: &mut Vec<String>) {
    match t {
        syn::UseTree::Path(p) => out.push(p.ident.to_string()),
        syn::UseTree::Name(n) => out.push(n.ident.to_string()),
        syn::UseTree::Rename(r) => out.push(r.ident.to_string()),
        syn::UseTree::Group(g) => g.items.iter().for_each(|i| use_targets(i, out)),
        syn::UseTree::Glob(_) => {}
    }
}

fn scan(text: &str) -> Scan {
    let file = syn::parse_file(text).expect("the source parses");
    let mut s = Scan::default();
    s.visit_file(&file);
    s
}

/// Every module of the core (file stem → its scan); `lib.rs` is the crate root, not a module.
/// A module's child files (`src/walker/*.rs`: `mod` items of `walker.rs`, parts of the one
/// module split for length) count as that module: their functions are measured, their
/// imports are the module's.
fn modules() -> BTreeMap<String, Scan> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let mut out: BTreeMap<String, Scan> = BTreeMap::new();
    let mut add = |module: String, file: String, path: &Path| {
        let mut s = scan(&std::fs::read_to_string(path).unwrap());
        s.fns.iter_mut().for_each(|f| f.file = file.clone());
        let m = out.entry(module).or_default();
        m.fns.extend(s.fns);
        m.uses.extend(s.uses);
    };
    for e in std::fs::read_dir(&dir).unwrap() {
        let p = e.unwrap().path();
        let stem = p.file_stem().unwrap().to_string_lossy().to_string();
        if p.is_dir() {
            assert!(dir.join(format!("{stem}.rs")).exists(), "{}: a directory of src/ holds the child modules of its .rs file", p.display());
            for c in std::fs::read_dir(&p).unwrap() {
                let c = c.unwrap().path();
                assert!(c.extension().is_some_and(|x| x == "rs"), "{}: the checks expect .rs files", c.display());
                add(stem.clone(), format!("{stem}/{}", c.file_name().unwrap().to_string_lossy()), &c);
            }
            continue;
        }
        assert!(p.extension().is_some_and(|x| x == "rs"), "{}: the checks expect src/ of .rs files", p.display());
        if stem != "lib" {
            add(stem.clone(), format!("{stem}.rs"), &p);
        }
    }
    out
}

/// The dependency graph: module → the other modules it names.
fn graph(mods: &BTreeMap<String, Scan>) -> BTreeMap<String, Vec<String>> {
    mods.iter()
        .map(|(m, s)| {
            let mut to: Vec<String> = s.uses.iter().filter(|u| *u != m && mods.contains_key(*u)).cloned().collect();
            to.sort();
            to.dedup();
            (m.clone(), to)
        })
        .collect()
}

/// A cycle in the graph (its modules in order, the first repeated at the end), if any.
fn find_cycle(g: &BTreeMap<String, Vec<String>>) -> Option<Vec<String>> {
    // 0 = not seen, 1 = on the current path, 2 = done.
    fn dfs(n: &str, g: &BTreeMap<String, Vec<String>>, mark: &mut BTreeMap<String, u8>, path: &mut Vec<String>) -> Option<Vec<String>> {
        mark.insert(n.to_string(), 1);
        path.push(n.to_string());
        for m in g.get(n).into_iter().flatten() {
            match mark.get(m).copied().unwrap_or(0) {
                1 => {
                    let i = path.iter().position(|p| p == m).unwrap();
                    let mut c = path[i..].to_vec();
                    c.push(m.clone());
                    return Some(c);
                }
                0 => {
                    if let Some(c) = dfs(m, g, mark, path) {
                        return Some(c);
                    }
                }
                _ => {}
            }
        }
        path.pop();
        mark.insert(n.to_string(), 2);
        None
    }
    let mut mark = BTreeMap::new();
    for n in g.keys() {
        if mark.get(n).copied().unwrap_or(0) == 0 {
            if let Some(c) = dfs(n, g, &mut mark, &mut Vec::new()) {
                return Some(c);
            }
        }
    }
    None
}

/// Edges that go up the layers (a lower module using a higher one).
fn layer_violations(g: &BTreeMap<String, Vec<String>>) -> Vec<String> {
    let rank = |m: &str| LAYERS.iter().position(|l| l.contains(&m));
    let mut bad = Vec::new();
    for (from, tos) in g {
        for to in tos {
            if let (Some(a), Some(b)) = (rank(from), rank(to)) {
                if b > a {
                    bad.push(format!("{from} -> {to}"));
                }
            }
        }
    }
    bad
}

#[test]
fn no_function_is_longer_than_the_limit() {
    let mut long = Vec::new();
    let mut pending = Vec::new();
    for s in modules().into_values() {
        for f in &s.fns {
            let file = &f.file;
            let allowed = LONG_ALLOWED.iter().any(|(fl, name, _)| fl == file && *name == f.name);
            let not_yet = NOT_YET_SPLIT.iter().any(|(fl, name)| fl == file && *name == f.name);
            if f.lines > MAX_FN_LINES && !allowed && !not_yet {
                long.push(format!("{file}:{} fn {} is {} lines", f.line, f.name, f.lines));
            }
            if f.lines > MAX_FN_LINES && not_yet {
                pending.push((file.clone(), f.name.clone()));
            }
        }
    }
    assert!(long.is_empty(), "functions longer than {MAX_FN_LINES} lines:\n{}", long.join("\n"));
    let done: Vec<_> = NOT_YET_SPLIT.iter().filter(|(fl, name)| !pending.iter().any(|(pf, pn)| pf == fl && pn == name)).collect();
    assert!(done.is_empty(), "split now (or gone): remove from NOT_YET_SPLIT: {done:?}");
}

#[test]
fn the_core_has_no_import_cycle() {
    let g = graph(&modules());
    assert!(g.contains_key("walker") && g["walker"].contains(&"swing".to_string()), "the scan sees the walker's imports: {g:?}");
    // The walker's child files are its: `trail` is used only by `walker/swing_phase.rs`.
    assert!(g["walker"].contains(&"trail".to_string()), "the scan sees the walker's child files: {g:?}");
    assert!(modules()["walker"].fns.iter().any(|f| f.file == "walker/swing_phase.rs" && f.name == "touch_down"));
    if let Some(c) = find_cycle(&g) {
        panic!("import cycle: {}", c.join(" -> "));
    }
}

#[test]
fn the_walker_modules_are_layered() {
    let g = graph(&modules());
    let bad = layer_violations(&g);
    assert!(bad.is_empty(), "a lower layer uses a higher one: {bad:?} (layers, lowest first: {LAYERS:?})");
}

// The checks themselves can fail.

#[test]
fn the_scan_measures_functions_and_sees_crate_paths() {
    let s = scan("use crate::a::{b, c::D};\nuse crate::{e, f as g};\nfn one() {\n    let x = crate::h::k();\n}\nimpl X {\n    fn two(&self) {}\n}\n");
    let fns: Vec<(&str, usize)> = s.fns.iter().map(|f| (f.name.as_str(), f.lines)).collect();
    assert_eq!(fns, [("one", 3), ("two", 1)]);
    let mut u = s.uses.clone();
    u.sort();
    u.dedup();
    assert_eq!(u, ["a", "e", "f", "h"]);
}

#[test]
fn a_cycle_and_an_upward_edge_are_found() {
    let g = |edges: &[(&str, &str)]| {
        let mut g: BTreeMap<String, Vec<String>> = BTreeMap::new();
        for (a, b) in edges {
            g.entry(a.to_string()).or_default().push(b.to_string());
            g.entry(b.to_string()).or_default();
        }
        g
    };
    assert_eq!(find_cycle(&g(&[("walker", "swing"), ("swing", "body"), ("body", "vec2")])), None);
    assert_eq!(find_cycle(&g(&[("walker", "swing"), ("swing", "body"), ("body", "walker")])), Some(vec!["body".into(), "walker".into(), "swing".into(), "body".into()]));
    assert!(layer_violations(&g(&[("walker", "swing"), ("swing", "stairs")])).is_empty());
    assert_eq!(layer_violations(&g(&[("swing", "walker"), ("body", "vec2")])), ["swing -> walker"]);
}

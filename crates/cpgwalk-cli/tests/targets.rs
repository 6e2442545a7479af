//! Output targets of `cpgwalk run` (issue: "output targets that are not files"): only regular
//! files and new paths are written; devices, FIFOs and two outputs on one file are refused with
//! exit code 2 before the run, naming the path; symlinks are written through; concurrent runs
//! into one `--out` never mix; what a killed run left is cleaned.

use std::fs;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

fn scratch(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("cpgwalk-targets-{}-{name}", std::process::id()));
    let _ = fs::remove_dir_all(&d);
    fs::create_dir_all(&d).unwrap();
    d
}

fn walker() -> PathBuf {
    root().join("scenarios/paper/fig08_flat_arms.toml")
}

fn run(dir: &Path, args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_cpgwalk")).current_dir(dir).arg("run").arg(walker()).args(["--quiet"]).args(args).output().unwrap()
}

fn refused(o: &Output, needles: &[&str]) {
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{err}");
    for n in needles {
        assert!(err.contains(n), "stderr lacks {n:?}: {err}");
    }
}

fn is_root() -> bool {
    Command::new("id").arg("-u").output().map(|o| o.stdout == b"0\n").unwrap_or(false)
}

/// The reproducer: `mknod x c 1 3; cpgwalk run w.toml --out o --bvh x` renamed the device aside
/// and put a regular file in its place, with exit code 0.
#[test]
fn output_target_device_is_refused_and_kept() {
    use std::os::unix::fs::FileTypeExt;
    let d = scratch("device");
    if !is_root() {
        // CI runs as root: there a skip would hide the reproducer, so it fails instead.
        assert!(std::env::var_os("CI").is_none(), "CI must run as root for the device-node case");
        eprintln!("not root: mknod is not possible; the FIFO and socket cases still run");
        return;
    }
    assert!(Command::new("mknod").arg(d.join("x")).args(["c", "1", "3"]).status().unwrap().success());
    for flag in ["--bvh", "--glb", "--gif"] {
        refused(&run(&d, &["--out", "o", flag, "x"]), &[flag, "x is a character device"]);
        assert!(fs::symlink_metadata(d.join("x")).unwrap().file_type().is_char_device());
    }
    assert!(!d.join("o").exists(), "nothing is written");
    refused(&run(&d, &["--out", "/dev/null"]), &["/dev/null is a character device, not a directory"]);
}

#[test]
fn output_target_fifo_socket_and_directory_are_refused() {
    let d = scratch("fifo");
    assert!(Command::new("mkfifo").arg(d.join("pipe")).status().unwrap().success());
    let _sock = std::os::unix::net::UnixListener::bind(d.join("sock")).unwrap();
    fs::create_dir(d.join("dir")).unwrap();
    refused(&run(&d, &["--out", "o", "--bvh", "pipe"]), &["--bvh", "pipe is a FIFO"]);
    refused(&run(&d, &["--out", "o", "--glb", "sock"]), &["--glb", "sock is a socket"]);
    refused(&run(&d, &["--out", "o", "--gif", "dir"]), &["--gif", "dir is a directory"]);
    std::os::unix::fs::symlink("pipe", d.join("link")).unwrap();
    refused(&run(&d, &["--out", "o", "--bvh", "link"]), &["pipe is a FIFO", "through the symlink link"]);
    assert!(!d.join("o").exists(), "nothing is written");
}

/// `--bvh` equal to `--glb`, or to `out/trajectory.csv`, said "No such file or directory".
#[test]
fn output_target_named_twice_is_refused_naming_both() {
    let d = scratch("twice");
    refused(&run(&d, &["--out", "o", "--bvh", "a", "--glb", "./a"]), &["--bvh", "--glb", "same file"]);
    refused(&run(&d, &["--out", "o", "--bvh", "o/trajectory.csv"]), &["--out trajectory.csv", "--bvh", "same file"]);
    assert!(!d.join("o").exists() && !d.join("a").exists());
}

#[test]
fn output_target_symlink_is_written_through_and_kept() {
    let d = scratch("symlink");
    std::os::unix::fs::symlink("real.bvh", d.join("walk.bvh")).unwrap();
    let o = run(&d, &["--out", "o", "--bvh", "walk.bvh"]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert!(fs::symlink_metadata(d.join("walk.bvh")).unwrap().file_type().is_symlink());
    assert!(fs::read_to_string(d.join("real.bvh")).unwrap().starts_with("HIERARCHY"));
}

#[test]
fn output_leftovers_of_a_killed_run_are_cleaned() {
    let d = scratch("leftovers");
    fs::create_dir(d.join("o")).unwrap();
    for n in [".trajectory.csv.cpgwalk-tmp-4194000", ".strobe.png.cpgwalk-tmp-77", ".trajectory.csv.tmp-4194000", ".metrics.json.bak-4194000"] {
        fs::write(d.join("o").join(n), b"partial").unwrap();
    }
    assert!(run(&d, &["--out", "o"]).status.success());
    let hidden: Vec<String> = fs::read_dir(d.join("o")).unwrap().flatten().map(|e| e.file_name().to_string_lossy().into_owned()).filter(|n| n.starts_with('.')).collect();
    // Old-style names (before the cpgwalk- marker) go only for a file this run writes.
    assert!(hidden.is_empty(), "{hidden:?}");
}

/// Two runs of different scenarios into one `--out` at the same time, several times: the
/// trajectory and the metrics that are left always come from the same run.
#[test]
fn output_two_runs_into_one_out_never_mix() {
    let d = scratch("concurrent");
    let scenarios = [walker(), root().join("scenarios/paper/fig09_c_change.toml")];
    let mut reference = Vec::new();
    for (i, s) in scenarios.iter().enumerate() {
        let out = d.join(format!("ref{i}"));
        assert!(Command::new(env!("CARGO_BIN_EXE_cpgwalk")).arg("run").arg(s).arg("--out").arg(&out).arg("--quiet").status().unwrap().success());
        reference.push((fs::read(out.join("trajectory.csv")).unwrap(), fs::read(out.join("metrics.json")).unwrap()));
    }
    for round in 0..4 {
        let out = d.join("shared");
        let kids: Vec<_> = scenarios.iter().map(|s| Command::new(env!("CARGO_BIN_EXE_cpgwalk")).arg("run").arg(s).arg("--out").arg(&out).arg("--quiet").spawn().unwrap()).collect();
        for mut k in kids {
            assert!(k.wait().unwrap().success());
        }
        let got = (fs::read(out.join("trajectory.csv")).unwrap(), fs::read(out.join("metrics.json")).unwrap());
        assert!(reference.contains(&got), "round {round}: trajectory.csv and metrics.json come from different runs");
    }
}

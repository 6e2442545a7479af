//! What an output may be written to, decided before anything is written.
//!
//! The rules (docs/reliability.md, "Output targets"):
//! - A target is a regular file (replaced) or a path that does not exist yet (created).
//! - A device, FIFO, socket or directory is refused, naming the path and what it is: renaming a
//!   file over `/dev/null` as root would destroy it.
//! - A symlink is written through: the file it points to is written (created if the link dangles)
//!   and the link itself is kept. A chain of more than 40 links is refused.
//! - Two outputs that resolve to the same file are refused, naming both.
//! - An existing ancestor that is not a directory is refused.

use crate::atomic::ExportError;
use std::fs;
use std::path::{Component, Path, PathBuf};

/// The longest chain of symlinks followed, as Linux's `MAXSYMLINKS`.
const MAX_LINKS: usize = 40;

fn refused(path: &Path, reason: impl Into<String>) -> ExportError {
    ExportError::Target { path: path.to_path_buf(), reason: reason.into() }
}

/// What an existing non-regular file is, in words.
fn kind_of(ft: fs::FileType) -> &'static str {
    #[cfg(unix)]
    {
        use std::os::unix::fs::FileTypeExt;
        if ft.is_char_device() {
            return "a character device";
        }
        if ft.is_block_device() {
            return "a block device";
        }
        if ft.is_fifo() {
            return "a FIFO (named pipe)";
        }
        if ft.is_socket() {
            return "a socket";
        }
    }
    if ft.is_dir() {
        "a directory"
    } else {
        "not a regular file"
    }
}

/// `path` made absolute and with `.` and `..` removed lexically (for comparing targets).
fn normalize(path: &Path) -> PathBuf {
    let abs = std::path::absolute(path).unwrap_or_else(|_| path.to_path_buf());
    let mut out = PathBuf::new();
    for c in abs.components() {
        match c {
            Component::ParentDir => {
                out.pop();
            }
            Component::CurDir => {}
            other => out.push(other),
        }
    }
    out
}

/// Follows `path` through any symlinks to the file that will really be written, and checks that
/// it is a regular file or does not exist, and that no existing ancestor is something else than
/// a directory. Returns the resolved path (equal to `path` when it is no symlink).
pub fn resolve(path: &Path) -> Result<PathBuf, ExportError> {
    let mut p = path.to_path_buf();
    for _ in 0..=MAX_LINKS {
        match fs::symlink_metadata(&p) {
            Ok(m) if m.file_type().is_symlink() => {
                let link = fs::read_link(&p).map_err(|source| ExportError::Io { path: p.clone(), source })?;
                p = match p.parent() {
                    Some(dir) if link.is_relative() => dir.join(link),
                    _ => link,
                };
            }
            Ok(m) if m.file_type().is_file() => return Ok(p),
            Ok(m) => {
                let via = if p == path { String::new() } else { format!(" (through the symlink {})", path.display()) };
                return Err(refused(path, format!("{} is {}{via}: outputs are written only to regular files or new paths", p.display(), kind_of(m.file_type()))));
            }
            Err(_) => {
                check_ancestors(path, &p)?;
                return Ok(p);
            }
        }
    }
    Err(refused(path, format!("more than {MAX_LINKS} levels of symbolic links")))
}

/// The nearest existing ancestor of a new path `p` must be a directory.
fn check_ancestors(named: &Path, p: &Path) -> Result<(), ExportError> {
    for a in p.ancestors().skip(1).filter(|a| !a.as_os_str().is_empty()) {
        if let Ok(m) = fs::metadata(a) {
            if !m.is_dir() {
                return Err(refused(named, format!("{} is {}, not a directory", a.display(), kind_of(m.file_type()))));
            }
            break;
        }
    }
    Ok(())
}

/// Checks every `(what, path)` before anything runs or is written: each must pass [`resolve`],
/// and no two may resolve to the same file. `what` names the option that gave the path (for
/// example `--bvh`), for the message.
pub fn check_targets<S: AsRef<str>>(targets: &[(S, PathBuf)]) -> Result<(), ExportError> {
    checked(targets, true).map(|_| ())
}

/// [`check_targets`], returning each target's resolved path (what [`resolve`] gives) for the
/// writer; `name` puts the option in front of a refusal's path.
pub(crate) fn checked<S: AsRef<str>>(targets: &[(S, PathBuf)], name: bool) -> Result<Vec<PathBuf>, ExportError> {
    let mut seen: Vec<(PathBuf, &str, &Path)> = Vec::with_capacity(targets.len());
    let mut resolved = Vec::with_capacity(targets.len());
    for (what, path) in targets {
        let r = resolve(path).map_err(|e| if name { e.named(what.as_ref()) } else { e })?;
        let real = normalize(&r);
        if let Some((_, other, other_path)) = seen.iter().find(|(n, _, _)| *n == real) {
            return Err(refused(path, format!("{} ({}) and {} ({}) are the same file: each output needs a path of its own", other, other_path.display(), what.as_ref(), path.display())));
        }
        seen.push((real, what.as_ref(), path));
        resolved.push(r);
    }
    Ok(resolved)
}

#[cfg(all(test, unix))]
mod tests {
    use super::*;
    use std::os::unix::fs::symlink;

    fn dir(name: &str) -> PathBuf {
        let d = std::env::temp_dir().join(format!("cpgwalk-targets-{}-{name}", std::process::id()));
        let _ = fs::remove_dir_all(&d);
        fs::create_dir_all(&d).unwrap();
        d
    }

    #[test]
    fn regular_files_and_new_paths_pass() {
        let d = dir("ok");
        fs::write(d.join("a"), b"x").unwrap();
        assert_eq!(resolve(&d.join("a")).unwrap(), d.join("a"));
        assert_eq!(resolve(&d.join("new/deeper/b")).unwrap(), d.join("new/deeper/b"));
    }

    #[test]
    fn a_fifo_a_socket_and_a_directory_are_refused_by_name() {
        let d = dir("kinds");
        assert!(std::process::Command::new("mkfifo").arg(d.join("fifo")).status().unwrap().success());
        let _sock = std::os::unix::net::UnixListener::bind(d.join("sock")).unwrap();
        fs::create_dir(d.join("sub")).unwrap();
        for (name, what) in [("fifo", "FIFO"), ("sock", "socket"), ("sub", "directory")] {
            let e = resolve(&d.join(name)).unwrap_err().to_string();
            assert!(e.contains(what) && e.contains(name), "{e}");
        }
        assert!(resolve(&Path::new("/dev/null").to_path_buf()).unwrap_err().to_string().contains("character device"));
    }

    #[test]
    fn symlinks_are_followed_to_what_they_name() {
        let d = dir("links");
        fs::write(d.join("real"), b"x").unwrap();
        symlink("real", d.join("link")).unwrap();
        symlink(d.join("missing"), d.join("dangling")).unwrap();
        symlink("/dev/null", d.join("null")).unwrap();
        symlink("loop", d.join("loop")).unwrap();
        assert_eq!(resolve(&d.join("link")).unwrap(), d.join("real"));
        assert_eq!(resolve(&d.join("dangling")).unwrap(), d.join("missing"));
        let e = resolve(&d.join("null")).unwrap_err().to_string();
        assert!(e.contains("character device") && e.contains("through the symlink"), "{e}");
        assert!(resolve(&d.join("loop")).unwrap_err().to_string().contains("levels of symbolic links"));
    }

    #[test]
    fn a_file_as_a_parent_is_refused() {
        let d = dir("parent");
        fs::write(d.join("f"), b"x").unwrap();
        let e = resolve(&d.join("f/x.bvh")).unwrap_err().to_string();
        assert!(e.contains("not a directory"), "{e}");
    }

    #[test]
    fn two_outputs_on_one_file_are_refused_naming_both() {
        let d = dir("same");
        symlink("b.bvh", d.join("a.bvh")).unwrap();
        let e = check_targets(&[("--bvh", d.join("a.bvh")), ("--glb", d.join("sub/../b.bvh"))]).unwrap_err().to_string();
        assert!(e.contains("--bvh") && e.contains("--glb") && e.contains("same file"), "{e}");
        assert!(check_targets(&[("--bvh", d.join("a.bvh")), ("--glb", d.join("c.glb"))]).is_ok());
    }
}

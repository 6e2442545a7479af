//! All-or-nothing output: every file goes to a temporary name beside its target, and only
//! when all of them are written are they renamed into place.

use std::fs;
use std::io::Write;
use std::path::{Path, PathBuf};
use thiserror::Error;

/// Failure to write outputs. Nothing is left behind when this is returned.
#[derive(Debug, Error)]
pub enum ExportError {
    /// An IO error on a path.
    #[error("cannot write {path}: {source}")]
    Io {
        /// The path being written.
        path: PathBuf,
        /// The cause.
        source: std::io::Error,
    },
    /// A renderer failed.
    #[error("cannot render {what}: {message}")]
    Render {
        /// Which output.
        what: &'static str,
        /// Why.
        message: String,
    },
}

fn io(path: &Path) -> impl FnOnce(std::io::Error) -> ExportError + '_ {
    move |source| ExportError::Io { path: path.to_path_buf(), source }
}

/// A hidden sibling name: `.NAME.SUFFIX-PID`.
fn with_suffix(path: &Path, suffix: &str) -> PathBuf {
    let name = path.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default();
    path.with_file_name(format!(".{name}.{suffix}-{}", std::process::id()))
}

/// Creates `dir` and its missing parents, recording the ones it made (deepest last).
fn create_dirs(dir: &Path, made: &mut Vec<PathBuf>) -> Result<(), ExportError> {
    let missing: Vec<PathBuf> = dir.ancestors().take_while(|a| !a.as_os_str().is_empty() && !a.exists()).map(Path::to_path_buf).collect();
    let result = fs::create_dir_all(dir).map_err(io(dir));
    made.extend(missing.into_iter().rev().filter(|d| d.is_dir()));
    result
}

/// Removes the directories `create_dirs` made, deepest first, if they are empty.
fn remove_dirs(made: &[PathBuf]) {
    for d in made.iter().rev() {
        let _ = fs::remove_dir(d);
    }
}

/// Writes every `(path, bytes)` atomically: parents are created, each file goes to a
/// temporary name first, and all are moved into place only after all were written. If moving
/// one fails, the ones already moved are put back: on error no new file (nor a directory made
/// for one) is left behind and every existing file keeps its old content.
pub fn write_files(files: &[(PathBuf, Vec<u8>)]) -> Result<(), ExportError> {
    let mut made: Vec<PathBuf> = Vec::new();
    let result = write_all(files, &mut made);
    if result.is_err() {
        remove_dirs(&made);
    }
    result
}

fn write_all(files: &[(PathBuf, Vec<u8>)], made: &mut Vec<PathBuf>) -> Result<(), ExportError> {
    let mut temps: Vec<PathBuf> = Vec::new();
    let written = (|| {
        for (path, bytes) in files {
            if path.is_dir() {
                return Err(ExportError::Io { path: path.clone(), source: std::io::Error::other("is a directory") });
            }
            if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
                create_dirs(dir, made)?;
            }
            let tmp = with_suffix(path, "tmp");
            let mut f = fs::File::create(&tmp).map_err(io(path))?;
            temps.push(tmp.clone());
            f.write_all(bytes).map_err(io(path))?;
            f.sync_all().map_err(io(path))?;
        }
        Ok(())
    })();
    if let Err(e) = written {
        for t in &temps {
            let _ = fs::remove_file(t);
        }
        return Err(e);
    }
    // Move into place, keeping the old files aside until every move has worked.
    let mut done: Vec<(PathBuf, Option<PathBuf>)> = Vec::new();
    let mut failure = None;
    for ((path, _), tmp) in files.iter().zip(&temps) {
        let backup = if path.exists() {
            let b = with_suffix(path, "bak");
            if let Err(e) = fs::rename(path, &b) {
                failure = Some(ExportError::Io { path: path.clone(), source: e });
                break;
            }
            Some(b)
        } else {
            None
        };
        if let Err(e) = fs::rename(tmp, path) {
            if let Some(b) = &backup {
                let _ = fs::rename(b, path);
            }
            failure = Some(ExportError::Io { path: path.clone(), source: e });
            break;
        }
        done.push((path.clone(), backup));
    }
    match failure {
        None => {
            for (_, b) in done {
                if let Some(b) = b {
                    let _ = fs::remove_file(b);
                }
            }
            Ok(())
        }
        Some(e) => {
            for (path, b) in done.into_iter().rev() {
                match b {
                    Some(b) => {
                        let _ = fs::rename(b, &path);
                    }
                    None => {
                        let _ = fs::remove_file(&path);
                    }
                }
            }
            for t in &temps {
                let _ = fs::remove_file(t);
            }
            Err(e)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn writes_all_or_nothing() {
        let dir = std::env::temp_dir().join(format!("cpgwalk-atomic-{}", std::process::id()));
        let _ = fs::remove_dir_all(&dir);
        let ok = dir.join("a.txt");
        write_files(&[(ok.clone(), b"one".to_vec())]).unwrap();
        assert_eq!(fs::read(&ok).unwrap(), b"one");
        // The second target is a directory: the whole batch fails and a.txt keeps its content.
        let blocked = dir.join("sub");
        fs::create_dir_all(blocked.join("x")).unwrap();
        let err = write_files(&[(ok.clone(), b"two".to_vec()), (blocked.clone(), b"x".to_vec())]);
        assert!(err.is_err());
        assert_eq!(fs::read(&ok).unwrap(), b"one");
        let leftovers: Vec<_> = fs::read_dir(&dir).unwrap().filter_map(|e| e.ok()).filter(|e| e.file_name().to_string_lossy().starts_with('.')).collect();
        assert!(leftovers.is_empty(), "{leftovers:?}");
        // Directories made for a failed batch are removed again; ones that existed stay.
        let deep = dir.join("made/deeper/c.txt");
        assert!(write_files(&[(deep.clone(), b"c".to_vec()), (blocked.clone(), b"x".to_vec())]).is_err());
        assert!(!dir.join("made").exists() && blocked.join("x").is_dir());
        // A successful batch replaces existing files and removes the set-aside old ones.
        let new = dir.join("new.txt");
        write_files(&[(new.clone(), b"n".to_vec()), (ok.clone(), b"three".to_vec())]).unwrap();
        assert_eq!(fs::read(&ok).unwrap(), b"three");
        assert_eq!(fs::read(&new).unwrap(), b"n");
        assert!(fs::read_dir(&dir).unwrap().filter_map(|e| e.ok()).all(|e| !e.file_name().to_string_lossy().starts_with('.')));
        fs::remove_dir_all(&dir).unwrap();
    }
}

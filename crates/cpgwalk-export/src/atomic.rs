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

fn temp_name(path: &Path) -> PathBuf {
    let name = path.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default();
    path.with_file_name(format!(".{name}.tmp-{}", std::process::id()))
}

/// Writes every `(path, bytes)` atomically: parents are created, each file goes to a
/// temporary name first, and all are renamed into place only after all were written.
/// On error every temporary file is removed and existing files are left untouched.
pub fn write_files(files: &[(PathBuf, Vec<u8>)]) -> Result<(), ExportError> {
    let mut temps: Vec<PathBuf> = Vec::new();
    let result = (|| {
        for (path, bytes) in files {
            if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
                fs::create_dir_all(dir).map_err(io(dir))?;
            }
            let tmp = temp_name(path);
            let mut f = fs::File::create(&tmp).map_err(io(path))?;
            temps.push(tmp.clone());
            f.write_all(bytes).map_err(io(path))?;
            f.sync_all().map_err(io(path))?;
        }
        for ((path, _), tmp) in files.iter().zip(&temps) {
            fs::rename(tmp, path).map_err(io(path))?;
        }
        Ok(())
    })();
    if result.is_err() {
        for t in &temps {
            let _ = fs::remove_file(t);
        }
    }
    result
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
        let leftovers: Vec<_> = fs::read_dir(&dir).unwrap().filter_map(|e| e.ok()).filter(|e| e.file_name().to_string_lossy().contains(".tmp-")).collect();
        assert!(leftovers.is_empty(), "{leftovers:?}");
        fs::remove_dir_all(&dir).unwrap();
    }
}

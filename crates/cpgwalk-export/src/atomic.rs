//! All-or-nothing output: every file goes to a temporary name beside its target, and only
//! when all of them are written are they renamed into place. A [`FileSet`] streams each file into
//! its temporary name as it is made (an hour's trajectory or animation is never held whole in
//! memory); [`write_files`] writes bytes already made.
//!
//! Each directory written into is locked (an exclusive `flock` on the directory) for the whole
//! write (for `cpgwalk run`, from its start), so two runs into the same place never leave a mix of their files: the set that ends
//! up there is the last writer's. Holding the lock, a writer removes the temporary files a killed
//! run left there (and puts back a file it had set aside). Targets are checked by
//! [`crate::targets::resolve`]: devices, FIFOs and sockets are refused, symlinks written through.

use std::fs;
use std::io::{ErrorKind, Write};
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
    /// A target that may not be written (a device, a FIFO, two outputs on one file, ...).
    #[error("cannot write {path}: {reason}")]
    Target {
        /// The path as given.
        path: PathBuf,
        /// What it is and what is allowed.
        reason: String,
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

impl ExportError {
    /// Whether the user's input is at fault (a target that may not be written, or a path that
    /// cannot be: no permission, read-only, not a directory, bad name): exit code 2. A full disk
    /// or any other IO failure is the environment's: exit code 1.
    pub fn is_bad_input(&self) -> bool {
        match self {
            ExportError::Target { .. } => true,
            ExportError::Io { source, .. } => matches!(
                source.kind(),
                ErrorKind::PermissionDenied | ErrorKind::ReadOnlyFilesystem | ErrorKind::NotADirectory | ErrorKind::IsADirectory | ErrorKind::InvalidFilename | ErrorKind::NotFound
            ),
            ExportError::Render { .. } => false,
        }
    }

    /// The same error with the option that named the path in front (`--bvh: cannot write ...`).
    pub fn named(self, what: &str) -> Self {
        match self {
            ExportError::Target { path, reason } => ExportError::Target { path: PathBuf::from(format!("{what} {}", path.display())), reason },
            other => other,
        }
    }
}

fn io(path: &Path) -> impl FnOnce(std::io::Error) -> ExportError + '_ {
    move |source| ExportError::Io { path: path.to_path_buf(), source }
}

/// The marker in the hidden names of temporary and set-aside files: `.NAME.cpgwalk-tmp-PID`.
const TMP: &str = "cpgwalk-tmp";
const BAK: &str = "cpgwalk-bak";

/// A hidden sibling name: `.NAME.SUFFIX-PID`.
fn with_suffix(path: &Path, suffix: &str) -> PathBuf {
    let name = path.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default();
    path.with_file_name(format!(".{name}.{suffix}-{}", std::process::id()))
}

/// If `name` is a temporary or set-aside file of some run, `(target name, is a backup)`. The
/// names before the `cpgwalk-` marker (`.NAME.tmp-PID`, `.NAME.bak-PID`) count only for the
/// targets being written now (`ours`), since other programs may use them.
fn leftover<'a>(name: &'a str, ours: &[&str]) -> Option<(&'a str, bool)> {
    let rest = name.strip_prefix('.')?;
    let (stem, pid) = rest.rsplit_once('-')?;
    if pid.is_empty() || !pid.bytes().all(|b| b.is_ascii_digit()) {
        return None;
    }
    let (target, kind) = stem.rsplit_once('.')?;
    match kind {
        TMP => Some((target, false)),
        BAK => Some((target, true)),
        "tmp" if ours.contains(&target) => Some((target, false)),
        "bak" if ours.contains(&target) => Some((target, true)),
        _ => None,
    }
}

/// Removes what killed runs left in `dir` (called with `dir` locked, so no live writer's files
/// are there): temporary files go; a set-aside file whose target is missing is put back.
fn clean_leftovers(dir: &Path, ours: &[&str]) {
    let Ok(entries) = fs::read_dir(dir) else { return };
    for e in entries.flatten() {
        let name = e.file_name().to_string_lossy().into_owned();
        if let Some((target, backup)) = leftover(&name, ours) {
            let target = dir.join(target);
            if backup && fs::symlink_metadata(&target).is_err() {
                let _ = fs::rename(e.path(), &target);
            } else {
                let _ = fs::remove_file(e.path());
            }
        }
    }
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

/// Creates and locks every directory of `paths` (in sorted order, so two writers cannot
/// deadlock), then cleans what killed runs left there. The locks last as long as the files.
fn lock_dirs(paths: &[PathBuf], made: &mut Vec<PathBuf>) -> Result<Vec<fs::File>, ExportError> {
    let mut dirs: Vec<PathBuf> = paths.iter().map(|p| p.parent().filter(|d| !d.as_os_str().is_empty()).unwrap_or(Path::new(".")).to_path_buf()).collect();
    dirs.sort();
    dirs.dedup();
    let mut locks = Vec::with_capacity(dirs.len());
    for d in &dirs {
        create_dirs(d, made)?;
        let f = fs::File::open(d).map_err(io(d))?;
        f.lock().map_err(io(d))?;
        let ours: Vec<&str> = paths.iter().filter(|p| p.parent().filter(|x| !x.as_os_str().is_empty()).unwrap_or(Path::new(".")) == d).filter_map(|p| p.file_name()?.to_str()).collect();
        clean_leftovers(d, &ours);
        locks.push(f);
    }
    Ok(locks)
}

/// A point inside a [`FileSet`] where tests inject a failure or a pause.
#[doc(hidden)]
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Stage {
    /// Before the temporary file of this target is written.
    Write,
    /// Before this target is moved into place.
    Rename,
}

/// What a test's hook is: called at each [`Stage`] with the target; an error is taken as that
/// step's IO error.
type Hook<'h> = Box<dyn FnMut(Stage, &Path) -> std::io::Result<()> + 'h>;

/// A set of outputs written all-or-nothing, one file at a time as each is produced (so a file
/// never has to be held in memory whole). [`FileSet::begin`] checks every target
/// ([`crate::targets`]), creates and locks their directories; [`FileSet::write`] streams one file
/// into its temporary name beside its target; [`FileSet::commit`] moves them all into place. If
/// moving one fails, the ones already moved are put back; a set dropped without a commit (an
/// error, a panic) removes its temporary files: on error no new file (nor a directory made for
/// one) is left behind and every existing file keeps its old content. A symlink target is
/// written through, the link kept. The directories stay locked until the set is gone.
pub struct FileSet<'h> {
    /// Each target as given and as resolved.
    targets: Vec<(PathBuf, PathBuf)>,
    /// The temporary file of each target written so far.
    temps: Vec<Option<PathBuf>>,
    /// The targets in the order they were written.
    order: Vec<usize>,
    made: Vec<PathBuf>,
    _locks: Vec<fs::File>,
    hook: Hook<'h>,
    committed: bool,
}

impl FileSet<'static> {
    /// Starts a set of the files `paths` (each must then be [`FileSet::write`]n once).
    pub fn begin(paths: &[PathBuf]) -> Result<Self, ExportError> {
        FileSet::begin_with(paths, Box::new(|_, _| Ok(())))
    }
}

impl<'h> FileSet<'h> {
    /// [`FileSet::begin`] with a test's hook called at each [`Stage`].
    #[doc(hidden)]
    pub fn begin_with(paths: &[PathBuf], hook: Hook<'h>) -> Result<Self, ExportError> {
        let labels: Vec<(String, PathBuf)> = paths.iter().map(|p| (p.display().to_string(), p.clone())).collect();
        let real = crate::targets::checked(&labels, false)?;
        let mut made: Vec<PathBuf> = Vec::new();
        match lock_dirs(&real, &mut made) {
            Ok(locks) => {
                let targets: Vec<(PathBuf, PathBuf)> = paths.iter().cloned().zip(real).collect();
                Ok(FileSet { temps: vec![None; targets.len()], targets, order: Vec::new(), made, _locks: locks, hook, committed: false })
            }
            Err(e) => {
                remove_dirs(&made);
                Err(e)
            }
        }
    }

    /// Writes target `path` (one of those the set began with): `content` streams the bytes into
    /// its temporary file, which is then synced to disk.
    pub fn write(&mut self, path: &Path, content: impl FnOnce(&mut fs::File) -> std::io::Result<()>) -> Result<(), ExportError> {
        let i = self.targets.iter().position(|(p, _)| p == path);
        let Some(i) = i.filter(|&i| self.temps[i].is_none()) else {
            return Err(ExportError::Target { path: path.to_path_buf(), reason: "not an output of this set, or written twice".into() });
        };
        let real = self.targets[i].1.clone();
        (self.hook)(Stage::Write, &real).map_err(io(&real))?;
        let tmp = with_suffix(&real, TMP);
        let mut f = fs::File::create(&tmp).map_err(io(&real))?;
        self.temps[i] = Some(tmp);
        self.order.push(i);
        content(&mut f).map_err(io(&real))?;
        f.sync_all().map_err(io(&real))
    }

    /// [`FileSet::write`] of bytes already made.
    pub fn write_bytes(&mut self, path: &Path, bytes: &[u8]) -> Result<(), ExportError> {
        self.write(path, |f| f.write_all(bytes))
    }

    /// Moves every file into place, keeping the old files aside until every move has worked;
    /// returns the targets (as given) in the order they were written.
    pub fn commit(mut self) -> Result<Vec<PathBuf>, ExportError> {
        if let Some(i) = self.temps.iter().position(Option::is_none) {
            return Err(ExportError::Target { path: self.targets[i].0.clone(), reason: "was never written".into() });
        }
        let mut done: Vec<(PathBuf, Option<PathBuf>)> = Vec::new();
        for &i in &self.order {
            let (path, tmp) = (&self.targets[i].1, self.temps[i].as_ref().expect("written"));
            match move_into_place(path, tmp, &mut self.hook) {
                Ok(backup) => done.push((path.clone(), backup)),
                Err(e) => {
                    roll_back(done);
                    return Err(e);
                }
            }
        }
        for b in done.into_iter().filter_map(|(_, b)| b) {
            let _ = fs::remove_file(b);
        }
        self.committed = true;
        Ok(self.order.iter().map(|&i| self.targets[i].0.clone()).collect())
    }
}

impl Drop for FileSet<'_> {
    /// Without a commit: removes the temporary files and the directories made for the set.
    fn drop(&mut self) {
        if !self.committed {
            for t in self.temps.iter().flatten() {
                let _ = fs::remove_file(t);
            }
            remove_dirs(&self.made);
        }
    }
}

/// Writes every `(path, bytes)` atomically, as a [`FileSet`].
pub fn write_files(files: &[(PathBuf, Vec<u8>)]) -> Result<(), ExportError> {
    write_files_with(files, &mut |_, _| Ok(()))
}

/// [`write_files`] with `hook` called at each [`Stage`]; an error it returns is taken as that
/// step's IO error. For tests of the rollback and the lock.
#[doc(hidden)]
pub fn write_files_with(files: &[(PathBuf, Vec<u8>)], hook: &mut dyn FnMut(Stage, &Path) -> std::io::Result<()>) -> Result<(), ExportError> {
    let paths: Vec<PathBuf> = files.iter().map(|(p, _)| p.clone()).collect();
    let mut set = FileSet::begin_with(&paths, Box::new(hook))?;
    for (p, b) in files {
        set.write_bytes(p, b)?;
    }
    set.commit().map(|_| ())
}

/// Moves `tmp` to `path`, setting an existing file aside first; returns where it was set aside.
fn move_into_place(path: &Path, tmp: &Path, hook: &mut Hook<'_>) -> Result<Option<PathBuf>, ExportError> {
    hook(Stage::Rename, path).map_err(io(path))?;
    let backup = if path.exists() {
        let b = with_suffix(path, BAK);
        fs::rename(path, &b).map_err(io(path))?;
        Some(b)
    } else {
        None
    };
    if let Err(e) = fs::rename(tmp, path) {
        if let Some(b) = &backup {
            let _ = fs::rename(b, path);
        }
        return Err(ExportError::Io { path: path.to_path_buf(), source: e });
    }
    Ok(backup)
}

/// Puts back what was moved (old files from their backups, new ones removed); the temporary
/// files still there go when the set is dropped.
fn roll_back(done: Vec<(PathBuf, Option<PathBuf>)>) {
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
}

#[cfg(test)]
mod tests;

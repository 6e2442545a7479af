//! Tests of the all-or-nothing writer (`super`): rollback, leftovers of killed runs, locks.

use super::*;

#[test]
fn writes_all_or_nothing() {
    let dir = std::env::temp_dir().join(format!("cpgwalk-atomic-{}", std::process::id()));
    let _ = fs::remove_dir_all(&dir);
    let ok = dir.join("a.txt");
    write_files(&[(ok.clone(), b"one".to_vec())]).unwrap();
    assert_eq!(fs::read(&ok).unwrap(), b"one");
    // The second target is a directory: the whole set fails and a.txt keeps its content.
    let blocked = dir.join("sub");
    fs::create_dir_all(blocked.join("x")).unwrap();
    let err = write_files(&[(ok.clone(), b"two".to_vec()), (blocked.clone(), b"x".to_vec())]);
    assert!(err.is_err());
    assert_eq!(fs::read(&ok).unwrap(), b"one");
    let leftovers: Vec<_> = fs::read_dir(&dir).unwrap().filter_map(|e| e.ok()).filter(|e| e.file_name().to_string_lossy().starts_with('.')).collect();
    assert!(leftovers.is_empty(), "{leftovers:?}");
    // Directories made for a failed set are removed again; ones that existed stay.
    let deep = dir.join("made/deeper/c.txt");
    assert!(write_files(&[(deep.clone(), b"c".to_vec()), (blocked.clone(), b"x".to_vec())]).is_err());
    assert!(!dir.join("made").exists() && blocked.join("x").is_dir());
    // A successful set replaces existing files and removes the set-aside old ones.
    let new = dir.join("new.txt");
    write_files(&[(new.clone(), b"n".to_vec()), (ok.clone(), b"three".to_vec())]).unwrap();
    assert_eq!(fs::read(&ok).unwrap(), b"three");
    assert_eq!(fs::read(&new).unwrap(), b"n");
    assert!(fs::read_dir(&dir).unwrap().filter_map(|e| e.ok()).all(|e| !e.file_name().to_string_lossy().starts_with('.')));
    fs::remove_dir_all(&dir).unwrap();
}

fn scratch(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("cpgwalk-atomic-{}-{name}", std::process::id()));
    let _ = fs::remove_dir_all(&d);
    fs::create_dir_all(&d).unwrap();
    d
}

fn hidden(dir: &Path) -> Vec<String> {
    fs::read_dir(dir).unwrap().filter_map(|e| e.ok()).map(|e| e.file_name().to_string_lossy().into_owned()).filter(|n| n.starts_with('.')).collect()
}

#[test]
fn a_failed_rename_rolls_every_file_back() {
    let d = scratch("rollback");
    let (a, b, c) = (d.join("a"), d.join("b"), d.join("c"));
    write_files(&[(a.clone(), b"old a".to_vec()), (b.clone(), b"old b".to_vec())]).unwrap();
    let mut n = 0;
    let mut fail_third = |stage: Stage, _: &Path| {
        n += (stage == Stage::Rename) as u32;
        if n == 3 { Err(std::io::Error::other("injected")) } else { Ok(()) }
    };
    let e = write_files_with(&[(a.clone(), b"new a".to_vec()), (c.clone(), b"new c".to_vec()), (b.clone(), b"new b".to_vec())], &mut fail_third).unwrap_err();
    assert!(e.to_string().contains("injected"), "{e}");
    assert_eq!(fs::read(&a).unwrap(), b"old a");
    assert_eq!(fs::read(&b).unwrap(), b"old b");
    assert!(!c.exists(), "a file new in the failed set is removed");
    assert!(hidden(&d).is_empty(), "{:?}", hidden(&d));
}

#[test]
fn a_full_disk_is_not_bad_input_and_no_permission_is() {
    let d = scratch("full");
    let mut full = |_: Stage, _: &Path| Err(std::io::Error::from(ErrorKind::StorageFull));
    let e = write_files_with(&[(d.join("x"), b"x".to_vec())], &mut full).unwrap_err();
    assert!(!e.is_bad_input(), "{e}");
    let mut denied = |_: Stage, _: &Path| Err(std::io::Error::from(ErrorKind::PermissionDenied));
    assert!(write_files_with(&[(d.join("x"), b"x".to_vec())], &mut denied).unwrap_err().is_bad_input());
    assert!(!d.join("x").exists() && hidden(&d).is_empty());
}

/// Writer A pauses between its two renames; writer B starts writing the same two files then.
/// Without the directory lock B would finish inside A's pause and A's second rename would
/// leave a.txt from B beside b.txt from A. With it B waits, and both files are B's.
#[test]
fn two_writers_into_one_place_never_mix() {
    let d = scratch("lock");
    let (a, b) = (d.join("a.txt"), d.join("b.txt"));
    let (tx, rx) = std::sync::mpsc::channel();
    let (a1, b1) = (a.clone(), b.clone());
    let first = std::thread::spawn(move || {
        let mut renames = 0;
        let mut pause = |stage: Stage, _: &Path| {
            if stage == Stage::Rename {
                renames += 1;
                if renames == 2 {
                    tx.send(()).unwrap();
                    std::thread::sleep(std::time::Duration::from_millis(300));
                }
            }
            Ok(())
        };
        write_files_with(&[(a1, b"A".to_vec()), (b1, b"A".to_vec())], &mut pause).unwrap();
    });
    rx.recv().unwrap();
    write_files(&[(a.clone(), b"B".to_vec()), (b.clone(), b"B".to_vec())]).unwrap();
    first.join().unwrap();
    assert_eq!((fs::read(&a).unwrap(), fs::read(&b).unwrap()), (b"B".to_vec(), b"B".to_vec()));
}

#[test]
fn what_a_killed_run_left_is_cleaned_by_the_next() {
    let d = scratch("killed");
    fs::write(d.join(".trajectory.csv.cpgwalk-tmp-4194301"), b"half").unwrap();
    fs::write(d.join(".other.png.cpgwalk-tmp-12"), b"half").unwrap();
    // Killed between setting metrics.json aside and moving the new one in: it is put back.
    fs::write(d.join(".metrics.json.cpgwalk-bak-4194301"), b"old metrics").unwrap();
    fs::write(d.join(".keep.tmp"), b"not ours").unwrap();
    fs::write(d.join(".notes.txt.tmp-12"), b"another program's").unwrap();
    write_files(&[(d.join("trajectory.csv"), b"t".to_vec())]).unwrap();
    let mut left = hidden(&d);
    left.sort();
    assert_eq!(left, vec![".keep.tmp".to_string(), ".notes.txt.tmp-12".to_string()]);
    assert_eq!(fs::read(d.join("metrics.json")).unwrap(), b"old metrics");
}

/// A set streams each file into its temporary name; one dropped without a commit (a run
/// that failed after some files were written, or whose writer failed half-way) leaves
/// nothing: no temporary file, no new file, no directory made for it, old files untouched.
#[test]
fn a_batch_dropped_or_failing_half_way_leaves_nothing() {
    let d = scratch("set");
    fs::write(d.join("old"), b"old").unwrap();
    let (old, sub) = (d.join("old"), d.join("made/new"));
    let mut b = FileSet::begin(&[old.clone(), sub.clone()]).unwrap();
    b.write(&old, |f| (0..1000).try_for_each(|i| write!(f, "{i},"))).unwrap();
    assert_eq!(hidden(&d).len(), 1, "the streamed file is under its temporary name");
    let e = b.write(&sub, |f| f.write_all(b"half").and(Err(std::io::Error::other("disk gone")))).unwrap_err();
    assert!(e.to_string().contains("disk gone") && e.to_string().contains("new"), "{e}");
    drop(b);
    assert!(hidden(&d).is_empty() && !d.join("made").exists(), "{:?}", hidden(&d));
    assert_eq!(fs::read(&old).unwrap(), b"old");
    // A path it was not begun with, or one written twice, is refused; a commit before every
    // file was written fails and leaves nothing.
    let mut b = FileSet::begin(std::slice::from_ref(&old)).unwrap();
    assert!(b.write_bytes(&sub, b"x").is_err());
    let e = b.commit().unwrap_err();
    assert!(e.to_string().contains("never written"), "{e}");
    let mut b = FileSet::begin(std::slice::from_ref(&old)).unwrap();
    b.write(&old, |f| (0..1000).try_for_each(|i| write!(f, "{i},"))).unwrap();
    assert!(b.write_bytes(&old, b"again").is_err());
    assert_eq!(b.commit().unwrap(), vec![old.clone()]);
    let text = fs::read_to_string(&old).unwrap();
    assert!(text.starts_with("0,1,2,") && text.ends_with("998,999,") && hidden(&d).is_empty());
}

#[cfg(unix)]
#[test]
fn symlinks_are_written_through_and_kept() {
    let d = scratch("symlink");
    std::os::unix::fs::symlink("real.bvh", d.join("link.bvh")).unwrap();
    write_files(&[(d.join("link.bvh"), b"one".to_vec())]).unwrap();
    write_files(&[(d.join("link.bvh"), b"two".to_vec())]).unwrap();
    assert!(fs::symlink_metadata(d.join("link.bvh")).unwrap().file_type().is_symlink());
    assert_eq!(fs::read(d.join("real.bvh")).unwrap(), b"two");
}

/// The reproducer of the issue: a device node as a target. It is refused and stays a device.
#[cfg(unix)]
#[test]
fn devices_and_fifos_are_refused_and_left_alone() {
    use std::os::unix::fs::FileTypeExt;
    let d = scratch("devices");
    assert!(std::process::Command::new("mkfifo").arg(d.join("fifo")).status().unwrap().success());
    let root = std::process::Command::new("id").arg("-u").output().map(|o| o.stdout == b"0\n").unwrap_or(false);
    if root {
        assert!(std::process::Command::new("mknod").arg(d.join("null")).args(["c", "1", "3"]).status().unwrap().success());
    }
    let names: &[&str] = if root { &["fifo", "null"] } else { &["fifo"] };
    for n in names {
        let e = write_files(&[(d.join("ok"), b"x".to_vec()), (d.join(n), b"x".to_vec())]).unwrap_err();
        assert!(e.is_bad_input() && e.to_string().contains(n), "{e}");
        let ft = fs::symlink_metadata(d.join(n)).unwrap().file_type();
        assert!(ft.is_fifo() || ft.is_char_device());
    }
    assert!(!d.join("ok").exists(), "nothing is written when one target is refused");
}

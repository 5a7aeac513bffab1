//! Faults during saves and exports: a file-size limit, a full disk, a read-only or vanished
//! folder, and `kill -9` at random moments. Each must leave the previous file whole and
//! loadable, report a clear error (exit 2), and leave no temporary file behind where the
//! process lived to clean up.

use std::path::Path;
use std::process::{Command, Stdio};

fn footing() -> Command {
    let mut c = Command::new(env!("CARGO_BIN_EXE_footing"));
    c.arg("--quiet");
    c
}

fn temp_files(dir: &Path) -> Vec<String> {
    std::fs::read_dir(dir).unwrap().flatten().map(|e| e.file_name().to_string_lossy().into_owned()).filter(|n| n.ends_with(".tmp")).collect()
}

/// A small project at `path`, the "previous file" every drill must leave intact.
fn previous(path: &Path) -> Vec<u8> {
    let out = footing().args(["generate", "-o", path.to_str().unwrap(), "--sequences", "1", "--frames", "50", "--persons", "2"]).output().unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    std::fs::read(path).unwrap()
}

fn big_generate(path: &Path) -> Command {
    let mut c = footing();
    c.args(["generate", "-o", path.to_str().unwrap(), "--sequences", "2", "--frames", "6000", "--persons", "8", "--force"]);
    c
}

#[test]
fn a_file_size_limit_is_a_clear_error_and_the_previous_file_stays() {
    if Command::new("prlimit").arg("--version").output().is_err() {
        eprintln!("skipped the file-size drill: no prlimit (util-linux)");
        return;
    }
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().join("p.footing.json");
    let before = previous(&p);
    let limit = before.len() * 3;
    let out = Command::new("prlimit")
        .arg(format!("--fsize={limit}"))
        .arg(env!("CARGO_BIN_EXE_footing"))
        .args(["--quiet", "generate", "-o", p.to_str().unwrap(), "--sequences", "2", "--frames", "6000", "--persons", "8"])
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "an error, not a signal: {err}");
    assert!(err.contains("p.footing.json") && err.to_lowercase().contains("too large"), "{err}");
    assert_eq!(std::fs::read(&p).unwrap(), before, "the previous file is intact");
    assert!(temp_files(dir.path()).is_empty(), "{:?}", temp_files(dir.path()));
    // Exports under the same limit: the same clear error.
    let out = Command::new("prlimit")
        .arg(format!("--fsize={}", 2000))
        .arg(env!("CARGO_BIN_EXE_footing"))
        .args(["--quiet", "export", p.to_str().unwrap(), "--format", "cvat-video", "-o", dir.path().join("x.xml").to_str().unwrap()])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2), "{}", String::from_utf8_lossy(&out.stderr));
    assert!(!dir.path().join("x.xml").exists());
    assert!(temp_files(dir.path()).is_empty());
}

#[test]
fn a_full_disk_is_a_clear_error_and_the_previous_file_stays() {
    let dir = tempfile::tempdir().unwrap();
    let mnt = dir.path().join("small");
    std::fs::create_dir_all(&mnt).unwrap();
    let mounted = Command::new("mount").args(["-t", "tmpfs", "-o", "size=256k", "tmpfs"]).arg(&mnt).stderr(Stdio::null()).status().is_ok_and(|s| s.success());
    if !mounted {
        eprintln!("skipped the full-disk drill: cannot mount a small tmpfs here (needs root)");
        return;
    }
    let p = mnt.join("p.footing.json");
    let before = previous(&p);
    let out = big_generate(&p).output().unwrap();
    let err = String::from_utf8_lossy(&out.stderr).into_owned();
    let left = temp_files(&mnt);
    let after = std::fs::read(&p).unwrap();
    let _ = Command::new("umount").arg(&mnt).status();
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert!(err.contains("p.footing.json") && err.to_lowercase().contains("no space"), "{err}");
    assert_eq!(after, before);
    assert!(left.is_empty(), "{left:?}");
}

#[test]
fn a_read_only_or_vanished_folder_is_a_clear_error() {
    let dir = tempfile::tempdir().unwrap();
    // A folder that is a file: nothing can be written below it, whoever runs the test.
    let blocked = dir.path().join("blocked");
    std::fs::write(&blocked, "a file").unwrap();
    let out = footing().args(["generate", "-o", blocked.join("p.footing.json").to_str().unwrap()]).output().unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2));
    assert!(err.contains("blocked"), "{err}");
    #[cfg(unix)]
    {
        use std::os::unix::fs::PermissionsExt;
        let ro = dir.path().join("ro");
        std::fs::create_dir_all(&ro).unwrap();
        let p = ro.join("p.footing.json");
        let before = previous(&p);
        std::fs::set_permissions(&ro, std::fs::Permissions::from_mode(0o555)).unwrap();
        let out = big_generate(&p).output().unwrap();
        std::fs::set_permissions(&ro, std::fs::Permissions::from_mode(0o755)).unwrap();
        if out.status.success() {
            eprintln!("skipped the read-only-folder drill: running as root, folder permissions do not apply");
        } else {
            let err = String::from_utf8_lossy(&out.stderr);
            assert_eq!(out.status.code(), Some(2));
            assert!(err.to_lowercase().contains("permission denied"), "{err}");
            assert_eq!(std::fs::read(&p).unwrap(), before);
        }
    }
    // A project whose folder vanished (an unmounted share) is not saved into a new folder.
    let gone = dir.path().join("share");
    std::fs::create_dir_all(&gone).unwrap();
    let p = gone.join("p.footing.json");
    previous(&p);
    let (ds, loaded) = footing::project::load_with_fingerprint(&p).unwrap();
    std::fs::remove_dir_all(&gone).unwrap();
    let err = footing::project::save_checked(&ds, &p, Some(&loaded), false).unwrap_err().to_string();
    assert!(err.contains("no longer exists"), "{err}");
    assert!(!gone.exists(), "not silently recreated");
}

#[test]
fn kill_dash_nine_during_saves_never_leaves_a_broken_project() {
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().join("big.footing.json");
    previous(&p);
    // How long one save of the big project takes (the quicker of two), to spread the kills over it.
    let mut full = u64::MAX;
    for _ in 0..2 {
        let t0 = std::time::Instant::now();
        assert!(big_generate(&p).status().unwrap().success());
        full = full.min(t0.elapsed().as_micros() as u64);
    }
    let mut seed: u64 = 0x9e37_79b9_7f4a_7c15;
    let (mut killed, mut runs) = (0, 0);
    // 50 kills at random moments in the first 70 % of a save (a run that finished first does not count).
    while killed < 50 && runs < 300 {
        runs += 1;
        seed = seed.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        let delay = std::time::Duration::from_micros((seed >> 33) % (full * 7 / 10).max(1));
        let mut child = big_generate(&p).stdout(Stdio::null()).stderr(Stdio::null()).spawn().unwrap();
        std::thread::sleep(delay);
        if child.try_wait().unwrap().is_none() {
            child.kill().unwrap(); // SIGKILL
            killed += 1;
        }
        let _ = child.wait();
        footing::project::load(&p).unwrap_or_else(|e| panic!("after a kill at {delay:?}: {e}"));
    }
    assert_eq!(killed, 50, "50 kills mid-save ({runs} runs)");
}

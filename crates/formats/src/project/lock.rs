//! One writer per project. Whoever writes a project (the app while it is open, a CLI command
//! while it runs) holds `<project>.lock` beside it: who, on which host, which process, since
//! when, refreshed while open. Another writer refuses (the CLI, exit 2, naming the holder) or
//! opens read-only (the app) unless told to take over. A lock whose process is gone (same host)
//! is stale and taken with a note naming its holder. Another host's process cannot be looked
//! at: its lock is never taken silently, but one not refreshed for [`GONE_AFTER_SECS`] (three of
//! the app's refresh periods: a crashed machine, a lost shared drive) is offered for take-over
//! with that said.
//!
//! Saves also check that the file on disk is still the one that was loaded ([`Fingerprint`]),
//! so that a writer who did not hold the lock never loses silently.

use std::path::{Path, PathBuf};
use std::time::{SystemTime, UNIX_EPOCH};

use serde::{Deserialize, Serialize};
use sha2::Digest;

/// How often the app refreshes its lock (with the autosave).
pub const REFRESH_SECS: u64 = 30;

/// A lock of another host not refreshed for this long (three refresh periods) is probably its
/// holder's that is gone: offered for take-over, saying so.
pub const GONE_AFTER_SECS: u64 = 3 * REFRESH_SECS;

#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct LockInfo {
    pub owner: String,
    pub host: String,
    pub pid: u32,
    /// What holds it: `footing app`, `footing prefill`, …
    pub what: String,
    /// Unix seconds.
    pub since: u64,
    pub refreshed: u64,
}

impl std::fmt::Display for LockInfo {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "{} ({}@{}, pid {}, since {}, refreshed {} s ago)",
            self.what,
            self.owner,
            self.host,
            self.pid,
            utc(self.since),
            now().saturating_sub(self.refreshed)
        )
    }
}

/// Unix seconds as `YYYY-MM-DD HH:MM:SS UTC` (the civil calendar from days since 1970,
/// Howard Hinnant's algorithm), so a lock says when it was taken in words people read.
pub fn utc(secs: u64) -> String {
    let (days, rem) = (secs / 86_400, secs % 86_400);
    let z = days as i64 + 719_468;
    let era = z.div_euclid(146_097);
    let doe = z.rem_euclid(146_097);
    let yoe = (doe - doe / 1_460 + doe / 36_524 - doe / 146_096) / 365;
    let doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
    let mp = (5 * doy + 2) / 153;
    let day = doy - (153 * mp + 2) / 5 + 1;
    let month = if mp < 10 { mp + 3 } else { mp - 9 };
    let year = yoe + era * 400 + i64::from(month <= 2);
    format!("{year:04}-{month:02}-{day:02} {:02}:{:02}:{:02} UTC", rem / 3_600, rem % 3_600 / 60, rem % 60)
}

fn now() -> u64 {
    SystemTime::now().duration_since(UNIX_EPOCH).map_or(0, |d| d.as_secs())
}

/// This machine's name, for telling our locks from other hosts'.
pub fn host_name() -> String {
    std::fs::read_to_string("/proc/sys/kernel/hostname")
        .or_else(|_| std::fs::read_to_string("/etc/hostname"))
        .map(|s| s.trim().to_string())
        .ok()
        .filter(|s| !s.is_empty())
        .or_else(|| std::env::var("HOSTNAME").ok())
        .or_else(|| std::env::var("COMPUTERNAME").ok())
        .unwrap_or_else(|| "unknown-host".into())
}

fn user_name() -> String {
    std::env::var("USER").or_else(|_| std::env::var("USERNAME")).unwrap_or_else(|_| "someone".into())
}

/// Is process `pid` of this host alive? Where that cannot be told, it is taken as alive.
fn alive(pid: u32) -> bool {
    if cfg!(target_os = "linux") { Path::new(&format!("/proc/{pid}")).exists() } else { true }
}

pub fn lock_path(project: &Path) -> PathBuf {
    let mut s = project.as_os_str().to_owned();
    s.push(".lock");
    PathBuf::from(s)
}

impl LockInfo {
    fn mine(what: &str) -> Self {
        let t = now();
        LockInfo { owner: user_name(), host: host_name(), pid: std::process::id(), what: what.into(), since: t, refreshed: t }
    }

    pub fn is_ours(&self) -> bool {
        self.pid == std::process::id() && self.host == host_name()
    }

    /// Its holder is surely gone: a dead process of this host (another host's cannot be told).
    pub fn is_stale(&self) -> bool {
        self.host == host_name() && !alive(self.pid)
    }

    /// Another host's lock not refreshed for [`GONE_AFTER_SECS`]: its holder has probably
    /// stopped; the user may take it over, told so.
    pub fn probably_gone(&self) -> bool {
        self.host != host_name() && self.unrefreshed_secs() > GONE_AFTER_SECS
    }

    /// Seconds since its holder last refreshed it.
    pub fn unrefreshed_secs(&self) -> u64 {
        now().saturating_sub(self.refreshed)
    }
}

/// Who holds the lock of `project`, if anyone does (stale ones included).
pub fn holder(project: &Path) -> Option<LockInfo> {
    let bytes = std::fs::read(lock_path(project)).ok()?;
    // An unreadable lock (half written, another version) is somebody's: say so.
    Some(serde_json::from_slice(&bytes).unwrap_or(LockInfo {
        owner: "?".into(),
        host: "?".into(),
        pid: 0,
        what: "an unreadable lock file".into(),
        since: 0,
        refreshed: now(),
    }))
}

/// What a refusal adds about a holder that has probably stopped.
fn gone_note(h: &LockInfo) -> String {
    if h.probably_gone() {
        format!(" — not refreshed for {} s (it refreshes every {REFRESH_SECS} s): probably gone", h.unrefreshed_secs())
    } else {
        String::new()
    }
}

#[derive(Debug, thiserror::Error)]
pub enum LockError {
    #[error("{path} is being written by {holder}{}; wait for it, or pass --force to take it over", gone_note(holder))]
    Held { path: PathBuf, holder: LockInfo },
    #[error("{path}: {source}")]
    Io { path: PathBuf, source: std::io::Error },
}

/// A held lock; dropping it releases it (if it is still ours).
#[derive(Debug)]
pub struct ProjectLock {
    path: PathBuf,
    info: LockInfo,
    /// The lock this one replaced: a holder that was gone, or one taken over when told to.
    taken_from: Option<LockInfo>,
}

impl ProjectLock {
    /// The holder whose lock this one replaced, and why it could be taken: for the note that
    /// says so (the app's status line, the CLI's stderr).
    pub fn taken_over(&self) -> Option<String> {
        let h = self.taken_from.as_ref()?;
        let why = if h.is_stale() {
            "its process is gone"
        } else if h.probably_gone() {
            "taken over as asked; it had not been refreshed for a long time"
        } else {
            "taken over as asked"
        };
        Some(format!("took over the project's lock from {h}: {why}"))
    }

    /// Take the lock of `project` for `what`. A live holder refuses unless `take_over`.
    pub fn acquire(project: &Path, what: &str, take_over: bool) -> Result<ProjectLock, LockError> {
        let path = lock_path(project);
        let info = LockInfo::mine(what);
        let bytes = serde_json::to_vec_pretty(&info).expect("plain data");
        let io = |source| LockError::Io { path: path.clone(), source };
        if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
            std::fs::create_dir_all(dir).map_err(io)?;
        }
        // create_new is the atomic test-and-set; an existing lock is looked at first.
        let mut taken_from = None;
        match std::fs::OpenOptions::new().write(true).create_new(true).open(&path) {
            Ok(mut f) => {
                use std::io::Write;
                f.write_all(&bytes).and_then(|()| f.sync_all()).map_err(io)?;
            }
            Err(e) if e.kind() == std::io::ErrorKind::AlreadyExists => {
                let current = holder(project);
                if let Some(h) = current.clone().filter(|h| !h.is_ours() && !h.is_stale() && !take_over) {
                    return Err(LockError::Held { path: project.to_path_buf(), holder: h });
                }
                super::write_atomic(&path, &bytes).map_err(io)?;
                taken_from = current.filter(|h| !h.is_ours());
            }
            Err(e) => return Err(io(e)),
        }
        Ok(ProjectLock { path, info, taken_from })
    }

    /// Say we are still here (the app calls it with its autosave tick). Returns false when
    /// somebody took the lock over: the holder must stop writing.
    pub fn refresh(&mut self) -> bool {
        match std::fs::read(&self.path).ok().and_then(|b| serde_json::from_slice::<LockInfo>(&b).ok()) {
            Some(h) if h.pid == self.info.pid && h.host == self.info.host && h.since == self.info.since => {
                self.info.refreshed = now();
                let _ = super::write_atomic(&self.path, &serde_json::to_vec_pretty(&self.info).expect("plain data"));
                true
            }
            _ => false,
        }
    }

    pub fn still_ours(&self) -> bool {
        holder_of(&self.path).is_some_and(|h| h.pid == self.info.pid && h.host == self.info.host && h.since == self.info.since)
    }
}

fn holder_of(lock: &Path) -> Option<LockInfo> {
    serde_json::from_slice(&std::fs::read(lock).ok()?).ok()
}

impl Drop for ProjectLock {
    fn drop(&mut self) {
        if self.still_ours() {
            let _ = std::fs::remove_file(&self.path);
        }
    }
}

/// What a project file on disk was when it was loaded or saved: size, modification time and
/// content hash. A save refuses when the file no longer matches.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Fingerprint {
    pub len: u64,
    pub modified: Option<SystemTime>,
    pub sha256: [u8; 32],
}

impl Fingerprint {
    pub fn of_bytes(bytes: &[u8], path: &Path) -> Fingerprint {
        let modified = std::fs::metadata(path).and_then(|m| m.modified()).ok();
        Fingerprint { len: bytes.len() as u64, modified, sha256: sha2::Sha256::digest(bytes).into() }
    }

    /// The file as it is now (`None`: there is none).
    pub fn of_file(path: &Path) -> Option<Fingerprint> {
        let bytes = std::fs::read(path).ok()?;
        Some(Self::of_bytes(&bytes, path))
    }

    /// Same content: the hash decides (a copy with the same bytes but a new time is the same).
    pub fn same_content(&self, other: &Fingerprint) -> bool {
        self.len == other.len && self.sha256 == other.sha256
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_live_holder_refuses_a_dead_one_is_stale_and_a_release_removes_the_file() {
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join("a.footing.json");
        // Someone else, alive: pid 1 on this host.
        let other = LockInfo { pid: 1, what: "footing app".into(), ..LockInfo::mine("x") };
        std::fs::write(lock_path(&p), serde_json::to_vec(&other).unwrap()).unwrap();
        let err = ProjectLock::acquire(&p, "footing prefill", false).unwrap_err().to_string();
        assert!(err.contains("is being written by footing app") && err.contains("pid 1") && err.contains("--force"), "{err}");
        // Taken over on request; the other's refresh then says it lost the lock.
        let lock = ProjectLock::acquire(&p, "footing prefill", true).unwrap();
        assert!(lock.still_ours());
        drop(lock);
        assert!(!lock_path(&p).exists());
        // A dead process of this host, and an old lock of another host, are stale.
        let dead = LockInfo { pid: u32::MAX - 7, ..other.clone() };
        assert!(dead.is_stale());
        // Another host's old lock is not taken silently: offered, saying it is probably gone.
        let far = LockInfo { host: "elsewhere".into(), refreshed: now() - GONE_AFTER_SECS - 5, ..other.clone() };
        assert!(!far.is_stale() && far.probably_gone());
        std::fs::write(lock_path(&p), serde_json::to_vec(&far).unwrap()).unwrap();
        let err = ProjectLock::acquire(&p, "footing import", false).unwrap_err().to_string();
        assert!(err.contains("@elsewhere") && err.contains("probably gone") && err.contains("--force"), "{err}");
        let taken = ProjectLock::acquire(&p, "footing import", true).unwrap();
        assert!(taken.taken_over().unwrap().contains("had not been refreshed"), "{:?}", taken.taken_over());
        drop(taken);
        let fresh_far = LockInfo { host: "elsewhere".into(), ..other };
        assert!(!fresh_far.is_stale());
        std::fs::write(lock_path(&p), serde_json::to_vec(&dead).unwrap()).unwrap();
        let mut lock = ProjectLock::acquire(&p, "footing import", false).expect("a stale lock is taken");
        let note = lock.taken_over().expect("taking a stale lock is said");
        assert!(note.contains(&format!("pid {}", u32::MAX - 7)) && note.contains("its process is gone") && note.contains(" UTC"), "{note}");
        assert!(lock.refresh());
        std::fs::write(lock_path(&p), serde_json::to_vec(&fresh_far).unwrap()).unwrap();
        assert!(!lock.refresh(), "taken over by another host");
        drop(lock);
        assert!(lock_path(&p).exists(), "not ours any more: left alone");
    }

    #[test]
    fn times_read_as_utc_dates() {
        assert_eq!(utc(0), "1970-01-01 00:00:00 UTC");
        assert_eq!(utc(951_782_400), "2000-02-29 00:00:00 UTC");
        assert_eq!(utc(1_798_156_799), "2026-12-24 23:59:59 UTC");
    }
}

//! The project file `*.footing.json`: a versioned envelope around the dataset, saved atomically.

pub mod lock;

pub use crate::atomic::{write_atomic, write_atomic_with};
pub use lock::{Fingerprint, LockInfo, ProjectLock};

use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};

use crate::edit::invariants;
use crate::model::Dataset;

/// The format tag every project file starts with.
pub const FORMAT: &str = "footing-project";
/// The newest project-file version this build reads and the one it writes.
pub const VERSION: u32 = 1;
/// The extension of project files.
pub const EXTENSION: &str = ".footing.json";

#[derive(Debug, thiserror::Error)]
pub enum ProjectError {
    #[error("{path}: {source}")]
    Io { path: PathBuf, source: std::io::Error },
    #[error("{path}:{line}:{column}: {message}")]
    Parse { path: PathBuf, line: usize, column: usize, message: String },
    #[error("{path}: not a Footing project (expected \"format\": \"{FORMAT}\")")]
    NotAProject { path: PathBuf },
    #[error("{path}: project version {found} is newer than this Footing reads ({VERSION}); update Footing")]
    TooNew { path: PathBuf, found: u32 },
    #[error("{path}: sequence '{sequence}': {message}")]
    Invalid { path: PathBuf, sequence: String, message: String },
    #[error("{path} changed on disk since it was loaded (someone else saved it): not overwritten; reload it, save under another name, or overwrite on purpose")]
    ChangedOnDisk { path: PathBuf },
}

#[derive(Serialize)]
struct EnvelopeOut<'a> {
    format: &'static str,
    version: u32,
    dataset: &'a Dataset,
}

#[derive(Deserialize)]
struct Header {
    format: Option<String>,
    version: Option<u32>,
}

#[derive(Deserialize)]
struct EnvelopeIn {
    format: Option<String>,
    version: Option<u32>,
    dataset: Dataset,
}

/// Serialize a dataset as project-file JSON.
pub fn to_json(ds: &Dataset) -> Vec<u8> {
    let env = EnvelopeOut { format: FORMAT, version: VERSION, dataset: ds };
    serde_json::to_vec(&env).expect("datasets always serialize")
}

/// Parse project-file JSON and check the invariants; `path` only names the source in errors.
pub fn from_json(bytes: &[u8], path: &Path) -> Result<Dataset, ProjectError> {
    let ds = parse_unchecked(bytes, path)?;
    for seq in &ds.sequences {
        invariants::check_sequence(seq).map_err(|message| ProjectError::Invalid { path: path.to_path_buf(), sequence: seq.name.clone(), message })?;
    }
    Ok(ds)
}

fn header_error(format: Option<&str>, version: Option<u32>, path: &Path) -> Option<ProjectError> {
    if format != Some(FORMAT) {
        return Some(ProjectError::NotAProject { path: path.to_path_buf() });
    }
    match version {
        Some(v) if v > VERSION => Some(ProjectError::TooNew { path: path.to_path_buf(), found: v }),
        Some(_) => None,
        None => Some(ProjectError::Parse { path: path.to_path_buf(), line: 1, column: 1, message: "missing field `version`".into() }),
    }
}

/// Parse without the invariant checks (for `validate`, which reports them as findings).
fn parse_unchecked(bytes: &[u8], path: &Path) -> Result<Dataset, ProjectError> {
    let env = match serde_json::from_slice::<EnvelopeIn>(bytes) {
        Ok(env) => env,
        Err(e) => {
            // A newer or foreign file explains its own failure better than the parse error does.
            if let Ok(h) = serde_json::from_slice::<Header>(bytes)
                && let Some(err) = header_error(h.format.as_deref(), h.version, path)
            {
                return Err(err);
            }
            let message = e.to_string();
            let message = message.split(" at line ").next().unwrap_or_default().to_string();
            return Err(ProjectError::Parse { path: path.to_path_buf(), line: e.line(), column: e.column(), message });
        }
    };
    if let Some(err) = header_error(env.format.as_deref(), env.version, path) {
        return Err(err);
    }
    let mut ds = env.dataset;
    // Even `validate` loops over frames: a sequence past the limit is refused before anything.
    if let Some((seq, e)) = ds.sequences.iter().find_map(|s| crate::limits::frames_error(u64::from(s.frame_count)).map(|e| (s.name.clone(), e))) {
        return Err(ProjectError::Invalid { path: path.to_path_buf(), sequence: seq, message: e });
    }
    for seq in &mut ds.sequences {
        seq.persons.sort_by_key(|p| p.id);
        seq.tags.sort_by_key(|t| t.id);
        for p in &mut seq.persons {
            p.prune_empty();
        }
    }
    Ok(ds)
}

pub fn load(path: &Path) -> Result<Dataset, ProjectError> {
    let bytes = crate::limits::read_file(path).map_err(|source| ProjectError::Io { path: path.to_path_buf(), source })?;
    from_json(&bytes, path)
}

/// Load, and say what the file was (for [`save_checked`]).
pub fn load_with_fingerprint(path: &Path) -> Result<(Dataset, Fingerprint), ProjectError> {
    let bytes = crate::limits::read_file(path).map_err(|source| ProjectError::Io { path: path.to_path_buf(), source })?;
    let ds = from_json(&bytes, path)?;
    Ok((ds, Fingerprint::of_bytes(&bytes, path)))
}

/// [`save`], unless the file on disk is no longer `loaded` (`None`: it must not exist, or be
/// whatever it is when `overwrite`). Returns the new file's fingerprint.
pub fn save_checked(ds: &Dataset, path: &Path, loaded: Option<&Fingerprint>, overwrite: bool) -> Result<Fingerprint, ProjectError> {
    if !overwrite {
        let now = Fingerprint::of_file(path);
        let unchanged = match (loaded, &now) {
            (Some(a), Some(b)) => a.same_content(b),
            (None, None) => true,
            (Some(_), None) => true,
            (None, Some(_)) => false,
        };
        if !unchanged {
            return Err(ProjectError::ChangedOnDisk { path: path.to_path_buf() });
        }
    }
    let bytes = to_json(ds);
    let io = |source| ProjectError::Io { path: path.to_path_buf(), source };
    // A project that was loaded from a folder that is gone (an unmounted share) is not saved
    // into a new empty folder of the same name: that is an error to see.
    let dir = path.parent().filter(|d| !d.as_os_str().is_empty()).unwrap_or(Path::new("."));
    if loaded.is_some() && !dir.is_dir() {
        return Err(io(std::io::Error::new(std::io::ErrorKind::NotFound, format!("its folder {} no longer exists", dir.display()))));
    }
    if path.exists() {
        std::fs::copy(path, backup_path(path)).map_err(io)?;
    }
    write_atomic(path, &bytes).map_err(io)?;
    Ok(Fingerprint::of_bytes(&bytes, path))
}

/// Load a project that may break the invariants, so its problems can be listed.
pub fn load_unchecked(path: &Path) -> Result<Dataset, ProjectError> {
    let bytes = crate::limits::read_file(path).map_err(|source| ProjectError::Io { path: path.to_path_buf(), source })?;
    parse_unchecked(&bytes, path)
}

/// Save atomically: the old file (if any) is kept as `<path>.bak`, and `path` is only ever
/// the complete old file or the complete new one.
pub fn save(ds: &Dataset, path: &Path) -> Result<(), ProjectError> {
    let io = |source| ProjectError::Io { path: path.to_path_buf(), source };
    if path.exists() {
        std::fs::copy(path, backup_path(path)).map_err(io)?;
    }
    write_atomic(path, &to_json(ds)).map_err(io)
}

pub fn backup_path(path: &Path) -> PathBuf {
    let mut s = path.as_os_str().to_owned();
    s.push(".bak");
    PathBuf::from(s)
}

/// Where autosave writes beside a project (or beside any opened file).
pub fn autosave_path(path: &Path) -> PathBuf {
    let mut s = path.as_os_str().to_owned();
    s.push(".autosave");
    PathBuf::from(s)
}

/// Where the autosave of `path` goes when the project's own folder cannot be written (made
/// read-only, full, a file in the way): the cache's `autosave/`, named by the project's
/// absolute path so that each project has its own.
pub fn fallback_autosave_path(path: &Path) -> PathBuf {
    use sha2::Digest as _;
    let abs = std::path::absolute(path).unwrap_or_else(|_| path.to_path_buf());
    let digest = sha2::Sha256::digest(abs.to_string_lossy().as_bytes());
    let key: String = digest[..8].iter().map(|b| format!("{b:02x}")).collect();
    let stem = path.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default();
    crate::paths::cache_dir().join("autosave").join(format!("{key}-{}.autosave", crate::names::component(&stem)))
}

/// The recovered state after a crash: the newest autosave (beside the project, or the fallback
/// in the cache) that is newer than the project it belongs to.
pub fn recoverable(path: &Path) -> Option<PathBuf> {
    let saved = std::fs::metadata(path).and_then(|m| m.modified()).ok();
    [autosave_path(path), fallback_autosave_path(path)]
        .into_iter()
        .filter_map(|a| std::fs::metadata(&a).and_then(|m| m.modified()).ok().map(|t| (t, a)))
        .filter(|(t, _)| saved.is_none_or(|s| s < *t))
        .max_by_key(|(t, _)| *t)
        .map(|(_, a)| a)
}

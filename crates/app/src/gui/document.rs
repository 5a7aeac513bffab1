//! What the app edits: the dataset, its history and where it lives on disk. Every annotation
//! change goes through [`Document::apply`], which is the edit layer.

use std::path::{Path, PathBuf};

use crate::edit::{Command, EditError, History};
use crate::model::{Dataset, MediaRef, Sequence};
use crate::project::{self, Fingerprint, LockInfo, ProjectLock};

/// Why a save did not happen.
#[derive(Debug, Clone, PartialEq)]
pub enum SaveError {
    /// The file changed on disk since it was loaded or saved here: ask before overwriting.
    ChangedOnDisk(PathBuf),
    /// Another Footing holds the project: this one is read-only until it takes over.
    ReadOnly(LockInfo),
    Other(String),
}

impl std::fmt::Display for SaveError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            SaveError::ChangedOnDisk(p) => write!(f, "{} changed on disk since it was loaded: not overwritten", p.display()),
            SaveError::ReadOnly(h) => write!(f, "read-only: {h} holds this project (take over, or save under another name)"),
            SaveError::Other(m) => f.write_str(m),
        }
    }
}

pub struct Document {
    pub dataset: Dataset,
    pub history: History,
    /// The project file, once saved or opened as one.
    pub path: Option<PathBuf>,
    /// Folder that relative media paths are resolved against.
    pub base_dir: PathBuf,
    saved_revision: u64,
    autosaved_revision: u64,
    /// The project's lock while this document may write it.
    lock: Option<ProjectLock>,
    /// Set when another Footing holds the project: saves to it are refused.
    pub read_only: Option<LockInfo>,
    /// The file as this document last read or wrote it.
    disk: Option<Fingerprint>,
    /// Why the last autosave went to the cache instead of beside the project (`None`: it did not).
    pub autosave_problem: Option<String>,
}

impl Document {
    pub fn new(dataset: Dataset, path: Option<PathBuf>, base_dir: PathBuf) -> Self {
        Self {
            dataset,
            history: History::new(),
            path,
            base_dir,
            saved_revision: 0,
            autosaved_revision: 0,
            lock: None,
            read_only: None,
            disk: None,
            autosave_problem: None,
        }
    }

    /// Open a project file: take its lock, or open read-only when another writer holds it.
    pub fn open_project(path: &Path) -> Result<Self, String> {
        let (ds, disk) = project::load_with_fingerprint(path).map_err(|e| e.to_string())?;
        let dir = path.parent().filter(|p| !p.as_os_str().is_empty()).unwrap_or(Path::new(".")).to_path_buf();
        Ok(Self::from_opened(crate::open::Opened {
            dataset: ds,
            base_dir: dir,
            kind: crate::open::OpenedKind::Project { path: path.to_path_buf(), disk },
            notes: Vec::new(),
        }))
    }

    /// A document over what `crate::open::open` opened; a project is locked for writing, or
    /// read-only when another writer holds it.
    pub fn from_opened(o: crate::open::Opened) -> Self {
        let crate::open::OpenedKind::Project { path, disk } = o.kind else { return Document::new(o.dataset, None, o.base_dir) };
        let mut doc = Document::new(o.dataset, Some(path.clone()), o.base_dir);
        doc.disk = Some(disk);
        match ProjectLock::acquire(&path, "footing app", false) {
            Ok(l) => doc.lock = Some(l),
            Err(project::lock::LockError::Held { holder, .. }) => doc.read_only = Some(holder),
            // A folder one cannot write to: read-only in effect; saving will say why.
            Err(e) => doc.read_only = Some(LockInfo { owner: String::new(), host: String::new(), pid: 0, what: e.to_string(), since: 0, refreshed: 0 }),
        }
        doc
    }

    /// How this document's lock was taken, when it replaced someone's (a holder that is gone):
    /// the status line says so, naming who held it and since when.
    pub fn lock_note(&self) -> Option<String> {
        self.lock.as_ref().and_then(ProjectLock::taken_over)
    }

    /// Take the lock from its holder (the user was warned that its unsaved work is at risk).
    pub fn take_over(&mut self) -> Result<(), String> {
        let path = self.path.clone().ok_or("no project file")?;
        self.lock = Some(ProjectLock::acquire(&path, "footing app", true).map_err(|e| e.to_string())?);
        self.read_only = None;
        Ok(())
    }

    /// Let the project's lock go (the app is ending); the document no longer writes the file.
    pub fn release_lock(&mut self) {
        self.lock = None;
    }

    /// Keep the lock fresh; if someone took it over, become read-only.
    pub fn refresh_lock(&mut self) {
        let Some(lock) = self.lock.as_mut() else { return };
        if !lock.refresh() {
            self.lock = None;
            self.read_only = self.path.as_deref().and_then(project::lock::holder);
        }
    }

    /// The file changed on disk since this document read or wrote it.
    pub fn changed_on_disk(&self) -> bool {
        match (&self.path, &self.disk) {
            (Some(p), Some(d)) => Fingerprint::of_file(p).is_some_and(|now| !now.same_content(d)),
            _ => false,
        }
    }

    pub fn apply(&mut self, cmd: Command) -> Result<(), EditError> {
        self.history.apply(&mut self.dataset, cmd)
    }

    pub fn undo(&mut self) -> Result<Option<String>, EditError> {
        self.history.undo(&mut self.dataset)
    }

    pub fn redo(&mut self) -> Result<Option<String>, EditError> {
        self.history.redo(&mut self.dataset)
    }

    pub fn is_dirty(&self) -> bool {
        self.history.revision() != self.saved_revision
    }

    pub fn sequence(&self, i: usize) -> Option<&Sequence> {
        self.dataset.sequences.get(i)
    }

    /// Save to `path` (or the current path) atomically; the autosave is then obsolete.
    pub fn save(&mut self, path: Option<PathBuf>) -> Result<PathBuf, String> {
        self.save_with(path, false).map_err(|e| e.to_string())
    }

    /// Save; to the document's own file only while this document holds it and the file is
    /// still what it read or wrote (unless `overwrite`). Another path takes that path's lock.
    pub fn save_with(&mut self, path: Option<PathBuf>, overwrite: bool) -> Result<PathBuf, SaveError> {
        let path = path.or_else(|| self.path.clone()).ok_or_else(|| SaveError::Other("no project path yet: use Save As".into()))?;
        // The document's own file however it is spelled (`./p.footing.json`, a symlinked folder):
        // taking its lock as another path's would let it go if the save failed.
        let own = self.path.as_deref().is_some_and(|p| same_place(p, &path));
        let path = if own { self.path.clone().unwrap_or(path) } else { path };
        if own && let Some(h) = &self.read_only {
            return Err(SaveError::ReadOnly(h.clone()));
        }
        // Another path's lock, held from here; the document's own lock is let go only once the
        // save there succeeded (a failed Save As keeps the project it has).
        let new_lock = if own { None } else { Some(ProjectLock::acquire(&path, "footing app", false).map_err(|e| SaveError::Other(e.to_string()))?) };
        let loaded = if own { self.disk.clone() } else { None };
        // Media paths are stored relative to the project file: written relative to the folder
        // it is saved in (Save As elsewhere), kept as they were if the save fails.
        let new_dir = path.parent().filter(|d| !d.as_os_str().is_empty()).map(Path::to_path_buf).unwrap_or_else(|| self.base_dir.clone());
        let before = self.rebase_media(&new_dir);
        let written = project::save_checked(&self.dataset, &path, loaded.as_ref(), overwrite || !own).map_err(|e| match e {
            project::ProjectError::ChangedOnDisk { path } => SaveError::ChangedOnDisk(path),
            other => SaveError::Other(other.to_string()),
        });
        let written = match written {
            Ok(w) => w,
            Err(e) => {
                if let Some((dir, media)) = before {
                    self.restore_media(dir, media);
                }
                return Err(e);
            }
        };
        if let Some(lock) = new_lock {
            self.lock = Some(lock);
            self.read_only = None;
        }
        self.disk = Some(written);
        let _ = std::fs::remove_file(project::autosave_path(&path));
        let _ = std::fs::remove_file(project::fallback_autosave_path(&path));
        self.autosave_problem = None;
        self.path = Some(path.clone());
        self.saved_revision = self.history.revision();
        self.autosaved_revision = self.saved_revision;
        Ok(path)
    }

    /// Write the autosave sidecar if anything changed since the last one, here and now (the
    /// app ends, a test); the app's timed autosaves go through [`Document::autosave_snapshot`].
    pub fn autosave(&mut self) -> Option<Result<PathBuf, String>> {
        let snapshot = self.autosave_snapshot()?;
        let written = snapshot.write();
        Some(self.autosave_done(written))
    }

    /// What an autosave writes, taken from the document now (the UI thread's only part: a copy
    /// of the dataset); `None` when nothing changed since the last one. [`AutosaveSnapshot::write`]
    /// serialises and writes it (on a thread of its own, in the app).
    pub fn autosave_snapshot(&self) -> Option<AutosaveSnapshot> {
        if self.history.revision() == self.autosaved_revision || !self.is_dirty() {
            return None;
        }
        Some(AutosaveSnapshot {
            dataset: self.dataset.clone(),
            revision: self.history.revision(),
            target: self.autosave_target(),
            fallback: project::fallback_autosave_path(&self.project_or_untitled()),
        })
    }

    /// Note what an autosave wrote; its result, for the status line.
    pub fn autosave_done(&mut self, written: Written) -> Result<PathBuf, String> {
        // Written after a save that holds as much: an autosave no newer than the project would be
        // offered for recovery over it at the next start.
        if let Written::Beside { path, revision } | Written::Fallback { path, revision, .. } = &written
            && *revision <= self.saved_revision
        {
            let _ = std::fs::remove_file(path);
            return Ok(path.clone());
        }
        match written {
            Written::Beside { path, revision } => {
                self.autosave_problem = None;
                self.autosaved_revision = self.autosaved_revision.max(revision);
                Ok(path)
            }
            Written::Fallback { path, revision, problem } => {
                self.autosave_problem = Some(problem);
                self.autosaved_revision = self.autosaved_revision.max(revision);
                Ok(path)
            }
            Written::Failed(e) => Err(e),
        }
    }

    /// The project file, or where an untitled document's autosave is named from.
    fn project_or_untitled(&self) -> PathBuf {
        self.path.clone().unwrap_or_else(|| self.base_dir.join(format!("untitled{}", project::EXTENSION)))
    }

    pub fn autosave_target(&self) -> PathBuf {
        match &self.path {
            // A read-only window keeps its work in an autosave of its own, not the holder's.
            Some(p) if self.read_only.is_some() => {
                let mut s = project::autosave_path(p).into_os_string();
                s.push(format!(".{}", std::process::id()));
                PathBuf::from(s)
            }
            Some(p) => project::autosave_path(p),
            None => project::autosave_path(&self.base_dir.join(format!("untitled{}", project::EXTENSION))),
        }
    }

    /// Media paths are stored relative to the project file; keep them valid when it moves.
    /// Not an edit (nothing to undo: the files stay where they are, only the folder they are
    /// named from changes), so not through the edit layer. Returns what it replaced.
    fn rebase_media(&mut self, new_dir: &Path) -> Option<(PathBuf, Vec<MediaRef>)> {
        if new_dir == self.base_dir {
            return None;
        }
        let media = self.dataset.sequences.iter().map(|s| s.media.clone()).collect();
        crate::open::relative_media(&mut self.dataset, &self.base_dir, new_dir);
        Some((std::mem::replace(&mut self.base_dir, new_dir.to_path_buf()), media))
    }

    fn restore_media(&mut self, base_dir: PathBuf, media: Vec<MediaRef>) {
        for (s, m) in self.dataset.sequences.iter_mut().zip(media) {
            s.media = m;
        }
        self.base_dir = base_dir;
    }

    /// Where sequence `seq`'s media is on disk (its path resolved against the project's folder).
    pub fn media_path(&self, seq: &Sequence) -> Option<PathBuf> {
        match &seq.media {
            MediaRef::ImageFolder { path } | MediaRef::Video { path } => Some(self.base_dir.join(path)),
            MediaRef::None => None,
        }
    }
}

/// Whether two paths name one file: the same folder (resolved) and the same name. The file
/// itself may not exist yet.
fn same_place(a: &Path, b: &Path) -> bool {
    let resolved = |p: &Path| {
        let dir = p.parent().filter(|d| !d.as_os_str().is_empty()).unwrap_or(Path::new("."));
        std::fs::canonicalize(dir).ok().map(|d| d.join(p.file_name().unwrap_or_default()))
    };
    a == b || resolved(a).is_some_and(|r| Some(r) == resolved(b))
}

/// What one autosave writes: the dataset as it was at `revision`, where it goes.
pub struct AutosaveSnapshot {
    dataset: crate::model::Dataset,
    revision: u64,
    target: PathBuf,
    fallback: PathBuf,
}

/// Where an autosave went.
#[derive(Debug)]
pub enum Written {
    Beside {
        path: PathBuf,
        revision: u64,
    },
    /// The project's folder could not be written: the cache holds it, and `problem` says so.
    Fallback {
        path: PathBuf,
        revision: u64,
        problem: String,
    },
    Failed(String),
}

impl AutosaveSnapshot {
    /// Serialise and write, beside the project or — when its folder cannot be written
    /// (read-only, full, something in the way) — in the cache.
    pub fn write(self) -> Written {
        let bytes = project::to_json(&self.dataset);
        let revision = self.revision;
        match project::write_atomic(&self.target, &bytes) {
            Ok(()) => {
                // Beside the project again: a fallback from before is older now.
                let _ = std::fs::remove_file(&self.fallback);
                Written::Beside { path: self.target, revision }
            }
            Err(e) => match project::write_atomic(&self.fallback, &bytes) {
                Ok(()) => Written::Fallback {
                    problem: format!("{} cannot be written ({e}): your edits are autosaved in {}", self.target.display(), self.fallback.display()),
                    path: self.fallback,
                    revision,
                },
                Err(e2) => Written::Failed(format!("{}: {e}; and the fallback {}: {e2}", self.target.display(), self.fallback.display())),
            },
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Save As into another folder writes media paths that resolve from the new folder (they
    /// were written relative to the old one), and a failed save leaves them as they were.
    #[test]
    fn save_as_elsewhere_writes_media_paths_from_the_new_folder() {
        let tmp = tempfile::tempdir().unwrap();
        let (old, new) = (tmp.path().join("old"), tmp.path().join("new"));
        std::fs::create_dir_all(old.join("videos")).unwrap();
        std::fs::create_dir_all(&new).unwrap();
        let mut seq = Sequence::new("a", 64, 48, 10, 25.0);
        seq.media = MediaRef::Video { path: "videos/a.mp4".into() };
        let mut ds = Dataset::default();
        ds.sequences.push(seq);
        let mut doc = Document::new(ds, Some(old.join("p.footing.json")), old.clone());
        doc.save(None).unwrap();
        // The own file spelled another way is the own file (its lock is not taken again).
        let spelled = old.join("videos/../p.footing.json");
        doc.save(Some(spelled)).unwrap();
        assert_eq!(doc.path.as_deref(), Some(old.join("p.footing.json").as_path()));
        let target = new.join("copy.footing.json");
        doc.save(Some(target.clone())).unwrap();
        let saved = project::load(&target).unwrap();
        let MediaRef::Video { path } = &saved.sequences[0].media else { panic!("media lost") };
        assert_eq!(new.join(path), old.join("videos/a.mp4"), "the saved path resolves from the new folder");
        assert_eq!(doc.media_path(&doc.dataset.sequences[0]), Some(old.join("videos/a.mp4")));
        // A save that fails (the name is taken by a folder) changes nothing in memory.
        let before = doc.dataset.sequences[0].media.clone();
        let blocked = tmp.path().join("elsewhere");
        std::fs::create_dir_all(blocked.join("taken.footing.json")).unwrap();
        assert!(doc.save(Some(blocked.join("taken.footing.json"))).is_err());
        assert_eq!(doc.path.as_deref(), Some(target.as_path()));
        assert_eq!(doc.dataset.sequences[0].media, before);
        assert_eq!(doc.media_path(&doc.dataset.sequences[0]), Some(old.join("videos/a.mp4")));
    }
}

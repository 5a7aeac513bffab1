//! What the app edits: the dataset, its history and where it lives on disk. Every annotation
//! change goes through [`Document::apply`], which is the edit layer.

use std::path::{Path, PathBuf};

use crate::edit::{Command, EditError, History};
use crate::model::{Dataset, MediaRef, Sequence};
use crate::project;

pub struct Document {
    pub dataset: Dataset,
    pub history: History,
    /// The project file, once saved or opened as one.
    pub path: Option<PathBuf>,
    /// Folder that relative media paths are resolved against.
    pub base_dir: PathBuf,
    saved_revision: u64,
    autosaved_revision: u64,
}

impl Document {
    pub fn new(dataset: Dataset, path: Option<PathBuf>, base_dir: PathBuf) -> Self {
        Self { dataset, history: History::new(), path, base_dir, saved_revision: 0, autosaved_revision: 0 }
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
        let path = path.or_else(|| self.path.clone()).ok_or("no project path yet: use Save As")?;
        project::save(&self.dataset, &path).map_err(|e| e.to_string())?;
        let _ = std::fs::remove_file(project::autosave_path(&path));
        if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
            self.rebase_media(dir);
        }
        self.path = Some(path.clone());
        self.saved_revision = self.history.revision();
        self.autosaved_revision = self.saved_revision;
        Ok(path)
    }

    /// Write the autosave sidecar if anything changed since the last one.
    pub fn autosave(&mut self) -> Option<Result<PathBuf, String>> {
        if self.history.revision() == self.autosaved_revision || !self.is_dirty() {
            return None;
        }
        let target = self.autosave_target();
        let result = project::write_atomic(&target, &project::to_json(&self.dataset)).map(|_| target).map_err(|e| e.to_string());
        if result.is_ok() {
            self.autosaved_revision = self.history.revision();
        }
        Some(result)
    }

    pub fn autosave_target(&self) -> PathBuf {
        match &self.path {
            Some(p) => project::autosave_path(p),
            None => project::autosave_path(&self.base_dir.join(format!("untitled{}", project::EXTENSION))),
        }
    }

    /// Media paths are stored relative to the project file; keep them valid when it moves.
    fn rebase_media(&mut self, new_dir: &Path) {
        if new_dir == self.base_dir {
            return;
        }
        for s in &mut self.dataset.sequences {
            if let MediaRef::ImageFolder { path } | MediaRef::Video { path } = &mut s.media {
                let abs = self.base_dir.join(&*path);
                *path = relative_to(&abs, new_dir).to_string_lossy().into_owned();
            }
        }
        self.base_dir = new_dir.to_path_buf();
    }

    pub fn media_path(&self, seq: &Sequence) -> Option<PathBuf> {
        match &seq.media {
            MediaRef::ImageFolder { path } | MediaRef::Video { path } => Some(self.base_dir.join(path)),
            MediaRef::None => None,
        }
    }
}

/// `target` relative to `dir` when it lies below it, else absolute.
fn relative_to(target: &Path, dir: &Path) -> PathBuf {
    let (t, d) = (std::path::absolute(target).unwrap_or(target.to_path_buf()), std::path::absolute(dir).unwrap_or(dir.to_path_buf()));
    t.strip_prefix(&d).map(Path::to_path_buf).unwrap_or(t)
}

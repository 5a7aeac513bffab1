//! Turning whatever the user opens (project, CVAT XML, MOT file or folder, image folder) into a
//! document plus, where there are frames, a frame source.

use std::path::{Path, PathBuf};

use crate::formats::{self, ImportOptions, LabelMap, labels::UnmappedLabels};
use crate::model::{Dataset, MediaRef, Sequence, Target};
use crate::project;

use super::document::Document;

/// Why a path did not open: a message for the status line, or labels the user must map first.
#[derive(Debug)]
pub enum OpenError {
    Message(String),
    Labels(UnmappedLabels),
}

impl From<String> for OpenError {
    fn from(m: String) -> Self {
        OpenError::Message(m)
    }
}

impl std::fmt::Display for OpenError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            OpenError::Message(m) => f.write_str(m),
            OpenError::Labels(u) => write!(f, "{u}"),
        }
    }
}

pub fn open(path: &Path) -> Result<Document, String> {
    open_with(path, &LabelMap::default()).map_err(|e| e.to_string())
}

/// Open with CVAT labels mapped as `labels` says.
pub fn open_with(path: &Path, labels: &LabelMap) -> Result<Document, OpenError> {
    let name = path.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default();
    let dir = path.parent().filter(|p| !p.as_os_str().is_empty()).unwrap_or(Path::new(".")).to_path_buf();
    if name.ends_with(project::EXTENSION) {
        let _ = dir;
        return Ok(Document::open_project(path)?);
    }
    if path.is_dir() {
        // A folder holding exactly one project opens that project (the sample_data/ case).
        let projects: Vec<PathBuf> = std::fs::read_dir(path)
            .map_err(|e| format!("{}: {e}", path.display()))?
            .flatten()
            .map(|e| e.path())
            .filter(|p| p.to_string_lossy().ends_with(project::EXTENSION))
            .collect();
        if let [only] = projects.as_slice() {
            return open_with(only, labels);
        }
        if path.join("gt").join("gt.txt").exists() {
            let imported = formats::import(path, Target::Body).map_err(|e| e.to_string())?;
            let mut ds = imported.dataset;
            for s in &mut ds.sequences {
                s.media = MediaRef::ImageFolder { path: path.join("img1").to_string_lossy().into_owned() };
            }
            return Ok(Document::new(ds, None, PathBuf::new()));
        }
        // Not itself a folder of frames: a TrackEval GT layout or a folder of sequences (MOT
        // sequence folders, frame folders, videos side by side) opens as one dataset.
        if crate::media::open(path).is_err() {
            let imported = formats::import(path, Target::Body).map_err(|e| e.to_string())?;
            return Ok(Document::new(imported.dataset, None, PathBuf::new()));
        }
        // A folder of frames: a new, empty sequence over them.
        let source = crate::media::open(path).map_err(|e| e.to_string())?;
        let (w, h) = source.size();
        let seq_name = name.clone();
        let mut seq = Sequence::new(if seq_name.is_empty() { "sequence".to_string() } else { seq_name }, w, h, source.len(), source.fps());
        seq.media = MediaRef::ImageFolder { path: std::path::absolute(path).unwrap_or(path.to_path_buf()).to_string_lossy().into_owned() };
        return Ok(Document::new(Dataset { name, sequences: vec![seq] }, None, PathBuf::new()));
    }
    if formats::discover::is_video(path) {
        // A video: a new, empty sequence over it.
        let source = crate::media::open(path).map_err(|e| e.to_string())?;
        let (w, h) = source.size();
        let stem = path.file_stem().map(|s| s.to_string_lossy().into_owned()).unwrap_or_else(|| "sequence".into());
        let mut seq = Sequence::new(stem.clone(), w, h, source.len(), source.fps());
        seq.media = MediaRef::Video { path: std::path::absolute(path).unwrap_or(path.to_path_buf()).to_string_lossy().into_owned() };
        return Ok(Document::new(Dataset { name: stem, sequences: vec![seq] }, None, PathBuf::new()));
    }
    let opts = ImportOptions { labels: labels.clone(), ..ImportOptions::new(Target::Body) };
    let imported = formats::import_with(path, &opts).map_err(|e| match e.unmapped {
        Some(u) => OpenError::Labels(*u),
        None => OpenError::Message(e.to_string()),
    })?;
    Ok(Document::new(imported.dataset, None, dir))
}

/// The bundled sample: `sample_data/` in the working folder, else beside the sources.
pub fn default_path() -> PathBuf {
    let here = PathBuf::from("sample_data");
    if here.is_dir() {
        return here;
    }
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("sample_data")
}

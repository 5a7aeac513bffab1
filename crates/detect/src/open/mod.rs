//! Opening whatever a user points at — a project, a CVAT or MOT file, a MOT sequence folder, the
//! TrackEval GT layout, a video, a folder of frames, a folder of sequences — as a dataset plus the
//! folder its media paths are relative to. The app and the CLI open through here, so both follow
//! one rule for media paths: absolute while a sequence is not in a project, relative to the
//! project's folder once it is saved below it ([`relative_media`]).

pub mod discover;
mod probe;

use std::path::{Path, PathBuf};

pub use probe::{MediaInfo, probe, sequence_over};

use crate::formats::{self, FormatError, ImportOptions, Imported, InputKind, LabelMap, labels::UnmappedLabels};
use crate::model::{Dataset, MediaRef, Target};
use crate::project::{self, Fingerprint};

/// Video containers ffmpeg reads, by extension.
pub fn is_video(path: &Path) -> bool {
    const EXT: [&str; 9] = ["mp4", "m4v", "mov", "avi", "mkv", "webm", "mpg", "mpeg", "wmv"];
    path.extension().and_then(|e| e.to_str()).is_some_and(|e| EXT.contains(&e.to_ascii_lowercase().as_str()))
}

fn abs(p: &Path) -> String {
    std::path::absolute(p).unwrap_or_else(|_| p.to_path_buf()).to_string_lossy().into_owned()
}

fn has_images(dir: &Path) -> bool {
    std::fs::read_dir(dir).is_ok_and(|mut it| {
        it.any(|e| {
            e.is_ok_and(|e| e.path().extension().and_then(|x| x.to_str()).is_some_and(|x| matches!(x.to_ascii_lowercase().as_str(), "jpg" | "jpeg" | "png")))
        })
    })
}

/// Import annotations from a file or folder: what `formats` reads, plus folders of sequences
/// (whose media must be probed) and the frames beside a MOT sequence's ground truth.
pub fn import(input: &Path, opts: &ImportOptions) -> Result<Imported, FormatError> {
    import_with_sources(input, opts).map(|(imported, _)| imported)
}

/// [`import`], and for a folder of sequences the entry each sequence was read from (empty for
/// any other input: its sequences come from `input` itself).
pub fn import_with_sources(input: &Path, opts: &ImportOptions) -> Result<(Imported, Vec<PathBuf>), FormatError> {
    if input.is_dir() && !formats::is_annotation_folder(input) {
        return match discover::sequences_with_sources(input, opts)? {
            Some((dataset, sources)) => Ok((Imported { dataset, kind: InputKind::SequenceFolder, notes: Vec::new() }, sources)),
            None => Err(FormatError::file(
                input,
                "neither a MOT sequence folder (gt/gt.txt + seqinfo.ini), a TrackEval GT folder (<bench>-body/, <bench>-face/) nor a folder of sequences (MOT sequence folders, frame folders, videos)",
            )),
        };
    }
    let mut imported = formats::import_with(input, opts)?;
    let img1 = input.join("img1");
    if imported.kind == InputKind::MotSequence && has_images(&img1) {
        for s in &mut imported.dataset.sequences {
            s.media = MediaRef::ImageFolder { path: abs(&img1) };
        }
    }
    Ok((imported, Vec::new()))
}

/// Why a path did not open: a message, or labels the user must map first.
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

/// What was opened.
#[derive(Clone, Debug, PartialEq)]
pub enum OpenedKind {
    /// A project file: saving goes back to it (under its lock).
    Project { path: PathBuf, disk: Fingerprint },
    /// Annotations in another format (CVAT, MOT, TrackEval layout, folder of sequences).
    Annotations(InputKind),
    /// A video or a folder of frames, with no annotations yet.
    Media,
}

#[derive(Debug)]
pub struct Opened {
    pub dataset: Dataset,
    /// The folder relative media paths resolve against.
    pub base_dir: PathBuf,
    pub kind: OpenedKind,
    /// What the reader noted on the way (defaults filled in, shapes skipped).
    pub notes: Vec<String>,
}

fn parent_of(p: &Path) -> PathBuf {
    p.parent().filter(|d| !d.as_os_str().is_empty()).unwrap_or(Path::new(".")).to_path_buf()
}

/// Open `path`, with CVAT labels mapped as `labels` says (unmapped ones: [`OpenError::Labels`]).
pub fn open(path: &Path, labels: &LabelMap) -> Result<Opened, OpenError> {
    let msg = |e: &dyn std::fmt::Display| OpenError::Message(e.to_string());
    if path.to_string_lossy().ends_with(project::EXTENSION) {
        let (dataset, disk) = project::load_with_fingerprint(path).map_err(|e| msg(&e))?;
        return Ok(Opened { dataset, base_dir: parent_of(path), kind: OpenedKind::Project { path: path.to_path_buf(), disk }, notes: Vec::new() });
    }
    if path.is_dir() {
        // A folder holding exactly one project opens that project (the sample_data/ case).
        let projects: Vec<PathBuf> = std::fs::read_dir(path)
            .map_err(|e| OpenError::Message(format!("{}: {e}", path.display())))?
            .flatten()
            .map(|e| e.path())
            .filter(|p| p.to_string_lossy().ends_with(project::EXTENSION))
            .collect();
        if let [only] = projects.as_slice() {
            return open(only, labels);
        }
        let annotated = formats::is_annotation_folder(path);
        // A folder of frames is a new, empty sequence over them (listed once: the probe is the
        // test); anything else a dataset.
        if let Some(seq) = (!annotated).then(|| sequence_over(path).ok()).flatten() {
            let name = seq.name.clone();
            return Ok(Opened { dataset: Dataset { name, sequences: vec![seq] }, base_dir: PathBuf::new(), kind: OpenedKind::Media, notes: Vec::new() });
        }
    } else if is_video(path) {
        let seq = sequence_over(path)?;
        let name = seq.name.clone();
        return Ok(Opened { dataset: Dataset { name, sequences: vec![seq] }, base_dir: PathBuf::new(), kind: OpenedKind::Media, notes: Vec::new() });
    }
    let opts = ImportOptions { labels: labels.clone(), ..ImportOptions::new(Target::Body) };
    let imported = import(path, &opts).map_err(|e| match e.unmapped {
        Some(u) => OpenError::Labels(*u),
        None => OpenError::Message(e.to_string()),
    })?;
    let base_dir = if path.is_dir() { PathBuf::new() } else { parent_of(path) };
    Ok(Opened { dataset: imported.dataset, base_dir, kind: OpenedKind::Annotations(imported.kind), notes: imported.notes })
}

/// Media paths of `ds`, resolved against `from`, rewritten for a project in `to`: relative
/// when the media lies below `to`, else absolute. Saving a project somewhere and opening media
/// for one (app or CLI) both go through this.
pub fn relative_media(ds: &mut Dataset, from: &Path, to: &Path) {
    let to_abs = std::path::absolute(to).unwrap_or_else(|_| to.to_path_buf());
    for s in &mut ds.sequences {
        if let MediaRef::ImageFolder { path } | MediaRef::Video { path } = &mut s.media {
            let media = std::path::absolute(from.join(&*path)).unwrap_or_else(|_| from.join(&*path));
            *path = media.strip_prefix(&to_abs).map(Path::to_path_buf).unwrap_or(media).to_string_lossy().into_owned();
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn media_below_the_project_becomes_relative_and_elsewhere_absolute() {
        let mut ds = Dataset::default();
        let mut a = crate::model::Sequence::new("a", 4, 4, 1, 25.0);
        a.media = MediaRef::Video { path: "/data/proj/videos/a.mp4".into() };
        let mut b = crate::model::Sequence::new("b", 4, 4, 1, 25.0);
        b.media = MediaRef::ImageFolder { path: "frames/b".into() };
        ds.sequences = vec![a, b];
        relative_media(&mut ds, Path::new("/data/old"), Path::new("/data/proj"));
        assert_eq!(ds.sequences[0].media, MediaRef::Video { path: "videos/a.mp4".into() });
        assert_eq!(ds.sequences[1].media, MediaRef::ImageFolder { path: "/data/old/frames/b".into() });
    }
}

//! A folder of sequences as one dataset: MOT sequence folders (`<seq>/img1/` with or without
//! `gt/gt.txt`), folders of frames, and video files side by side — the layout of MOT17's
//! `train/` or of a robot's recordings. Ground truth found is imported; the rest open empty.

use std::path::{Path, PathBuf};

use super::{FormatError, ImportOptions};
use crate::model::{Dataset, MediaRef, Sequence};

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
        it.any(|e| e.is_ok_and(|e| e.path().extension().and_then(|x| x.to_str()).is_some_and(|x| matches!(x.to_ascii_lowercase().as_str(), "jpg" | "jpeg" | "png"))))
    })
}

/// One sequence for an entry of the folder, if it is one.
fn sequence_of(entry: &Path, opts: &ImportOptions) -> Result<Option<Sequence>, FormatError> {
    let name = entry.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default();
    let open_err = |e: crate::media::MediaError| FormatError::file(entry, e.to_string());
    if entry.is_file() {
        if !is_video(entry) {
            return Ok(None);
        }
        let src = crate::media::open(entry).map_err(open_err)?;
        let (w, h) = src.size();
        let stem = entry.file_stem().map_or(name, |s| s.to_string_lossy().into_owned());
        let mut seq = Sequence::new(stem, w, h, src.len(), src.fps());
        seq.media = MediaRef::Video { path: abs(entry) };
        return Ok(Some(seq));
    }
    let gt = entry.join("gt").join("gt.txt");
    let frames = if entry.join("img1").is_dir() { entry.join("img1") } else { entry.to_path_buf() };
    if gt.is_file() {
        let mut seq = super::import_folder(entry, opts)?.dataset.sequences.remove(0);
        if has_images(&frames) {
            seq.media = MediaRef::ImageFolder { path: abs(&frames) };
        }
        return Ok(Some(seq));
    }
    if !has_images(&frames) {
        return Ok(None);
    }
    let src = crate::media::open(entry).map_err(open_err)?;
    let (w, h) = src.size();
    let mut seq = Sequence::new(name, w, h, src.len(), src.fps());
    seq.media = MediaRef::ImageFolder { path: abs(&frames) };
    Ok(Some(seq))
}

/// The sequences of `dir`, in name order; `None` when it holds none.
pub fn folder_of_sequences(dir: &Path, opts: &ImportOptions) -> Result<Option<Dataset>, FormatError> {
    let mut entries: Vec<PathBuf> = std::fs::read_dir(dir).map_err(|e| FormatError::io(dir, e))?.flatten().map(|e| e.path()).collect();
    entries.sort();
    let mut sequences = Vec::new();
    for e in &entries {
        if let Some(mut seq) = sequence_of(e, opts)? {
            // Sequence names must be unique in a dataset (exports use them as folder names).
            let base = seq.name.clone();
            let mut k = 2;
            while sequences.iter().any(|s: &Sequence| s.name == seq.name) {
                seq.name = format!("{base}-{k}");
                k += 1;
            }
            sequences.push(seq);
        }
    }
    if sequences.is_empty() {
        return Ok(None);
    }
    let name = dir.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_else(|| "dataset".into());
    Ok(Some(Dataset { name, sequences }))
}

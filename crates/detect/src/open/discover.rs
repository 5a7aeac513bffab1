//! A folder of sequences as one dataset: MOT sequence folders (`<seq>/img1/` with or without
//! `gt/gt.txt`), folders of frames, and video files side by side — the layout of MOT17's
//! `train/` or of a robot's recordings — or a benchmark's root whose split folders hold them
//! (MOT17's download: `train/`, `test/`). Ground truth found is imported; the rest open empty.

use std::path::{Path, PathBuf};

use super::{abs, has_images, is_video, probe};
use crate::formats::{self, FormatError, ImportOptions};
use crate::model::{Dataset, MediaRef, Sequence};

/// One sequence for an entry of the folder, if it is one.
fn sequence_of(entry: &Path, opts: &ImportOptions) -> Result<Option<Sequence>, FormatError> {
    let name = entry.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default();
    if entry.is_file() {
        if !is_video(entry) {
            return Ok(None);
        }
        return probe::sequence_over(entry).map(Some).map_err(|e| FormatError::file(entry, e));
    }
    let gt = entry.join("gt").join("gt.txt");
    let frames = if entry.join("img1").is_dir() { entry.join("img1") } else { entry.to_path_buf() };
    if gt.is_file() {
        let mut seq = formats::import_with(entry, opts)?.dataset.sequences.remove(0);
        if has_images(&frames) {
            seq.media = MediaRef::ImageFolder { path: abs(&frames) };
        }
        return Ok(Some(seq));
    }
    if !has_images(&frames) {
        return Ok(None);
    }
    let mut seq = probe::sequence_over(entry).map_err(|e| FormatError::file(entry, e))?;
    seq.name = name;
    Ok(Some(seq))
}

/// The sequences of `dir`, in name order; `None` when it holds none. A folder holding no
/// sequence itself is read one level down, so that a benchmark's root opens with its splits
/// (`MOT17/train/MOT17-02-DPM`, …, then `MOT17/test/…`).
pub fn folder_of_sequences(dir: &Path, opts: &ImportOptions) -> Result<Option<Dataset>, FormatError> {
    Ok(sequences_with_sources(dir, opts)?.map(|(dataset, _)| dataset))
}

/// [`folder_of_sequences`], and beside each sequence the entry it was read from (its folder or
/// video file): a sequence's name may have been made unique (`-2`), its entry says where it is.
pub fn sequences_with_sources(dir: &Path, opts: &ImportOptions) -> Result<Option<(Dataset, Vec<PathBuf>)>, FormatError> {
    let (mut sequences, mut sources) = (Vec::new(), Vec::new());
    let entries = sorted_entries(dir)?;
    take_sequences(&entries, opts, &mut sequences, &mut sources)?;
    if sequences.is_empty() {
        for split in entries.iter().filter(|e| e.is_dir()) {
            take_sequences(&sorted_entries(split)?, opts, &mut sequences, &mut sources)?;
        }
    }
    if sequences.is_empty() {
        return Ok(None);
    }
    let name = dir.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_else(|| "dataset".into());
    Ok(Some((Dataset { name, sequences }, sources)))
}

/// The entries that are sequences, appended under unique names, each with its entry.
fn take_sequences(entries: &[PathBuf], opts: &ImportOptions, sequences: &mut Vec<Sequence>, sources: &mut Vec<PathBuf>) -> Result<(), FormatError> {
    for e in entries {
        if let Some(seq) = sequence_of(e, opts)? {
            push_unique(sequences, seq);
            sources.push(e.clone());
        }
    }
    Ok(())
}

fn sorted_entries(dir: &Path) -> Result<Vec<PathBuf>, FormatError> {
    let mut entries: Vec<PathBuf> = std::fs::read_dir(dir).map_err(|e| FormatError::io(dir, e))?.flatten().map(|e| e.path()).collect();
    entries.sort();
    Ok(entries)
}

/// Sequence names must be unique in a dataset (exports use them as folder names): a repeated
/// one gets `-2`, `-3`, ….
fn push_unique(sequences: &mut Vec<Sequence>, mut seq: Sequence) {
    let base = seq.name.clone();
    let mut k = 2;
    while sequences.iter().any(|s| s.name == seq.name) {
        seq.name = format!("{base}-{k}");
        k += 1;
    }
    sequences.push(seq);
}

//! File formats at the boundary: MOT Challenge text (TrackEval layout), CVAT for video 1.1 and
//! CVAT for images 1.1. Every reader reports errors as `file:line:column: cause`.

mod cvat_read;
mod cvat_write;
mod error;
pub mod discover;
mod extras;
pub mod mot;
pub mod seqinfo;

pub use cvat_write::DumpCounts;
pub use error::FormatError;
pub use extras::Extras;

use std::path::{Path, PathBuf};

use crate::model::{Dataset, Sequence, Target};
use crate::project;

/// Parse CVAT XML bytes (video or images 1.1) into a sequence; `path` names the source in errors.
pub fn cvat_parse(bytes: &[u8], path: &Path) -> Result<Sequence, FormatError> {
    cvat_read::parse(bytes, path).map(|p| p.sequence)
}

/// Write one output file atomically, creating its folder.
pub(crate) fn write_file(path: &Path, bytes: &[u8]) -> std::io::Result<()> {
    project::write_atomic(path, bytes)
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ExportFormat {
    Mot,
    CvatVideo,
    CvatImages,
}

/// What an export wrote.
#[derive(Debug, Default, Clone, PartialEq, Eq)]
pub struct ExportSummary {
    pub files: Vec<PathBuf>,
    pub tracks: usize,
    pub boxes: usize,
}

/// Export a dataset. MOT writes the TrackEval layout under `out`; CVAT writes `<seq>.xml` per
/// sequence (or exactly `out` when it ends in `.xml` and there is one sequence) with a
/// `.footing-extras.json` sidecar holding what CVAT has no place for.
pub fn export(ds: &Dataset, format: ExportFormat, out: &Path, bench: &str) -> std::io::Result<ExportSummary> {
    let mut summary = ExportSummary::default();
    match format {
        ExportFormat::Mot => {
            let c = mot::export(ds, out, bench)?;
            summary.tracks = c.tracks;
            summary.boxes = c.boxes;
            summary.files.push(out.to_path_buf());
        }
        ExportFormat::CvatVideo | ExportFormat::CvatImages => {
            let single_file = out.extension().is_some_and(|e| e == "xml");
            if single_file && ds.sequences.len() != 1 {
                return Err(std::io::Error::other(format!(
                    "{}: a dataset of {} sequences needs an output folder, not one .xml file",
                    out.display(),
                    ds.sequences.len()
                )));
            }
            for seq in &ds.sequences {
                let path = if single_file { out.to_path_buf() } else { out.join(format!("{}.xml", seq.name)) };
                // The sidecar is written beside the XML, on a second thread.
                let (counts, sidecar) = std::thread::scope(|s| {
                    let sidecar = s.spawn(|| write_file(&Extras::path_for(&path), &Extras::of(seq).to_json()));
                    let counts = if format == ExportFormat::CvatVideo {
                        let mut counts = cvat_write::DumpCounts::default();
                        project::write_atomic_with(&path, |w| {
                            counts = cvat_write::video_to(seq, &mut |s| w.write_all(s.as_bytes()))?;
                            Ok(())
                        })
                        .map(|()| counts)
                    } else {
                        let (xml, counts) = cvat_write::images(seq, |f| image_name(seq, f));
                        write_file(&path, xml.as_bytes()).map(|()| counts)
                    };
                    (counts, sidecar.join().unwrap_or_else(|e| std::panic::resume_unwind(e)))
                });
                let counts = counts?;
                sidecar?;
                summary.tracks += counts.tracks;
                summary.boxes += counts.boxes;
                summary.files.push(path);
            }
        }
    }
    Ok(summary)
}

/// The image file name of frame `f` (0-based) as the MOT image layout names it.
pub fn image_name(seq: &Sequence, f: u32) -> String {
    let ext = seqinfo::SeqInfo::of(seq).im_ext;
    format!("{:06}{ext}", f + 1)
}

/// What `import` understood its input to be.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum InputKind {
    CvatVideo,
    CvatImages,
    MotFile,
    MotSequence,
    TrackEvalGt,
    /// A folder of sequences: MOT sequence folders, frame folders and videos side by side.
    SequenceFolder,
}

#[derive(Debug)]
pub struct Imported {
    pub dataset: Dataset,
    pub kind: InputKind,
    /// Rows or elements left out on purpose, with why.
    pub notes: Vec<String>,
}

/// Import a CVAT XML file, a MOT text file, a MOT sequence folder (`gt/gt.txt` + `seqinfo.ini`)
/// or a TrackEval GT folder as Footing writes it (`<bench>-body`, `<bench>-face`, `seqmaps`).
/// `target` says what a MOT file holds.
pub fn import(input: &Path, target: Target) -> Result<Imported, FormatError> {
    if input.is_dir() {
        return import_folder(input, target);
    }
    let head = std::fs::read(input).map_err(|e| FormatError::io(input, e))?;
    let text_start = String::from_utf8_lossy(&head[..head.len().min(512)]).trim_start().to_string();
    if text_start.starts_with('<') {
        let extras = Extras::path_for(input);
        // The sidecar (tens of MB of JSON for a long sequence) parses beside the XML.
        let (parsed, sidecar) = std::thread::scope(|s| {
            let sidecar = s.spawn(|| extras.exists().then(|| Extras::read(&extras)).transpose());
            let parsed = cvat_read::parse(&head, input);
            (parsed, sidecar.join().unwrap_or_else(|e| std::panic::resume_unwind(e)))
        });
        let parsed = parsed?;
        let mut seq = parsed.sequence;
        let mut notes = Vec::new();
        if let Some(ex) = sidecar? {
            ex.apply(&mut seq, &extras)?;
            notes.push(format!("read {}", extras.display()));
        }
        let kind = if parsed.mode_images { InputKind::CvatImages } else { InputKind::CvatVideo };
        return Ok(Imported { dataset: Dataset { name: seq.name.clone(), sequences: vec![seq] }, kind, notes });
    }
    let text = String::from_utf8(head).map_err(|e| FormatError::file(input, format!("not UTF-8 text: {e}")))?;
    let rows = mot::parse(&text, input)?;
    let info_path = input.parent().and_then(Path::parent).map(|p| p.join("seqinfo.ini"));
    let info = match info_path.filter(|p| p.exists()) {
        Some(p) => Some(seqinfo::SeqInfo::read(&p)?),
        None => None,
    };
    let name = info.as_ref().map(|i| i.name.clone()).unwrap_or_else(|| stem(input));
    let imp = mot::import_rows(&rows, target, &name, info.as_ref(), input)?;
    let notes = skipped_note(imp.skipped, input);
    Ok(Imported { dataset: Dataset { name, sequences: vec![imp.sequence] }, kind: InputKind::MotFile, notes })
}

fn stem(p: &Path) -> String {
    p.file_stem().map_or_else(|| "sequence".into(), |s| s.to_string_lossy().into_owned())
}

fn skipped_note(skipped: usize, path: &Path) -> Vec<String> {
    if skipped == 0 {
        Vec::new()
    } else {
        vec![format!("{}: left out {skipped} rows marked ignore (conf 0) or not of class 1, as TrackEval does", path.display())]
    }
}

fn import_folder(dir: &Path, target: Target) -> Result<Imported, FormatError> {
    let gt = dir.join("gt").join("gt.txt");
    if gt.exists() {
        let info = seqinfo::SeqInfo::read(&dir.join("seqinfo.ini"))?;
        let rows = mot::read(&gt)?;
        let imp = mot::import_rows(&rows, target, &info.name, Some(&info), &gt)?;
        let notes = skipped_note(imp.skipped, &gt);
        return Ok(Imported {
            dataset: Dataset { name: info.name.clone(), sequences: vec![imp.sequence] },
            kind: InputKind::MotSequence,
            notes,
        });
    }
    // The TrackEval layout: <bench>-body/<seq>/gt/gt.txt and <bench>-face/<seq>/gt/gt.txt.
    let mut dataset = Dataset::default();
    let mut notes = Vec::new();
    let mut splits: Vec<(Target, PathBuf)> = Vec::new();
    let entries = std::fs::read_dir(dir).map_err(|e| FormatError::io(dir, e))?;
    for e in entries.flatten() {
        let name = e.file_name().to_string_lossy().into_owned();
        for t in Target::ALL {
            if let Some(bench) = name.strip_suffix(&format!("-{t}")) {
                if e.path().is_dir() {
                    dataset.name = bench.to_string();
                    splits.push((t, e.path()));
                }
            }
        }
    }
    if splits.is_empty() {
        if let Some(dataset) = discover::folder_of_sequences(dir)? {
            return Ok(Imported { dataset, kind: InputKind::SequenceFolder, notes });
        }
        return Err(FormatError::file(
            dir,
            "neither a MOT sequence folder (gt/gt.txt + seqinfo.ini), a TrackEval GT folder (<bench>-body/, <bench>-face/) nor a folder of sequences (MOT sequence folders, frame folders, videos)",
        ));
    }
    splits.sort();
    for (t, split) in splits {
        let mut seqs: Vec<PathBuf> = std::fs::read_dir(&split)
            .map_err(|e| FormatError::io(&split, e))?
            .flatten()
            .map(|e| e.path())
            .filter(|p| p.join("gt").join("gt.txt").exists())
            .collect();
        seqs.sort();
        for s in seqs {
            let one = import_folder(&s, t)?;
            notes.extend(one.notes);
            let incoming = one.dataset.sequences.into_iter().next().expect("one sequence");
            match dataset.sequence_index(&incoming.name) {
                None => dataset.sequences.push(incoming),
                Some(i) => merge_target(&mut dataset.sequences[i], incoming, t),
            }
        }
    }
    Ok(Imported { dataset, kind: InputKind::TrackEvalGt, notes })
}

/// Bring the `target` tracks of `from` into `into`, person by person (same id = same person).
fn merge_target(into: &mut Sequence, from: Sequence, target: Target) {
    for p in from.persons {
        if let Some(track) = p.track(target).cloned() {
            *into.person_entry(p.id).track_slot(target) = Some(track);
        }
    }
}

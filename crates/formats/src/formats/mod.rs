//! File formats at the boundary: MOT Challenge text (TrackEval layout), CVAT for video 1.1 and
//! CVAT for images 1.1. Every reader reports errors as `file:line:column: cause`.

mod cvat_read;
mod cvat_write;
mod error;
mod extras;
pub mod labels;
pub mod mot;
pub mod seqinfo;

pub use cvat_write::DumpCounts;
pub use error::FormatError;
pub use extras::Extras;
pub use labels::{LabelChoice, LabelMap};
pub use mot::MotBenchmark;

use std::path::{Path, PathBuf};

use crate::model::{Dataset, Sequence, Target};
use crate::project;

/// Parse CVAT XML bytes (video or images 1.1) into a sequence; `path` names the source in errors.
pub fn cvat_parse(bytes: &[u8], path: &Path) -> Result<Sequence, FormatError> {
    cvat_read::parse(bytes, path, &LabelMap::default()).map(|mut p| p.sequences.remove(0))
}

/// Parse CVAT XML with labels mapped (one sequence per task); for fuzzing and tools.
pub fn cvat_parse_with(bytes: &[u8], path: &Path, labels: &LabelMap) -> Result<Vec<Sequence>, FormatError> {
    cvat_read::parse(bytes, path, labels).map(|p| p.sequences)
}

/// Write one output file atomically, creating its folder; an error names the file.
pub(crate) fn write_file(path: &Path, bytes: &[u8]) -> std::io::Result<()> {
    project::write_atomic(path, bytes).map_err(|e| std::io::Error::new(e.kind(), format!("{}: {e}", path.display())))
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
            // One `<name>.xml` per sequence, the name made safe; inside, `<task><name>` keeps it.
            let (root, files) = if single_file {
                (None, Vec::new())
            } else {
                let root = crate::names::OutputRoot::create(out)?;
                let files = crate::names::unique_components(ds.sequences.iter().map(|s| s.name.as_str()));
                (Some(root), files)
            };
            for (i, seq) in ds.sequences.iter().enumerate() {
                let path = match &root {
                    None => out.to_path_buf(),
                    Some(r) => r.file(&[&format!("{}.xml", files[i])])?,
                };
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
                        .map_err(|e| std::io::Error::new(e.kind(), format!("{}: {e}", path.display())))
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

/// How to read what `import` is given.
#[derive(Clone, Debug)]
pub struct ImportOptions {
    /// What the boxes of a MOT file are.
    pub target: Target,
    /// What each CVAT label becomes (labels called body or face need no entry).
    pub labels: LabelMap,
    /// The ground-truth rule for MOT files; `None`: chosen from the columns, with a note.
    pub mot_benchmark: Option<MotBenchmark>,
    /// Accept an import that reads no box from a file that holds rows or shapes.
    pub allow_empty: bool,
}

impl ImportOptions {
    pub fn new(target: Target) -> Self {
        ImportOptions { target, labels: LabelMap::default(), mot_benchmark: None, allow_empty: false }
    }
}

/// Import a CVAT XML file, a MOT text file, a MOT sequence folder (`gt/gt.txt` + `seqinfo.ini`)
/// or a TrackEval GT folder as Footing writes it (`<bench>-body`, `<bench>-face`, `seqmaps`).
/// `target` says what a MOT file holds.
pub fn import(input: &Path, target: Target) -> Result<Imported, FormatError> {
    import_with(input, &ImportOptions::new(target))
}

/// [`import`] with labels mapped, a MOT benchmark rule and the empty-import check as asked.
pub fn import_with(input: &Path, opts: &ImportOptions) -> Result<Imported, FormatError> {
    let imported = if input.is_dir() { import_folder(input, opts)? } else { import_file(input, opts)? };
    // What reaches the app holds the model's invariants, whatever the reader.
    for s in &imported.dataset.sequences {
        crate::edit::invariants::check_sequence(s).map_err(|e| FormatError::file(input, format!("sequence '{}': {e}", s.name)))?;
    }
    Ok(imported)
}

fn import_file(input: &Path, opts: &ImportOptions) -> Result<Imported, FormatError> {
    let head = crate::limits::read_file(input).map_err(|e| FormatError::io(input, e))?;
    let text_start = String::from_utf8_lossy(&head[..head.len().min(512)]).trim_start_matches(|c: char| c.is_whitespace() || c == '\u{feff}').to_string();
    let ext = input.extension().map(|e| e.to_string_lossy().to_ascii_lowercase()).unwrap_or_default();
    if let Some(refusal) = not_importable(input, &text_start, &ext) {
        return Err(refusal);
    }
    if text_start.starts_with('<') {
        let extras = Extras::path_for(input);
        // The sidecar (tens of MB of JSON for a long sequence) parses beside the XML.
        let (parsed, sidecar) = std::thread::scope(|s| {
            let sidecar = s.spawn(|| extras.exists().then(|| Extras::read(&extras)).transpose());
            let parsed = cvat_read::parse(&head, input, &opts.labels);
            (parsed, sidecar.join().unwrap_or_else(|e| std::panic::resume_unwind(e)))
        });
        let parsed = parsed?;
        let mut sequences = parsed.sequences;
        let mut notes = parsed.notes;
        if let Some(ex) = sidecar?
            && sequences.len() == 1
        {
            ex.apply(&mut sequences[0], &extras)?;
            notes.push(format!("read {}", extras.display()));
        }
        let boxes: u64 = sequences.iter().map(Sequence::box_count).sum();
        if boxes == 0 && !opts.allow_empty {
            return Err(FormatError::file(input, empty_cvat_reason(&parsed.counts, parsed.skipped_boxes)));
        }
        let kind = if parsed.mode_images { InputKind::CvatImages } else { InputKind::CvatVideo };
        let name = parsed.project.unwrap_or_else(|| sequences[0].name.clone());
        return Ok(Imported { dataset: Dataset { name, sequences }, kind, notes });
    }
    let text = String::from_utf8(head).map_err(|e| FormatError::file(input, format!("not UTF-8 text: {e}")))?;
    let rows = mot::MotReader::footing().parse::<mot::MotRow>(text.as_bytes(), input)?;
    if rows.is_empty() && !opts.allow_empty {
        let what = if text.trim().is_empty() { "the file is empty" } else { "the file holds no rows (only comments)" };
        return Err(FormatError::file(input, format!("0 boxes imported: {what} (pass --allow-empty to import the empty sequence anyway)")));
    }
    let info_path = input.parent().and_then(Path::parent).map(|p| p.join("seqinfo.ini"));
    let info = match info_path.filter(|p| p.exists()) {
        Some(p) => Some((seqinfo::SeqInfo::read(&p)?, p)),
        None => None,
    };
    let name = info.as_ref().map(|(i, _)| i.name.clone()).unwrap_or_else(|| stem(input));
    let one = import_mot(&rows, &name, info, input, input.parent().and_then(Path::parent), opts)?;
    Ok(Imported { kind: InputKind::MotFile, ..one })
}

/// Files `import` must not read as MOT text although they do not start with `<`: an empty or
/// non-XML `.xml` (not CVAT XML, whatever MOT would make of it), a Footing project, other JSON.
fn not_importable(input: &Path, text_start: &str, ext: &str) -> Option<FormatError> {
    if ext == "xml" && !text_start.starts_with('<') {
        let what = if text_start.is_empty() { "the file is empty" } else { "it does not start with '<'" };
        return Some(FormatError::file(input, format!("not CVAT XML: {what} (CVAT XML starts with <?xml or <annotations>)")));
    }
    if text_start.starts_with('{') || text_start.starts_with('[') {
        let name = input.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default();
        let compact: String = text_start.chars().filter(|c| !c.is_whitespace()).collect();
        let message = if name.ends_with(".footing.json") || compact.starts_with("{\"format\":\"footing-project\"") {
            format!(
                "this is a Footing project, not a file to import: open it (`footing open {name}`, or File → Open in the app), \
                 or write it out as MOT or CVAT with `footing export {name} --format mot|cvat-video|cvat-images -o OUT`"
            )
        } else {
            "JSON is not a format `footing import` reads (CVAT XML, MOT text, a MOT or TrackEval folder)".to_string()
        };
        return Some(FormatError::file(input, message));
    }
    None
}

/// Why a CVAT import read no box.
fn empty_cvat_reason(counts: &labels::LabelCounts, skipped_boxes: usize) -> String {
    let mut what: Vec<String> =
        counts.0.iter().map(|(l, kinds)| format!("{l}: {}", kinds.iter().map(|(k, n)| format!("{n} {}", k.name())).collect::<Vec<_>>().join(", "))).collect();
    if what.is_empty() {
        what.push("no annotations at all".into());
    }
    let why = if skipped_boxes > 0 { "every box has a label mapped to skip" } else { "the file holds no boxes (only shapes Footing does not model, or none)" };
    format!("0 boxes imported: {why}; the file holds {} (pass --allow-empty to import the empty sequence anyway)", what.join("; "))
}

/// MOT rows (a gt.txt or a results file) into one sequence, with the rule and defaults noted.
fn import_mot(
    rows: &[mot::MotRow],
    name: &str,
    info: Option<(seqinfo::SeqInfo, PathBuf)>,
    path: &Path,
    seq_dir: Option<&Path>,
    opts: &ImportOptions,
) -> Result<Imported, FormatError> {
    let mut notes = Vec::new();
    let info = match info {
        Some((mut i, ini)) => {
            if ini.exists() {
                notes.extend(i.defaults_note(&ini));
            }
            if (i.width == 0 || i.height == 0)
                && let Some((w, h)) = seq_dir.and_then(|d| first_image_size(&d.join(&i.im_dir)))
            {
                (i.width, i.height) = (w, h);
            }
            Some(i)
        }
        None => None,
    };
    let imp = mot::import_rows(rows, opts.target, name, info.as_ref(), path, opts.mot_benchmark)?;
    if let (Some(b), true) = (imp.benchmark, imp.detected)
        && b == MotBenchmark::Mot15
    {
        notes.push(format!(
                "{}: columns 8–10 are not class/visibility: read as MOT15 ground truth (TrackEval's rule: rows with column 7 ≠ 0); force a rule with --mot-benchmark",
                path.display()
            ));
    }
    if imp.skipped.total() > 0 {
        notes.push(format!(
            "{}: left out {} rows as TrackEval does ({} rule): {}",
            path.display(),
            imp.skipped.total(),
            imp.benchmark.map_or("", MotBenchmark::name),
            imp.skipped.describe()
        ));
    }
    if imp.sequence.box_count() == 0 && !rows.is_empty() && !opts.allow_empty {
        let hint = if imp.benchmark.is_some_and(MotBenchmark::has_classes) {
            "; if columns 8–10 are not class and visibility, pass --mot-benchmark MOT15"
        } else {
            ""
        };
        return Err(FormatError::file(
            path,
            format!("0 boxes imported from {} rows: {}{hint} (pass --allow-empty to import the empty sequence anyway)", rows.len(), imp.skipped.describe()),
        ));
    }
    Ok(Imported { dataset: Dataset { name: name.to_string(), sequences: vec![imp.sequence] }, kind: InputKind::MotSequence, notes })
}

/// The size of the first image in a frame folder, read from its header only.
fn first_image_size(dir: &Path) -> Option<(u32, u32)> {
    let mut files: Vec<PathBuf> = std::fs::read_dir(dir).ok()?.flatten().map(|e| e.path()).filter(|p| p.is_file()).collect();
    files.sort();
    files.iter().find_map(|f| image::image_dimensions(f).ok())
}

fn stem(p: &Path) -> String {
    p.file_stem().map_or_else(|| "sequence".into(), |s| s.to_string_lossy().into_owned())
}

/// Whether `dir` holds annotations this module reads: a MOT sequence folder (`gt/gt.txt`) or the
/// TrackEval GT layout (`<bench>-body/`, `<bench>-face/`).
pub fn is_annotation_folder(dir: &Path) -> bool {
    if dir.join("gt").join("gt.txt").is_file() {
        return true;
    }
    let Ok(entries) = std::fs::read_dir(dir) else { return false };
    entries.flatten().any(|e| {
        let name = e.file_name().to_string_lossy().into_owned();
        e.path().is_dir() && Target::ALL.iter().any(|t| name.ends_with(&format!("-{t}")))
    })
}

fn import_folder(dir: &Path, opts: &ImportOptions) -> Result<Imported, FormatError> {
    let gt = dir.join("gt").join("gt.txt");
    if gt.exists() {
        // A sequence folder without seqinfo.ini (Datumaro writes them) is named after itself.
        let ini = dir.join("seqinfo.ini");
        let info = if ini.exists() { Some((seqinfo::SeqInfo::read(&ini)?, ini)) } else { None };
        let mut notes = Vec::new();
        if info.is_none() {
            notes.push(format!("{}: no seqinfo.ini: name from the folder, size from img1/ or the boxes, length from the rows, 25 fps", dir.display()));
        }
        let name = info.as_ref().map(|(i, _)| i.name.clone()).unwrap_or_else(|| stem(dir));
        let rows = mot::MotReader::footing().read::<mot::MotRow>(&gt)?;
        if rows.is_empty() && !opts.allow_empty {
            return Err(FormatError::file(&gt, "0 boxes imported: the file holds no rows (pass --allow-empty to import the empty sequence anyway)"));
        }
        let info = match info {
            Some(i) => Some(i),
            None => first_image_size(&dir.join("img1")).map(|(w, h)| {
                let mut i = seqinfo::SeqInfo::of(&Sequence::new(&name, w, h, 0, 25.0));
                i.missing = vec!["seqLength"];
                (i, dir.join("seqinfo.ini"))
            }),
        };
        let one = import_mot(&rows, &name, info, &gt, Some(dir), opts)?;
        notes.extend(one.notes);
        return Ok(Imported { notes, ..one });
    }
    // The TrackEval layout: <bench>-body/<seq>/gt/gt.txt and <bench>-face/<seq>/gt/gt.txt.
    let mut dataset = Dataset::default();
    let mut notes = Vec::new();
    let mut splits: Vec<(Target, PathBuf)> = Vec::new();
    let entries = std::fs::read_dir(dir).map_err(|e| FormatError::io(dir, e))?;
    for e in entries.flatten() {
        let name = e.file_name().to_string_lossy().into_owned();
        for t in Target::ALL {
            if let Some(bench) = name.strip_suffix(&format!("-{t}"))
                && e.path().is_dir()
            {
                dataset.name = bench.to_string();
                splits.push((t, e.path()));
            }
        }
    }
    if splits.is_empty() {
        // A folder of sequences needs the media probed: `crate::open::import` handles it.
        return Err(FormatError::file(dir, "neither a MOT sequence folder (gt/gt.txt + seqinfo.ini) nor a TrackEval GT folder (<bench>-body/, <bench>-face/)"));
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
            // One target of a sequence may have no boxes (a sequence without faces): only the
            // whole layout must hold some.
            let one = import_folder(&s, &ImportOptions { target: t, allow_empty: true, ..opts.clone() })?;
            notes.extend(one.notes);
            let incoming = one.dataset.sequences.into_iter().next().expect("one sequence");
            match dataset.sequence_index(&incoming.name) {
                None => dataset.sequences.push(incoming),
                Some(i) => merge_target(&mut dataset.sequences[i], incoming, t),
            }
        }
    }
    if dataset.sequences.iter().all(|s| s.box_count() == 0) && !opts.allow_empty {
        return Err(FormatError::file(dir, "0 boxes imported: every gt.txt of the layout is empty (pass --allow-empty to import the empty sequences anyway)"));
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

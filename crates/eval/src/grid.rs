//! The study's experiment grid, `[Target]-[Detector]-[Tracker]-[Buffer]` (e.g. `B-GT-BT-30`):
//! run a tracker on a sequence's ground-truth boxes or detector proposals and score it against
//! the ground truth. The GUI's tracker preview runs one cell of it.

use std::collections::BTreeMap;

use crate::eval::{self, SequenceResult};
use crate::failures::FailureCounts;
use crate::formats::mot::MotRow;
use crate::model::{Dataset, Sequence, Target};
use crate::track::{self, Detection, EmptyFrames, FrameDetections, TrackerConfig, TrackerKind};

/// Where the tracker's input boxes come from.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub enum DetectorSource {
    /// The ground-truth boxes with score 1 (an oracle detector: isolates association errors).
    GroundTruth,
    /// The detector proposals stored in the project.
    Proposals,
}

#[derive(Clone, Debug, PartialEq)]
pub struct Cell {
    pub target: Target,
    pub source: DetectorSource,
    pub tracker: TrackerConfig,
    /// The study's code of the detector behind the proposals (`YX`, `RF`, `YN`; `DET` when
    /// unknown), see [`detector_code`].
    pub detector: &'static str,
}

impl Cell {
    /// The study's name of this configuration.
    pub fn name(&self) -> String {
        let t = match self.target {
            Target::Body => "B",
            Target::Face => "F",
        };
        let d = match self.source {
            DetectorSource::GroundTruth => "GT",
            DetectorSource::Proposals => self.detector,
        };
        // The study's BS is BoT-SORT for bodies and BoT-FaceSORT for faces; BoT-SORT run on
        // faces is named in full so the two are never confused.
        let k = match (self.tracker.kind, self.tracker.reid, self.target) {
            (TrackerKind::ByteTrack, _, _) => "BT",
            (TrackerKind::BotSort, true, Target::Body) => "BSR",
            (TrackerKind::BotSort, false, Target::Body) => "BS",
            (TrackerKind::BotSort, true, Target::Face) => "BOTSORTR",
            (TrackerKind::BotSort, false, Target::Face) => "BOTSORT",
            (TrackerKind::BotFaceSort, _, Target::Face) => "BS",
            (TrackerKind::BotFaceSort, _, Target::Body) => "BFS",
        };
        format!("{t}-{d}-{k}-{}", self.tracker.buffer)
    }

    /// The same cell named after the detector behind `seq`'s proposals.
    pub fn with_detector_of(mut self, seqs: &[&Sequence]) -> Self {
        self.detector = detector_code(seqs, self.target);
        self
    }
}

/// The study's detector code for the model that made the proposals of `target` (read off the
/// detector keyframes pre-fill wrote): YOLOX `YX`, RetinaFace `RF`, YuNet `YN`; `DET` otherwise.
pub fn detector_code(seqs: &[&Sequence], target: Target) -> &'static str {
    for s in seqs {
        for p in &s.persons {
            for k in p.track(target).into_iter().flat_map(|t| &t.keyframes) {
                if let crate::model::Source::Detector { model, .. } = &k.source {
                    let m = model.to_ascii_lowercase();
                    if m.starts_with("yolox") {
                        return "YX";
                    } else if m.starts_with("retinaface") {
                        return "RF";
                    } else if m.starts_with("yunet") {
                        return "YN";
                    }
                }
            }
        }
    }
    "DET"
}

/// Which frames of `seq` are shot changes, from its media as BoT-FaceSORT's `--sc` finds them;
/// none when the media is absent or unreadable.
pub fn shot_changes(seq: &Sequence, base: &std::path::Path) -> Vec<bool> {
    let Some(path) = seq.media.resolve(base) else { return Vec::new() };
    let Ok(src) = crate::media::open(&path) else { return Vec::new() };
    let n = src.len().min(seq.frame_count);
    track::shot::shot_changes((0..n).map(|i| src.frame(i))).unwrap_or_default()
}

/// The cells `patterns` name (`*` matches any run of characters, e.g. `F-*-2500`), in their
/// order; all of them when there is no pattern. A pattern that names no cell is an error that
/// lists the names there are.
pub fn select(cells: Vec<Cell>, patterns: &[String]) -> Result<Vec<Cell>, String> {
    let names: Vec<String> = cells.iter().map(Cell::name).collect();
    if let Some(p) = patterns.iter().find(|p| !names.iter().any(|n| glob(p, n))) {
        return Err(format!("--configs {p}: no configuration of this project is called that (there are: {})", names.join(", ")));
    }
    Ok(cells.into_iter().filter(|c| patterns.is_empty() || patterns.iter().any(|p| glob(p, &c.name()))).collect())
}

/// `*`-glob match of a whole name.
pub fn glob(pattern: &str, name: &str) -> bool {
    let parts: Vec<&str> = pattern.split('*').collect();
    if parts.len() == 1 {
        return pattern == name;
    }
    let (first, last) = (parts[0], parts[parts.len() - 1]);
    if !name.starts_with(first) || !name[first.len()..].ends_with(last) || name.len() < first.len() + last.len() {
        return false;
    }
    let mut rest = &name[first.len()..name.len() - last.len()];
    for p in &parts[1..parts.len() - 1] {
        match rest.find(p) {
            Some(i) => rest = &rest[i + p.len()..],
            None => return false,
        }
    }
    true
}

pub const BUFFERS: [u32; 3] = [30, 120, 2500];

/// The ground truth of one target as MOT rows (1-based frames, id = person id).
pub fn gt_rows(seq: &Sequence, target: Target) -> Vec<MotRow> {
    let mut rows: Vec<MotRow> = seq
        .persons
        .iter()
        .filter_map(|p| p.track(target).map(|t| (p.id, t)))
        .flat_map(|(id, t)| {
            t.boxes().map(move |b| MotRow { frame: b.frame + 1, id: i64::from(id), bbox: b.bbox, conf: 1.0, tail: smallvec::smallvec![1.0, 1.0], line: 0 })
        })
        .collect();
    rows.sort_by_key(|r| (r.frame, r.id));
    rows
}

/// Tracker input for every frame of the sequence.
pub fn detections(seq: &Sequence, target: Target, source: DetectorSource) -> Vec<FrameDetections> {
    let mut frames: Vec<FrameDetections> = (1..=seq.frame_count).map(|frame| FrameDetections { frame, detections: Vec::new(), shot_change: false }).collect();
    match source {
        DetectorSource::GroundTruth => {
            for r in gt_rows(seq, target) {
                let b = r.bbox;
                frames[(r.frame - 1) as usize].detections.push(Detection { tlwh: [b.x, b.y, b.w, b.h], score: 1.0, feature: None });
            }
        }
        DetectorSource::Proposals => {
            for p in seq.proposals.iter().filter(|p| p.target == target && p.frame < seq.frame_count) {
                let b = p.bbox;
                let feature = p.feature.as_ref().map(|f| f.iter().map(|&v| f64::from(v)).collect());
                frames[p.frame as usize].detections.push(Detection { tlwh: [b.x, b.y, b.w, b.h], score: p.score, feature });
            }
        }
    }
    frames
}

/// The tracker's output rows, as `footing track` writes them.
pub fn track_rows(seq: &Sequence, cell: &Cell) -> Vec<MotRow> {
    track_rows_with(seq, cell, &[])
}

/// [`track_rows`] with the sequence's shot changes (0-based frame flags; BoT-FaceSORT reads them).
pub fn track_rows_with(seq: &Sequence, cell: &Cell, shots: &[bool]) -> Vec<MotRow> {
    let mut frames = detections(seq, cell.target, cell.source);
    for (f, &cut) in frames.iter_mut().zip(shots) {
        f.shot_change = cut;
    }
    let mut cfg = cell.tracker.clone();
    cfg.frame_rate = seq.fps;
    track::run(&cfg, &frames, EmptyFrames::Update)
        .into_iter()
        .map(|(frame, id, bbox, conf)| MotRow { frame, id, bbox, conf, tail: Default::default(), line: 0 })
        .collect()
}

/// Run and score one cell on one sequence.
pub fn run_cell(seq: &Sequence, cell: &Cell) -> SequenceResult {
    run_cell_with(seq, cell, &[])
}

pub fn run_cell_with(seq: &Sequence, cell: &Cell, shots: &[bool]) -> SequenceResult {
    score(seq, cell.target, &track_rows_with(seq, cell, shots))
}

/// Score tracker rows of `target` against the sequence's ground truth.
pub fn score(seq: &Sequence, target: Target, results: &[MotRow]) -> SequenceResult {
    let gt = gt_rows(seq, target);
    let data = eval::prepare(&gt, results, Some(seq.frame_count as usize)).expect("rows built inside the sequence");
    eval::evaluate(&seq.name, &data)
}

/// The cells the study ran that this dataset can feed: proposals only where a sequence has
/// them, ReID only where the proposals carry appearance vectors. Faces run ByteTrack and
/// BoT-FaceSORT (the study's F-*-BS-*), bodies ByteTrack and BoT-SORT.
pub fn cells(ds: &Dataset) -> Vec<Cell> {
    let all: Vec<&Sequence> = ds.sequences.iter().collect();
    let mut out = Vec::new();
    for target in Target::ALL {
        let props: Vec<_> = ds.sequences.iter().flat_map(|s| &s.proposals).filter(|p| p.target == target).collect();
        let mut sources = vec![DetectorSource::GroundTruth];
        if !props.is_empty() {
            sources.push(DetectorSource::Proposals);
        }
        for source in sources {
            let reid = source == DetectorSource::Proposals && props.iter().all(|p| p.feature.is_some());
            let detector = if source == DetectorSource::Proposals { detector_code(&all, target) } else { "GT" };
            for buffer in BUFFERS {
                out.push(Cell { target, source, detector, tracker: TrackerConfig { buffer, ..TrackerConfig::bytetrack() } });
                let second = match target {
                    Target::Body => TrackerConfig { buffer, reid, ..TrackerConfig::botsort() },
                    Target::Face => TrackerConfig { buffer, ..TrackerConfig::botfacesort() },
                };
                out.push(Cell { target, source, detector, tracker: second });
            }
        }
    }
    out
}

#[derive(Clone, Debug)]
pub struct GridResult {
    pub cell: Cell,
    /// One per sequence that has ground truth of the cell's target.
    pub sequences: Vec<SequenceResult>,
    pub combined: SequenceResult,
    /// Combined per sequence category (the study's Table III).
    pub by_category: BTreeMap<String, SequenceResult>,
    /// Its identity switches by the failure events tagged where they happen.
    pub failures: FailureCounts,
}

/// Run every cell; `base` is the project's folder (media paths are relative to it), for the
/// shot changes BoT-FaceSORT reads from the media.
pub fn run(ds: &Dataset, base: &std::path::Path, progress: impl FnMut(usize, usize)) -> Vec<GridResult> {
    run_cells(ds, base, cells(ds), progress)
}

/// [`run`] over chosen cells (e.g. `footing grid --configs`).
pub fn run_cells(ds: &Dataset, base: &std::path::Path, cells: Vec<Cell>, mut progress: impl FnMut(usize, usize)) -> Vec<GridResult> {
    let total = cells.len();
    let needs_shots = cells.iter().any(|c| c.tracker.kind == TrackerKind::BotFaceSort);
    let shots: Vec<Vec<bool>> = ds.sequences.iter().map(|s| if needs_shots { shot_changes(s, base) } else { Vec::new() }).collect();
    let shots_of = |s: &Sequence| ds.sequences.iter().position(|x| std::ptr::eq(x, s)).map_or(&[][..], |i| &shots[i][..]);
    cells
        .into_iter()
        .enumerate()
        .map(|(i, cell)| {
            progress(i, total);
            let seqs: Vec<&Sequence> = ds
                .sequences
                .iter()
                .filter(|s| s.persons.iter().any(|p| p.track(cell.target).is_some()))
                .filter(|s| cell.source == DetectorSource::GroundTruth || s.proposals.iter().any(|p| p.target == cell.target))
                .collect();
            let sequences: Vec<SequenceResult> = seqs.iter().map(|s| run_cell_with(s, &cell, shots_of(s))).collect();
            let combined = eval::combine(&sequences);
            let mut groups: BTreeMap<String, Vec<SequenceResult>> = BTreeMap::new();
            for (s, r) in seqs.iter().zip(&sequences) {
                let cat = if s.meta.category.is_empty() { "(none)".to_string() } else { s.meta.category.clone() };
                groups.entry(cat).or_default().push(r.clone());
            }
            let by_category = groups.into_iter().map(|(k, v)| (k, eval::combine(&v))).collect();
            let mut failures = FailureCounts::default();
            for (s, r) in seqs.iter().zip(&sequences) {
                failures.add(s, cell.target, &r.idsw_events);
            }
            GridResult { cell, sequences, combined, by_category, failures }
        })
        .collect()
}

#[cfg(test)]
mod tests {
    #[test]
    fn globs_match_whole_names() {
        assert!(super::glob("B-GT-BT-30", "B-GT-BT-30"));
        assert!(!super::glob("B-GT-BT-30", "B-GT-BT-300"));
        assert!(super::glob("F-*-2500", "F-GT-BS-2500"));
        assert!(!super::glob("F-*-2500", "B-GT-BS-2500"));
        assert!(super::glob("*BT*", "B-YX-BT-30"));
    }
}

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
            DetectorSource::Proposals => "DET",
        };
        let k = match (self.tracker.kind, self.tracker.reid) {
            (TrackerKind::ByteTrack, _) => "BT",
            (TrackerKind::BotSort, true) => "BSR",
            (TrackerKind::BotSort, false) => "BS",
        };
        format!("{t}-{d}-{k}-{}", self.tracker.buffer)
    }
}

pub const BUFFERS: [u32; 3] = [30, 120, 2500];

/// The ground truth of one target as MOT rows (1-based frames, id = person id).
pub fn gt_rows(seq: &Sequence, target: Target) -> Vec<MotRow> {
    let mut rows: Vec<MotRow> = seq
        .persons
        .iter()
        .filter_map(|p| p.track(target).map(|t| (p.id, t)))
        .flat_map(|(id, t)| {
            t.boxes().map(move |b| MotRow {
                frame: b.frame + 1,
                id: i64::from(id),
                bbox: b.bbox,
                conf: 1.0,
                class: Some(1.0),
                visibility: Some(1.0),
                tail: vec![1.0, 1.0],
                line: 0,
            })
        })
        .collect();
    rows.sort_by_key(|r| (r.frame, r.id));
    rows
}

/// Tracker input for every frame of the sequence.
pub fn detections(seq: &Sequence, target: Target, source: DetectorSource) -> Vec<FrameDetections> {
    let mut frames: Vec<FrameDetections> =
        (1..=seq.frame_count).map(|frame| FrameDetections { frame, detections: Vec::new() }).collect();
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
    let frames = detections(seq, cell.target, cell.source);
    let mut cfg = cell.tracker.clone();
    cfg.frame_rate = seq.fps;
    track::run(&cfg, &frames, EmptyFrames::Update)
        .into_iter()
        .map(|(frame, id, bbox, conf)| MotRow { frame, id, bbox, conf, class: None, visibility: None, tail: vec![], line: 0 })
        .collect()
}

/// Run and score one cell on one sequence.
pub fn run_cell(seq: &Sequence, cell: &Cell) -> SequenceResult {
    score(seq, cell.target, &track_rows(seq, cell))
}

/// Score tracker rows of `target` against the sequence's ground truth.
pub fn score(seq: &Sequence, target: Target, results: &[MotRow]) -> SequenceResult {
    let gt = gt_rows(seq, target);
    let data = eval::prepare(&gt, results, Some(seq.frame_count as usize)).expect("rows built inside the sequence");
    eval::evaluate(&seq.name, &data)
}

/// The cells the study ran that this dataset can feed: proposals only where a sequence has
/// them, ReID only where the proposals carry appearance vectors.
pub fn cells(ds: &Dataset) -> Vec<Cell> {
    let mut out = Vec::new();
    for target in Target::ALL {
        let props: Vec<_> = ds.sequences.iter().flat_map(|s| &s.proposals).filter(|p| p.target == target).collect();
        let mut sources = vec![DetectorSource::GroundTruth];
        if !props.is_empty() {
            sources.push(DetectorSource::Proposals);
        }
        for source in sources {
            let reid = source == DetectorSource::Proposals && props.iter().all(|p| p.feature.is_some());
            for buffer in BUFFERS {
                out.push(Cell { target, source, tracker: TrackerConfig { buffer, ..TrackerConfig::bytetrack() } });
                out.push(Cell { target, source, tracker: TrackerConfig { buffer, reid, ..TrackerConfig::botsort() } });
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

pub fn run(ds: &Dataset, mut progress: impl FnMut(usize, usize)) -> Vec<GridResult> {
    let cells = cells(ds);
    let total = cells.len();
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
            let sequences: Vec<SequenceResult> = seqs.iter().map(|s| run_cell(s, &cell)).collect();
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

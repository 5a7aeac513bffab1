//! The tracker preview: one cell of the experiment grid run on a background thread, its scores,
//! the tracker's boxes per frame (drawn beside the ground truth) and every ID switch.

use std::collections::HashMap;

use crate::eval::{IdSwitch, SequenceResult};
use crate::grid::{self, Cell, DetectorSource};
use crate::jobs::{Job, Waker};
use crate::model::{BBox, Sequence, Target};
use crate::track::{TrackerConfig, TrackerKind};

#[derive(Clone, Debug, PartialEq)]
pub struct Settings {
    pub target: Target,
    pub source: DetectorSource,
    pub kind: TrackerKind,
    pub buffer: u32,
    pub reid: bool,
    pub gating: bool,
    /// The proposals' detector code (set from the sequence when the preview runs).
    pub detector: &'static str,
}

impl Default for Settings {
    fn default() -> Self {
        Self { target: Target::Body, source: DetectorSource::GroundTruth, kind: TrackerKind::ByteTrack, buffer: 30, reid: false, gating: true, detector: "DET" }
    }
}

impl Settings {
    /// The settings that give `cell` back (the inverse of [`Settings::cell`]).
    pub fn from_cell(cell: &Cell) -> Self {
        Self {
            target: cell.target,
            source: cell.source,
            kind: cell.tracker.kind,
            buffer: cell.tracker.buffer,
            reid: cell.tracker.reid,
            gating: cell.tracker.proximity_thresh < 1.0,
            detector: cell.detector,
        }
    }

    pub fn cell(&self) -> Cell {
        let base = match self.kind {
            TrackerKind::ByteTrack => TrackerConfig::bytetrack(),
            TrackerKind::BotSort => TrackerConfig::botsort(),
            TrackerKind::BotFaceSort => TrackerConfig::botfacesort(),
        };
        let tracker = TrackerConfig {
            buffer: self.buffer,
            reid: match self.kind {
                TrackerKind::ByteTrack => false,
                TrackerKind::BotSort => self.reid,
                TrackerKind::BotFaceSort => true,
            },
            proximity_thresh: if self.gating { base.proximity_thresh } else { 1.0 },
            ..base
        };
        let detector = if self.source == DetectorSource::GroundTruth { "GT" } else { self.detector };
        Cell { target: self.target, source: self.source, tracker, detector }
    }
}

pub struct Outcome {
    pub name: String,
    pub target: Target,
    pub result: SequenceResult,
    /// Tracker boxes by 0-based frame: (tracker id, box).
    pub boxes: HashMap<u32, Vec<(i64, BBox)>>,
    /// The annotation revision it was computed on (markers go stale after edits).
    pub revision: u64,
}

impl Outcome {
    pub fn events(&self) -> &[IdSwitch] {
        &self.result.idsw_events
    }
}

/// Run `settings` on `seq` as a background job; `base` is the project's folder (BoT-FaceSORT
/// reads shot changes from the media there).
pub fn start(seq: Sequence, base: std::path::PathBuf, settings: &Settings, revision: u64, wake: Option<Waker>) -> std::io::Result<Job<Outcome>> {
    let mut cell = settings.cell();
    if cell.source == DetectorSource::Proposals {
        cell = cell.with_detector_of(&[&seq]);
    }
    Job::spawn("preview", 1, wake, move |_| {
        let shots = if cell.tracker.kind == TrackerKind::BotFaceSort { grid::shot_changes(&seq, &base) } else { Vec::new() };
        let rows = grid::track_rows_with(&seq, &cell, &shots);
        let result = grid::score(&seq, cell.target, &rows);
        let mut boxes: HashMap<u32, Vec<(i64, BBox)>> = HashMap::new();
        for r in rows {
            boxes.entry(r.frame - 1).or_default().push((r.id, r.bbox));
        }
        Outcome { name: cell.name(), target: cell.target, result, boxes, revision }
    })
}

#[cfg(test)]
mod tests {
    use super::Settings;

    #[test]
    fn every_grid_cell_survives_a_round_trip_through_the_settings() {
        let mut seq = crate::model::Sequence::new("s", 64, 48, 10, 25.0);
        seq.proposals.push(crate::model::Proposal {
            target: crate::model::Target::Face,
            frame: 0,
            bbox: crate::model::BBox::new(1.0, 1.0, 5.0, 5.0),
            score: 0.9,
            feature: Some(vec![1.0, 0.0]),
        });
        let ds = crate::model::Dataset { name: "d".into(), sequences: vec![seq] };
        for cell in crate::grid::cells(&ds) {
            assert_eq!(Settings::from_cell(&cell).cell(), cell, "{}", cell.name());
        }
    }
}

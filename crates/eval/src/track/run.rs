//! Running a tracker over a sequence of per-frame detections.

use super::engine::Detection;
use super::{Tracker, TrackerConfig, TrackerKind};
use crate::formats::mot::MotRow;
use crate::model::BBox;

/// What to do on frames without any detection.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum EmptyFrames {
    /// Call `update` on every frame from 1 to the last (what the reference runs do). Default:
    /// a frame without detections still ages lost tracks.
    #[default]
    Update,
    /// Skip frames without detections, as the official evaluation loops do.
    Skip,
}

/// Detections of one 1-based frame.
#[derive(Clone, Debug, Default)]
pub struct FrameDetections {
    pub frame: u32,
    pub detections: Vec<Detection>,
    /// The frame is a shot change (a cut: BoT-FaceSORT matches on appearance alone).
    pub shot_change: bool,
}

/// Group MOT rows by frame (file order inside a frame); rows with extra columns carry a feature.
pub fn group_by_frame(rows: &[MotRow], with_features: bool) -> Vec<FrameDetections> {
    let last = rows.iter().map(|r| r.frame).max().unwrap_or(0);
    // Each frame's vector at its final size: one allocation a frame, none grown.
    let mut counts = vec![0usize; last as usize];
    rows.iter().for_each(|r| counts[(r.frame - 1) as usize] += 1);
    let mut frames: Vec<FrameDetections> =
        (1..=last).zip(counts).map(|(frame, n)| FrameDetections { frame, detections: Vec::with_capacity(n), shot_change: false }).collect();
    for r in rows {
        // Embedding files: frame,-1,x,y,w,h,score,e0,e1,… (the vector follows the score).
        let feature = (with_features && !r.tail.is_empty()).then(|| r.tail.to_vec());
        frames[(r.frame - 1) as usize].detections.push(Detection { tlwh: [r.bbox.x, r.bbox.y, r.bbox.w, r.bbox.h], score: r.conf, feature });
    }
    frames
}

/// One output row: frame (1-based), track id, box, score.
pub type ResultRow = (u32, i64, BBox, f64);

/// Run a tracker over the frames. BoT-FaceSORT's loop (`track.py`) keeps the detections scoring
/// at least `high_thresh` and calls `update()` only on frames where one is left, whatever
/// `empty` says: its frame counter counts those calls.
pub fn run(cfg: &TrackerConfig, frames: &[FrameDetections], empty: EmptyFrames) -> Vec<ResultRow> {
    let mut tracker = Tracker::new(cfg.clone());
    let mut out = Vec::new();
    let face = cfg.kind == TrackerKind::BotFaceSort;
    let mut kept = Vec::new();
    for f in frames {
        let dets: &[Detection] = if face {
            kept.clear();
            kept.extend(f.detections.iter().filter(|d| d.score >= cfg.high_thresh).cloned());
            &kept
        } else {
            &f.detections
        };
        if (empty == EmptyFrames::Skip || face) && dets.is_empty() {
            continue;
        }
        // An empty frame on an idle tracker (after a long gap every track has aged out) only
        // moves its clock: count it instead of running the association on nothing.
        if dets.is_empty() && tracker.is_idle() {
            tracker.advance_idle(1);
            continue;
        }
        for t in tracker.update_frame(dets, f.shot_change) {
            out.push((f.frame, t.id as i64, BBox::new(t.tlwh[0], t.tlwh[1], t.tlwh[2], t.tlwh[3]), t.score));
        }
    }
    out
}

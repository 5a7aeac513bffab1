//! Trackers as the official code runs them: ByteTrack (ifzhang/ByteTrack d1bf019), BoT-SORT
//! (NirAharon/BoT-SORT 2519854, camera-motion compensation off) and BoT-FaceSORT
//! (bellhyeon/BoT-FaceSORT 4473bcc, shared memory + shot change). Plain boxes in, tracks out.

mod assign;
mod botfacesort;
mod engine;
pub mod kalman;
mod lapjv;
mod run;
pub mod shot;

pub use assign::{Assignment, linear_assignment};
pub use botfacesort::MEMORY_LEN;
pub use engine::{Detection, TrackOutput};
pub use lapjv::lapjv;
pub use run::{EmptyFrames, FrameDetections, group_by_frame, run};

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum TrackerKind {
    ByteTrack,
    BotSort,
    /// The study's face tracker.
    BotFaceSort,
}

impl TrackerKind {
    pub fn parse(s: &str) -> Option<TrackerKind> {
        match s {
            "bytetrack" => Some(TrackerKind::ByteTrack),
            "botsort" => Some(TrackerKind::BotSort),
            "botfacesort" => Some(TrackerKind::BotFaceSort),
            _ => None,
        }
    }

    pub fn name(self) -> &'static str {
        match self {
            TrackerKind::ByteTrack => "ByteTrack",
            TrackerKind::BotSort => "BoT-SORT",
            TrackerKind::BotFaceSort => "BoT-FaceSORT",
        }
    }
}

/// A tracker of any kind, one per sequence.
pub struct Tracker(Inner);

enum Inner {
    Classic(engine::Classic),
    Face(botfacesort::FaceTracker),
}

impl Tracker {
    pub fn new(cfg: TrackerConfig) -> Self {
        Tracker(match cfg.kind {
            TrackerKind::BotFaceSort => Inner::Face(botfacesort::FaceTracker::new(cfg)),
            _ => Inner::Classic(engine::Classic::new(cfg)),
        })
    }

    /// One frame. Returns the tracks the official code reports for it.
    pub fn update(&mut self, detections: &[Detection]) -> Vec<TrackOutput> {
        self.update_frame(detections, false)
    }

    /// No track is tracked or lost: an update without detections would only move the clock.
    pub fn is_idle(&self) -> bool {
        match &self.0 {
            Inner::Classic(t) => t.is_idle(),
            Inner::Face(t) => t.is_idle(),
        }
    }

    /// `n` updates without detections on an idle tracker, in O(1): its clock moves on.
    pub fn advance_idle(&mut self, n: u32) {
        debug_assert!(self.is_idle());
        match &mut self.0 {
            Inner::Classic(t) => t.advance_idle(n),
            Inner::Face(t) => t.advance_idle(n),
        }
    }

    /// One frame that may be a shot change (only BoT-FaceSORT reads it).
    pub fn update_frame(&mut self, detections: &[Detection], shot_changed: bool) -> Vec<TrackOutput> {
        match &mut self.0 {
            Inner::Classic(t) => t.update(detections),
            Inner::Face(t) => t.update(detections, shot_changed),
        }
    }
}

/// Every knob of both trackers. The defaults are the official ones.
#[derive(Clone, Debug, PartialEq)]
pub struct TrackerConfig {
    pub kind: TrackerKind,
    /// Detections above this are "high" (ByteTrack's track_thresh, BoT-SORT's track_high_thresh).
    pub high_thresh: f64,
    /// Detections above this and below `high_thresh` are "low" (hard-coded 0.1 in ByteTrack).
    pub low_thresh: f64,
    /// A new track needs at least this score (ByteTrack: track_thresh + 0.1).
    pub new_track_thresh: f64,
    pub match_thresh: f64,
    /// Frames a lost track is kept, at 30 fps (scaled by frame_rate / 30).
    pub buffer: u32,
    pub frame_rate: f64,
    /// Multiply IoU by the detection score in the first association (the official default: mot20 off).
    pub fuse_score: bool,
    /// BoT-SORT only: use appearance embeddings.
    pub reid: bool,
    /// BoT-SORT ReID gate on 1 − IoU; 1.0 switches spatial gating off.
    pub proximity_thresh: f64,
    pub appearance_thresh: f64,
}

impl TrackerConfig {
    /// ByteTrack's defaults (track_thresh 0.5, match_thresh 0.8, buffer 30).
    pub fn bytetrack() -> Self {
        Self {
            kind: TrackerKind::ByteTrack,
            high_thresh: 0.5,
            low_thresh: 0.1,
            new_track_thresh: 0.5 + 0.1,
            match_thresh: 0.8,
            buffer: 30,
            frame_rate: 30.0,
            fuse_score: true,
            reid: false,
            proximity_thresh: 0.5,
            appearance_thresh: 0.25,
        }
    }

    /// BoT-SORT's defaults (high 0.6, low 0.1, new 0.7, match 0.8, proximity 0.5, appearance 0.25).
    pub fn botsort() -> Self {
        Self { kind: TrackerKind::BotSort, high_thresh: 0.6, new_track_thresh: 0.7, reid: true, ..Self::bytetrack() }
    }

    /// BoT-FaceSORT's values (`botfacesort.yaml`, the inference scripts' `--conf 0.5`):
    /// detections kept at score ≥ 0.5 (`high_thresh`), match 0.8 in both stages, face
    /// appearance threshold 0.3 (on cosine distance / 2), proximity gate 0.35.
    pub fn botfacesort() -> Self {
        Self {
            kind: TrackerKind::BotFaceSort,
            high_thresh: 0.5,
            low_thresh: 0.5,
            new_track_thresh: 0.0,
            fuse_score: false,
            reid: true,
            proximity_thresh: 0.35,
            appearance_thresh: 0.3,
            ..Self::bytetrack()
        }
    }

    /// Set ByteTrack's track_thresh, which also fixes its birth threshold.
    pub fn with_track_thresh(mut self, t: f64) -> Self {
        self.high_thresh = t;
        if self.kind == TrackerKind::ByteTrack {
            self.new_track_thresh = t + 0.1;
        }
        self
    }

    /// `int(frame_rate / 30 * buffer)`, as ByteTrack and BoT-SORT compute it; BoT-FaceSORT
    /// takes the buffer as it is.
    pub fn max_time_lost(&self) -> u32 {
        match self.kind {
            TrackerKind::BotFaceSort => self.buffer,
            _ => (self.frame_rate / 30.0 * f64::from(self.buffer)) as u32,
        }
    }
}

/// IoU with the +1 pixel convention of cython_bbox, on `x1, y1, x2, y2` boxes.
pub fn iou_plus_one(a: &[f64; 4], b: &[f64; 4]) -> f64 {
    let iw = a[2].min(b[2]) - a[0].max(b[0]) + 1.0;
    if iw <= 0.0 {
        return 0.0;
    }
    let ih = a[3].min(b[3]) - a[1].max(b[1]) + 1.0;
    if ih <= 0.0 {
        return 0.0;
    }
    let b_area = (b[2] - b[0] + 1.0) * (b[3] - b[1] + 1.0);
    let ua = (a[2] - a[0] + 1.0) * (a[3] - a[1] + 1.0) + b_area - iw * ih;
    iw * ih / ua
}

/// IoU without the +1 pixel (BoT-FaceSORT's `iou_batch`), on `x1, y1, x2, y2` boxes.
pub fn iou_plain(a: &[f64; 4], b: &[f64; 4]) -> f64 {
    let iw = (a[2].min(b[2]) - a[0].max(b[0])).max(0.0);
    let ih = (a[3].min(b[3]) - a[1].max(b[1])).max(0.0);
    let inter = iw * ih;
    let union = (a[2] - a[0]) * (a[3] - a[1]) + (b[2] - b[0]) * (b[3] - b[1]) - inter;
    if union <= 0.0 { 0.0 } else { inter / union }
}

//! Quality checks on annotations, the ones an annotator wants before exporting ground truth.

use serde::Serialize;

use crate::edit::invariants;
use crate::model::{Dataset, PersonId, Sequence, Target};

/// Interpolating longer than this without a keyframe usually hides a missed occlusion or exit.
pub const LONG_INTERPOLATION: u32 = 30;
/// A face counts as inside its body box when at least this share of it is.
pub const FACE_INSIDE_SHARE: f64 = 0.9;

#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum FindingKind {
    /// Breaks an invariant of the edit layer (duplicate ids, bad sizes, frames past the end…).
    Invalid,
    OffImage,
    SingleBoxTrack,
    FaceOutsideBody,
    LongInterpolation,
    TagPersonAbsent,
}

#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Finding {
    pub sequence: String,
    pub kind: FindingKind,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub person: Option<PersonId>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub target: Option<Target>,
    /// 0-based, inclusive.
    pub first_frame: u32,
    pub last_frame: u32,
    pub message: String,
}

pub fn check_dataset(ds: &Dataset) -> Vec<Finding> {
    ds.sequences.iter().flat_map(check_sequence).collect()
}

/// Consecutive frames collapsed into `(first, last)` runs.
fn runs(frames: impl IntoIterator<Item = u32>) -> Vec<(u32, u32)> {
    let mut out: Vec<(u32, u32)> = Vec::new();
    for f in frames {
        match out.last_mut() {
            Some(r) if r.1 + 1 == f => r.1 = f,
            _ => out.push((f, f)),
        }
    }
    out
}

pub fn check_sequence(seq: &Sequence) -> Vec<Finding> {
    let mut out = Vec::new();
    let mut push = |kind, person, target, (a, b): (u32, u32), message: String| {
        out.push(Finding { sequence: seq.name.clone(), kind, person, target, first_frame: a, last_frame: b, message });
    };
    if let Err(m) = invariants::check_sequence(seq) {
        push(FindingKind::Invalid, None, None, (0, 0), m);
    }
    let image = seq.image_rect();
    for p in &seq.persons {
        for (target, track) in p.tracks() {
            let off = runs(track.boxes().filter(|b| b.bbox.fraction_inside(&image) == 0.0).map(|b| b.frame));
            for r in off {
                push(FindingKind::OffImage, Some(p.id), Some(target), r, format!("P{} {target}: box wholly outside the image but not marked outside", p.id));
            }
            if track.present_frames() == 1 {
                let f = track.boxes().next().map_or(0, |b| b.frame);
                push(FindingKind::SingleBoxTrack, Some(p.id), Some(target), (f, f), format!("P{} {target}: a track of one box", p.id));
            }
            for w in track.keyframes.windows(2) {
                if !w[0].outside && w[1].frame - w[0].frame > LONG_INTERPOLATION {
                    push(
                        FindingKind::LongInterpolation,
                        Some(p.id),
                        Some(target),
                        (w[0].frame, w[1].frame),
                        format!("P{} {target}: {} frames interpolated without a keyframe", p.id, w[1].frame - w[0].frame - 1),
                    );
                }
            }
        }
        if let (Some(body), Some(face)) = (p.track(Target::Body), p.track(Target::Face)) {
            let bad = runs(face.boxes().filter_map(|fb| {
                let bb = body.box_at(fb.frame)?;
                (fb.bbox.fraction_inside(&bb.bbox) < FACE_INSIDE_SHARE).then_some(fb.frame)
            }));
            for r in bad {
                push(FindingKind::FaceOutsideBody, Some(p.id), None, r, format!("P{}: face box not inside the body box", p.id));
            }
        }
    }
    for t in &seq.tags {
        for id in &t.persons {
            let present =
                seq.person(*id).is_some_and(|p| p.tracks().any(|(_, tr)| tr.present_runs().iter().any(|(a, b)| *a <= t.last_frame && *b >= t.first_frame)));
            if !present {
                push(
                    FindingKind::TagPersonAbsent,
                    Some(*id),
                    None,
                    (t.first_frame, t.last_frame),
                    format!("tag {} ({}) names P{id}, who has no box in its frames", t.id, t.category),
                );
            }
        }
    }
    out
}

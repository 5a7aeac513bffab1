//! Annotation effort, simulated: how many keyframes an annotator needs until every box of a
//! ground-truth track is within an IoU threshold of the truth, when the frames between
//! keyframes are filled linearly (what CVAT and DarkLabel do) or from the proposals
//! (`crate::fill`).
//!
//! The simulated annotator starts each visible run of a track (consecutive frames with a box)
//! with keyframes at its two ends, then repeatedly adds a keyframe — the true box — at the
//! frame where the filled box is furthest from the truth (lowest IoU; the earliest on a tie),
//! until no frame is below the threshold.

use crate::fill::{FillParams, Filled, ProposalIndex, fill_gap, keyframe_gain, linear_gap, proposals_win};
use crate::model::{BBox, Sequence, Target};

/// Keyframes one method needed.
#[derive(Clone, Copy, Debug, Default, PartialEq, serde::Serialize)]
pub struct Count {
    pub keyframes: u64,
    /// Keyframes per 100 ground-truth boxes.
    pub per_100: f64,
}

#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct Effort {
    pub boxes: u64,
    pub tracks: u64,
    pub iou: f64,
    /// What no method can go below: the two ends of every visible run.
    pub floor: Count,
    pub linear: Count,
    pub proposals: Count,
    /// Linear keyframes over proposal keyframes: how many times fewer clicks.
    pub ratio: f64,
}

/// The visible runs of every track of `target` in `seq`: consecutive frames with their boxes.
pub fn runs(seq: &Sequence, target: Target) -> Vec<Vec<(u32, BBox)>> {
    let mut out = Vec::new();
    for p in &seq.persons {
        let Some(track) = p.track(target) else { continue };
        // Tracks pre-fill made and nobody checked are proposals, not ground truth.
        if track.keyframes.iter().all(|k| matches!(k.source, crate::model::Source::Detector { .. })) {
            continue;
        }
        let mut run: Vec<(u32, BBox)> = Vec::new();
        for b in track.boxes() {
            if run.last().is_some_and(|l| l.0 + 1 != b.frame) {
                out.push(std::mem::take(&mut run));
            }
            run.push((b.frame, b.bbox));
        }
        if !run.is_empty() {
            out.push(run);
        }
    }
    out
}

/// Keyframes the simulated annotator sets on one run; `fill` None: linear interpolation.
/// With the proposals, each track's keyframes decide whether its gaps are filled from them or
/// linearly (`fill::proposals_win`, as `footing fill` and the app decide), so a keyframe can
/// change every gap of the run: the worst frame is sought over the whole run each time. Gaps
/// and keyframe votes are remembered, each computed once.
pub fn keyframes_for(run: &[(u32, BBox)], iou: f64, proposals: &ProposalIndex, fill: Option<&FillParams>) -> u64 {
    use std::collections::HashMap;
    if run.len() <= 2 {
        return run.len() as u64;
    }
    // The worst frame of gap (i, j) (indices into the run) filled one way, if below the threshold.
    let worst_of = |i: usize, j: usize, from_proposals: bool| -> Option<(usize, f64)> {
        let ((a, sa), (b, sb)) = (run[i], run[j]);
        let filled: Vec<Filled> = match fill {
            Some(p) if from_proposals => fill_gap(a, sa, b, sb, proposals, p),
            _ => linear_gap(a, sa, b, sb),
        };
        filled
            .iter()
            .enumerate()
            .map(|(k, f)| (i + 1 + k, f.bbox.iou(&run[i + 1 + k].1)))
            .filter(|&(_, v)| v < iou)
            .min_by(|x, y| x.1.total_cmp(&y.1).then(x.0.cmp(&y.0)))
    };
    let mut keys = vec![0usize, run.len() - 1];
    let mut worst: HashMap<(usize, usize, bool), Option<(usize, f64)>> = HashMap::new();
    let mut gains: HashMap<(usize, usize, usize), f64> = HashMap::new();
    loop {
        let from_proposals = fill.is_some_and(|p| {
            proposals_win(
                keys.windows(3).map(|w| *gains.entry((w[0], w[1], w[2])).or_insert_with(|| keyframe_gain(run[w[0]], run[w[1]], run[w[2]], proposals, p))),
            )
        });
        let next = keys
            .windows(2)
            .filter(|w| w[1] > w[0] + 1)
            .filter_map(|w| *worst.entry((w[0], w[1], from_proposals)).or_insert_with(|| worst_of(w[0], w[1], from_proposals)))
            .min_by(|x, y| x.1.total_cmp(&y.1).then(x.0.cmp(&y.0)));
        let Some((m, _)) = next else { break };
        let at = keys.partition_point(|&k| k < m);
        keys.insert(at, m);
    }
    keys.len() as u64
}

/// The effort for the ground truth of `target` in `seq` against `proposals` (of the same
/// sequence and target; ids ignored).
pub fn measure(seqs: &[(&Sequence, ProposalIndex)], target: Target, iou: f64, params: &FillParams) -> Effort {
    let (mut boxes, mut tracks, mut floor, mut linear, mut filled) = (0u64, 0u64, 0u64, 0u64, 0u64);
    for (seq, proposals) in seqs {
        for run in runs(seq, target) {
            boxes += run.len() as u64;
            tracks += 1;
            floor += run.len().min(2) as u64;
            linear += keyframes_for(&run, iou, proposals, None);
            filled += keyframes_for(&run, iou, proposals, Some(params));
        }
    }
    let per_100 = |k: u64| if boxes == 0 { 0.0 } else { 100.0 * k as f64 / boxes as f64 };
    Effort {
        boxes,
        tracks,
        iou,
        floor: Count { keyframes: floor, per_100: per_100(floor) },
        linear: Count { keyframes: linear, per_100: per_100(linear) },
        proposals: Count { keyframes: filled, per_100: per_100(filled) },
        ratio: if filled == 0 { 0.0 } else { linear as f64 / filled as f64 },
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::Proposal;

    fn run_of(n: u32, x: impl Fn(u32) -> f64) -> Vec<(u32, BBox)> {
        (0..n).map(|f| (f, BBox::new(x(f), 50.0, 40.0, 100.0))).collect()
    }

    #[test]
    fn a_straight_walk_needs_only_its_two_ends() {
        let run = run_of(100, |f| 10.0 + 3.0 * f64::from(f));
        let none = ProposalIndex::new(&[], Target::Body, 32);
        assert_eq!(keyframes_for(&run, 0.9, &none, None), 2);
        assert_eq!(keyframes_for(&run, 0.9, &none, Some(&FillParams::default())), 2);
        assert_eq!(keyframes_for(&run[..1], 0.9, &none, None), 1);
    }

    /// A walk that sways a little around a straight line (a gait, a hand-held camera): at
    /// IoU 0.9 linear interpolation needs keyframes all along, the fill snaps to the proposals.
    #[test]
    fn proposals_save_keyframes_on_a_swaying_walk() {
        let x = |f: u32| 100.0 + 2.0 * f64::from(f) + 6.0 * (f64::from(f) * std::f64::consts::PI / 8.0).sin();
        let run = run_of(200, x);
        let props: Vec<Proposal> =
            run.iter().filter(|(f, _)| f % 9 != 4).map(|&(frame, bbox)| Proposal { target: Target::Body, frame, bbox, score: 0.9, feature: None }).collect();
        let idx = ProposalIndex::new(&props, Target::Body, 32);
        let linear = keyframes_for(&run, 0.9, &idx, None);
        let filled = keyframes_for(&run, 0.9, &idx, Some(&FillParams::default()));
        assert!(linear >= 20, "linear needs keyframes along the sway: {linear}");
        assert!(filled * 2 <= linear, "the fill needs half as many at most: {filled} vs {linear}");
    }
}

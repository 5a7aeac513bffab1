//! One sequence's boxes as TrackEval holds them: ids relabelled to 0..N in ascending order of
//! the original ids, and per frame the IoU matrix between ground truth (rows) and tracker (cols).

use crate::formats::mot::{MotBenchmark, MotRow};

#[derive(Clone, Debug, Default)]
pub struct SequenceData {
    pub num_timesteps: usize,
    pub gt_ids: Vec<Vec<usize>>,
    pub tracker_ids: Vec<Vec<usize>>,
    /// Per frame, row-major `gt × tracker` IoU.
    pub similarity: Vec<Vec<f64>>,
    pub num_gt_ids: usize,
    pub num_tracker_ids: usize,
    pub num_gt_dets: usize,
    pub num_tracker_dets: usize,
    /// Original ids, indexed by the relabelled ones.
    pub gt_original: Vec<i64>,
    pub tracker_original: Vec<i64>,
}

impl SequenceData {
    /// How many frames each ground-truth id and each tracker id appears in.
    pub fn id_counts(&self) -> (Vec<f64>, Vec<f64>) {
        let mut gt = vec![0.0; self.num_gt_ids];
        let mut tr = vec![0.0; self.num_tracker_ids];
        for t in 0..self.num_timesteps {
            self.gt_ids[t].iter().for_each(|&g| gt[g] += 1.0);
            self.tracker_ids[t].iter().for_each(|&k| tr[k] += 1.0);
        }
        (gt, tr)
    }
}

/// IoU of `x, y, w, h` boxes as TrackEval's `_calculate_box_ious` (no +1).
pub fn box_iou(a: &[f64; 4], b: &[f64; 4]) -> f64 {
    let (ax1, ay1, bx1, by1) = (a[0] + a[2], a[1] + a[3], b[0] + b[2], b[1] + b[3]);
    let area_a = (ax1 - a[0]) * (ay1 - a[1]);
    let area_b = (bx1 - b[0]) * (by1 - b[1]);
    let mut inter = (ax1.min(bx1) - a[0].max(b[0])).max(0.0) * (ay1.min(by1) - a[1].max(b[1])).max(0.0);
    let mut union = area_a + area_b - inter;
    if area_a <= super::EPS || area_b <= super::EPS {
        inter = 0.0;
    }
    if union <= super::EPS {
        inter = 0.0;
        union = 1.0;
    }
    inter / union
}

/// Rows of one file that take part, grouped by frame without a vector per frame:
/// frame `f`'s are `items[start[f]..start[f + 1]]`, in file order.
struct Grouped {
    start: Vec<usize>,
    /// (dense id, box, index of the row in the file's rows).
    items: Vec<(usize, [f64; 4], usize)>,
    /// The original ids, ascending; the dense id indexes it.
    ids: Vec<i64>,
}

impl Grouped {
    fn frame(&self, f: usize) -> &[(usize, [f64; 4], usize)] {
        &self.items[self.start[f]..self.start[f + 1]]
    }
}

/// The rows `keep` accepts, grouped by frame (counting sort: stable, no per-frame vectors),
/// with (when `checked_as` names the file) the error the reading stops at first in file
/// order: a frame past the sequence, or an id twice in one frame.
fn group_rows(rows: &[MotRow], t: usize, keep: impl Fn(&MotRow) -> bool, checked_as: Option<&str>) -> Result<Grouped, String> {
    let kept: Vec<usize> = (0..rows.len()).filter(|&k| keep(&rows[k])).collect();
    let first_past = kept.iter().copied().find(|&k| rows[k].frame as usize > t);
    let mut ids: Vec<i64> = kept.iter().map(|&k| rows[k].id).collect();
    ids.sort_unstable();
    ids.dedup();
    let mut start = vec![0usize; t + 1];
    let in_range = |k: &usize| (rows[*k].frame as usize) <= t;
    for &k in kept.iter().filter(|k| in_range(k)) {
        start[rows[k].frame as usize] += 1;
    }
    for f in 1..=t {
        start[f] += start[f - 1];
    }
    let mut fill = start.clone();
    let mut items = vec![(0, [0.0; 4], 0); start[t]];
    for &k in kept.iter().filter(|k| in_range(k)) {
        let r = &rows[k];
        let slot = &mut fill[r.frame as usize - 1];
        items[*slot] = (ids.binary_search(&r.id).expect("collected above"), [r.bbox.x, r.bbox.y, r.bbox.w, r.bbox.h], k);
        *slot += 1;
    }
    // A second row of an id in a frame: the stamp holds the frame it was last seen in.
    let mut stamp = vec![usize::MAX; ids.len()];
    let mut first_twice: Option<usize> = None;
    for f in 0..t {
        for &(id, _, k) in &items[start[f]..start[f + 1]] {
            if stamp[id] == f {
                first_twice = Some(first_twice.map_or(k, |m| m.min(k)));
            }
            stamp[id] = f;
        }
    }
    let Some(what) = checked_as else {
        return Ok(Grouped { start, items, ids });
    };
    match (first_past, first_twice) {
        (Some(p), d) if d.is_none_or(|d| p < d) => Err(format!("{what} line {}: frame {} is past the sequence's {t} frames", rows[p].line, rows[p].frame)),
        (_, Some(d)) => Err(format!("{what} line {}: id {} appears twice in frame {}", rows[d].line, rows[d].id, rows[d].frame)),
        _ => Ok(Grouped { start, items, ids }),
    }
}

/// IoU as [`box_iou`], returning its exact 0 early for boxes apart in x (most pairs).
#[inline]
fn iou_or_zero(a: &[f64; 4], b: &[f64; 4]) -> f64 {
    if (a[0] + a[2]).min(b[0] + b[2]) - a[0].max(b[0]) <= 0.0 {
        return 0.0;
    }
    box_iou(a, b)
}

/// Build the evaluation data. GT rows with confidence 0 ("ignore") are dropped as TrackEval
/// does; `num_timesteps` defaults to the last frame of either file.
pub fn prepare(gt: &[MotRow], tracker: &[MotRow], num_timesteps: Option<usize>) -> Result<SequenceData, String> {
    prepare_with(gt, tracker, num_timesteps, None)
}

/// [`prepare`] with a benchmark's preprocessing, as TrackEval's `MotChallenge2DBox` runs it
/// (`mot_challenge_2d_box.py`, `get_preprocessed_seq_data`). With a benchmark that has classes
/// (MOT16/17/20), per frame:
/// 1. tracker boxes matched to a distractor-class GT box are removed. The match is an optimal
///    assignment maximising IoU over *all* GT boxes of the frame (every class, zero-marked rows
///    too), with IoU below 0.5 − eps counted as 0 and only pairs above 0 + eps matched;
/// 2. GT keeps the rows with `int(conf) != 0` and class 1;
/// 3. ids are relabelled after that, so a tracker id seen only in removed boxes is gone.
///
/// MOT15 (no class column) and `None` only drop zero-marked GT rows (`int(conf) == 0`).
pub fn prepare_with(gt: &[MotRow], tracker: &[MotRow], num_timesteps: Option<usize>, benchmark: Option<MotBenchmark>) -> Result<SequenceData, String> {
    let last = gt.iter().chain(tracker).map(|r| r.frame as usize).max().unwrap_or(0);
    let t = num_timesteps.unwrap_or(last);
    let zero_marked = |r: &MotRow| r.conf.trunc() == 0.0;
    let classes = benchmark.filter(|b| b.has_classes());
    let class_of = |r: &MotRow| r.class.map_or(-1, |c| c.trunc() as i64);
    let g = group_rows(gt, t, |r| !zero_marked(r) && classes.is_none_or(|_| class_of(r) == 1), Some("ground truth"))?;
    let k = group_rows(tracker, t, |_| true, Some("tracker"))?;
    let mut removed = vec![false; k.items.len()];
    if let Some(bench) = classes {
        // Every GT row of the frame takes part in the distractor match.
        // Rows past the sequence or twice in a frame are not checked here: only kept rows are.
        let all = group_rows(gt, t, |r| r.frame as usize <= t, None)?;
        let mut score = Vec::new();
        let mut pairs = Vec::new();
        let mut assigner = super::Assigner::default();
        for f in 0..t {
            let (a, b) = (all.frame(f), k.frame(f));
            if a.is_empty() || b.is_empty() || !a.iter().any(|&(_, _, r)| bench.is_distractor(class_of(&gt[r]))) {
                continue;
            }
            score.clear();
            for (_, ga, _) in a {
                score.extend(b.iter().map(|(_, kb, _)| {
                    let iou = iou_or_zero(ga, kb);
                    if iou < 0.5 - super::EPS { 0.0 } else { iou }
                }));
            }
            assigner.maximise_positive(&score, a.len(), b.len(), &mut pairs);
            for &(i, j) in &pairs {
                if score[i * b.len() + j] > 0.0 + super::EPS && bench.is_distractor(class_of(&gt[a[i].2])) {
                    removed[k.start[f] + j] = true;
                }
            }
        }
    }
    // Tracker ids seen only in removed boxes are gone: relabel over what is left.
    let mut used = vec![false; k.ids.len()];
    for (x, &(id, _, _)) in k.items.iter().enumerate() {
        used[id] |= !removed[x];
    }
    let mut dense = vec![usize::MAX; k.ids.len()];
    let mut tracker_original = Vec::new();
    for (id, &u) in used.iter().enumerate() {
        if u {
            dense[id] = tracker_original.len();
            tracker_original.push(k.ids[id]);
        }
    }
    let mut gt_ids = Vec::with_capacity(t);
    let mut tracker_ids = Vec::with_capacity(t);
    let mut similarity = Vec::with_capacity(t);
    let mut kept_boxes: Vec<[f64; 4]> = Vec::new();
    for f in 0..t {
        let ks = k.start[f]..k.start[f + 1];
        kept_boxes.clear();
        let mut ids = Vec::with_capacity(ks.len());
        for x in ks {
            if !removed[x] {
                ids.push(dense[k.items[x].0]);
                kept_boxes.push(k.items[x].1);
            }
        }
        let gf = g.frame(f);
        let mut sim = Vec::with_capacity(gf.len() * kept_boxes.len());
        for (_, a, _) in gf {
            sim.extend(kept_boxes.iter().map(|b| iou_or_zero(a, b)));
        }
        gt_ids.push(gf.iter().map(|&(id, _, _)| id).collect::<Vec<usize>>());
        tracker_ids.push(ids);
        similarity.push(sim);
    }
    Ok(SequenceData {
        num_timesteps: t,
        num_gt_dets: g.items.len(),
        num_tracker_dets: tracker_ids.iter().map(Vec::len).sum(),
        num_gt_ids: g.ids.len(),
        num_tracker_ids: tracker_original.len(),
        gt_ids,
        tracker_ids,
        similarity,
        gt_original: g.ids,
        tracker_original,
    })
}

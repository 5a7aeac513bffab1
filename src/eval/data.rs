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

type Frames = Vec<Vec<(i64, [f64; 4])>>;

fn by_frame(rows: &[MotRow], t: usize, keep: impl Fn(&MotRow) -> bool, what: &str) -> Result<Frames, String> {
    let mut out: Frames = vec![Vec::new(); t];
    for r in rows.iter().filter(|r| keep(r)) {
        let i = r.frame as usize - 1;
        let slot = out.get_mut(i).ok_or_else(|| format!("{what} line {}: frame {} is past the sequence's {t} frames", r.line, r.frame))?;
        if slot.iter().any(|(id, _)| *id == r.id) {
            return Err(format!("{what} line {}: id {} appears twice in frame {}", r.line, r.id, r.frame));
        }
        slot.push((r.id, [r.bbox.x, r.bbox.y, r.bbox.w, r.bbox.h]));
    }
    Ok(out)
}

fn relabel(frames: &Frames) -> (Vec<Vec<usize>>, Vec<i64>) {
    let mut ids: Vec<i64> = frames.iter().flatten().map(|(id, _)| *id).collect();
    ids.sort_unstable();
    ids.dedup();
    let map = |id: i64| ids.binary_search(&id).expect("collected above");
    let relabelled = frames.iter().map(|f| f.iter().map(|(id, _)| map(*id)).collect()).collect();
    (relabelled, ids)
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
    let gt_frames = by_frame(gt, t, |r| !zero_marked(r) && classes.is_none_or(|_| class_of(r) == 1), "ground truth")?;
    let mut tr_frames = by_frame(tracker, t, |_| true, "tracker")?;
    if let Some(bench) = classes {
        // Every GT row of the frame takes part in the distractor match.
        let mut all_gt: Vec<Vec<(&MotRow, [f64; 4])>> = vec![Vec::new(); t];
        for r in gt {
            if let Some(slot) = all_gt.get_mut(r.frame as usize - 1) {
                slot.push((r, [r.bbox.x, r.bbox.y, r.bbox.w, r.bbox.h]));
            }
        }
        for (g, k) in all_gt.iter().zip(tr_frames.iter_mut()) {
            if g.is_empty() || k.is_empty() || !g.iter().any(|(r, _)| bench.is_distractor(class_of(r))) {
                continue;
            }
            let (rows, cols) = (g.len(), k.len());
            let mut cost = vec![0.0; rows * cols];
            for (i, (_, a)) in g.iter().enumerate() {
                for (j, (_, b)) in k.iter().enumerate() {
                    let iou = box_iou(a, b);
                    cost[i * cols + j] = -(if iou < 0.5 - super::EPS { 0.0 } else { iou });
                }
            }
            let mut remove = vec![false; cols];
            for (i, j) in super::lsa(&cost, rows, cols) {
                if -cost[i * cols + j] > 0.0 + super::EPS && bench.is_distractor(class_of(g[i].0)) {
                    remove[j] = true;
                }
            }
            let mut j = 0;
            k.retain(|_| {
                j += 1;
                !remove[j - 1]
            });
        }
    }
    let (gt_ids, gt_original) = relabel(&gt_frames);
    let (tracker_ids, tracker_original) = relabel(&tr_frames);
    let similarity = gt_frames.iter().zip(&tr_frames).map(|(g, k)| g.iter().flat_map(|(_, a)| k.iter().map(move |(_, b)| box_iou(a, b))).collect()).collect();
    Ok(SequenceData {
        num_timesteps: t,
        num_gt_dets: gt_ids.iter().map(Vec::len).sum(),
        num_tracker_dets: tracker_ids.iter().map(Vec::len).sum(),
        num_gt_ids: gt_original.len(),
        num_tracker_ids: tracker_original.len(),
        gt_ids,
        tracker_ids,
        similarity,
        gt_original,
        tracker_original,
    })
}

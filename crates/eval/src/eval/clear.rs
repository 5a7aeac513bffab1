//! CLEAR MOT (MOTA, MOTP, IDSW, Frag, MT/PT/ML…), as TrackEval's `metrics/clear.py`, plus every
//! identity switch as an event traced by the same matching, so their number equals IDSW.

use serde::Serialize;

use super::{EPS, SequenceData};

#[derive(Clone, Debug, Default, PartialEq)]
pub struct Clear {
    pub mota: f64,
    pub motp: f64,
    pub moda: f64,
    pub clr_re: f64,
    pub clr_pr: f64,
    pub mtr: f64,
    pub ptr: f64,
    pub mlr: f64,
    pub smota: f64,
    pub clr_f1: f64,
    pub fp_per_frame: f64,
    pub motal: f64,
    pub motp_sum: f64,
    pub clr_tp: i64,
    pub clr_fn: i64,
    pub clr_fp: i64,
    pub idsw: i64,
    pub mt: i64,
    pub pt: i64,
    pub ml: i64,
    pub frag: f64,
    pub clr_frames: i64,
}

/// One identity switch: at `frame` (1-based) ground-truth `person` went from tracker id
/// `from` to `to`. `takeover`: `to` was matched to another person just before.
#[derive(Clone, Debug, PartialEq, Eq, Serialize)]
pub struct IdSwitch {
    pub frame: u32,
    pub person: i64,
    pub from: i64,
    pub to: i64,
    pub takeover: bool,
}

impl Clear {
    pub fn eval(d: &SequenceData) -> (Clear, Vec<IdSwitch>) {
        Self::eval_with(d, |_, _| {})
    }

    /// [`Clear::eval`], calling `matched(t, pairs)` with each frame's matches (indices into
    /// `d.gt_ids[t]` and `d.tracker_ids[t]`): what `compare` reads its IoUs and identities from.
    pub fn eval_with(d: &SequenceData, mut matched: impl FnMut(usize, &[(usize, usize)])) -> (Clear, Vec<IdSwitch>) {
        let mut r = Clear::default();
        if d.num_tracker_dets == 0 {
            r.clr_fn = d.num_gt_dets as i64;
            r.ml = d.num_gt_ids as i64;
            r.mlr = 1.0;
            return (r, vec![]);
        }
        if d.num_gt_dets == 0 {
            r.clr_fp = d.num_tracker_dets as i64;
            r.mlr = 1.0;
            return (r, vec![]);
        }
        let g_n = d.num_gt_ids;
        let mut gt_count = vec![0u32; g_n];
        let mut matched_count = vec![0u32; g_n];
        let mut frag_count = vec![0u32; g_n];
        let mut prev_tracker: Vec<Option<usize>> = vec![None; g_n];
        // TrackEval's `prev_timestep_tracker_id`, reset on every frame that has both GT and
        // tracker boxes: a person's entry counts only if it was set on the previous such frame
        // (`step` counts them), which spares clearing the array each frame.
        let mut prev_step_tracker: Vec<usize> = vec![0; g_n];
        let mut prev_step_at: Vec<usize> = vec![usize::MAX; g_n];
        // Which person each tracker id was last matched to, for the takeover flag.
        let mut tracker_owner: Vec<Option<usize>> = vec![None; d.num_tracker_ids];
        let mut events = Vec::new();
        let mut assigner = super::Assigner::default();
        let (mut edges, mut edge_iou, mut chosen) = (Vec::new(), Vec::new(), Vec::new());
        let (mut pairs, mut ious) = (Vec::new(), Vec::new());
        let mut step = 0usize;
        for t in 0..d.num_timesteps {
            let (g, k, s) = (&d.gt_ids[t], &d.tracker_ids[t], &d.similarity[t]);
            if g.is_empty() {
                r.clr_fp += k.len() as i64;
                continue;
            }
            if k.is_empty() {
                r.clr_fn += g.len() as i64;
                g.iter().for_each(|&gi| gt_count[gi] += 1);
                continue;
            }
            step += 1;
            let was_matched_last = |gi: usize| prev_step_at[gi] == step - 1;
            let m = k.len();
            // The nonzero scores: IoU from 0.5 (TrackEval zeroes the rest), plus 1000 for the
            // pair matched on the last step.
            edges.clear();
            edge_iou.clear();
            for o in s.iter().filter(|o| o.iou >= 0.5 - EPS) {
                let (i, j) = (o.gt as usize, o.tracker as usize);
                let bonus = if was_matched_last(g[i]) && prev_step_tracker[g[i]] == k[j] { 1000.0 } else { 0.0 };
                edges.push((i, j, bonus + o.iou));
                edge_iou.push(o.iou);
            }
            assigner.assign_positive(&edges, g.len(), m, &mut chosen);
            pairs.clear();
            ious.clear();
            for &e in &chosen {
                let (i, j, score) = edges[e];
                if score > 0.0 + EPS {
                    pairs.push((i, j));
                    ious.push(edge_iou[e]);
                }
            }
            matched(t, &pairs);
            // `tracker_owner` still holds the owners before this frame here.
            for &(i, j) in &pairs {
                let (gi, kj) = (g[i], k[j]);
                if let Some(prev) = prev_tracker[gi].filter(|p| *p != kj) {
                    r.idsw += 1;
                    events.push(IdSwitch {
                        frame: t as u32 + 1,
                        person: d.gt_original[gi],
                        from: d.tracker_original[prev],
                        to: d.tracker_original[kj],
                        takeover: tracker_owner[kj].is_some_and(|o| o != gi),
                    });
                }
            }
            g.iter().for_each(|&gi| gt_count[gi] += 1);
            for &(i, j) in &pairs {
                let (gi, kj) = (g[i], k[j]);
                matched_count[gi] += 1;
                // A fragment starts where a person matched now was not matched on the last step.
                if !was_matched_last(gi) {
                    frag_count[gi] += 1;
                }
                prev_tracker[gi] = Some(kj);
                tracker_owner[kj] = Some(gi);
            }
            for &(i, j) in &pairs {
                prev_step_tracker[g[i]] = k[j];
                prev_step_at[g[i]] = step;
            }
            let nm = pairs.len() as i64;
            r.clr_tp += nm;
            r.clr_fn += g.len() as i64 - nm;
            r.clr_fp += m as i64 - nm;
            if nm > 0 {
                r.motp_sum += ious.iter().sum::<f64>();
            }
        }
        for x in 0..g_n {
            if gt_count[x] == 0 {
                continue;
            }
            let ratio = f64::from(matched_count[x]) / f64::from(gt_count[x]);
            if ratio > 0.8 {
                r.mt += 1;
            } else if ratio >= 0.2 {
                r.pt += 1;
            }
        }
        r.ml = g_n as i64 - r.mt - r.pt;
        r.frag = frag_count.iter().filter(|c| **c > 0).map(|c| f64::from(c - 1)).sum();
        r.clr_frames = d.num_timesteps as i64;
        r.final_fields();
        (r, events)
    }

    fn final_fields(&mut self) {
        let n_ids = (self.mt + self.ml + self.pt) as f64;
        self.mtr = self.mt as f64 / n_ids.max(1.0);
        self.mlr = self.ml as f64 / n_ids.max(1.0);
        self.ptr = self.pt as f64 / n_ids.max(1.0);
        let (tp, fn_, fp, idsw) = (self.clr_tp as f64, self.clr_fn as f64, self.clr_fp as f64, self.idsw as f64);
        self.clr_re = tp / (tp + fn_).max(1.0);
        self.clr_pr = tp / (tp + fp).max(1.0);
        self.moda = (tp - fp) / (tp + fn_).max(1.0);
        self.mota = (tp - fp - idsw) / (tp + fn_).max(1.0);
        self.motp = self.motp_sum / tp.max(1.0);
        self.smota = (self.motp_sum - fp - idsw) / (tp + fn_).max(1.0);
        self.clr_f1 = tp / (tp + 0.5 * fn_ + 0.5 * fp).max(1.0);
        self.fp_per_frame = fp / (self.clr_frames as f64).max(1.0);
        let safe_log = if idsw > 0.0 { idsw.log10() } else { idsw };
        self.motal = (tp - fp - safe_log) / (tp + fn_).max(1.0);
    }

    pub fn combine(all: &[&Clear]) -> Clear {
        let mut r = Clear {
            clr_tp: all.iter().map(|c| c.clr_tp).sum(),
            clr_fn: all.iter().map(|c| c.clr_fn).sum(),
            clr_fp: all.iter().map(|c| c.clr_fp).sum(),
            idsw: all.iter().map(|c| c.idsw).sum(),
            mt: all.iter().map(|c| c.mt).sum(),
            pt: all.iter().map(|c| c.pt).sum(),
            ml: all.iter().map(|c| c.ml).sum(),
            frag: all.iter().map(|c| c.frag).sum(),
            clr_frames: all.iter().map(|c| c.clr_frames).sum(),
            motp_sum: all.iter().map(|c| c.motp_sum).sum(),
            ..Default::default()
        };
        r.final_fields();
        r
    }
}

//! The VACE metrics (STDA, ATA, FDA, SFDA; Manohar et al. 2006), as TrackEval's `metrics/vace.py`
//! computes them — the "relaxed" variant, an overlap threshold per frame. Run only when asked for
//! (`footing eval --METRICS … VACE`): its per-frame assignment is scipy's over the dense IoU matrix,
//! zeros included, because which rows the zeros fall on decides numpy's order of additions.

use super::{Assigner, SequenceData, numpy};

#[derive(Clone, Debug, Default, PartialEq)]
pub struct Vace {
    /// Sum of the temporal IoUs of the best track correspondence.
    pub stda: f64,
    pub vace_ids: i64,
    pub vace_gt_ids: i64,
    /// Sum over frames holding both kinds of boxes of the matched IoUs over the mean box count.
    pub fda: f64,
    /// No frame held both: TrackEval's FDA is then still Python's integer 0, and prints so.
    pub fda_is_int: bool,
    pub num_non_empty_timesteps: i64,
    pub ata: f64,
    pub sfda: f64,
}

/// TrackEval's threshold for a frame's match to count towards the temporal IoU (`>=`, no eps).
const THRESHOLD: f64 = 0.5;

impl Vace {
    pub fn eval(d: &SequenceData) -> Vace {
        let (ng, nt) = (d.num_gt_ids, d.num_tracker_ids);
        let mut assigner = Assigner::default();
        let mut pairs = Vec::new();
        // The frames each id is present in, and the frame count of every pair that overlaps at
        // the threshold (sparse: most pairs never do, and their temporal IoU is 0 whatever the
        // union is, which is never 0).
        let (mut gt_frames, mut tr_frames) = (vec![Vec::new(); ng], vec![Vec::new(); nt]);
        let mut matched: std::collections::HashMap<(usize, usize), u32> = std::collections::HashMap::new();
        for t in 0..d.num_timesteps {
            let (g, k) = (&d.gt_ids[t], &d.tracker_ids[t]);
            g.iter().for_each(|&id| gt_frames[id].push(t as u32));
            k.iter().for_each(|&id| tr_frames[id].push(t as u32));
            for o in d.similarity[t].iter().filter(|o| o.iou >= THRESHOLD) {
                *matched.entry((g[o.gt as usize], k[o.tracker as usize])).or_default() += 1;
            }
        }
        let mut temporal_iou = vec![0.0; ng * nt];
        for (&(g, k), &m) in &matched {
            let both = common(&gt_frames[g], &tr_frames[k]);
            let union = gt_frames[g].len() + tr_frames[k].len() - both;
            temporal_iou[g * nt + k] = f64::from(m) / union as f64;
        }
        let negated: Vec<f64> = temporal_iou.iter().map(|x| -x).collect();
        assigner.minimise(&negated, ng, nt, &mut pairs);
        let stda = numpy::sum(&pairs.iter().map(|&(r, c)| temporal_iou[r * nt + c]).collect::<Vec<f64>>());

        let (mut fda, mut fda_is_int, mut non_empty) = (0.0, true, 0i64);
        let mut dense = Vec::new();
        for t in 0..d.num_timesteps {
            let (n_g, n_d) = (d.gt_ids[t].len(), d.tracker_ids[t].len());
            if n_g == 0 && n_d == 0 {
                continue;
            }
            non_empty += 1;
            if n_g == 0 || n_d == 0 {
                continue;
            }
            dense.clear();
            dense.resize(n_g * n_d, 0.0);
            for o in &d.similarity[t] {
                dense[o.gt as usize * n_d + o.tracker as usize] = o.iou;
            }
            let negated: Vec<f64> = dense.iter().map(|x| -x).collect();
            assigner.minimise(&negated, n_g, n_d, &mut pairs);
            let overlap = numpy::sum(&pairs.iter().map(|&(r, c)| dense[r * n_d + c]).collect::<Vec<f64>>());
            fda += overlap / (0.5 * (n_g + n_d) as f64);
            fda_is_int = false;
        }
        let mut v = Vace { stda, vace_ids: nt as i64, vace_gt_ids: ng as i64, fda, fda_is_int, num_non_empty_timesteps: non_empty, ..Default::default() };
        v.final_fields();
        v
    }

    /// ATA and SFDA from the additive fields (NaN where TrackEval divides by zero: 0/0 gives NaN
    /// there for ATA, and stops it for SFDA).
    fn final_fields(&mut self) {
        self.ata = self.stda / (0.5 * (self.vace_ids + self.vace_gt_ids) as f64);
        self.sfda = if self.num_non_empty_timesteps == 0 { f64::NAN } else { self.fda / self.num_non_empty_timesteps as f64 };
    }

    /// TrackEval's `combine_sequences`: the additive fields summed (in the sequences' order, as
    /// Python's `sum` adds them), the rest from them.
    pub fn combine(all: &[&Vace]) -> Vace {
        let mut v = Vace {
            stda: all.iter().fold(0.0, |s, v| s + v.stda),
            vace_ids: all.iter().map(|v| v.vace_ids).sum(),
            vace_gt_ids: all.iter().map(|v| v.vace_gt_ids).sum(),
            fda: all.iter().fold(0.0, |s, v| s + v.fda),
            fda_is_int: all.iter().all(|v| v.fda_is_int),
            num_non_empty_timesteps: all.iter().map(|v| v.num_non_empty_timesteps).sum(),
            ..Default::default()
        };
        v.final_fields();
        v
    }

    /// The fields under TrackEval's names, FDA an integer where TrackEval's is.
    pub fn raw(&self) -> serde_json::Value {
        let fda = if self.fda_is_int { serde_json::json!(self.fda as i64) } else { serde_json::json!(self.fda) };
        serde_json::json!({
            "STDA": self.stda, "ATA": self.ata, "FDA": fda, "SFDA": self.sfda,
            "VACE_IDs": self.vace_ids, "VACE_GT_IDs": self.vace_gt_ids, "num_non_empty_timesteps": self.num_non_empty_timesteps,
        })
    }
}

/// How many values two ascending lists share.
fn common(a: &[u32], b: &[u32]) -> usize {
    let (mut i, mut j, mut n) = (0, 0, 0);
    while i < a.len() && j < b.len() {
        match a[i].cmp(&b[j]) {
            std::cmp::Ordering::Less => i += 1,
            std::cmp::Ordering::Greater => j += 1,
            std::cmp::Ordering::Equal => {
                n += 1;
                i += 1;
                j += 1;
            }
        }
    }
    n
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::eval::Overlap;

    /// A frame: its GT ids, tracker ids and nonzero IoUs (GT position, tracker position, IoU).
    type Frame<'a> = (&'a [usize], &'a [usize], &'a [(u32, u32, f64)]);

    fn data(frames: &[Frame]) -> SequenceData {
        let gt_ids: Vec<Vec<usize>> = frames.iter().map(|f| f.0.to_vec()).collect();
        let tracker_ids: Vec<Vec<usize>> = frames.iter().map(|f| f.1.to_vec()).collect();
        let num_gt_ids = gt_ids.iter().flatten().max().map_or(0, |m| m + 1);
        let num_tracker_ids = tracker_ids.iter().flatten().max().map_or(0, |m| m + 1);
        SequenceData {
            num_timesteps: frames.len(),
            num_gt_dets: gt_ids.iter().map(Vec::len).sum(),
            num_tracker_dets: tracker_ids.iter().map(Vec::len).sum(),
            gt_ids: std::sync::Arc::new(gt_ids.into()),
            tracker_ids: tracker_ids.into(),
            similarity: frames.iter().map(|f| f.2.iter().map(|&(gt, tracker, iou)| Overlap { gt, tracker, iou }).collect()).collect::<Vec<Vec<_>>>().into(),
            num_gt_ids,
            num_tracker_ids,
            gt_original: (0..num_gt_ids as i64).collect(),
            tracker_original: (0..num_tracker_ids as i64).collect(),
            counts: Default::default(),
        }
    }

    /// By hand: GT 0 on frames 0–3, tracker 0 over it on 0–2 (IoU 0.8) and gone on 3; tracker 1
    /// a false alarm on frame 1; frame 4 empty.
    #[test]
    fn vace_by_hand() {
        let d = data(&[(&[0], &[0], &[(0, 0, 0.8)]), (&[0], &[0, 1], &[(0, 0, 0.8)]), (&[0], &[0], &[(0, 0, 0.8)]), (&[0], &[], &[]), (&[], &[], &[])]);
        let v = Vace::eval(&d);
        // Temporal IoU of (0, 0): 3 matched frames over the 4 either is on.
        assert_eq!(v.stda, 0.75);
        assert_eq!((v.vace_ids, v.vace_gt_ids, v.num_non_empty_timesteps), (2, 1, 4));
        assert_eq!(v.ata, 0.75 / 1.5);
        // Frames 0 and 2: 0.8 / 1; frame 1: 0.8 / 1.5; frame 3 counts as non-empty, adds nothing.
        assert_eq!(v.fda, 0.8 + 0.8 / 1.5 + 0.8);
        assert_eq!(v.sfda, v.fda / 4.0);
        assert!(!v.fda_is_int);
        let c = Vace::combine(&[&v, &v]);
        assert_eq!((c.stda, c.vace_ids, c.ata), (1.5, 4, 1.5 / 3.0));
        // No frame with both kinds of boxes: FDA stays TrackEval's integer 0.
        let none = Vace::eval(&data(&[(&[0], &[], &[]), (&[], &[0], &[])]));
        assert!(none.fda_is_int && none.raw()["FDA"].is_i64());
        assert_eq!((none.stda, none.sfda), (0.0, 0.0));
    }
}

//! HOTA (Luiten et al.), as TrackEval's `metrics/hota.py`.

use super::{EPS, SequenceData};

pub const N_ALPHA: usize = 19;

/// 0.05, 0.10, … 0.95, computed as numpy's arange produces them.
pub const ALPHAS: [f64; N_ALPHA] = {
    let mut a = [0.0; N_ALPHA];
    let mut i = 0;
    while i < N_ALPHA {
        a[i] = 0.05 + i as f64 * 0.05;
        i += 1;
    }
    a
};

/// `alpha - EPS` for each alpha, as TrackEval compares a similarity with them: ascending, so
/// the alphas a similarity passes are a prefix.
const THRESHOLDS: [f64; N_ALPHA] = {
    let mut t = [0.0; N_ALPHA];
    let mut i = 0;
    while i < N_ALPHA {
        t[i] = ALPHAS[i] - EPS;
        i += 1;
    }
    t
};

type Arr = [f64; N_ALPHA];

#[derive(Clone, Debug, Default, PartialEq)]
pub struct Hota {
    pub hota: Arr,
    pub det_a: Arr,
    pub ass_a: Arr,
    pub det_re: Arr,
    pub det_pr: Arr,
    pub ass_re: Arr,
    pub ass_pr: Arr,
    pub loc_a: Arr,
    pub owta: Arr,
    pub tp: Arr,
    pub fn_: Arr,
    pub fp: Arr,
    pub hota0: f64,
    pub loca0: f64,
    pub hotaloca0: f64,
}

impl Hota {
    pub fn eval(d: &SequenceData) -> Hota {
        let mut r = Hota::default();
        if d.num_tracker_dets == 0 || d.num_gt_dets == 0 {
            let (fnv, fpv) = if d.num_tracker_dets == 0 { (d.num_gt_dets, 0) } else { (0, d.num_tracker_dets) };
            r.fn_ = [fnv as f64; N_ALPHA];
            r.fp = [fpv as f64; N_ALPHA];
            r.loc_a = [1.0; N_ALPHA];
            r.loca0 = 1.0;
            return r;
        }
        let (g_n, k_n) = (d.num_gt_ids, d.num_tracker_ids);
        let mut pmc = vec![0.0; g_n * k_n];
        let (gt_count, tr_count) = d.id_counts();
        let (mut colsum, mut rowsum): (Vec<f64>, Vec<f64>) = (Vec::new(), Vec::new());
        for t in 0..d.num_timesteps {
            let (g, k, s) = (&d.gt_ids[t], &d.tracker_ids[t], &d.similarity[t]);
            // Row and column sums of the frame's matrix, each added in the order the dense
            // matrix would add it (zeros change no sum).
            colsum.clear();
            colsum.resize(k.len(), 0.0);
            rowsum.clear();
            rowsum.resize(g.len(), 0.0);
            for o in s {
                rowsum[o.gt as usize] += o.iou;
                colsum[o.tracker as usize] += o.iou;
            }
            for o in s {
                let (i, j) = (o.gt as usize, o.tracker as usize);
                let denom = colsum[j] + rowsum[i] - o.iou;
                let v = if denom > 0.0 + EPS { o.iou / denom } else { 0.0 };
                pmc[g[i] * k_n + k[j]] += v;
            }
        }
        // Row by row: no integer division per entry.
        let mut gas = Vec::with_capacity(g_n * k_n);
        for (gi, row) in pmc.chunks_exact(k_n.max(1)).enumerate().take(g_n) {
            gas.extend(row.iter().zip(tr_count).map(|(&p, &tc)| p / (gt_count[gi] + tc - p)));
        }
        // Per pair of ids, how many of its matches passed exactly 1, 2, … 19 alphas (a match
        // counts for every alpha up to the ones it passes: one write instead of up to 19).
        // Kept for the pairs that ever match only (most never do): `slot` points into `passed_counts`.
        let mut slot = vec![u32::MAX; g_n * k_n];
        let mut passed_counts: Vec<[u32; N_ALPHA]> = Vec::new();
        let mut assigner = super::Assigner::default();
        let (mut edges, mut edge_iou, mut chosen) = (Vec::new(), Vec::new(), Vec::new());
        for t in 0..d.num_timesteps {
            let (g, k, s) = (&d.gt_ids[t], &d.tracker_ids[t], &d.similarity[t]);
            if g.is_empty() {
                r.fp.iter_mut().for_each(|v| *v += k.len() as f64);
                continue;
            }
            if k.is_empty() {
                r.fn_.iter_mut().for_each(|v| *v += g.len() as f64);
                continue;
            }
            let m = k.len();
            edges.clear();
            edge_iou.clear();
            for o in s {
                let (i, j) = (o.gt as usize, o.tracker as usize);
                let score = gas[g[i] * k_n + k[j]] * o.iou;
                if score > 0.0 {
                    edges.push((i, j, score));
                    edge_iou.push(o.iou);
                }
            }
            // A pair scoring 0 has similarity 0 (its global alignment is positive wherever the
            // two ever overlap), so no alpha would keep it: the positive pairs are all that count.
            assigner.assign_positive(&edges, g.len(), m, &mut chosen);
            // The alphas ascend, so the ones a pair passes are a prefix: count them once.
            let mut kept = [0usize; N_ALPHA];
            let mut loc = [0.0; N_ALPHA];
            for &e in &chosen {
                let (i, j, _) = edges[e];
                let sim = edge_iou[e];
                // Counted and added without a branch (a search or a loop to `passed` mispredicts
                // about once a match): adding 0.0 leaves a sum of positive terms as it was.
                let mut passed = 0;
                for a in 0..N_ALPHA {
                    let pass = sim >= THRESHOLDS[a];
                    passed += usize::from(pass);
                    kept[a] += usize::from(pass);
                    loc[a] += if pass { sim } else { 0.0 };
                }
                if passed > 0 {
                    let x = g[i] * k_n + k[j];
                    if slot[x] == u32::MAX {
                        slot[x] = passed_counts.len() as u32;
                        passed_counts.push([0; N_ALPHA]);
                    }
                    passed_counts[slot[x] as usize][passed - 1] += 1;
                }
            }
            for a in 0..N_ALPHA {
                let nm = kept[a] as f64;
                r.tp[a] += nm;
                r.fn_[a] += g.len() as f64 - nm;
                r.fp[a] += m as f64 - nm;
                if kept[a] > 0 {
                    r.loc_a[a] += loc[a];
                }
            }
        }
        // TrackEval's `np.sum` over the dense `gt × tracker` matrices of each alpha: the nonzero
        // terms at their places in the flattened matrix, added in numpy's pairwise order.
        let mut terms: [[Vec<(usize, f64)>; 3]; N_ALPHA] = std::array::from_fn(|_| Default::default());
        for (x, &at) in slot.iter().enumerate() {
            let Some(counts) = passed_counts.get(at as usize) else { continue };
            let (gi, kj) = (x / k_n, x % k_n);
            // The matches at alpha a: those that passed more than a alphas. Where no match
            // stopped at an alpha the count and its three terms are the next alpha's.
            let mut mc = 0u32;
            let mut three = [0.0; 3];
            for a in (0..N_ALPHA).rev() {
                if counts[a] > 0 {
                    mc += counts[a];
                    let m = f64::from(mc);
                    three = [m * (m / (gt_count[gi] + tr_count[kj] - m).max(1.0)), m * (m / gt_count[gi].max(1.0)), m * (m / tr_count[kj].max(1.0))];
                }
                if mc == 0 {
                    continue;
                }
                for (f, &term) in three.iter().enumerate() {
                    terms[a][f].push((x, term));
                }
            }
        }
        let sum = |a: usize, f: usize| super::numpy::sparse_sum(g_n * k_n, &terms[a][f]);
        let ass_a: Arr = std::array::from_fn(|a| sum(a, 0));
        let ass_re: Arr = std::array::from_fn(|a| sum(a, 1));
        let ass_pr: Arr = std::array::from_fn(|a| sum(a, 2));
        for a in 0..N_ALPHA {
            let tp = r.tp[a].max(1.0);
            r.ass_a[a] = ass_a[a] / tp;
            r.ass_re[a] = ass_re[a] / tp;
            r.ass_pr[a] = ass_pr[a] / tp;
            r.loc_a[a] = r.loc_a[a].max(1e-10) / r.tp[a].max(1e-10);
        }
        r.final_fields();
        r
    }

    fn final_fields(&mut self) {
        for a in 0..N_ALPHA {
            let (tp, fn_, fp) = (self.tp[a], self.fn_[a], self.fp[a]);
            self.det_re[a] = tp / (tp + fn_).max(1.0);
            self.det_pr[a] = tp / (tp + fp).max(1.0);
            self.det_a[a] = tp / (tp + fn_ + fp).max(1.0);
            self.hota[a] = (self.det_a[a] * self.ass_a[a]).sqrt();
            self.owta[a] = (self.det_re[a] * self.ass_a[a]).sqrt();
        }
        self.hota0 = self.hota[0];
        self.loca0 = self.loc_a[0];
        self.hotaloca0 = self.hota0 * self.loca0;
    }

    /// TrackEval's combine_sequences: counts summed, association and localisation weighted by TP.
    pub fn combine(all: &[&Hota]) -> Hota {
        let mut r = Hota::default();
        for a in 0..N_ALPHA {
            r.tp[a] = all.iter().map(|h| h.tp[a]).sum();
            r.fn_[a] = all.iter().map(|h| h.fn_[a]).sum();
            r.fp[a] = all.iter().map(|h| h.fp[a]).sum();
            let tp = r.tp[a].max(1.0);
            r.ass_re[a] = all.iter().map(|h| h.ass_re[a] * h.tp[a]).sum::<f64>() / tp;
            r.ass_pr[a] = all.iter().map(|h| h.ass_pr[a] * h.tp[a]).sum::<f64>() / tp;
            r.ass_a[a] = all.iter().map(|h| h.ass_a[a] * h.tp[a]).sum::<f64>() / tp;
            r.loc_a[a] = all.iter().map(|h| h.loc_a[a] * h.tp[a]).sum::<f64>().max(1e-10) / r.tp[a].max(1e-10);
        }
        r.final_fields();
        r
    }
}

//! The Identity metrics (IDF1, IDP, IDR; Ristani et al.), as TrackEval's `metrics/identity.py`.

use super::SequenceData;

#[derive(Clone, Debug, Default, PartialEq)]
pub struct Identity {
    pub idf1: f64,
    pub idr: f64,
    pub idp: f64,
    pub idtp: i64,
    pub idfn: i64,
    pub idfp: i64,
}

impl Identity {
    pub fn eval(d: &SequenceData) -> Identity {
        if d.num_tracker_dets == 0 {
            return Identity { idfn: d.num_gt_dets as i64, ..Default::default() };
        }
        if d.num_gt_dets == 0 {
            return Identity { idfp: d.num_tracker_dets as i64, ..Default::default() };
        }
        let k_n = d.num_tracker_ids;
        // Frames each (GT id, tracker id) pair matches at IoU ≥ 0.5 (HOTA keeps the same table).
        let mut pmc = vec![0.0; d.num_gt_ids * k_n];
        let (gt_count, tr_count) = d.id_counts();
        for t in 0..d.num_timesteps {
            let (g, k, s) = (&d.gt_ids[t], &d.tracker_ids[t], &d.similarity[t]);
            for o in s.iter().filter(|o| o.iou >= 0.5) {
                pmc[g[o.gt as usize] * k_n + k[o.tracker as usize]] += 1.0;
            }
        }
        // TrackEval solves a (GT ids + tracker ids)² assignment whose cost is
        // ΣGT + Σtracker − 2·(matched counts), so its optimum holds a maximum-weight matching of
        // the counts and IDTP is that matching's weight: every count and sum is an integer below
        // 2^53, exact in any order, so the weight found on the sparse counts is the same number
        // (and the (n)² matrix, 800 MB at 10,000 ids, is never built). Row-major, as it wants.
        let edges: Vec<(usize, usize, f64)> = pmc.iter().enumerate().filter(|(_, c)| **c > 0.0).map(|(x, &c)| (x / k_n, x % k_n, c)).collect();
        let mut chosen = Vec::new();
        super::Assigner::default().assign_positive(&edges, d.num_gt_ids, k_n, &mut chosen);
        let idtp: f64 = chosen.iter().map(|&e| edges[e].2).sum();
        let mut out = Identity {
            idtp: idtp as i64,
            idfn: (gt_count.iter().sum::<f64>() - idtp) as i64,
            idfp: (tr_count.iter().sum::<f64>() - idtp) as i64,
            ..Default::default()
        };
        out.final_fields();
        out
    }

    fn final_fields(&mut self) {
        let (tp, fn_, fp) = (self.idtp as f64, self.idfn as f64, self.idfp as f64);
        self.idr = tp / (tp + fn_).max(1.0);
        self.idp = tp / (tp + fp).max(1.0);
        self.idf1 = tp / (tp + 0.5 * fp + 0.5 * fn_).max(1.0);
    }

    pub fn combine(all: &[&Identity]) -> Identity {
        let mut r = Identity {
            idtp: all.iter().map(|i| i.idtp).sum(),
            idfn: all.iter().map(|i| i.idfn).sum(),
            idfp: all.iter().map(|i| i.idfp).sum(),
            ..Default::default()
        };
        r.final_fields();
        r
    }
}

#[cfg(test)]
mod tests {
    use proptest::prelude::*;

    /// IDTP as TrackEval computes it: the (GT ids + tracker ids)² assignment of identity.py.
    fn trackeval_idtp(pmc: &[f64], gt_count: &[f64], tr_count: &[f64]) -> f64 {
        let (g_n, k_n) = (gt_count.len(), tr_count.len());
        let n = g_n + k_n;
        let (mut fn_m, mut fp_m) = (vec![0.0; n * n], vec![0.0; n * n]);
        for r in g_n..n {
            (0..k_n).for_each(|c| fp_m[r * n + c] = 1e10);
        }
        for r in 0..g_n {
            (k_n..n).for_each(|c| fn_m[r * n + c] = 1e10);
        }
        for x in 0..g_n {
            (0..k_n).for_each(|c| fn_m[x * n + c] = gt_count[x] - pmc[x * k_n + c]);
            fn_m[x * n + k_n + x] = gt_count[x];
        }
        for y in 0..k_n {
            (0..g_n).for_each(|r| fp_m[r * n + y] = tr_count[y] - pmc[r * k_n + y]);
            fp_m[(g_n + y) * n + y] = tr_count[y];
        }
        let cost: Vec<f64> = fn_m.iter().zip(&fp_m).map(|(a, b)| a + b).collect();
        let idfn: f64 = crate::eval::lsa(&cost, n, n).iter().map(|(r, c)| fn_m[r * n + c]).sum();
        gt_count.iter().sum::<f64>() - idfn
    }

    proptest! {
        /// The weight of a best matching of the sparse counts is TrackEval's IDTP, ties included.
        #[test]
        fn the_sparse_matching_gives_trackevals_idtp(g_n in 1usize..7, k_n in 1usize..7, cells in prop::collection::vec(0u8..5, 36), extra in prop::collection::vec(0u8..4, 12)) {
            let pmc: Vec<f64> = (0..g_n * k_n).map(|x| if cells[x] > 2 { f64::from(cells[x] - 2) } else { 0.0 }).collect();
            // Each id appears at least as often as it matches.
            let gt_count: Vec<f64> = (0..g_n).map(|i| (0..k_n).map(|j| pmc[i * k_n + j]).sum::<f64>() + f64::from(extra[i])).collect();
            let tr_count: Vec<f64> = (0..k_n).map(|j| (0..g_n).map(|i| pmc[i * k_n + j]).sum::<f64>() + f64::from(extra[6 + j])).collect();
            let edges: Vec<(usize, usize, f64)> = (0..g_n * k_n).filter(|&x| pmc[x] > 0.0).map(|x| (x / k_n, x % k_n, pmc[x])).collect();
            let mut chosen = Vec::new();
            crate::eval::Assigner::default().assign_positive(&edges, g_n, k_n, &mut chosen);
            let sparse: f64 = chosen.iter().map(|&e| edges[e].2).sum();
            prop_assert_eq!(sparse, trackeval_idtp(&pmc, &gt_count, &tr_count));
        }
    }
}

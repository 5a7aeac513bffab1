//! The Identity metrics (IDF1, IDP, IDR; Ristani et al.), as TrackEval's `metrics/identity.py`.

use super::{SequenceData, lsa};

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
        let (g_n, k_n) = (d.num_gt_ids, d.num_tracker_ids);
        let mut pmc = vec![0.0; g_n * k_n];
        let (gt_count, tr_count) = d.id_counts();
        for t in 0..d.num_timesteps {
            let (g, k, s) = (&d.gt_ids[t], &d.tracker_ids[t], &d.similarity[t]);
            for o in s.iter().filter(|o| o.iou >= 0.5) {
                pmc[g[o.gt as usize] * k_n + k[o.tracker as usize]] += 1.0;
            }
        }
        let n = g_n + k_n;
        let mut fn_m = vec![0.0; n * n];
        let mut fp_m = vec![0.0; n * n];
        for r in g_n..n {
            for c in 0..k_n {
                fp_m[r * n + c] = 1e10;
            }
        }
        for r in 0..g_n {
            for c in k_n..n {
                fn_m[r * n + c] = 1e10;
            }
        }
        for x in 0..g_n {
            for c in 0..k_n {
                fn_m[x * n + c] = gt_count[x];
            }
            fn_m[x * n + k_n + x] = gt_count[x];
        }
        for y in 0..k_n {
            for r in 0..g_n {
                fp_m[r * n + y] = tr_count[y];
            }
            fp_m[(g_n + y) * n + y] = tr_count[y];
        }
        for x in 0..g_n {
            for y in 0..k_n {
                fn_m[x * n + y] -= pmc[x * k_n + y];
                fp_m[x * n + y] -= pmc[x * k_n + y];
            }
        }
        let cost: Vec<f64> = fn_m.iter().zip(&fp_m).map(|(a, b)| a + b).collect();
        let pairs = lsa(&cost, n, n);
        let idfn: f64 = pairs.iter().map(|(r, c)| fn_m[r * n + c]).sum();
        let idfp: f64 = pairs.iter().map(|(r, c)| fp_m[r * n + c]).sum();
        let mut out = Identity { idfn: idfn as i64, idfp: idfp as i64, idtp: (gt_count.iter().sum::<f64>() - idfn) as i64, ..Default::default() };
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

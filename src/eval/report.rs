//! Per-sequence results and their JSON form, with TrackEval's field names (fractions 0..1).

use serde_json::{Map, Value, json};

use super::{Clear, Hota, IdSwitch, Identity, SequenceData, Vace};

#[derive(Clone, Debug, Default, PartialEq)]
pub struct Count {
    pub dets: i64,
    pub gt_dets: i64,
    pub ids: i64,
    pub gt_ids: i64,
    /// None when combined (TrackEval does not sum frames).
    pub frames: Option<i64>,
}

#[derive(Clone, Debug)]
pub struct SequenceResult {
    pub name: String,
    pub hota: Hota,
    pub clear: Clear,
    pub identity: Identity,
    pub count: Count,
    pub idsw_events: Vec<IdSwitch>,
    /// Only where asked for ([`SequenceResult::with_vace`]; TrackEval runs it only by name).
    pub vace: Option<Vace>,
}

pub fn evaluate(name: &str, d: &SequenceData) -> SequenceResult {
    evaluate_timed(name, d, &mut MetricTimes::default())
}

/// Time spent in each metric, summed over the sequences it is passed for (`eval --timings`).
#[derive(Clone, Copy, Debug, Default)]
pub struct MetricTimes {
    pub hota: std::time::Duration,
    pub clear: std::time::Duration,
    pub identity: std::time::Duration,
}

/// [`evaluate`], adding each metric's time to `times`.
pub fn evaluate_timed(name: &str, d: &SequenceData, times: &mut MetricTimes) -> SequenceResult {
    let clock = std::time::Instant::now();
    let hota = Hota::eval(d);
    let after_hota = clock.elapsed();
    let (clear, idsw_events) = Clear::eval(d);
    let after_clear = clock.elapsed();
    let identity = Identity::eval(d);
    times.hota += after_hota;
    times.clear += after_clear - after_hota;
    times.identity += clock.elapsed() - after_clear;
    SequenceResult {
        name: name.to_string(),
        hota,
        clear,
        identity,
        count: Count {
            dets: d.num_tracker_dets as i64,
            gt_dets: d.num_gt_dets as i64,
            ids: d.num_tracker_ids as i64,
            gt_ids: d.num_gt_ids as i64,
            frames: Some(d.num_timesteps as i64),
        },
        idsw_events,
        vace: None,
    }
}

/// TrackEval's COMBINED_SEQ over sequences (sorted by name, as TrackEval iterates them).
pub fn combine(results: &[SequenceResult]) -> SequenceResult {
    let mut sorted: Vec<&SequenceResult> = results.iter().collect();
    sorted.sort_by(|a, b| a.name.cmp(&b.name));
    SequenceResult {
        name: "COMBINED".into(),
        hota: Hota::combine(&sorted.iter().map(|r| &r.hota).collect::<Vec<_>>()),
        clear: Clear::combine(&sorted.iter().map(|r| &r.clear).collect::<Vec<_>>()),
        identity: Identity::combine(&sorted.iter().map(|r| &r.identity).collect::<Vec<_>>()),
        count: Count {
            dets: sorted.iter().map(|r| r.count.dets).sum(),
            gt_dets: sorted.iter().map(|r| r.count.gt_dets).sum(),
            ids: sorted.iter().map(|r| r.count.ids).sum(),
            gt_ids: sorted.iter().map(|r| r.count.gt_ids).sum(),
            frames: None,
        },
        idsw_events: sorted.iter().flat_map(|r| r.idsw_events.iter().cloned()).collect(),
        vace: sorted.iter().map(|r| r.vace.as_ref()).collect::<Option<Vec<&Vace>>>().map(|v| Vace::combine(&v)),
    }
}

/// `np.mean`, as TrackEval averages over the alphas (numpy's pairwise order, to the last bit).
fn mean(a: &[f64]) -> f64 {
    super::numpy::mean(a)
}

impl SequenceResult {
    /// The result with VACE computed on the same data too.
    pub fn with_vace(mut self, d: &SequenceData) -> Self {
        self.vace = Some(Vace::eval(d));
        self
    }

    /// The headline numbers under TrackEval's names; HOTA-family values are means over the 19 α.
    pub fn summary(&self) -> Map<String, Value> {
        let (h, c, i, n) = (&self.hota, &self.clear, &self.identity, &self.count);
        let mut m = Map::new();
        for (k, v) in [
            ("HOTA", mean(&h.hota)),
            ("DetA", mean(&h.det_a)),
            ("AssA", mean(&h.ass_a)),
            ("LocA", mean(&h.loc_a)),
            ("DetRe", mean(&h.det_re)),
            ("DetPr", mean(&h.det_pr)),
            ("AssRe", mean(&h.ass_re)),
            ("AssPr", mean(&h.ass_pr)),
            ("OWTA", mean(&h.owta)),
            ("HOTA(0)", h.hota0),
            ("LocA(0)", h.loca0),
            ("IDF1", i.idf1),
            ("IDP", i.idp),
            ("IDR", i.idr),
        ] {
            m.insert(k.into(), json!(v));
        }
        for (k, v) in [("IDTP", i.idtp), ("IDFP", i.idfp), ("IDFN", i.idfn)] {
            m.insert(k.into(), json!(v));
        }
        for (k, v) in [("MOTA", c.mota), ("MOTP", c.motp), ("MODA", c.moda), ("sMOTA", c.smota), ("CLR_Re", c.clr_re), ("CLR_Pr", c.clr_pr)] {
            m.insert(k.into(), json!(v));
        }
        for (k, v) in [("CLR_TP", c.clr_tp), ("CLR_FP", c.clr_fp), ("CLR_FN", c.clr_fn), ("IDSW", c.idsw)] {
            m.insert(k.into(), json!(v));
        }
        m.insert("Frag".into(), json!(c.frag));
        for (k, v) in [
            ("MT", c.mt),
            ("PT", c.pt),
            ("ML", c.ml),
            ("CLR_Frames", c.clr_frames),
            ("Dets", n.dets),
            ("GT_Dets", n.gt_dets),
            ("IDs", n.ids),
            ("GT_IDs", n.gt_ids),
        ] {
            m.insert(k.into(), json!(v));
        }
        m
    }

    /// Every TrackEval field, grouped by metric as TrackEval's `eval_sequence` returns them.
    pub fn raw(&self) -> Value {
        let (h, c, i, n) = (&self.hota, &self.clear, &self.identity, &self.count);
        let mut count = json!({"Dets": n.dets, "GT_Dets": n.gt_dets, "IDs": n.ids, "GT_IDs": n.gt_ids});
        if let Some(f) = n.frames {
            count["Frames"] = json!(f);
        }
        let mut raw = json!({
            "HOTA": {
                "HOTA": h.hota, "DetA": h.det_a, "AssA": h.ass_a, "DetRe": h.det_re, "DetPr": h.det_pr,
                "AssRe": h.ass_re, "AssPr": h.ass_pr, "LocA": h.loc_a, "OWTA": h.owta,
                "HOTA_TP": h.tp, "HOTA_FN": h.fn_, "HOTA_FP": h.fp,
                "HOTA(0)": h.hota0, "LocA(0)": h.loca0, "HOTALocA(0)": h.hotaloca0,
            },
            "CLEAR": {
                "MOTA": c.mota, "MOTP": c.motp, "MODA": c.moda, "CLR_Re": c.clr_re, "CLR_Pr": c.clr_pr,
                "MTR": c.mtr, "PTR": c.ptr, "MLR": c.mlr, "sMOTA": c.smota, "CLR_F1": c.clr_f1,
                "FP_per_frame": c.fp_per_frame, "MOTAL": c.motal, "MOTP_sum": c.motp_sum,
                "CLR_TP": c.clr_tp, "CLR_FN": c.clr_fn, "CLR_FP": c.clr_fp, "IDSW": c.idsw,
                "MT": c.mt, "PT": c.pt, "ML": c.ml, "Frag": c.frag, "CLR_Frames": c.clr_frames,
            },
            "Identity": {"IDF1": i.idf1, "IDR": i.idr, "IDP": i.idp, "IDTP": i.idtp, "IDFN": i.idfn, "IDFP": i.idfp},
            "Count": count,
        });
        if let Some(v) = &self.vace {
            raw["VACE"] = v.raw();
        }
        raw
    }

    pub fn to_json(&self) -> Value {
        json!({
            "summary": Value::Object(self.summary()),
            "raw": self.raw(),
            "idsw_events": self.idsw_events,
        })
    }
}

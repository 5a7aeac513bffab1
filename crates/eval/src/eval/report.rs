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
        match Json::Map(self.summary_fields()).to_value() {
            Value::Object(m) => m,
            _ => unreachable!("a map is an object"),
        }
    }

    fn summary_fields(&self) -> Vec<(&'static str, Json<'_>)> {
        let (h, c, i, n) = (&self.hota, &self.clear, &self.identity, &self.count);
        use Json::{F64, I64};
        vec![
            ("HOTA", F64(mean(&h.hota))),
            ("DetA", F64(mean(&h.det_a))),
            ("AssA", F64(mean(&h.ass_a))),
            ("LocA", F64(mean(&h.loc_a))),
            ("DetRe", F64(mean(&h.det_re))),
            ("DetPr", F64(mean(&h.det_pr))),
            ("AssRe", F64(mean(&h.ass_re))),
            ("AssPr", F64(mean(&h.ass_pr))),
            ("OWTA", F64(mean(&h.owta))),
            ("HOTA(0)", F64(h.hota0)),
            ("LocA(0)", F64(h.loca0)),
            ("IDF1", F64(i.idf1)),
            ("IDP", F64(i.idp)),
            ("IDR", F64(i.idr)),
            ("IDTP", I64(i.idtp)),
            ("IDFP", I64(i.idfp)),
            ("IDFN", I64(i.idfn)),
            ("MOTA", F64(c.mota)),
            ("MOTP", F64(c.motp)),
            ("MODA", F64(c.moda)),
            ("sMOTA", F64(c.smota)),
            ("CLR_Re", F64(c.clr_re)),
            ("CLR_Pr", F64(c.clr_pr)),
            ("CLR_TP", I64(c.clr_tp)),
            ("CLR_FP", I64(c.clr_fp)),
            ("CLR_FN", I64(c.clr_fn)),
            ("IDSW", I64(c.idsw)),
            ("Frag", F64(c.frag)),
            ("MT", I64(c.mt)),
            ("PT", I64(c.pt)),
            ("ML", I64(c.ml)),
            ("CLR_Frames", I64(c.clr_frames)),
            ("Dets", I64(n.dets)),
            ("GT_Dets", I64(n.gt_dets)),
            ("IDs", I64(n.ids)),
            ("GT_IDs", I64(n.gt_ids)),
        ]
    }

    /// Every TrackEval field, grouped by metric as TrackEval's `eval_sequence` returns them.
    pub fn raw(&self) -> Value {
        self.raw_fields().to_value()
    }

    fn raw_fields(&self) -> Json<'_> {
        let (h, c, i, n) = (&self.hota, &self.clear, &self.identity, &self.count);
        use Json::{Alphas, F64, I64, Map};
        let mut count = vec![("Dets", I64(n.dets)), ("GT_Dets", I64(n.gt_dets)), ("IDs", I64(n.ids)), ("GT_IDs", I64(n.gt_ids))];
        if let Some(f) = n.frames {
            count.push(("Frames", I64(f)));
        }
        let mut raw = vec![
            (
                "HOTA",
                Map(vec![
                    ("HOTA", Alphas(&h.hota)),
                    ("DetA", Alphas(&h.det_a)),
                    ("AssA", Alphas(&h.ass_a)),
                    ("DetRe", Alphas(&h.det_re)),
                    ("DetPr", Alphas(&h.det_pr)),
                    ("AssRe", Alphas(&h.ass_re)),
                    ("AssPr", Alphas(&h.ass_pr)),
                    ("LocA", Alphas(&h.loc_a)),
                    ("OWTA", Alphas(&h.owta)),
                    ("HOTA_TP", Alphas(&h.tp)),
                    ("HOTA_FN", Alphas(&h.fn_)),
                    ("HOTA_FP", Alphas(&h.fp)),
                    ("HOTA(0)", F64(h.hota0)),
                    ("LocA(0)", F64(h.loca0)),
                    ("HOTALocA(0)", F64(h.hotaloca0)),
                ]),
            ),
            (
                "CLEAR",
                Map(vec![
                    ("MOTA", F64(c.mota)),
                    ("MOTP", F64(c.motp)),
                    ("MODA", F64(c.moda)),
                    ("CLR_Re", F64(c.clr_re)),
                    ("CLR_Pr", F64(c.clr_pr)),
                    ("MTR", F64(c.mtr)),
                    ("PTR", F64(c.ptr)),
                    ("MLR", F64(c.mlr)),
                    ("sMOTA", F64(c.smota)),
                    ("CLR_F1", F64(c.clr_f1)),
                    ("FP_per_frame", F64(c.fp_per_frame)),
                    ("MOTAL", F64(c.motal)),
                    ("MOTP_sum", F64(c.motp_sum)),
                    ("CLR_TP", I64(c.clr_tp)),
                    ("CLR_FN", I64(c.clr_fn)),
                    ("CLR_FP", I64(c.clr_fp)),
                    ("IDSW", I64(c.idsw)),
                    ("MT", I64(c.mt)),
                    ("PT", I64(c.pt)),
                    ("ML", I64(c.ml)),
                    ("Frag", F64(c.frag)),
                    ("CLR_Frames", I64(c.clr_frames)),
                ]),
            ),
            (
                "Identity",
                Map(vec![("IDF1", F64(i.idf1)), ("IDR", F64(i.idr)), ("IDP", F64(i.idp)), ("IDTP", I64(i.idtp)), ("IDFN", I64(i.idfn)), ("IDFP", I64(i.idfp))]),
            ),
            ("Count", Map(count)),
        ];
        if let Some(v) = &self.vace {
            raw.push(("VACE", Json::Value(v.raw())));
        }
        Map(raw)
    }

    pub fn to_json(&self) -> Value {
        self.json().to_value()
    }

    /// [`Self::to_json`] without building it: to serialize straight out (`eval --json`).
    pub fn json(&self) -> Json<'_> {
        Json::Map(vec![("summary", Json::Map(self.summary_fields())), ("raw", self.raw_fields()), ("idsw_events", Json::Events(&self.idsw_events))])
    }
}

/// A result's JSON, borrowed from it: built into a `serde_json::Value` ([`Json::to_value`]) or
/// serialized straight out — the same text, maps in sorted key order either way (serde_json's
/// maps sort their keys) — without a tree of one allocation per number (MOT17's results hold
/// 60,000).
pub enum Json<'a> {
    F64(f64),
    I64(i64),
    Bool(bool),
    Alphas(&'a [f64]),
    Events(&'a [IdSwitch]),
    Value(Value),
    Map(Vec<(&'a str, Json<'a>)>),
}

impl Json<'_> {
    pub fn to_value(&self) -> Value {
        match self {
            Json::F64(x) => json!(x),
            Json::I64(x) => json!(x),
            Json::Bool(x) => json!(x),
            Json::Alphas(a) => json!(a),
            Json::Events(e) => Value::Array(e.iter().map(|e| Json::Map(event_fields(e)).to_value()).collect()),
            Json::Value(v) => v.clone(),
            Json::Map(m) => Value::Object(m.iter().map(|(k, v)| (k.to_string(), v.to_value())).collect()),
        }
    }
}

fn event_fields(e: &IdSwitch) -> Vec<(&'static str, Json<'static>)> {
    vec![
        ("frame", Json::I64(e.frame.into())),
        ("person", Json::I64(e.person)),
        ("from", Json::I64(e.from)),
        ("to", Json::I64(e.to)),
        ("takeover", Json::Bool(e.takeover)),
    ]
}

impl serde::Serialize for Json<'_> {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        use serde::ser::{SerializeMap, SerializeSeq};
        match self {
            Json::F64(x) => s.serialize_f64(*x),
            Json::I64(x) => s.serialize_i64(*x),
            Json::Bool(x) => s.serialize_bool(*x),
            Json::Alphas(a) => a.serialize(s),
            Json::Events(e) => {
                let mut seq = s.serialize_seq(Some(e.len()))?;
                for e in e.iter() {
                    seq.serialize_element(&Json::Map(event_fields(e)))?;
                }
                seq.end()
            }
            Json::Value(v) => v.serialize(s),
            Json::Map(m) => {
                // As a `serde_json::Map` holds them: sorted, the last of a key given twice.
                let mut sorted: Vec<&(&str, Json)> = m.iter().collect();
                sorted.sort_by_key(|(k, _)| *k);
                let sorted: Vec<_> = sorted.iter().enumerate().filter(|&(x, e)| sorted.get(x + 1).is_none_or(|next| next.0 != e.0)).map(|(_, e)| *e).collect();
                let mut map = s.serialize_map(Some(sorted.len()))?;
                for (k, v) in sorted {
                    map.serialize_entry(k, v)?;
                }
                map.end()
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::path::Path;

    /// Written straight out, a result's JSON is the text of its `serde_json::Value`: keys
    /// sorted at every level, identity switches included, NaN as null, VACE's own map, and of a
    /// key given twice the last.
    #[test]
    fn json_written_out_is_the_values_text() {
        let gt = crate::formats::mot::MotReader::footing()
            .parse::<crate::formats::mot::MotRow>("1,1,0,0,10,10,1\n2,1,0,0,10,10,1\n3,1,0,0,10,10,1\n".as_bytes(), Path::new("gt"))
            .unwrap();
        let tr = crate::formats::mot::MotReader::footing()
            .parse::<crate::formats::mot::MotRow>("1,5,0,0,10,10,1\n2,6,0,0,10,10,1\n3,6,1,0,10,10,1\n".as_bytes(), Path::new("tr"))
            .unwrap();
        let d = crate::eval::prepare(&gt, &tr, Some(4)).unwrap();
        let mut r = evaluate("s", &d).with_vace(&d);
        assert_eq!(r.idsw_events.len(), 1);
        r.clear.motp = f64::NAN;
        let pretty = |j: &Json| serde_json::to_string_pretty(j).unwrap();
        assert_eq!(pretty(&r.json()), serde_json::to_string_pretty(&r.to_json()).unwrap());
        assert!(pretty(&r.json()).contains("\"MOTP\": null"));
        let twice = Json::Map(vec![("b", Json::I64(1)), ("a", r.json()), ("b", Json::I64(2))]);
        assert_eq!(pretty(&twice), serde_json::to_string_pretty(&twice.to_value()).unwrap());
        assert!(pretty(&twice).ends_with("\"b\": 2\n}"));
    }
}

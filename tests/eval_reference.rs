//! Our evaluation against TrackEval's own fields for every shared reference run (1e-9), and
//! the ID-switch events against the reference harness's trace of CLEAR's matching.

use crate::common;

use footing::eval;
use footing::formats::mot::{self, MotRow};
use serde_json::Value;

fn compare(ours: &Value, theirs: &Value, path: &str) {
    match (ours, theirs) {
        (Value::Object(a), Value::Object(b)) => {
            for (k, v) in b {
                let mine = a.get(k).unwrap_or_else(|| panic!("{path}: missing field {k}"));
                compare(mine, v, &format!("{path}.{k}"));
            }
        }
        (Value::Array(a), Value::Array(b)) => {
            assert_eq!(a.len(), b.len(), "{path}: length");
            for (i, (x, y)) in a.iter().zip(b).enumerate() {
                compare(x, y, &format!("{path}[{i}]"));
            }
        }
        (a, b) => {
            let (x, y) = (a.as_f64().unwrap_or(f64::NAN), b.as_f64().unwrap());
            assert!((x - y).abs() <= 1e-9, "{path}: ours {x}, TrackEval {y}");
        }
    }
}

fn tud(rel: &str) -> std::path::PathBuf {
    common::reference::tud_with(rel, "eval_reference").expect("checked by have_reference()")
}

fn have_reference(test: &str) -> bool {
    common::reference::tud_with("", test).is_some()
}

fn rounded(rows: Vec<MotRow>) -> Vec<MotRow> {
    let r2 = |v: f64| format!("{v:.2}").parse::<f64>().unwrap();
    rows.into_iter()
        .map(|mut r| {
            r.bbox = footing::model::BBox::new(r2(r.bbox.x), r2(r.bbox.y), r2(r.bbox.w), r2(r.bbox.h));
            r
        })
        .collect()
}

fn check_file(json_rel: &str) {
    let doc: Value = serde_json::from_slice(&std::fs::read(tud(json_rel)).unwrap()).unwrap();
    let (_, seq) = doc["sequences"].as_object().unwrap().iter().next().unwrap();
    let tracker_name = seq["tracker"].as_str().unwrap().rsplit('/').next().unwrap().to_string();
    let gt = mot::MotReader::footing().read::<mot::MotRow>(&tud("gt.txt")).unwrap();
    let tracker = if tracker_name == "test.txt" {
        mot::MotReader::footing().read::<mot::MotRow>(&tud("test.txt")).unwrap()
    } else if json_rel.starts_with("emb/") {
        mot::MotReader::footing().read::<mot::MotRow>(&tud(&format!("emb/{tracker_name}"))).unwrap()
    } else {
        // These runs were evaluated on output written with 2 decimals.
        rounded(mot::MotReader::footing().read::<mot::MotRow>(&tud(&format!("official/{tracker_name}"))).unwrap())
    };
    let data = eval::prepare(&gt, &tracker, Some(71)).unwrap();
    let res = eval::evaluate("TUD-Campus", &data);
    compare(&res.raw(), &seq["raw"], json_rel);
    compare(&Value::Object(res.summary()), &seq["summary"], &format!("{json_rel} summary"));
    let events: Vec<[i64; 4]> = res.idsw_events.iter().map(|e| [i64::from(e.frame), e.person, e.from, e.to]).collect();
    let expected: Vec<[i64; 4]> = serde_json::from_value(seq["idsw_events"].clone()).unwrap();
    assert_eq!(events, expected, "{json_rel}: idsw events");
    assert_eq!(events.len() as i64, res.clear.idsw);
}

#[test]
fn every_trackeval_field_matches_on_all_shared_references() {
    if !have_reference("every_trackeval_field_matches_on_all_shared_references") {
        return;
    }
    let mut n = 0;
    for dir in ["eval", "emb/eval"] {
        let mut names: Vec<String> = std::fs::read_dir(tud(dir)).unwrap().map(|e| e.unwrap().file_name().to_string_lossy().into_owned()).collect();
        names.sort();
        for name in names.iter().filter(|n| n.ends_with(".json")) {
            check_file(&format!("{dir}/{name}"));
            n += 1;
        }
    }
    assert_eq!(n, 29, "all 29 reference evaluations checked");
}

#[test]
fn combined_over_one_sequence_equals_the_sequence() {
    if !have_reference("combined_over_one_sequence_equals_the_sequence") {
        return;
    }
    let gt = mot::MotReader::footing().read::<mot::MotRow>(&tud("gt.txt")).unwrap();
    let tr = mot::MotReader::footing().read::<mot::MotRow>(&tud("test.txt")).unwrap();
    let r = eval::evaluate("TUD-Campus", &eval::prepare(&gt, &tr, Some(71)).unwrap());
    let c = eval::combine(std::slice::from_ref(&r));
    compare(&Value::Object(c.summary()), &Value::Object(r.summary()), "combined");
}

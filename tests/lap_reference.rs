//! Footing's assignment reproduces `lap.lapjv` (the solver the official trackers call) on
//! tie-heavy matrices, optimum for optimum: golden file from scripts/lap_golden.py (costs as bit patterns).

use footing::track::{lapjv, linear_assignment};

#[test]
fn every_golden_assignment_is_reproduced() {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/golden/lap/cases.json");
    let golden: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap();
    let cases = golden["cases"].as_array().unwrap();
    assert!(cases.len() > 1000);
    let mut wrong = Vec::new();
    for (k, c) in cases.iter().enumerate() {
        let rows = c["rows"].as_u64().unwrap() as usize;
        let cols = c["cols"].as_u64().unwrap() as usize;
        let cost: Vec<f64> = c["cost"].as_array().unwrap().iter().map(|v| f64::from_bits(v.as_u64().unwrap())).collect();
        let want_x: Vec<i64> = c["x"].as_array().unwrap().iter().map(|v| v.as_i64().unwrap()).collect();
        let want_y: Vec<i64> = c["y"].as_array().unwrap().iter().map(|v| v.as_i64().unwrap()).collect();
        let (x, y): (Vec<i64>, Vec<i64>) = match c["limit"].as_f64() {
            Some(limit) => {
                let a = linear_assignment(&cost, rows, cols, limit);
                let mut x = vec![-1; rows];
                let mut y = vec![-1; cols];
                for &(i, j) in &a.matches {
                    x[i] = j as i64;
                    y[j] = i as i64;
                }
                (x, y)
            }
            None => {
                let (x, y) = lapjv(&cost, rows);
                (x.into_iter().map(|v| v as i64).collect(), y.into_iter().map(|v| v as i64).collect())
            }
        };
        if x != want_x || y != want_y {
            wrong.push(format!("case {k} ({rows}x{cols}, limit {}): got {x:?}, lap {want_x:?}", c["limit"]));
        }
    }
    assert!(wrong.is_empty(), "{} of {} cases differ from lap {}:\n{}", wrong.len(), cases.len(), golden["lap"], wrong.join("\n"));
}

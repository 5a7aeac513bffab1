#![no_main]
//! MOT text: parse, import under every benchmark rule (chosen from the columns, MOT15, MOT17),
//! and evaluate the rows against themselves with MOT17's distractor preprocessing. Errors are
//! fine; panics are bugs.

use footing::formats::mot::{self, MotBenchmark};
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let path = std::path::Path::new("fuzz.txt");
    let Ok(rows) = mot::MotReader::footing().parse::<mot::MotRow>(data, path) else { return };
    for rule in [None, Some(MotBenchmark::Mot15), Some(MotBenchmark::Mot17)] {
        if let Ok(imp) = mot::import_rows(&rows, footing::model::Target::Body, "s", None, path, rule) {
            footing::edit::invariants::check_sequence(&imp.sequence).expect("imports are valid");
        }
    }
    if rows.iter().all(|r| r.frame <= 5000) {
        if let Ok(d) = footing::eval::prepare_with(&rows, &rows, None, Some(MotBenchmark::Mot17)) {
            let _ = footing::eval::evaluate("s", &d);
        }
    }
});

#![no_main]
//! MOT text: parse, then import as ground truth. Errors are fine; panics are bugs.

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let path = std::path::Path::new("fuzz.txt");
    if let Ok(rows) = footing::formats::mot::parse(&String::from_utf8_lossy(data), path) {
        let _ = footing::formats::mot::import_rows(&rows, footing::model::Target::Body, "s", None, path, None);
    }
});

#![no_main]
//! A CVAT XML and its `.footing-extras.json` sidecar (the input split at the first 0xFF byte):
//! parse both, apply the sidecar, and check the model's invariants. Errors are fine; panics are bugs.

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let cut = data.iter().position(|&b| b == 0xFF).unwrap_or(data.len());
    let (xml, json) = (&data[..cut], data.get(cut + 1..).unwrap_or(&[]));
    let path = std::path::Path::new("fuzz.xml");
    let (Ok(mut seq), Ok(extras)) = (footing::formats::cvat_parse(xml, path), footing::formats::Extras::from_bytes(json, path)) else { return };
    if extras.apply(&mut seq, path).is_ok() {
        let _ = footing::edit::invariants::check_sequence(&seq);
    }
});

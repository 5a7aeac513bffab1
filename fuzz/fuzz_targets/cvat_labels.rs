#![no_main]
//! CVAT XML with a label mapping: the first line holds `NAME=body|face|skip` pairs separated by
//! `,`, the rest is the file. Every sequence read must hold the model's invariants.

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let nl = data.iter().position(|&b| b == b'\n').unwrap_or(0);
    let head = String::from_utf8_lossy(&data[..nl]);
    let args: Vec<String> = head.split(',').filter(|s| !s.is_empty()).map(str::to_string).collect();
    let Ok(labels) = footing::formats::LabelMap::from_args(&args) else { return };
    if let Ok(seqs) = footing::formats::cvat_parse_with(&data[nl..], std::path::Path::new("fuzz.xml"), &labels) {
        for s in &seqs {
            footing::edit::invariants::check_sequence(s).expect("the reader builds valid sequences");
        }
    }
});

#![no_main]
//! CVAT XML (video and images 1.1). Errors are fine; panics are bugs.

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let _ = footing::formats::cvat_parse(data, std::path::Path::new("fuzz.xml"));
});

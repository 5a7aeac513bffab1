#![no_main]
//! Project files. Errors are fine; panics are bugs.

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let _ = footing::project::from_json(data, std::path::Path::new("fuzz.footing.json"));
});

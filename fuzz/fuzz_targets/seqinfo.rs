#![no_main]
//! seqinfo.ini: parse, then write back and parse again (the writer keeps every value on one
//! line). Errors are fine; panics are bugs.

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let path = std::path::Path::new("seqinfo.ini");
    if let Ok(info) = footing::formats::seqinfo::SeqInfo::parse(&String::from_utf8_lossy(data), path) {
        let again = footing::formats::seqinfo::SeqInfo::parse(&info.to_ini(), path).expect("what Footing writes it reads");
        assert_eq!(again.length, info.length);
    }
});

//! The readers never panic: random bytes and random mutations of valid files (MOT, CVAT XML,
//! project JSON) give an error or a value, never a crash.

use std::path::Path;

use proptest::prelude::*;

fn valid_inputs() -> Vec<(&'static str, Vec<u8>)> {
    let ds = footing::generate::dataset(&footing::generate::Spec { frames: 40, persons: 2, ..Default::default() });
    let seq = &ds.sequences[0];
    let dir = tempfile::tempdir().unwrap();
    let xml = dir.path().join("a.xml");
    footing::formats::export(&ds, footing::formats::ExportFormat::CvatVideo, &xml, "x").unwrap();
    let img = dir.path().join("b.xml");
    footing::formats::export(&ds, footing::formats::ExportFormat::CvatImages, &img, "x").unwrap();
    vec![
        ("mot", footing::formats::mot::gt_text(seq, footing::model::Target::Body).into_bytes()),
        ("xml", std::fs::read(&xml).unwrap()),
        ("xml", std::fs::read(&img).unwrap()),
        ("json", footing::project::to_json(&ds)),
    ]
}

fn feed(kind: &str, bytes: &[u8]) {
    let p = Path::new("fuzz.input");
    match kind {
        "mot" => {
            let _ = footing::formats::mot::MotReader::footing()
                .parse::<footing::formats::mot::MotRow>(bytes, p)
                .map(|rows| footing::formats::mot::import_rows(&rows, footing::model::Target::Body, "s", None, p, None).ok());
        }
        "xml" => {
            let _ = footing::formats::cvat_parse(bytes, p);
        }
        _ => {
            let _ = footing::project::from_json(bytes, p);
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 300, ..ProptestConfig::default() })]

    #[test]
    fn random_bytes_never_panic(bytes in proptest::collection::vec(any::<u8>(), 0..400), kind in 0usize..3) {
        feed(["mot", "xml", "json"][kind], &bytes);
    }

    #[test]
    fn mutated_valid_files_never_panic(which in 0usize..4, edits in proptest::collection::vec((any::<prop::sample::Index>(), any::<u8>(), 0u8..3), 1..12)) {
        let inputs = valid_inputs();
        let (kind, mut bytes) = inputs[which].clone();
        for (at, byte, op) in edits {
            if bytes.is_empty() { break; }
            let i = at.index(bytes.len());
            match op {
                0 => bytes[i] = byte,
                1 => { bytes.remove(i); }
                _ => bytes.truncate(i),
            }
        }
        feed(kind, &bytes);
    }
}

//! The committed sample scene is exactly what `footing synth` makes, and it plays its events.

use std::path::Path;

fn same_bytes(a: &Path, b: &Path) {
    let (x, y) = (std::fs::read(a).unwrap(), std::fs::read(b).unwrap());
    assert!(x == y, "{} differs from a fresh render {}", a.display(), b.display());
}

#[test]
fn sample_data_regenerates_byte_identically() {
    // Other ffmpeg builds (Debian's on PATH) encode other bytes: this test uses the pinned one.
    let pinned = footing::setup::pinned_ffmpeg().expect("fetching the pinned ffmpeg (footing setup)");
    let committed = Path::new(env!("CARGO_MANIFEST_DIR")).join("sample_data");
    let dir = tempfile::tempdir().unwrap();
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_footing"))
        .args(["synth", "-o", dir.path().to_str().unwrap(), "--seed", "1", "--frames", "500", "--video", "--quiet"])
        .env("FOOTING_FFMPEG", &pinned)
        .output()
        .unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    for rel in [
        "sample.footing.json",
        "sample.mp4",
        "mot/sample-body/sample/gt/gt.txt",
        "mot/sample-face/sample/gt/gt.txt",
        "cvat/sample.xml",
        "cvat/sample.footing-extras.json",
    ] {
        same_bytes(&committed.join(rel), &dir.path().join(rel));
    }
}

#[test]
fn the_sample_holds_every_failure_event_and_validates_clean() {
    let ds = footing::project::load(&Path::new(env!("CARGO_MANIFEST_DIR")).join("sample_data/sample.footing.json")).unwrap();
    let seq = &ds.sequences[0];
    assert_eq!((seq.width, seq.height, seq.frame_count, seq.fps), (640, 480, 500, 25.0));
    for cat in footing::model::TagCategory::PRESETS {
        assert!(seq.tags.iter().any(|t| t.category == cat), "no {cat} tag");
    }
    let long = seq.tags.iter().filter(|t| t.category == footing::model::TagCategory::ProlongedOcclusion).all(|t| t.last_frame - t.first_frame + 1 > 30);
    assert!(long, "prolonged occlusions last more than 30 frames");
    assert!(footing::qa::check_sequence(seq).is_empty(), "{:?}", footing::qa::check_sequence(seq));
    if footing::media::find_ffmpeg().is_none() {
        footing::setup::ensure_ffmpeg(false).expect("fetching the pinned ffmpeg (footing setup)");
    }
    let v = footing::media::open(&Path::new(env!("CARGO_MANIFEST_DIR")).join("sample_data/sample.mp4")).unwrap();
    assert_eq!(v.len(), 500);
}

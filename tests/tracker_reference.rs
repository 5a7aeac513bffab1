//! Our ByteTrack and BoT-SORT against the official code's output on the shared TUD-Campus
//! references: the same boxes (1e-6 px), the same ids, the same order.

use crate::common;

use footing::formats::mot;
use footing::track::{self, EmptyFrames, TrackerConfig};

fn tud(rel: &str) -> std::path::PathBuf {
    common::reference::tud_with(rel, "tracker_reference").expect("checked by have_reference()")
}

fn have_reference(test: &str) -> bool {
    common::reference::tud_with("", test).is_some()
}

fn check(cfg: &TrackerConfig, input: &str, force_score_one: bool, features: bool, expected: &str) {
    let mut rows = mot::MotReader::footing().read::<mot::MotRow>(&tud(input)).unwrap();
    if force_score_one {
        for r in &mut rows {
            r.conf = 1.0;
        }
    }
    let frames = track::group_by_frame(&rows, features);
    let ours = track::run(cfg, &frames, EmptyFrames::Update);
    let official = mot::MotReader::footing().read::<mot::MotRow>(&tud(expected)).unwrap();
    assert_eq!(ours.len(), official.len(), "{expected}: number of output rows");
    for (o, r) in ours.iter().zip(&official) {
        assert_eq!((o.0, o.1), (r.frame, r.id), "{expected} line {}: frame and id", r.line);
        for (a, b) in [(o.2.x, r.bbox.x), (o.2.y, r.bbox.y), (o.2.w, r.bbox.w), (o.2.h, r.bbox.h)] {
            assert!((a - b).abs() <= 1e-6, "{expected} line {}: {a} vs {b}", r.line);
        }
        assert!((o.3 - r.conf).abs() <= 1e-12, "{expected} line {}: score", r.line);
    }
}

fn botfacesort(buffer: u32, proximity: f64) -> TrackerConfig {
    TrackerConfig { buffer, proximity_thresh: proximity, ..TrackerConfig::botfacesort() }
}

fn bytetrack(buffer: u32) -> TrackerConfig {
    TrackerConfig { buffer, frame_rate: 25.0, ..TrackerConfig::bytetrack() }
}

fn botsort(buffer: u32, reid: bool, proximity: f64) -> TrackerConfig {
    TrackerConfig {
        buffer,
        frame_rate: 25.0,
        high_thresh: 0.5,
        low_thresh: 0.1,
        new_track_thresh: 0.6,
        match_thresh: 0.8,
        reid,
        proximity_thresh: proximity,
        appearance_thresh: 0.25,
        ..TrackerConfig::botsort()
    }
}

#[test]
fn bytetrack_matches_the_official_code() {
    if !have_reference("bytetrack_matches_the_official_code") {
        return;
    }
    for buf in [30, 120, 2500] {
        let cfg = bytetrack(buf);
        check(&cfg, "gt.txt", true, false, &format!("official/bt_TUD-Campus_gtdets_buf{buf}.txt"));
        check(&cfg, "dets_jitter.txt", false, false, &format!("official/bt_TUD-Campus_jitter_buf{buf}.txt"));
        check(&cfg, "dets_gaps.txt", false, false, &format!("official/bt_TUD-Campus_gaps_buf{buf}.txt"));
    }
}

#[test]
fn botsort_without_reid_matches_the_official_code() {
    if !have_reference("botsort_without_reid_matches_the_official_code") {
        return;
    }
    check(&botsort(30, false, 0.5), "dets_jitter.txt", false, false, "official/bs_TUD-Campus_jitter_noreid.txt");
    for variant in ["gaps", "jitter"] {
        for buf in [30, 120, 2500] {
            let input = format!("emb/TUD-Campus_{variant}_emb32.txt");
            check(&botsort(buf, false, 0.5), &input, false, true, &format!("emb/bs_TUD-Campus_{variant}_noreid_buf{buf}.txt"));
        }
    }
}

#[test]
fn botsort_with_reid_matches_the_official_code_gated_and_ungated() {
    if !have_reference("botsort_with_reid_matches_the_official_code_gated_and_ungated") {
        return;
    }
    for variant in ["gaps", "jitter"] {
        for buf in [30, 120, 2500] {
            let input = format!("emb/TUD-Campus_{variant}_emb32.txt");
            check(&botsort(buf, true, 0.5), &input, false, true, &format!("emb/bs_TUD-Campus_{variant}_reid_gated_buf{buf}.txt"));
            check(&botsort(buf, true, 1.0), &input, false, true, &format!("emb/bs_TUD-Campus_{variant}_reid_ungated_buf{buf}.txt"));
        }
    }
}

#[test]
fn botfacesort_matches_the_official_code_gated_and_ungated() {
    if !have_reference("botfacesort_matches_the_official_code_gated_and_ungated") {
        return;
    }
    for variant in ["gaps", "jitter"] {
        for buf in [30, 120, 2500] {
            let input = format!("emb/TUD-Campus_{variant}_emb32.txt");
            for (gate, prox) in [("gated", 0.35), ("ungated", 1.0)] {
                check(&botfacesort(buf, prox), &input, false, true, &format!("botfacesort/bfs_TUD-Campus_{variant}_{gate}_buf{buf}.txt"));
            }
        }
    }
}

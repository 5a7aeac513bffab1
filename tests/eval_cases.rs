//! Hand-made cases for the ID-switch events, the tracker's buffer and empty-frame policy, and
//! the experiment grid.

use footing::eval;
use footing::formats::mot::MotRow;
use footing::model::BBox;
use footing::track::{self, Detection, EmptyFrames, FrameDetections, TrackerConfig};

fn row(frame: u32, id: i64, x: f64) -> MotRow {
    MotRow { frame, id, bbox: BBox::new(x, 0.0, 50.0, 100.0), conf: 1.0, tail: Default::default(), line: 0 }
}

fn events(gt: &[MotRow], tr: &[MotRow]) -> Vec<(u32, i64, i64, i64, bool)> {
    let r = eval::evaluate("s", &eval::prepare(gt, tr, None).unwrap());
    assert_eq!(r.idsw_events.len() as i64, r.clear.idsw, "one event per IDSW");
    r.idsw_events.iter().map(|e| (e.frame, e.person, e.from, e.to, e.takeover)).collect()
}

#[test]
fn a_plain_switch_is_one_event() {
    let gt: Vec<MotRow> = (1..=6).map(|f| row(f, 1, 0.0)).collect();
    let tr: Vec<MotRow> = (1..=6).map(|f| row(f, if f <= 3 { 10 } else { 11 }, 0.0)).collect();
    assert_eq!(events(&gt, &tr), vec![(4, 1, 10, 11, false)]);
}

#[test]
fn crossing_people_give_two_takeovers() {
    // Persons 1 (left) and 2 (right); from frame 4 the tracker's ids are exchanged.
    let mut gt = Vec::new();
    let mut tr = Vec::new();
    for f in 1..=6 {
        gt.push(row(f, 1, 0.0));
        gt.push(row(f, 2, 300.0));
        let (a, b) = if f < 4 { (10, 20) } else { (20, 10) };
        tr.push(row(f, a, 0.0));
        tr.push(row(f, b, 300.0));
    }
    assert_eq!(events(&gt, &tr), vec![(4, 1, 10, 20, true), (4, 2, 20, 10, true)]);
}

#[test]
fn reacquired_after_a_gap_with_a_new_id_is_a_switch_and_with_the_old_id_is_not() {
    let gt: Vec<MotRow> = (1..=10).map(|f| row(f, 1, 0.0)).collect();
    let gap_new: Vec<MotRow> = (1..=10).filter(|f| !(4..=7).contains(f)).map(|f| row(f, if f < 4 { 5 } else { 6 }, 0.0)).collect();
    assert_eq!(events(&gt, &gap_new), vec![(8, 1, 5, 6, false)]);
    let gap_same: Vec<MotRow> = (1..=10).filter(|f| !(4..=7).contains(f)).map(|f| row(f, 5, 0.0)).collect();
    assert!(events(&gt, &gap_same).is_empty());
}

#[test]
fn boxes_below_half_iou_are_not_matched_so_no_switch() {
    let gt: Vec<MotRow> = (1..=4).map(|f| row(f, 1, 0.0)).collect();
    let tr: Vec<MotRow> = (1..=4).map(|f| row(f, if f <= 2 { 3 } else { 4 }, if f <= 2 { 0.0 } else { 40.0 })).collect();
    assert!(events(&gt, &tr).is_empty());
}

/// One person detected on frames 1..=10 and again from `back` on, in a sequence of `back + 5` frames.
fn gap_frames(back: u32) -> Vec<FrameDetections> {
    (1..=back + 5)
        .map(|frame| FrameDetections {
            frame,
            detections: if frame <= 10 || frame >= back { vec![Detection { tlwh: [100.0, 100.0, 50.0, 100.0], score: 0.9, feature: None }] } else { vec![] },
            shot_change: false,
        })
        .collect()
}

fn ids(cfg: &TrackerConfig, frames: &[FrameDetections], empty: EmptyFrames) -> Vec<i64> {
    let mut v: Vec<i64> = track::run(cfg, frames, empty).into_iter().map(|r| r.1).collect();
    v.dedup();
    v
}

#[test]
fn the_buffer_counts_frames_at_the_frame_rate() {
    // frame_rate 25, buffer 30 → a lost track survives int(25/30·30) = 25 frames; it is removed
    // when frame − last_seen > 25, and (as in the official code) still re-found for one frame after.
    let cfg = TrackerConfig { buffer: 30, frame_rate: 25.0, ..TrackerConfig::bytetrack() };
    assert_eq!(cfg.max_time_lost(), 25);
    assert_eq!(ids(&cfg, &gap_frames(36), EmptyFrames::Update), vec![1]);
    assert_eq!(ids(&cfg, &gap_frames(37), EmptyFrames::Update), vec![1], "one-frame zombie re-found");
    assert_eq!(ids(&cfg, &gap_frames(38), EmptyFrames::Update), vec![1, 2]);
    let at30 = TrackerConfig { frame_rate: 30.0, ..cfg.clone() };
    assert_eq!(ids(&at30, &gap_frames(42), EmptyFrames::Update), vec![1], "30 fps keeps it 30 frames");
    // Skipping empty frames freezes the tracker's clock: the person keeps the id after any gap.
    assert_eq!(ids(&cfg, &gap_frames(500), EmptyFrames::Skip), vec![1]);
    assert_eq!(ids(&cfg, &gap_frames(500), EmptyFrames::Update), vec![1, 2]);
}

#[test]
fn the_grid_names_its_cells_as_the_study_does() {
    let mut ds = footing::generate::dataset(&footing::generate::Spec { frames: 300, persons: 3, ..Default::default() });
    let names: Vec<String> = footing::grid::cells(&ds).iter().map(|c| c.name()).collect();
    assert_eq!(names.len(), 12);
    assert!(names.contains(&"B-GT-BT-30".to_string()) && names.contains(&"F-GT-BS-2500".to_string()), "{names:?}");
    // The study's F-*-BS-* cells are BoT-FaceSORT, B-*-BS-* BoT-SORT.
    for c in footing::grid::cells(&ds) {
        let kind = c.tracker.kind;
        if c.name().contains("-BS-") {
            let want = if c.target == footing::model::Target::Face { footing::track::TrackerKind::BotFaceSort } else { footing::track::TrackerKind::BotSort };
            assert_eq!(kind, want, "{}", c.name());
        }
    }
    // With proposals (with appearance vectors) the grid adds the detector cells with ReID, named
    // after the detector that made them (the generated persons' detector keyframes: YOLOX).
    let seq = &mut ds.sequences[0];
    let rows = footing::grid::gt_rows(seq, footing::model::Target::Body);
    seq.proposals = rows
        .iter()
        .map(|r| footing::model::Proposal {
            target: footing::model::Target::Body,
            frame: r.frame - 1,
            bbox: r.bbox,
            score: 0.9,
            feature: Some(vec![r.id as f32, 1.0]),
        })
        .collect();
    let names: Vec<String> = footing::grid::cells(&ds).iter().map(|c| c.name()).collect();
    assert_eq!(names.len(), 18);
    assert!(names.contains(&"B-YX-BSR-120".to_string()), "{names:?}");
    let results = footing::grid::run(&ds, std::path::Path::new("."), |_, _| {});
    let oracle = results.iter().find(|g| g.cell.name() == "B-YX-BSR-2500").unwrap();
    assert!(oracle.combined.summary()["DetA"].as_f64().unwrap() > 0.99, "proposals equal to the GT are all detected");
}

//! Format round trips on generated datasets: project, CVAT video (lossless), CVAT images, MOT.

use crate::common;

use footing::formats::{self, ExportFormat, InputKind};
use footing::model::Target;
use footing::project;

#[test]
fn project_file_round_trip_is_exact_and_keeps_a_backup() {
    let ds = common::generated(400, 6, 7);
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("g.footing.json");
    project::save(&ds, &path).unwrap();
    assert_eq!(project::load(&path).unwrap(), ds);
    let mut changed = ds.clone();
    changed.sequences[0].meta.notes = "second save".into();
    project::save(&changed, &path).unwrap();
    assert_eq!(project::load(&path).unwrap(), changed);
    assert_eq!(project::load(&project::backup_path(&path)).unwrap(), ds, "the previous file is kept as .bak");
}

#[test]
fn cvat_video_round_trip_is_lossless() {
    let ds = common::generated(300, 5, 11);
    let dir = tempfile::tempdir().unwrap();
    let summary = formats::export(&ds, ExportFormat::CvatVideo, dir.path(), "x").unwrap();
    assert_eq!(summary.files.len(), 2);
    for (seq, file) in ds.sequences.iter().zip(&summary.files) {
        let back = formats::import(file, Target::Body).unwrap();
        assert_eq!(back.kind, InputKind::CvatVideo);
        common::assert_same_sequence(seq, &back.dataset.sequences[0], 1e-6);
    }
}

#[test]
fn cvat_video_without_sidecar_keeps_identities_and_boxes() {
    let ds = common::generated(200, 4, 3);
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("one.xml");
    let mut one = ds.clone();
    one.sequences.truncate(1);
    formats::export(&one, ExportFormat::CvatVideo, &file, "x").unwrap();
    std::fs::remove_file(formats::Extras::path_for(&file)).unwrap();
    let back = formats::import(&file, Target::Body).unwrap().dataset;
    let (a, b) = (&one.sequences[0], &back.sequences[0]);
    assert_eq!(a.persons.len(), b.persons.len());
    for (pa, pb) in a.persons.iter().zip(&b.persons) {
        assert_eq!(pa.id, pb.id, "person_id attribute survives");
        for t in Target::ALL {
            let boxes = |p: &footing::model::Person| p.track(t).map(|tr| tr.boxes().map(|b| (b.frame, b.occluded)).collect::<Vec<_>>());
            assert_eq!(boxes(pa), boxes(pb), "P{} {t}", pa.id);
        }
    }
}

#[test]
fn cvat_images_round_trip_keeps_every_visible_box() {
    let ds = common::generated(150, 4, 5);
    let dir = tempfile::tempdir().unwrap();
    let summary = formats::export(&ds, ExportFormat::CvatImages, dir.path(), "x").unwrap();
    let back = formats::import(&summary.files[0], Target::Body).unwrap();
    assert_eq!(back.kind, InputKind::CvatImages);
    let (a, b) = (&ds.sequences[0], &back.dataset.sequences[0]);
    assert_eq!(a.box_count(), b.box_count());
    assert_eq!(a.tags, b.tags);
    for pa in &a.persons {
        let pb = b.person(pa.id).expect("same ids");
        for t in Target::ALL {
            let (Some(ta), Some(tb)) = (pa.track(t), pb.track(t)) else {
                assert!(pa.track(t).is_none_or(|x| x.present_frames() == 0));
                continue;
            };
            let (va, vb): (Vec<_>, Vec<_>) = (ta.boxes().collect(), tb.boxes().collect());
            assert_eq!(va.len(), vb.len());
            for (x, y) in va.iter().zip(&vb) {
                assert_eq!((x.frame, x.occluded), (y.frame, y.occluded));
                assert!((x.bbox.x - y.bbox.x).abs() <= 0.005 + 1e-9 && (x.bbox.w - y.bbox.w).abs() <= 0.01 + 1e-9);
            }
        }
    }
}

#[test]
fn mot_round_trip_keeps_every_visible_box_to_a_hundredth() {
    let ds = common::generated(250, 5, 9);
    let dir = tempfile::tempdir().unwrap();
    formats::export(&ds, ExportFormat::Mot, dir.path(), "bench").unwrap();
    assert!(dir.path().join("seqmaps/bench-body.txt").exists());
    assert!(dir.path().join("bench-face/gen-01/gt/gt.txt").exists());
    let back = formats::import(dir.path(), Target::Body).unwrap();
    assert_eq!(back.kind, InputKind::TrackEvalGt);
    assert_eq!(back.dataset.sequences.len(), 2);
    for a in &ds.sequences {
        let b = &back.dataset.sequences[back.dataset.sequence_index(&a.name).unwrap()];
        assert_eq!((a.width, a.height, a.frame_count), (b.width, b.height, b.frame_count));
        assert_eq!(a.box_count(), b.box_count());
        for pa in &a.persons {
            for t in Target::ALL {
                let Some(ta) = pa.track(t) else { continue };
                let tb = b.person(pa.id).and_then(|p| p.track(t)).expect("same id and target");
                for x in ta.boxes() {
                    let y = tb.box_at(x.frame).expect("present in the same frames");
                    if x.bbox.fraction_inside(&a.image_rect()) > 0.01 {
                        assert_eq!(x.occluded, y.occluded, "P{} {t} frame {}: occlusion via visibility", pa.id, x.frame);
                    }
                    for (u, v) in [(x.bbox.x, y.bbox.x), (x.bbox.y, y.bbox.y), (x.bbox.w, y.bbox.w), (x.bbox.h, y.bbox.h)] {
                        assert!((u - v).abs() <= 0.005 + 1e-9, "P{} {t} frame {}: {u} vs {v}", pa.id, x.frame);
                    }
                }
            }
        }
    }
}

#[test]
fn export_never_leaves_partial_files_on_a_bad_target() {
    let ds = common::generated(50, 2, 1);
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("two.xml");
    let err = formats::export(&ds, ExportFormat::CvatVideo, &out, "x").unwrap_err();
    assert!(err.to_string().contains("needs an output folder"), "{err}");
    assert!(!out.exists());
}

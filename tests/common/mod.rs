#![allow(dead_code)]
//! Helpers shared by the integration tests.

pub mod reference;

use footing::model::{Dataset, Sequence, Target};

/// Assert two datasets hold the same annotations, boxes within `tol` pixels.
pub fn assert_same(a: &Dataset, b: &Dataset, tol: f64) {
    assert_eq!(a.sequences.len(), b.sequences.len(), "sequence count");
    for (sa, sb) in a.sequences.iter().zip(&b.sequences) {
        assert_same_sequence(sa, sb, tol);
    }
}

pub fn assert_same_sequence(sa: &Sequence, sb: &Sequence, tol: f64) {
    assert_eq!(sa.name, sb.name);
    assert_eq!((sa.width, sa.height, sa.frame_count), (sb.width, sb.height, sb.frame_count));
    assert_eq!(sa.meta, sb.meta);
    assert_eq!(sa.tags, sb.tags);
    let ids = |s: &Sequence| s.persons.iter().map(|p| p.id).collect::<Vec<_>>();
    assert_eq!(ids(sa), ids(sb), "person ids of {}", sa.name);
    for (pa, pb) in sa.persons.iter().zip(&sb.persons) {
        assert_eq!((pa.role, &pa.name, pa.consent), (pb.role, &pb.name, pb.consent), "P{}", pa.id);
        for t in Target::ALL {
            let (ka, kb) = (pa.track(t).map(|t| &t.keyframes), pb.track(t).map(|t| &t.keyframes));
            assert_eq!(ka.map(Vec::len), kb.map(Vec::len), "P{} {t} keyframe count", pa.id);
            for (x, y) in ka.into_iter().flatten().zip(kb.into_iter().flatten()) {
                assert_eq!((x.frame, x.occluded, x.outside, &x.source), (y.frame, y.occluded, y.outside, &y.source), "P{} {t}", pa.id);
                for (u, v) in [(x.bbox.x, y.bbox.x), (x.bbox.y, y.bbox.y), (x.bbox.w, y.bbox.w), (x.bbox.h, y.bbox.h)] {
                    assert!((u - v).abs() <= tol, "P{} {t} frame {}: {u} vs {v}", pa.id, x.frame);
                }
            }
        }
    }
}

pub fn generated(frames: u32, persons: u32, seed: u64) -> Dataset {
    let mut ds = footing::generate::dataset(&footing::generate::Spec { frames, persons, seed, sequences: 2, ..Default::default() });
    // Every other person agreed to publish their face: round trips must carry the field.
    for p in ds.sequences.iter_mut().flat_map(|s| s.persons.iter_mut()).filter(|p| p.id % 2 == 1) {
        p.consent = footing::model::Consent::PublishFace;
    }
    ds
}

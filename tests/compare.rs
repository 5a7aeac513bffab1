//! `footing compare`: two annotations of one sequence. The sample against itself agrees
//! perfectly; a copy changed by one edit each (an identity swap, a shifted box, a removed tag)
//! shows exactly that change and nothing else.

use footing::compare::{Comparison, compare};
use footing::edit::{Command, History};
use footing::model::{BBox, Dataset, Keyframe, Target};

fn sample() -> Dataset {
    footing::project::load(&std::path::PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("sample_data/sample.footing.json")).unwrap()
}

fn edited(cmds: impl IntoIterator<Item = Command>) -> Dataset {
    let mut ds = sample();
    let mut h = History::new();
    for c in cmds {
        h.apply(&mut ds, c).unwrap();
    }
    ds
}

fn target(c: &Comparison, t: Target) -> &footing::compare::TargetAgreement {
    c.sequences[0].targets.iter().find(|x| x.target == t).unwrap()
}

#[test]
fn the_sample_agrees_with_itself_perfectly() {
    let c = compare(&sample(), &sample()).unwrap();
    assert_eq!(c.sequences.len(), 1);
    for t in &c.sequences[0].targets {
        assert_eq!((t.hota, t.det_a, t.ass_a, t.idf1, t.mota, t.idsw), (1.0, 1.0, 1.0, 1.0, 1.0, 0), "{:?}", t.target);
        assert_eq!((t.iou.matched, t.iou.min), (t.boxes_a, 1.0));
        assert!(t.only_a.is_empty() && t.only_b.is_empty() && t.disagreements.is_empty());
    }
    assert_eq!(c.sequences[0].targets.len(), 2, "bodies and faces");
    assert!(c.sequences[0].tags.len() >= 6);
    assert!(c.sequences[0].tags.iter().all(|g| g.kappa == 1.0 && g.span_f1 == 1.0 && g.spans_matched == g.spans_a));
}

#[test]
fn one_identity_swap_is_one_disagreement_at_its_frame() {
    // P1 and P4 have bodies at frame 150 (0-based): from there on their body tracks are exchanged.
    let ds = sample();
    assert!([1, 4].iter().all(|&id| ds.sequences[0].person(id).unwrap().box_at(Target::Body, 150).is_some()));
    let b = edited([Command::SwapFrom { seq: 0, a: 1, b: 4, frame: 150, target: Some(Target::Body) }]);
    let c = compare(&ds, &b).unwrap();
    let body = target(&c, Target::Body);
    assert_eq!(body.disagreements.len(), 1, "{:?}", body.disagreements);
    let d = &body.disagreements[0];
    assert_eq!((d.frame, d.kind), (151, "swap"));
    let mut who: Vec<(i64, i64, i64)> = d.a_persons.iter().zip(&d.b_before).zip(&d.b_after).map(|((p, x), y)| (*p, *x, *y)).collect();
    who.sort();
    assert_eq!(who, vec![(1, 1, 4), (4, 4, 1)]);
    assert!(d.until.iter().all(|u| *u > d.frame), "{:?}", d.until);
    assert!(body.only_a.is_empty() && body.only_b.is_empty(), "every box still has its twin");
    assert_eq!(body.iou.min, 1.0);
    assert!(body.idf1 < 1.0 && body.ass_a < 1.0 && body.det_a == 1.0);
    assert!(target(&c, Target::Face).disagreements.is_empty(), "faces untouched");
}

#[test]
fn one_shifted_box_is_one_box_on_each_side() {
    let ds = sample();
    let p1 = ds.sequences[0].person(1).unwrap();
    let at = |f: u32| p1.box_at(Target::Body, f).unwrap().bbox;
    // Frames 99 and 101 pinned as keyframes where they are, so only frame 100 moves.
    let pin = |f: u32| Command::SetKeyframe { seq: 0, person: 1, target: Target::Body, keyframe: Keyframe::new(f, at(f)) };
    let b100 = at(100);
    let moved = BBox::new(b100.x + 0.6 * b100.w, b100.y, b100.w, b100.h);
    let b = edited([pin(99), pin(101), Command::SetKeyframe { seq: 0, person: 1, target: Target::Body, keyframe: Keyframe::new(100, moved) }]);
    let c = compare(&ds, &b).unwrap();
    let body = target(&c, Target::Body);
    let one = |v: &Vec<footing::compare::OneSided>| v.iter().map(|o| (o.person, o.boxes, o.first_frame)).collect::<Vec<_>>();
    assert_eq!(one(&body.only_a), vec![(1, 1, 101)]);
    assert_eq!(one(&body.only_b), vec![(1, 1, 101)]);
    assert!(body.disagreements.is_empty());
    assert_eq!(body.iou.matched, body.boxes_a - 1);
}

#[test]
fn one_removed_tag_lowers_its_categorys_agreement_only() {
    let ds = sample();
    let tag = ds.sequences[0].tags.iter().find(|t| t.category == footing::model::TagCategory::UTurn).unwrap().clone();
    let b = edited([Command::RemoveTag { seq: 0, id: tag.id }]);
    let c = compare(&ds, &b).unwrap();
    for g in &c.sequences[0].tags {
        if g.category == "U-Turn" {
            assert_eq!((g.spans_a, g.spans_b, g.spans_matched, g.frames_b), (1, 0, 0, 0));
            assert_eq!(g.frames_a, tag.last_frame - tag.first_frame + 1);
            assert_eq!(g.span_f1, 0.0);
            assert!(g.kappa <= 0.0, "{}", g.kappa);
        } else {
            assert_eq!((g.kappa, g.span_f1), (1.0, 1.0), "{}", g.category);
        }
    }
    assert!(c.sequences[0].targets.iter().all(|t| t.hota == 1.0), "boxes untouched");
}

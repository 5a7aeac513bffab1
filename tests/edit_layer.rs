//! The edit layer: identity tools keep every box, refusals change nothing, and any sequence of
//! commands undoes back to the exact start.

use footing::edit::{Command, History};
use footing::generate::Rng;
use footing::model::{BBox, Consent, Dataset, Keyframe, Person, Sequence, Tag, TagCategory, TagTarget, Target, Track};
use proptest::prelude::*;

fn kf(frame: u32, x: f64) -> Keyframe {
    Keyframe::new(frame, BBox::new(x, 10.0, 20.0, 40.0))
}

/// Two persons walking across 100 frames, body and face.
fn two_people() -> Dataset {
    let mut seq = Sequence::new("s", 640, 480, 100, 25.0);
    for (id, x0) in [(1, 0.0), (2, 300.0)] {
        let mut p = Person::new(id);
        p.body = Some(Track::new(vec![kf(0, x0), kf(99, x0 + 99.0)]));
        p.face = Some(Track::new(vec![kf(0, x0 + 5.0), kf(99, x0 + 104.0)]));
        seq.persons.push(p);
    }
    Dataset { name: "t".into(), sequences: vec![seq] }
}

fn x_at(ds: &Dataset, id: u32, t: Target, f: u32) -> Option<f64> {
    ds.sequences[0].person(id)?.box_at(t, f).map(|b| b.bbox.x)
}

#[test]
fn reassign_from_a_frame_moves_body_and_face_tails() {
    let mut ds = two_people();
    let before = ds.clone();
    let mut h = History::new();
    h.apply(&mut ds, Command::ReassignFrom { seq: 0, from: 1, to: 7, frame: 40, target: None }).unwrap();
    for t in Target::ALL {
        assert_eq!(x_at(&ds, 1, t, 39), x_at(&before, 1, t, 39));
        assert_eq!(x_at(&ds, 1, t, 40), None, "{t}: P1 ends at 39");
        assert_eq!(x_at(&ds, 7, t, 40), x_at(&before, 1, t, 40), "{t}: P7 starts at 40 with the same box");
        assert_eq!(x_at(&ds, 7, t, 99), x_at(&before, 1, t, 99));
    }
    h.undo(&mut ds).unwrap();
    assert_eq!(ds, before);
    h.redo(&mut ds).unwrap();
    assert!(ds.sequences[0].person(7).is_some());
}

#[test]
fn swap_exchanges_the_tails_only() {
    let mut ds = two_people();
    let before = ds.clone();
    let mut h = History::new();
    h.apply(&mut ds, Command::SwapFrom { seq: 0, a: 1, b: 2, frame: 50, target: Some(Target::Body) }).unwrap();
    assert_eq!(x_at(&ds, 1, Target::Body, 49), x_at(&before, 1, Target::Body, 49));
    assert_eq!(x_at(&ds, 1, Target::Body, 50), x_at(&before, 2, Target::Body, 50));
    assert_eq!(x_at(&ds, 2, Target::Body, 80), x_at(&before, 1, Target::Body, 80));
    assert_eq!(x_at(&ds, 1, Target::Face, 80), x_at(&before, 1, Target::Face, 80), "face untouched");
    h.undo(&mut ds).unwrap();
    assert_eq!(ds, before);
}

#[test]
fn split_then_merge_restores_every_box() {
    let mut ds = two_people();
    let before = ds.clone();
    let mut h = History::new();
    h.apply(&mut ds, Command::Split { seq: 0, person: 2, frame: 30, new_id: 3 }).unwrap();
    assert_eq!(x_at(&ds, 2, Target::Body, 30), None);
    assert!(x_at(&ds, 3, Target::Body, 30).is_some());
    h.apply(&mut ds, Command::Merge { seq: 0, keep: 2, absorb: 3 }).unwrap();
    assert!(ds.sequences[0].person(3).is_none());
    for f in 0..100 {
        for t in Target::ALL {
            let (a, b) = (x_at(&ds, 2, t, f).unwrap(), x_at(&before, 2, t, f).unwrap());
            assert!((a - b).abs() < 1e-9, "frame {f}");
        }
    }
}

/// Consent belongs to an identity: it is one undoable edit, a split-off identity starts without
/// it, and a merge keeps it only when both halves had it (the absorbed boxes may be a stranger's).
#[test]
fn consent_is_an_edit_and_never_spreads_to_other_boxes() {
    let mut ds = two_people();
    let before = ds.clone();
    let mut h = History::new();
    let consent = |ds: &Dataset, id: u32| ds.sequences[0].person(id).map(|p| p.consent);
    h.apply(&mut ds, Command::SetConsent { seq: 0, id: 1, consent: Consent::PublishFace }).unwrap();
    assert_eq!(consent(&ds, 1), Some(Consent::PublishFace));
    assert_eq!(consent(&ds, 2), Some(Consent::None));
    h.undo(&mut ds).unwrap();
    assert_eq!(ds, before);
    h.redo(&mut ds).unwrap();
    h.apply(&mut ds, Command::Split { seq: 0, person: 1, frame: 50, new_id: 3 }).unwrap();
    assert_eq!(consent(&ds, 3), Some(Consent::None), "a split-off identity has not agreed to anything");
    h.apply(&mut ds, Command::ReassignFrom { seq: 0, from: 1, to: 4, frame: 20, target: None }).unwrap();
    assert_eq!(consent(&ds, 4), Some(Consent::None));
    assert_eq!(consent(&ds, 1), Some(Consent::PublishFace));
    h.apply(&mut ds, Command::Merge { seq: 0, keep: 1, absorb: 4 }).unwrap();
    assert_eq!(consent(&ds, 1), Some(Consent::None), "merged with an identity without consent");
    assert!(h.apply(&mut ds, Command::SetConsent { seq: 0, id: 99, consent: Consent::PublishFace }).is_err());
}

#[test]
fn conflicting_identity_edits_are_refused_and_change_nothing() {
    let mut ds = two_people();
    let before = ds.clone();
    let mut h = History::new();
    let err = h.apply(&mut ds, Command::Merge { seq: 0, keep: 1, absorb: 2 }).unwrap_err();
    assert!(err.reason.contains("both have a body box at frame 0"), "{err}");
    let err = h.apply(&mut ds, Command::ReassignFrom { seq: 0, from: 1, to: 2, frame: 10, target: None }).unwrap_err();
    assert!(err.reason.contains("already has boxes"), "{err}");
    let bad = Keyframe::new(5, BBox::new(0.0, 0.0, -3.0, 10.0));
    let err = h.apply(&mut ds, Command::SetKeyframe { seq: 0, person: 1, target: Target::Body, keyframe: bad }).unwrap_err();
    assert!(err.reason.contains("positive size"), "{err}");
    let late = kf(100, 0.0);
    assert!(h.apply(&mut ds, Command::SetKeyframe { seq: 0, person: 1, target: Target::Body, keyframe: late }).is_err());
    assert_eq!(ds, before);
    assert!(!h.can_undo());
}

#[test]
fn delete_range_leaves_the_rest_of_the_track_alone() {
    let mut ds = two_people();
    let before = ds.clone();
    let mut h = History::new();
    h.apply(&mut ds, Command::DeleteTrackRange { seq: 0, person: 1, target: Target::Body, first: 20, last: 29 }).unwrap();
    for f in 0..100 {
        let expect = if (20..=29).contains(&f) { None } else { x_at(&before, 1, Target::Body, f) };
        let got = x_at(&ds, 1, Target::Body, f);
        assert_eq!(got.map(|v| (v * 1e6).round()), expect.map(|v| (v * 1e6).round()), "frame {f}");
    }
}

#[test]
fn a_drag_is_one_undo_step() {
    let mut ds = two_people();
    let before = ds.clone();
    let mut h = History::new();
    h.begin_group("Move box");
    for dx in 1..=20 {
        h.apply(&mut ds, Command::SetKeyframe { seq: 0, person: 1, target: Target::Body, keyframe: kf(10, f64::from(dx)) }).unwrap();
    }
    h.end_group();
    assert_eq!(x_at(&ds, 1, Target::Body, 10), Some(20.0));
    h.undo(&mut ds).unwrap();
    assert_eq!(ds, before);
    assert!(!h.can_undo());
}

/// A random command on the current state: mostly valid, sometimes not (refusals are part of the test).
fn random_command(ds: &Dataset, rng: &mut Rng) -> Command {
    let seq = &ds.sequences[0];
    let n = seq.frame_count;
    let ids: Vec<u32> = seq.persons.iter().map(|p| p.id).collect();
    let pick = |rng: &mut Rng| if ids.is_empty() { 1 } else { ids[rng.below(0, ids.len() as u32) as usize] };
    let target = if rng.chance(0.5) { Target::Body } else { Target::Face };
    let frame = rng.below(0, n);
    match rng.below(0, 13) {
        0..=3 => {
            let mut k = Keyframe::new(frame, BBox::new(rng.range(-50.0, 600.0), rng.range(-50.0, 400.0), rng.range(5.0, 200.0), rng.range(5.0, 300.0)));
            k.occluded = rng.chance(0.2);
            k.outside = rng.chance(0.1);
            Command::SetKeyframe { seq: 0, person: pick(rng), target, keyframe: k }
        }
        4 => Command::RemoveKeyframe { seq: 0, person: pick(rng), target, frame },
        5 => Command::DeleteTrackRange { seq: 0, person: pick(rng), target, first: frame, last: (frame + rng.below(0, 20)).min(n - 1) },
        6 => Command::ReassignFrom { seq: 0, from: pick(rng), to: rng.below(1, 12), frame, target: rng.chance(0.5).then_some(target) },
        7 => Command::SwapFrom { seq: 0, a: pick(rng), b: pick(rng), frame, target: rng.chance(0.5).then_some(target) },
        8 => Command::Merge { seq: 0, keep: pick(rng), absorb: pick(rng) },
        9 => Command::Split { seq: 0, person: pick(rng), frame, new_id: rng.below(1, 14) },
        10 => Command::AddPerson { seq: 0, person: Person::new(rng.below(1, 14)) },
        11 => {
            let first = rng.below(0, n);
            let tag = Tag {
                id: rng.below(1, 6),
                category: TagCategory::UTurn,
                first_frame: first,
                last_frame: (first + 5).min(n - 1),
                persons: vec![pick(rng)],
                target: TagTarget::Both,
                note: String::new(),
            };
            if rng.chance(0.5) { Command::AddTag { seq: 0, tag } } else { Command::RemoveTag { seq: 0, id: tag.id } }
        }
        _ => Command::RemovePerson { seq: 0, id: pick(rng) },
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 4, ..ProptestConfig::default() })]

    #[test]
    fn ten_thousand_random_commands_undo_to_the_exact_start(seed in any::<u64>()) {
        let start = footing::generate::dataset(&footing::generate::Spec { frames: 120, persons: 4, seed, ..Default::default() });
        let mut ds = start.clone();
        let mut h = History::new();
        let mut rng = Rng::new(seed);
        let mut applied = 0;
        for i in 0..10_000 {
            if i % 7 == 0 { h.begin_group("burst"); }
            let cmd = random_command(&ds, &mut rng);
            let snapshot_ok = h.apply(&mut ds, cmd).is_ok();
            applied += usize::from(snapshot_ok);
            if i % 7 == 6 { h.end_group(); }
            for s in &ds.sequences {
                prop_assert!(footing::edit::invariants::check_sequence(s).is_ok(), "invariants hold after every command");
            }
        }
        h.end_group();
        prop_assert!(applied > 2_000, "enough commands landed: {}", applied);
        let end = ds.clone();
        while h.undo(&mut ds).unwrap().is_some() {}
        prop_assert_eq!(&ds, &start);
        while h.redo(&mut ds).unwrap().is_some() {}
        prop_assert_eq!(&ds, &end);
    }
}

//! Suggested failure tags: on the synthetic scene, whose events are scripted (so the truth is
//! known independently of the rules), every scripted event the rules can see is suggested; on
//! hand-made tracks each rule fires where it should and stays quiet where it should not.

use footing::model::{BBox, Keyframe, Person, Proposal, Sequence, Tag, TagCategory, Target, Track};
use footing::suggest::suggest;
use footing::synth::{Sprite, ground_truth, sample_script};

fn overlaps(a: &Tag, b: &Tag) -> bool {
    a.first_frame <= b.last_frame && b.first_frame <= a.last_frame
}

#[test]
fn the_scripted_events_of_the_sample_are_suggested() {
    let script = sample_script(1, 500);
    let full = ground_truth(&script, &Sprite::load_default().unwrap());
    let mut bare = full.clone();
    bare.tags.clear();
    let found = suggest(&bare);
    // Fragmentation needs detector proposals; the sample has none.
    for event in script.events.iter().filter(|e| e.category != TagCategory::Fragmentation) {
        assert!(
            found.iter().any(|s| s.category == event.category && overlaps(s, event) && event.persons.iter().all(|p| s.persons.contains(p))),
            "no suggestion for scripted {} {}..{} {:?}; got {found:#?}",
            event.category,
            event.first_frame,
            event.last_frame,
            event.persons
        );
    }
    // The body occlusions the scene generator measured from its silhouettes, exactly.
    let measured: Vec<(u32, u32, Vec<u32>)> =
        full.tags.iter().filter(|t| t.category == TagCategory::ProlongedOcclusion).map(|t| (t.first_frame, t.last_frame, t.persons.clone())).collect();
    let mut suggested: Vec<(u32, u32, Vec<u32>)> = found
        .iter()
        .filter(|t| t.category == TagCategory::ProlongedOcclusion && t.target == footing::model::TagTarget::Body)
        .map(|t| (t.first_frame, t.last_frame, t.persons.clone()))
        .collect();
    suggested.sort();
    let mut measured = measured;
    measured.sort();
    assert_eq!(suggested, measured);

    // With the tags in place, nothing already said is suggested again.
    let again = suggest(&full);
    assert!(again.len() < found.len());
    for s in &again {
        assert!(
            !full
                .tags
                .iter()
                .any(|t| t.category == s.category && overlaps(t, s) && s.persons.iter().any(|p| t.persons.contains(p)) && t.target.name() == s.target.name()),
            "suggested again: {s:?}"
        );
    }
}

/// A person walking with the given centre x per frame (None: not annotated), 100×200 boxes.
fn walker(id: u32, xs: &[Option<f64>], occluded: impl Fn(u32) -> bool) -> Person {
    let mut kfs = Vec::new();
    for (f, x) in xs.iter().enumerate() {
        let f = f as u32;
        match x {
            Some(x) => kfs.push(Keyframe::new(f, BBox::new(x - 50.0, 200.0, 100.0, 200.0)).occluded(occluded(f))),
            None if kfs.last().is_some_and(|k: &Keyframe| !k.outside) => {
                kfs.push(Keyframe { outside: true, ..Keyframe::new(f, BBox::new(0.0, 0.0, 1.0, 1.0)) })
            }
            None => {}
        }
    }
    Person { id, role: footing::model::Role::MainActor, body: Some(Track { keyframes: kfs }), ..Person::default() }
}

fn scene(persons: Vec<Person>) -> Sequence {
    let mut s = Sequence::new("s", 1280, 720, 300, 25.0);
    s.persons = persons;
    s
}

fn categories(s: &Sequence) -> Vec<TagCategory> {
    suggest(s).into_iter().map(|t| t.category).collect()
}

#[test]
fn a_person_walking_straight_in_plain_view_raises_nothing() {
    let xs: Vec<Option<f64>> = (0..300).map(|f| Some(200.0 + 3.0 * f64::from(f))).collect();
    assert_eq!(categories(&scene(vec![walker(1, &xs, |_| false)])), []);
}

#[test]
fn hidden_in_the_image_is_an_occlusion_gone_at_the_edge_is_in_out_screen() {
    // Not annotated for 40 frames in the middle of the image: hidden behind something.
    let hidden: Vec<Option<f64>> = (0..300).map(|f| (!(100..140).contains(&f)).then_some(640.0)).collect();
    let s = scene(vec![walker(1, &hidden, |_| false)]);
    let tags = suggest(&s);
    assert_eq!(tags.iter().map(|t| t.category.clone()).collect::<Vec<_>>(), [TagCategory::ProlongedOcclusion]);
    assert_eq!((tags[0].first_frame, tags[0].last_frame), (100, 139));
    // The same gap, but they walk out through the left edge and come back.
    let out_in: Vec<Option<f64>> = (0..300)
        .map(|f| match f {
            0..80 => Some(300.0 - 4.0 * f64::from(f)),
            80..160 => None,
            _ => Some(-20.0 + 4.0 * f64::from(f - 160)),
        })
        .collect();
    let tags = suggest(&scene(vec![walker(1, &out_in, |_| false)]));
    assert!(tags.iter().any(|t| t.category == TagCategory::InOutScreen && (t.first_frame, t.last_frame) == (79, 160)), "{tags:?}");
    assert!(!tags.iter().any(|t| t.category == TagCategory::ProlongedOcclusion));
    // 30 occluded frames are not prolonged; 31 are.
    let still: Vec<Option<f64>> = (0..300).map(|_| Some(640.0)).collect();
    assert_eq!(categories(&scene(vec![walker(1, &still, |f| (50..80).contains(&f))])), []);
    assert_eq!(categories(&scene(vec![walker(1, &still, |f| (50..81).contains(&f))])), [TagCategory::ProlongedOcclusion]);
}

#[test]
fn turning_round_while_hidden_is_a_u_turn_walking_on_is_not() {
    let turn = |f: u32| if f < 120 { 300.0 + 4.0 * f64::from(f) } else { 780.0 - 4.0 * f64::from(f - 120) };
    let xs: Vec<Option<f64>> = (0..240).map(|f| Some(turn(f))).collect();
    let tags = suggest(&scene(vec![walker(1, &xs, |f| (100..160).contains(&f))]));
    let u: Vec<&Tag> = tags.iter().filter(|t| t.category == TagCategory::UTurn).collect();
    assert_eq!(u.len(), 1, "{tags:?}");
    assert_eq!((u[0].first_frame, u[0].last_frame), (99, 160));
    let on: Vec<Option<f64>> = (0..240).map(|f| Some(300.0 + 4.0 * f64::from(f))).collect();
    assert!(!categories(&scene(vec![walker(1, &on, |f| (100..160).contains(&f))])).contains(&TagCategory::UTurn));
}

#[test]
fn zig_zags_are_nonlinear_motion_one_turn_is_not() {
    let zig: Vec<Option<f64>> = (0..300).map(|f| Some(640.0 + 120.0 * (std::f64::consts::TAU * f64::from(f) / 40.0).sin())).collect();
    let tags = suggest(&scene(vec![walker(1, &zig, |_| false)]));
    assert!(tags.iter().any(|t| t.category == TagCategory::NonlinearMotion && t.first_frame < 30 && t.last_frame > 270), "{tags:?}");
    let corner: Vec<Option<f64>> = (0..300).map(|f| Some(if f < 150 { 200.0 + 5.0 * f64::from(f) } else { 950.0 })).collect();
    assert!(!categories(&scene(vec![walker(1, &corner, |_| false)])).contains(&TagCategory::NonlinearMotion));
    // A turn whose error wavers around the threshold (a jittery annotation) is still one turn.
    let jitter: Vec<Option<f64>> = corner.iter().enumerate().map(|(f, x)| x.map(|x| x + [0.0, 4.0, -4.0][f % 3])).collect();
    assert!(!categories(&scene(vec![walker(1, &jitter, |_| false)])).contains(&TagCategory::NonlinearMotion));
}

#[test]
fn bodies_passing_each_other_are_a_takeover_standing_together_is_not() {
    let a: Vec<Option<f64>> = (0..300).map(|f| Some(200.0 + 3.0 * f64::from(f))).collect();
    let b: Vec<Option<f64>> = (0..300).map(|f| Some(1100.0 - 3.0 * f64::from(f))).collect();
    let tags = suggest(&scene(vec![walker(1, &a, |_| false), walker(2, &b, |_| false)]));
    let t: Vec<&Tag> = tags.iter().filter(|t| t.category == TagCategory::IdTakeover).collect();
    assert_eq!(t.len(), 1, "{tags:?}");
    assert_eq!(t[0].persons, vec![1, 2]);
    assert!(t[0].first_frame < 150 && t[0].last_frame > 150);
    let side_by_side: Vec<Option<f64>> = (0..300).map(|_| Some(640.0)).collect();
    let near: Vec<Option<f64>> = (0..300).map(|_| Some(660.0)).collect();
    let tags = suggest(&scene(vec![walker(1, &side_by_side, |_| false), walker(2, &near, |_| false)]));
    assert!(!tags.iter().any(|t| t.category == TagCategory::IdTakeover), "overlap without passing: {tags:?}");
}

#[test]
fn boxes_the_detector_drops_for_a_frame_or_two_are_fragmentation() {
    let xs: Vec<Option<f64>> = (0..300).map(|f| Some(300.0 + 2.0 * f64::from(f))).collect();
    let mut s = scene(vec![walker(1, &xs, |_| false)]);
    let body = s.persons[0].body.clone().unwrap();
    // Dropped at 50, 51 and 60 (one event), at 200 (another), and for 6 frames at 120 (a miss, not a drop).
    let dropped = |f: u32| [50, 51, 60, 200].contains(&f) || (120..126).contains(&f);
    s.proposals = body
        .boxes()
        .filter(|b| !dropped(b.frame))
        .map(|b| Proposal { target: Target::Body, frame: b.frame, bbox: b.bbox, score: 0.9, feature: None })
        .collect();
    let frag: Vec<(u32, u32)> = suggest(&s).into_iter().filter(|t| t.category == TagCategory::Fragmentation).map(|t| (t.first_frame, t.last_frame)).collect();
    assert_eq!(frag, [(50, 60), (200, 200)]);
}

//! Publishable data: the frames with every face covered but those of persons who agreed to show
//! theirs, driven by the human-verified face tracks rather than a detector's per-frame guesses,
//! then checked by independent face detectors (`leaks`).
//!
//! What is covered (`plan`): at every frame, the face box of every person not kept — amodal
//! boxes clipped to the image, enlarged by `margin` of their size on each side, and spread over
//! ±`dilate` frames so a face entering view or a keyframe set a frame late never shows. A person
//! with a body track but no face track gets the head region of the body box (`head_of`).

pub mod error;
pub mod leaks;
pub mod paint;
pub mod publish;
pub mod write;

use std::collections::BTreeSet;

use crate::model::{BBox, Consent, Person, PersonId, Sequence, Target, Track};

/// How a covered region is made unrecognisable.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Method {
    /// Blocks of the region's mean colour, at most `paint::PIXELATE_BLOCKS` across the face:
    /// what is left is a few averages, which no transform inverts.
    Pixelate,
    /// A strong blur (three box passes of a third of the region's size), then pixelated lightly
    /// so that no deconvolution recovers the face.
    Blur,
    /// A solid black box.
    Fill,
}

impl Method {
    pub fn parse(s: &str) -> Option<Method> {
        match s {
            "pixelate" => Some(Method::Pixelate),
            "blur" => Some(Method::Blur),
            "fill" => Some(Method::Fill),
            _ => None,
        }
    }
}

#[derive(Clone, Debug)]
pub struct Params {
    pub method: Method,
    /// Fraction of the face box's size added on each side.
    pub margin: f64,
    /// Frames before and after each face box that it covers too.
    pub dilate: u32,
    /// Persons whose faces stay visible besides those with `Consent::PublishFace`.
    pub keep: BTreeSet<PersonId>,
    /// A face detector (`name` or `name:score`) run on every source frame whose faces are
    /// covered too, besides the tracks' (deface's way, on top of the verified tracks): faces
    /// the tracks miss. Detections on a kept person's face are left alone.
    pub detector_pass: Option<String>,
}

impl Default for Params {
    fn default() -> Self {
        Self { method: Method::Pixelate, margin: 0.2, dilate: 3, keep: BTreeSet::new(), detector_pass: None }
    }
}

/// Which of `kept_faces` a detection (`x1, y1, x2, y2`) lies on: its centre inside the face box
/// enlarged by half its size (a detector's box of a face differs from the annotator's: forehead,
/// chin). The detector pass and the leak check both ask this.
pub fn kept_face_under(det: &[f64; 4], kept_faces: &[BBox], width: u32, height: u32) -> Option<usize> {
    let (cx, cy) = ((det[0] + det[2]) / 2.0, (det[1] + det[3]) / 2.0);
    kept_faces.iter().position(|f| {
        let k = cover(f, 0.5, width, height).unwrap_or(*f);
        cx >= k.x && cx <= k.right() && cy >= k.y && cy <= k.bottom()
    })
}

/// The kept persons' face boxes at `frame`.
pub fn kept_faces_at(seq: &Sequence, kept: &BTreeSet<PersonId>, frame: u32) -> Vec<BBox> {
    seq.persons.iter().filter(|p| kept.contains(&p.id)).filter_map(|p| p.box_at(Target::Face, frame)).map(|b| b.bbox).collect()
}

/// One covered rectangle at one frame, and why.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Region {
    pub person: PersonId,
    /// In image pixels, inside the image.
    pub bbox: BBox,
    /// From the body's head region (the person has no face track).
    pub from_body: bool,
}

/// The persons whose faces stay visible: consent in the project, or named by `keep`.
pub fn kept(seq: &Sequence, p: &Params) -> BTreeSet<PersonId> {
    seq.persons.iter().filter(|x| x.consent == Consent::PublishFace || p.keep.contains(&x.id)).map(|x| x.id).collect()
}

/// The head region of a body box, for persons without a face track: the top of the box, the
/// middle 70 % of its width, as tall as the larger of a quarter of the body's height and 60 % of
/// that width (a standing person's head and neck fill about the top seventh; a close, cut-off
/// upper body is wider than tall, so its head is measured from the width).
pub fn head_of(body: &BBox) -> BBox {
    let w = body.w * 0.7;
    let h = (body.h * 0.25).max(w * 0.6).min(body.h);
    BBox::new(body.x + body.w * 0.15, body.y, w, h)
}

/// `b` enlarged by `margin` of its size on each side and clipped to a `width × height` image;
/// `None` when nothing of it is inside.
pub fn cover(b: &BBox, margin: f64, width: u32, height: u32) -> Option<BBox> {
    let (x0, y0) = ((b.x - b.w * margin).max(0.0), (b.y - b.h * margin).max(0.0));
    let (x1, y1) = ((b.right() + b.w * margin).min(f64::from(width)), (b.bottom() + b.h * margin).min(f64::from(height)));
    (x1 > x0 && y1 > y0).then(|| BBox::new(x0, y0, x1 - x0, y1 - y0))
}

/// The track a person's covers come from: the face track, or — without one — the body's
/// (`true`: its head region).
fn what_covers(person: &Person) -> Option<(&Track, bool)> {
    match person.face.as_ref().filter(|t| !t.is_empty()) {
        Some(face) => Some((face, false)),
        None => person.track(Target::Body).map(|b| (b, true)),
    }
}

/// Every frame's regions to cover (`frame_count` lists; see the module documentation).
pub fn plan(seq: &Sequence, p: &Params) -> Vec<Vec<Region>> {
    let n = seq.frame_count as usize;
    let keep = kept(seq, p);
    let mut out: Vec<Vec<Region>> = vec![Vec::new(); n];
    for person in seq.persons.iter().filter(|x| !keep.contains(&x.id)) {
        let Some((track, from_body)) = what_covers(person) else { continue };
        for fb in track.boxes().filter(|b| (b.frame as usize) < n) {
            let face = if from_body { head_of(&fb.bbox) } else { fb.bbox };
            let Some(bbox) = cover(&face, p.margin, seq.width, seq.height) else { continue };
            let lo = fb.frame.saturating_sub(p.dilate) as usize;
            let hi = ((fb.frame + p.dilate) as usize).min(n - 1);
            for regions in &mut out[lo..=hi] {
                regions.push(Region { person: person.id, bbox, from_body });
            }
        }
    }
    out
}

/// The regions of one frame, by the same rule as `plan` (the app's anonymised preview: one
/// frame at a time, without planning a 45,000-frame sequence on every edit).
pub fn regions_at(seq: &Sequence, p: &Params, frame: u32) -> Vec<Region> {
    let keep = kept(seq, p);
    let mut out: Vec<Region> = Vec::new();
    for person in seq.persons.iter().filter(|x| !keep.contains(&x.id)) {
        let Some((track, from_body)) = what_covers(person) else { continue };
        let last = seq.frame_count.saturating_sub(1);
        for g in frame.saturating_sub(p.dilate)..=(frame + p.dilate).min(last) {
            let Some(fb) = track.box_at(g) else { continue };
            let face = if from_body { head_of(&fb.bbox) } else { fb.bbox };
            if let Some(bbox) = cover(&face, p.margin, seq.width, seq.height) {
                out.push(Region { person: person.id, bbox, from_body });
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::Keyframe;

    fn seq() -> Sequence {
        let mut s = Sequence::new("s", 640, 480, 50, 25.0);
        let mut a = Person::new(1);
        a.face = Some(Track::new(vec![Keyframe::new(10, BBox::new(100.0, 100.0, 40.0, 50.0)), Keyframe::outside(20, BBox::new(100.0, 100.0, 40.0, 50.0))]));
        let mut b = Person::new(2);
        b.body = Some(Track::new(vec![Keyframe::new(0, BBox::new(600.0, 100.0, 100.0, 300.0)), Keyframe::new(49, BBox::new(600.0, 100.0, 100.0, 300.0))]));
        let mut c = Person::new(3);
        c.consent = Consent::PublishFace;
        c.face = Some(Track::new(vec![Keyframe::new(0, BBox::new(300.0, 100.0, 40.0, 50.0)), Keyframe::new(49, BBox::new(300.0, 100.0, 40.0, 50.0))]));
        s.persons = vec![a, b, c];
        s
    }

    #[test]
    fn faces_are_enlarged_clipped_and_spread_over_neighbouring_frames() {
        let s = seq();
        let plan = plan(&s, &Params::default());
        // P1's face lives on frames 10..19; dilated by 3 it covers 7..22.
        let p1: Vec<usize> = (0..50).filter(|&f| plan[f].iter().any(|r| r.person == 1)).collect();
        assert_eq!(p1, (7..=22).collect::<Vec<_>>());
        let r = plan[15].iter().find(|r| r.person == 1).unwrap();
        assert_eq!(r.bbox, BBox::new(92.0, 90.0, 56.0, 70.0), "20 % on each side");
        // P2 has no face track: the head of its body, clipped at the image's right edge.
        let h = plan[0].iter().find(|r| r.person == 2).unwrap();
        assert!(h.from_body);
        assert_eq!(h.bbox, BBox::new(601.0, 85.0, 39.0, 105.0));
        // P3 agreed: never covered; --keep does the same for P1.
        assert!(plan.iter().flatten().all(|r| r.person != 3));
        let keep = Params { keep: [1].into(), ..Params::default() };
        assert!(super::plan(&s, &keep).iter().flatten().all(|r| r.person == 2));
    }

    #[test]
    fn one_frame_at_a_time_covers_what_the_plan_covers() {
        let s = seq();
        let p = Params::default();
        let plan = plan(&s, &p);
        for f in 0..50 {
            let mut a: Vec<String> = plan[f as usize].iter().map(|r| format!("{r:?}")).collect();
            let mut b: Vec<String> = regions_at(&s, &p, f).iter().map(|r| format!("{r:?}")).collect();
            a.sort();
            b.sort();
            assert_eq!(a, b, "frame {f}");
        }
    }

    #[test]
    fn the_head_of_a_standing_body_and_of_a_close_upper_body() {
        assert_eq!(head_of(&BBox::new(0.0, 0.0, 100.0, 400.0)), BBox::new(15.0, 0.0, 70.0, 100.0));
        // Wider than tall: 60 % of the head's width, capped by the box.
        let close = head_of(&BBox::new(0.0, 0.0, 400.0, 300.0));
        assert_eq!((close.w, close.h), (280.0, 168.0));
        assert_eq!(cover(&BBox::new(700.0, 0.0, 10.0, 10.0), 0.2, 640, 480), None);
    }
}

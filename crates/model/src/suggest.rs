//! Candidate failure events read off the annotations, for a researcher to confirm or reject:
//! the study's taxonomy, each category found by a plain geometric rule on the ground truth
//! (and, for Fragmentation, on the detector proposals). These are suggestions, not labels: the
//! rules know nothing of the pixels, so every one is reviewed before it becomes a tag.

use crate::model::{BBox, Person, PersonId, Sequence, Tag, TagCategory, TagTarget, Target, Track};

/// Occlusions longer than this many frames are "prolonged" in the study's taxonomy.
pub const PROLONGED: u32 = 30;
/// A box at least this much inside the image has not left it.
const INSIDE: f64 = 0.98;
/// Frames over which velocities are measured (0.2 s at 25 fps).
const VELOCITY_FRAMES: u32 = 5;
/// Slower than this (box heights per frame), a person is standing, not walking somewhere.
const MIN_SPEED: f64 = 0.01;
/// Horizon of the constant-velocity prediction the nonlinear-motion rule checks (0.4 s at 25 fps).
const NLM_FRAMES: u32 = 10;
/// Prediction error, in box heights, above which motion counts as breaking a linear model.
const NLM_ERROR: f64 = 0.2;
/// A single turn is not erratic motion: a span needs this many deviations, each the other way
/// from the one before.
const NLM_PEAKS: usize = 2;
/// Overlap of two bodies at which a tracker's association can swap them.
const TAKEOVER_IOU: f64 = 0.5;
/// The overlap that bounds a takeover span on either side.
const TAKEOVER_SPAN_IOU: f64 = 0.2;
/// A proposal matches a ground-truth box at this IoU (the evaluation's threshold).
const MATCH_IOU: f64 = 0.5;
/// Misses of at most this many frames, between hits, are dropped boxes (fragmentation).
const FRAGMENT_FRAMES: u32 = 3;
/// Dropped boxes closer than this many frames form one event.
const FRAGMENT_CLUSTER: u32 = 25;

/// Suggested tags for `seq` (ids 0, notes saying why), leaving out what its tags already say:
/// a suggestion overlapping a tag of the same category about the same person is dropped.
pub fn suggest(seq: &Sequence) -> Vec<Tag> {
    let mut out = Vec::new();
    for p in &seq.persons {
        for target in Target::ALL {
            if let Some(t) = p.track(target) {
                prolonged_occlusions(p.id, target, t, seq, &mut out);
                fragmentation(p.id, target, t, seq, &mut out);
            }
        }
        // Motion and leaving the view are the person's, read off the body where there is one.
        if let Some(t) = p.body.as_ref().or(p.face.as_ref()) {
            in_out_screen(p.id, t, seq, &mut out);
            u_turns(p.id, t, seq, &mut out);
            nonlinear_motion(p.id, t, &mut out);
        }
    }
    takeovers(&seq.persons, &mut out);
    out.retain(|s| !seq.tags.iter().any(|t| same_event(t, s)));
    out.sort_by_key(|t| (t.first_frame, t.persons.first().copied(), order(&t.category)));
    out
}

fn order(c: &TagCategory) -> usize {
    TagCategory::PRESETS.iter().position(|p| p == c).unwrap_or(usize::MAX)
}

fn same_event(existing: &Tag, s: &Tag) -> bool {
    let persons = existing.persons.is_empty() || s.persons.iter().any(|p| existing.persons.contains(p));
    let targets = existing.target == TagTarget::Both || s.target == TagTarget::Both || existing.target == s.target;
    existing.category == s.category && persons && targets && existing.first_frame <= s.last_frame && s.first_frame <= existing.last_frame
}

fn tag(category: TagCategory, first: u32, last: u32, persons: Vec<PersonId>, target: TagTarget, note: String) -> Tag {
    Tag { id: 0, category, first_frame: first, last_frame: last, persons, target, note }
}

fn tag_target(t: Target) -> TagTarget {
    match t {
        Target::Body => TagTarget::Body,
        Target::Face => TagTarget::Face,
    }
}

/// Frames in which the person is there but cannot be seen: occluded boxes, and gaps between two
/// appearances that begin and end well inside the image (hidden, not gone off screen).
fn hidden_spans(t: &Track, seq: &Sequence) -> Vec<(u32, u32)> {
    let image = seq.image_rect();
    let mut frames: Vec<(u32, u32)> = Vec::new();
    let push = |a: u32, b: u32, spans: &mut Vec<(u32, u32)>| match spans.last_mut() {
        Some(last) if last.1 + 1 >= a => last.1 = last.1.max(b),
        _ => spans.push((a, b)),
    };
    let runs = t.present_runs();
    for (i, &(a, b)) in runs.iter().enumerate() {
        for f in a..=b {
            if t.box_at(f).is_some_and(|x| x.occluded) {
                push(f, f, &mut frames);
            }
        }
        if let Some(&(next, _)) = runs.get(i + 1) {
            let before = t.box_at(b).map(|x| x.bbox);
            let after = t.box_at(next).map(|x| x.bbox);
            let inside = |x: Option<BBox>| x.is_some_and(|x| x.fraction_inside(&image) >= INSIDE);
            if inside(before) && inside(after) {
                push(b + 1, next - 1, &mut frames);
            }
        }
    }
    frames
}

fn prolonged_occlusions(id: PersonId, target: Target, t: &Track, seq: &Sequence, out: &mut Vec<Tag>) {
    for (a, b) in hidden_spans(t, seq) {
        let n = b - a + 1;
        if n > PROLONGED {
            let note = format!("{target} hidden for {n} frames (occluded or not annotated inside the image)");
            out.push(tag(TagCategory::ProlongedOcclusion, a, b, vec![id], tag_target(target), note));
        }
    }
}

fn in_out_screen(id: PersonId, t: &Track, seq: &Sequence, out: &mut Vec<Tag>) {
    let image = seq.image_rect();
    let runs = t.present_runs();
    for w in runs.windows(2) {
        let (last, next) = (w[0].1, w[1].0);
        let at_edge = |f: u32| t.box_at(f).is_some_and(|x| x.bbox.fraction_inside(&image) < INSIDE);
        if at_edge(last) || at_edge(next) {
            let note = format!("out of view for {} frames (leaves or returns at the image edge)", next - last - 1);
            out.push(tag(TagCategory::InOutScreen, last, next, vec![id], TagTarget::Both, note));
        }
    }
}

fn centre_x(t: &Track, f: u32) -> Option<f64> {
    t.box_at(f).map(|b| b.bbox.center().0)
}

fn height(t: &Track, f: u32) -> f64 {
    t.box_at(f).map_or(1.0, |b| b.bbox.h.max(1.0))
}

/// Horizontal velocity (px/frame) over the `VELOCITY_FRAMES` frames ending (`forward` false) or
/// starting (`forward` true) at `f`, where the person is present throughout.
fn velocity(t: &Track, f: u32, forward: bool) -> Option<f64> {
    let (a, b) = if forward { (f, f + VELOCITY_FRAMES) } else { (f.checked_sub(VELOCITY_FRAMES)?, f) };
    if !(a..=b).all(|g| t.is_present(g)) {
        return None;
    }
    Some((centre_x(t, b)? - centre_x(t, a)?) / f64::from(VELOCITY_FRAMES))
}

/// Hidden while turning round: walking one way into a hidden span and coming out of it on the
/// side they came from, at least half a body width behind where they went in.
fn u_turns(id: PersonId, t: &Track, seq: &Sequence, out: &mut Vec<Tag>) {
    for (a, b) in hidden_spans(t, seq) {
        // Where the span is annotated (amodal boxes of an occluded person) or just outside it.
        let entry = if t.is_present(a.saturating_sub(1)) && a > 0 { a - 1 } else { a };
        let exit = if t.is_present(b + 1) { b + 1 } else { b };
        let (Some(v0), Some(x0), Some(x1)) = (velocity(t, entry, false).or_else(|| velocity(t, entry, true)), centre_x(t, entry), centre_x(t, exit)) else {
            continue;
        };
        let width = t.box_at(entry).map_or(1.0, |x| x.bbox.w);
        if v0.abs() >= MIN_SPEED * height(t, entry) && (x1 - x0) * v0.signum() <= -width / 2.0 {
            let note = format!(
                "enters a {}-frame hidden span walking {}, leaves it {:.0} px to the {}",
                b - a + 1,
                if v0 > 0.0 { "right" } else { "left" },
                (x1 - x0).abs(),
                if v0 > 0.0 { "left" } else { "right" }
            );
            out.push(tag(TagCategory::UTurn, entry, exit, vec![id], TagTarget::Both, note));
        }
    }
}

/// Where a constant-velocity model over `NLM_FRAMES` misses the centre by more than `NLM_ERROR`
/// box heights, more than once in a row of such frames: erratic motion a Kalman filter loses.
fn nonlinear_motion(id: PersonId, t: &Track, out: &mut Vec<Tag>) {
    let h = NLM_FRAMES;
    for (a, b) in t.present_runs() {
        if b < a + 2 * h {
            continue;
        }
        // The miss of the prediction, as (size in box heights, the way it points).
        let error = |f: u32| -> (f64, (bool, bool)) {
            let c = |g: u32| t.box_at(g).map_or((0.0, 0.0), |x| x.bbox.center());
            let (p, q, r) = (c(f - h), c(f), c(f + h));
            let (ex, ey) = (r.0 - 2.0 * q.0 + p.0, r.1 - 2.0 * q.1 + p.1);
            let way = if ex.abs() >= ey.abs() { (true, ex > 0.0) } else { (false, ey > 0.0) };
            (ex.hypot(ey) / height(t, f), way)
        };
        // Runs of frames above the threshold, merged when closer than twice the horizon (a
        // zig-zag's deviations come every half period). A new peak is a deviation the other way
        // from the last one: a zig-zag alternates, while one turn whose error wavers around the
        // threshold keeps pointing the same way and stays one peak.
        let mut spans: Vec<(u32, u32, usize, (bool, bool))> = Vec::new();
        for f in a + h..=b - h {
            let (e, way) = error(f);
            if e <= NLM_ERROR {
                continue;
            }
            match spans.last_mut() {
                Some(s) if f < s.1 + 2 * h => {
                    s.1 = f;
                    if way != s.3 {
                        s.2 += 1;
                        s.3 = way;
                    }
                }
                _ => spans.push((f, f, 1, way)),
            }
        }
        for (first, last, peaks, _) in spans.into_iter().filter(|s| s.2 >= NLM_PEAKS) {
            let note = format!("{peaks} departures from straight-line motion of more than {NLM_ERROR} box heights over {h} frames");
            out.push(tag(TagCategory::NonlinearMotion, first - h, last + h, vec![id], TagTarget::Both, note));
        }
    }
}

/// Two bodies overlapping heavily while one passes the other: the association can hand one
/// person's identity to the other.
fn takeovers(persons: &[Person], out: &mut Vec<Tag>) {
    for (i, p) in persons.iter().enumerate() {
        for q in &persons[i + 1..] {
            let (Some(a), Some(b)) = (p.body.as_ref(), q.body.as_ref()) else { continue };
            let (Some((a0, a1)), Some((b0, b1))) = (a.span(), b.span()) else { continue };
            let mut span: Option<(u32, u32, f64)> = None;
            let mut close = |span: &mut Option<(u32, u32, f64)>| {
                let Some((first, last, best)) = span.take() else { return };
                let side = |f: u32| -> Option<f64> { Some(centre_x(a, f)? - centre_x(b, f)?) };
                let crossed = matches!((side(first), side(last)), (Some(s), Some(e)) if s * e < 0.0);
                if best >= TAKEOVER_IOU && crossed {
                    let note = format!("bodies cross with IoU up to {best:.2}");
                    out.push(tag(TagCategory::IdTakeover, first, last, vec![p.id, q.id], TagTarget::Body, note));
                }
            };
            for f in a0.max(b0)..=a1.min(b1) {
                let iou = match (a.box_at(f), b.box_at(f)) {
                    (Some(x), Some(y)) => x.bbox.iou(&y.bbox),
                    _ => 0.0,
                };
                if iou >= TAKEOVER_SPAN_IOU {
                    let s = span.get_or_insert((f, f, 0.0));
                    s.1 = f;
                    s.2 = s.2.max(iou);
                } else {
                    close(&mut span);
                }
            }
            close(&mut span);
        }
    }
}

/// Visible ground-truth boxes the detector dropped for a frame or three between hits.
fn fragmentation(id: PersonId, target: Target, t: &Track, seq: &Sequence, out: &mut Vec<Tag>) {
    let proposals: Vec<_> = seq.proposals.iter().filter(|p| p.target == target).collect();
    if proposals.is_empty() {
        return;
    }
    let mut by_frame: std::collections::HashMap<u32, Vec<BBox>> = std::collections::HashMap::new();
    for p in proposals {
        by_frame.entry(p.frame).or_default().push(p.bbox);
    }
    let hit = |f: u32, b: &BBox| by_frame.get(&f).is_some_and(|v| v.iter().any(|d| d.iou(b) >= MATCH_IOU));
    // Per visible frame: detected or not.
    let frames: Vec<(u32, bool)> = t.boxes().filter(|b| !b.occluded).map(|b| (b.frame, hit(b.frame, &b.bbox))).collect();
    let mut drops: Vec<(u32, u32)> = Vec::new();
    let mut i = 0;
    while i < frames.len() {
        if frames[i].1 {
            i += 1;
            continue;
        }
        let start = i;
        while i < frames.len() && !frames[i].1 && (i == start || frames[i].0 == frames[i - 1].0 + 1) {
            i += 1;
        }
        let (first, last) = (frames[start].0, frames[i - 1].0);
        let hit_before = start > 0 && frames[start - 1].1 && frames[start - 1].0 + 1 == first;
        let hit_after = i < frames.len() && frames[i].1 && frames[i].0 == last + 1;
        if hit_before && hit_after && last - first < FRAGMENT_FRAMES {
            drops.push((first, last));
        }
    }
    let mut clusters: Vec<(u32, u32, usize)> = Vec::new();
    for (a, b) in drops {
        match clusters.last_mut() {
            Some(c) if a < c.1 + FRAGMENT_CLUSTER => {
                c.1 = b;
                c.2 += 1;
            }
            _ => clusters.push((a, b, 1)),
        }
    }
    for (a, b, n) in clusters {
        let note = format!("the detector drops the {target} {n} time(s) for at most {FRAGMENT_FRAMES} frames");
        out.push(tag(TagCategory::Fragmentation, a, b, vec![id], tag_target(target), note));
    }
}

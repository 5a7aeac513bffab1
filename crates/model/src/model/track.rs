//! A track: the keyframes of one target (body or face) of one person, and the boxes they imply.
//!
//! Semantics follow CVAT's interpolation mode, except that a track ends at its last keyframe:
//! - before the first keyframe the target is absent;
//! - between two keyframes the box is interpolated linearly, flags come from the earlier keyframe;
//! - after an `outside` keyframe the target is absent until the next keyframe;
//! - after the last keyframe the track ends.

use serde::{Deserialize, Serialize};

use super::BBox;

/// Where a keyframe came from. Pre-fill only ever replaces `Detector` keyframes.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "lowercase")]
pub enum Source {
    #[default]
    Manual,
    Detector {
        model: String,
        score: f64,
    },
    Imported,
    /// Set by the proposal fill (`crate::fill`) between two keyframes an annotator or detector
    /// set; `confidence` 0 where no proposal supports the frame. Touching the box makes it a
    /// manual keyframe; filling again replaces these.
    Filled {
        confidence: f64,
    },
}

impl Source {
    pub fn is_manual(&self) -> bool {
        matches!(self, Source::Manual)
    }

    pub fn is_filled(&self) -> bool {
        matches!(self, Source::Filled { .. })
    }
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Keyframe {
    /// 0-based frame index.
    pub frame: u32,
    #[serde(flatten)]
    pub bbox: BBox,
    #[serde(default, skip_serializing_if = "is_false")]
    pub occluded: bool,
    #[serde(default, skip_serializing_if = "is_false")]
    pub outside: bool,
    #[serde(default, skip_serializing_if = "Source::is_manual")]
    pub source: Source,
}

fn is_false(b: &bool) -> bool {
    !*b
}

impl Keyframe {
    pub fn new(frame: u32, bbox: BBox) -> Self {
        Self { frame, bbox, occluded: false, outside: false, source: Source::Manual }
    }

    pub fn with_source(mut self, source: Source) -> Self {
        self.source = source;
        self
    }

    pub fn occluded(mut self, occluded: bool) -> Self {
        self.occluded = occluded;
        self
    }

    /// An `outside` keyframe: the target leaves view at this frame. Its box is kept only so the
    /// CVAT export can write one; it is never shown.
    pub fn outside(frame: u32, bbox: BBox) -> Self {
        Self { frame, bbox, occluded: false, outside: true, source: Source::Manual }
    }
}

/// The box of a track at one frame.
#[derive(Clone, Debug, PartialEq)]
pub struct FrameBox {
    pub frame: u32,
    pub bbox: BBox,
    pub occluded: bool,
    /// True when the frame holds a keyframe, false when interpolated.
    pub keyframe: bool,
}

#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Track {
    /// Sorted by frame, at most one per frame (checked by `edit::invariants`).
    pub keyframes: Vec<Keyframe>,
}

impl Track {
    pub fn new(mut keyframes: Vec<Keyframe>) -> Self {
        keyframes.sort_by_key(|k| k.frame);
        Self { keyframes }
    }

    pub fn is_empty(&self) -> bool {
        self.keyframes.is_empty()
    }

    /// Index of the keyframe at `frame`, or where it would be inserted.
    pub fn search(&self, frame: u32) -> Result<usize, usize> {
        self.keyframes.binary_search_by_key(&frame, |k| k.frame)
    }

    pub fn keyframe(&self, frame: u32) -> Option<&Keyframe> {
        self.search(frame).ok().map(|i| &self.keyframes[i])
    }

    /// Insert or replace the keyframe at `kf.frame`; returns the one it replaced.
    pub fn set_keyframe(&mut self, kf: Keyframe) -> Option<Keyframe> {
        match self.search(kf.frame) {
            Ok(i) => Some(std::mem::replace(&mut self.keyframes[i], kf)),
            Err(i) => {
                self.keyframes.insert(i, kf);
                None
            }
        }
    }

    pub fn remove_keyframe(&mut self, frame: u32) -> Option<Keyframe> {
        self.search(frame).ok().map(|i| self.keyframes.remove(i))
    }

    /// The box at `frame`, or `None` where the target is absent.
    pub fn box_at(&self, frame: u32) -> Option<FrameBox> {
        match self.search(frame) {
            Ok(i) => {
                let k = &self.keyframes[i];
                (!k.outside).then_some(FrameBox { frame, bbox: k.bbox, occluded: k.occluded, keyframe: true })
            }
            Err(0) => None,
            Err(i) if i == self.keyframes.len() => None,
            Err(i) => Some(interpolate(&self.keyframes[i - 1], &self.keyframes[i], frame)?),
        }
    }

    /// First and last frame at which the track has a keyframe.
    pub fn span(&self) -> Option<(u32, u32)> {
        Some((self.keyframes.first()?.frame, self.keyframes.last()?.frame))
    }

    /// Every frame at which the target is present, in order, with its box.
    pub fn boxes(&self) -> impl Iterator<Item = FrameBox> + '_ {
        self.keyframes.iter().enumerate().flat_map(move |(i, k)| {
            let next = self.keyframes.get(i + 1);
            let end = next.map_or(k.frame + 1, |n| n.frame);
            let this = if k.outside { None } else { Some(k) };
            this.into_iter().flat_map(move |k| {
                (k.frame..end).filter_map(move |f| match next {
                    Some(n) if f != k.frame => interpolate(k, n, f),
                    _ => Some(FrameBox { frame: f, bbox: k.bbox, occluded: k.occluded, keyframe: true }),
                })
            })
        })
    }

    /// The frames where the target is present, as maximal runs `(first, last)`.
    pub fn present_runs(&self) -> Vec<(u32, u32)> {
        let mut runs: Vec<(u32, u32)> = Vec::new();
        for (i, k) in self.keyframes.iter().enumerate() {
            if k.outside {
                continue;
            }
            let last = match self.keyframes.get(i + 1) {
                Some(n) => n.frame - 1,
                None => k.frame,
            };
            match runs.last_mut() {
                Some(run) if run.1 + 1 == k.frame => run.1 = last,
                _ => runs.push((k.frame, last)),
            }
        }
        runs
    }

    pub fn is_present(&self, frame: u32) -> bool {
        self.box_at(frame).is_some()
    }

    /// Number of frames at which the target is present.
    pub fn present_frames(&self) -> u64 {
        self.present_runs().iter().map(|(a, b)| u64::from(b - a + 1)).sum()
    }

    /// Make `frame` a keyframe holding the box it shows now, so that edits on one side of it
    /// leave the other side unchanged. Does nothing where the target is absent or a keyframe exists.
    pub fn materialize(&mut self, frame: u32) {
        if self.keyframe(frame).is_some() {
            return;
        }
        if let Some(b) = self.box_at(frame) {
            let source = self.search(frame).err().and_then(|i| i.checked_sub(1)).map(|i| self.keyframes[i].source.clone());
            self.set_keyframe(Keyframe { frame, bbox: b.bbox, occluded: b.occluded, outside: false, source: source.unwrap_or_default() });
        }
    }

    /// Cut the track at `frame`: returns the part from `frame` on and keeps the part before it.
    /// Boxes on both sides are unchanged; the kept part ends at `frame - 1`.
    pub fn split_off(&mut self, frame: u32) -> Track {
        self.materialize(frame);
        if frame > 0 {
            self.materialize(frame - 1);
        }
        let at = self.search(frame).unwrap_or_else(|i| i);
        let tail = self.keyframes.split_off(at);
        // A trailing outside keyframe carries no information once the track ends there.
        while self.keyframes.last().is_some_and(|k| k.outside) {
            self.keyframes.pop();
        }
        Track { keyframes: tail }
    }

    /// Append `other`, whose keyframes all come after this track's, so that the gap between them
    /// stays empty (an `outside` keyframe closes this track when the two do not touch).
    pub fn append(&mut self, mut other: Track) {
        if let (Some(last), Some(first)) = (self.keyframes.last(), other.keyframes.first()) {
            debug_assert!(last.frame < first.frame);
            if !last.outside && first.frame > last.frame + 1 {
                let close = Keyframe::outside(last.frame + 1, last.bbox);
                self.keyframes.push(close);
            }
        }
        self.keyframes.append(&mut other.keyframes);
    }
}

fn interpolate(a: &Keyframe, b: &Keyframe, frame: u32) -> Option<FrameBox> {
    if a.outside {
        return None;
    }
    let t = f64::from(frame - a.frame) / f64::from(b.frame - a.frame);
    Some(FrameBox { frame, bbox: a.bbox.lerp(&b.bbox, t), occluded: a.occluded, keyframe: false })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn kf(frame: u32, x: f64) -> Keyframe {
        Keyframe::new(frame, BBox::new(x, 0.0, 10.0, 20.0))
    }

    #[test]
    fn interpolates_between_keyframes_and_ends_at_the_last() {
        let t = Track::new(vec![kf(2, 0.0), kf(6, 40.0)]);
        assert_eq!(t.box_at(1), None);
        assert_eq!(t.box_at(4).unwrap().bbox.x, 20.0);
        assert!(!t.box_at(4).unwrap().keyframe);
        assert!(t.box_at(6).unwrap().keyframe);
        assert_eq!(t.box_at(7), None);
        let frames: Vec<u32> = t.boxes().map(|b| b.frame).collect();
        assert_eq!(frames, vec![2, 3, 4, 5, 6]);
    }

    #[test]
    fn outside_hides_until_next_keyframe() {
        let mut t = Track::new(vec![kf(0, 0.0), kf(10, 10.0)]);
        t.set_keyframe(Keyframe::outside(3, BBox::new(3.0, 0.0, 10.0, 20.0)));
        assert!(t.box_at(2).is_some());
        assert_eq!(t.box_at(3), None);
        assert_eq!(t.box_at(9), None);
        assert!(t.box_at(10).is_some());
        assert_eq!(t.present_runs(), vec![(0, 2), (10, 10)]);
        assert_eq!(t.boxes().count(), 4);
    }

    #[test]
    fn split_and_append_keep_every_box() {
        let orig = Track::new(vec![kf(0, 0.0), kf(10, 100.0)]);
        let mut head = orig.clone();
        let tail = head.split_off(4);
        assert_eq!(head.span(), Some((0, 3)));
        assert_eq!(tail.span(), Some((4, 10)));
        for f in 0..=10 {
            let part = if f < 4 { &head } else { &tail };
            let (a, b) = (orig.box_at(f).unwrap().bbox, part.box_at(f).unwrap().bbox);
            assert!((a.x - b.x).abs() < 1e-9, "frame {f}");
        }
        head.append(tail);
        assert_eq!(head.boxes().count(), 11);
    }

    #[test]
    fn append_with_gap_closes_the_first_part() {
        let mut a = Track::new(vec![kf(0, 0.0), kf(2, 2.0)]);
        a.append(Track::new(vec![kf(8, 8.0)]));
        assert_eq!(a.box_at(5), None);
        assert_eq!(a.present_runs(), vec![(0, 2), (8, 8)]);
    }
}

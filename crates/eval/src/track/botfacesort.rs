//! BoT-FaceSORT (Kim, Ju, Kim, Lee, ACCV 2024) as its public code runs it: bellhyeon/BoT-FaceSORT
//! 4473bcc, `tracker/trackers/botfacesort/bot_facesort.py` — the variant `track.py --sc --sm`
//! selects (shot change + shared memory), camera-motion compensation off.
//!
//! How it differs from BoT-SORT (see `engine.rs`), all on purpose:
//! - no high/low split and no birth threshold: every detection passed in is associated, and
//!   every one left over starts a track (the caller drops scores below the detector threshold);
//! - stage 1 (tracked + lost) costs `min(1 − IoU, e)`, `e` = the smallest cosine distance / 2
//!   between the detection and the track's entries in **one memory of 1,000 smoothed features
//!   shared by all tracks**, `e > 0.3 → 1`, gate `1 − IoU > proximity → e = 1`; IoU without the
//!   +1 pixel, no score fusion;
//! - stage 2 is appearance only, over the stage-1 leftovers still tracked plus the unconfirmed;
//!   what stays unmatched becomes Lost (also unconfirmed tracks), not Removed;
//! - `max_time_lost` = the buffer (no frame-rate scaling); unconfirmed tracks are not predicted;
//! - a shot change makes stage 1 appearance-only and restarts the Kalman filter of every matched
//!   track from its detection.

use std::collections::{HashMap, VecDeque};

use super::assign::linear_assignment;
use super::engine::{Book, Detection, State, TrackOutput, joint, normalize, tlbr};
use super::kalman::Layout;
use super::{TrackerConfig, iou_plain};

/// Entries the shared memory holds; older ones fall out (`deque(maxlen=1000)`).
pub const MEMORY_LEN: usize = 1000;
/// The EMA weight of the old smoothed feature.
const ALPHA: f64 = 0.9;
/// BoT-SORT's (cx, cy, w, h) Kalman filter.
const LAYOUT: Layout = Layout::Xywh;

struct Det {
    /// The Kalman measurement `(cx, cy, w, h)` from `x1, y1, x2, y2` as `STrack` computes it.
    xywh: [f64; 4],
    /// The box IoU uses: the `xywh → xyxy` round trip.
    xyxy: [f64; 4],
    score: f64,
    /// Empty when the detection came without an embedding: appearance unknown (e = 1).
    feat: Vec<f64>,
    norm: f64,
}

/// One memory entry: a track's smoothed feature after one of its updates.
struct Entry {
    id: u64,
    feat: Vec<f64>,
    norm: f64,
}

pub struct FaceTracker {
    cfg: TrackerConfig,
    book: Book,
    memory: VecDeque<Entry>,
}

/// A dot product in four lanes, so that the compiler vectorises it (the memory makes every
/// association O(tracks × 1000 × D)).
fn dot(a: &[f64], b: &[f64]) -> f64 {
    let mut acc = [0.0f64; 4];
    let (ca, cb) = (a.chunks_exact(4), b.chunks_exact(4));
    let (ra, rb) = (ca.remainder(), cb.remainder());
    for (x, y) in ca.zip(cb) {
        for l in 0..4 {
            acc[l] += x[l] * y[l];
        }
    }
    let tail: f64 = ra.iter().zip(rb).map(|(x, y)| x * y).sum();
    (acc[0] + acc[1]) + (acc[2] + acc[3]) + tail
}

fn l2(v: &[f64]) -> f64 {
    v.iter().map(|x| x * x).sum::<f64>().sqrt()
}

impl FaceTracker {
    pub fn new(cfg: TrackerConfig) -> Self {
        Self { cfg, book: Book::default(), memory: VecDeque::with_capacity(MEMORY_LEN) }
    }

    pub(super) fn is_idle(&self) -> bool {
        self.book.is_idle()
    }

    pub(super) fn advance_idle(&mut self, n: u32) {
        self.book.frame_id += n;
    }

    /// `update_features`: normalise, EMA with the track's smoothed feature (the first one is
    /// the feature itself), normalise, and append `(smoothed, id)` to the shared memory.
    fn push_feature(&mut self, h: usize, feat: &[f64]) {
        if feat.is_empty() {
            return;
        }
        let mut f = feat.to_vec();
        normalize(&mut f);
        let t = &mut self.book.arena[h];
        let smooth = match t.smooth_feat.take() {
            Some(mut s) => {
                for (x, y) in s.iter_mut().zip(&f) {
                    *x = ALPHA * *x + (1.0 - ALPHA) * y;
                }
                s
            }
            None => f,
        };
        let mut smooth = smooth;
        normalize(&mut smooth);
        if self.memory.len() == MEMORY_LEN {
            self.memory.pop_front();
        }
        self.memory.push_back(Entry { id: t.id, norm: l2(&smooth), feat: smooth.clone() });
        t.smooth_feat = Some(smooth);
    }

    /// `e` for every (track, detection): the smallest cosine distance between the detection and
    /// the track's memory entries, halved, `> threshold → 1`. A track with no entry left in the
    /// memory gets 0 against every detection, as the official code does. Pairs `skip` marks are
    /// not computed (left at 1): stage 1's gate sets them to 1 whatever they would be.
    fn appearance(&self, tracks: &[usize], dets: &[&Det], skip: Option<&[bool]>) -> Vec<f64> {
        let mut by_id: HashMap<u64, Vec<&Entry>> = HashMap::new();
        for e in &self.memory {
            by_id.entry(e.id).or_default().push(e);
        }
        // Without any embedding (boxes from the ground truth) appearance is unknown: e = 1.
        let mut c: Vec<f64> = (0..tracks.len()).flat_map(|_| dets.iter().map(|d| if d.feat.is_empty() { 1.0 } else { 0.0 })).collect();
        for (i, &h) in tracks.iter().enumerate() {
            let Some(entries) = by_id.get(&self.book.arena[h].id) else { continue };
            for (j, d) in dets.iter().enumerate() {
                let k = i * dets.len() + j;
                if d.feat.is_empty() {
                    continue;
                }
                if skip.is_some_and(|s| s[k]) {
                    c[k] = 1.0;
                    continue;
                }
                let mut best = f64::INFINITY;
                for e in entries {
                    best = best.min(1.0 - dot(&e.feat, &d.feat) / (e.norm * d.norm));
                }
                let v = best.max(0.0) / 2.0;
                c[k] = if v > self.cfg.appearance_thresh { 1.0 } else { v };
            }
        }
        c
    }

    /// A match: a tracked track goes to `activated`, a lost one (re-activated) to `refind`.
    fn match_into(&mut self, h: usize, d: &Det, shot_changed: bool, activated: &mut Vec<usize>, refind: &mut Vec<usize>) {
        let was_tracked = self.book.arena[h].state == State::Tracked;
        self.match_track(h, d, shot_changed);
        if was_tracked { activated.push(h) } else { refind.push(h) }
    }

    fn match_track(&mut self, h: usize, d: &Det, shot_changed: bool) {
        let frame = self.book.frame_id;
        {
            let t = &mut self.book.arena[h];
            if shot_changed {
                (t.mean, t.cov) = LAYOUT.initiate(d.xywh);
            } else {
                LAYOUT.update(&mut t.mean, &mut t.cov, d.xywh);
            }
            t.frame_id = frame;
            t.state = State::Tracked;
            t.activated = true;
            t.score = d.score;
        }
        self.push_feature(h, &d.feat);
    }

    /// One call of the official `update()`: the frame's kept detections (each with its face
    /// embedding), and whether the frame is a shot change.
    pub fn update(&mut self, detections: &[Detection], shot_changed: bool) -> Vec<TrackOutput> {
        self.book.frame_id += 1;
        let dets: Vec<Det> = detections
            .iter()
            .map(|d| {
                let [x, y, w, h] = d.tlwh;
                let (x1, y1, x2, y2) = (x, y, x + w, y + h);
                let xywh = [(x1 + x2) / 2.0, (y1 + y2) / 2.0, x2 - x1, y2 - y1];
                let xyxy = [xywh[0] - xywh[2] / 2.0, xywh[1] - xywh[3] / 2.0, xywh[0] + xywh[2] / 2.0, xywh[1] + xywh[3] / 2.0];
                let mut feat = d.feature.clone().unwrap_or_default();
                normalize(&mut feat);
                let norm = l2(&feat);
                Det { xywh, xyxy, score: d.score, feat, norm }
            })
            .collect();
        let mut activated = Vec::new();
        let mut refind = Vec::new();
        let mut newly_lost = Vec::new();
        let mut newly_removed = Vec::new();

        let (unconfirmed, tracked): (Vec<usize>, Vec<usize>) = self.book.tracked.iter().partition(|h| !self.book.arena[**h].activated);
        let pool = joint(&self.book.arena, &tracked, &self.book.lost);
        // Only the pool is predicted: an unconfirmed track is updated from its birth state.
        self.book.predict(LAYOUT, &pool);

        // Stage 1: min(1 − IoU, gated appearance), or appearance alone on a shot change.
        let refs: Vec<&Det> = dets.iter().collect();
        let c1 = if shot_changed {
            self.appearance(&pool, &refs, None)
        } else {
            let mut iou_dist = Vec::with_capacity(pool.len() * refs.len());
            for &h in &pool {
                let tb = tlbr(&self.book.tlwh_of(LAYOUT, h));
                iou_dist.extend(refs.iter().map(|d| 1.0 - iou_plain(&tb, &d.xyxy)));
            }
            let gated: Vec<bool> = iou_dist.iter().map(|d| *d > self.cfg.proximity_thresh).collect();
            let e = self.appearance(&pool, &refs, Some(&gated));
            iou_dist.iter().zip(&e).map(|(d, e)| d.min(*e)).collect()
        };
        let a1 = linear_assignment(&c1, pool.len(), refs.len(), self.cfg.match_thresh);
        for &(ti, di) in &a1.matches {
            self.match_into(pool[ti], refs[di], shot_changed, &mut activated, &mut refind);
        }

        // Stage 2: appearance only, the leftovers still tracked and the unconfirmed.
        let left: Vec<usize> = a1.unmatched_rows.iter().map(|&i| pool[i]).filter(|&h| self.book.arena[h].state == State::Tracked).collect();
        let remain = joint(&self.book.arena, &left, &unconfirmed);
        let dets2: Vec<&Det> = a1.unmatched_cols.iter().map(|&j| refs[j]).collect();
        let c2 = self.appearance(&remain, &dets2, None);
        let a2 = linear_assignment(&c2, remain.len(), dets2.len(), self.cfg.match_thresh);
        for &(ti, di) in &a2.matches {
            self.match_into(remain[ti], dets2[di], shot_changed, &mut activated, &mut refind);
        }
        for &ti in &a2.unmatched_rows {
            let h = remain[ti];
            if self.book.arena[h].state != State::Lost {
                self.book.arena[h].state = State::Lost;
                newly_lost.push(h);
            }
        }

        // Births: every detection still unmatched, whatever its score.
        for &di in &a2.unmatched_cols {
            let d = dets2[di];
            let h = self.book.birth(LAYOUT, d.xywh, d.score, None);
            self.push_feature(h, &d.feat);
            activated.push(h);
        }

        self.book.age_out(self.cfg.max_time_lost(), &mut newly_removed);
        self.book.merge(LAYOUT, iou_plain, &activated, &refind, newly_lost, &newly_removed);

        let book = &self.book;
        book.tracked
            .iter()
            .filter(|&&h| book.arena[h].activated)
            .map(|&h| {
                let m = &book.arena[h].mean;
                let (x1, y1, x2, y2) = (m[0] - m[2] / 2.0, m[1] - m[3] / 2.0, m[0] + m[2] / 2.0, m[1] + m[3] / 2.0);
                TrackOutput { id: book.arena[h].id, tlwh: [x1, y1, x2 - x1, y2 - y1], score: book.arena[h].score }
            })
            .collect()
    }

    /// Entries in the shared memory (for tests of its bound).
    #[cfg(test)]
    fn memory_len(&self) -> usize {
        self.memory.len()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::track::TrackerKind;

    fn cfg(buffer: u32) -> TrackerConfig {
        TrackerConfig { buffer, ..TrackerConfig::botfacesort() }
    }

    fn det(x: f64, feat: &[f64]) -> Detection {
        Detection { tlwh: [x, 10.0, 20.0, 20.0], score: 0.9, feature: Some(feat.to_vec()) }
    }

    #[test]
    fn the_buffer_is_not_scaled_by_the_frame_rate() {
        let c = TrackerConfig { frame_rate: 15.0, ..cfg(120) };
        assert_eq!(c.kind, TrackerKind::BotFaceSort);
        assert_eq!(c.max_time_lost(), 120);
    }

    #[test]
    fn a_track_with_no_entry_left_in_the_memory_costs_zero_against_any_face() {
        let mut t = FaceTracker::new(cfg(30));
        t.update(&[det(0.0, &[1.0, 0.0])], false);
        assert_eq!(t.memory_len(), 1);
        // Another track's 1,000 updates push the first track's only entry out.
        t.update(&[det(0.0, &[1.0, 0.0]), det(500.0, &[0.0, 1.0])], false);
        let first = t.book.tracked[0];
        for _ in 0..MEMORY_LEN {
            let h = t.book.tracked[1];
            t.push_feature(h, &[0.0, 1.0]);
        }
        assert!(t.memory.iter().all(|e| e.id != t.book.arena[first].id));
        let far = Det { xywh: [0.0; 4], xyxy: [0.0; 4], score: 1.0, feat: vec![0.0, 1.0], norm: 1.0 };
        // An orthogonal face costs 0 for the forgotten track, 0 for the other (same vector).
        let e = t.appearance(&[first, t.book.tracked[1]], &[&far], None);
        assert_eq!(e, vec![0.0, 0.0]);
        // A face of the other direction costs the remembered track 1 (over the threshold).
        let opposite = Det { feat: vec![1.0, 0.0], ..far };
        assert_eq!(t.appearance(&[first, t.book.tracked[1]], &[&opposite], None), vec![0.0, 1.0]);
        assert_eq!(t.memory_len(), MEMORY_LEN);
    }

    #[test]
    fn iou_has_no_plus_one_pixel() {
        // Two 10×10 boxes overlapping by 5 px: 50 / 150 without the +1 (cython_bbox gives 66/176).
        let v = iou_plain(&[0.0, 0.0, 10.0, 10.0], &[5.0, 0.0, 15.0, 10.0]);
        assert!((v - 50.0 / 150.0).abs() < 1e-15, "{v}");
    }

    #[test]
    fn every_leftover_detection_starts_a_track_and_unmatched_ones_go_lost_not_removed() {
        let mut t = FaceTracker::new(cfg(30));
        // A low score still starts a track: no birth threshold.
        let low = Detection { score: 0.05, ..det(0.0, &[1.0, 0.0]) };
        let out = t.update(&[low], false);
        assert_eq!(out.len(), 1, "born on the first call: activated at once");
        // Frame 2: a track born now is unconfirmed; frame 3 without it makes it Lost, not Removed.
        t.update(&[det(0.0, &[1.0, 0.0]), det(300.0, &[0.0, 1.0])], false);
        let newborn = *t.book.tracked.last().unwrap();
        assert!(!t.book.arena[newborn].activated);
        t.update(&[det(0.0, &[1.0, 0.0])], false);
        assert_eq!(t.book.arena[newborn].state, State::Lost);
        assert!(t.book.lost.contains(&newborn));
        // It comes back in stage 1 and is then output (activated by the re-find).
        let out = t.update(&[det(0.0, &[1.0, 0.0]), det(300.0, &[0.0, 1.0])], false);
        assert!(out.iter().any(|o| o.id == t.book.arena[newborn].id), "{out:?}");
    }

    #[test]
    fn a_shot_change_matches_on_appearance_alone_and_restarts_the_filter() {
        let mut t = FaceTracker::new(cfg(30));
        t.update(&[det(0.0, &[1.0, 0.0])], false);
        t.update(&[det(2.0, &[1.0, 0.0])], false);
        // The face jumps across the image: no overlap, but the same appearance.
        let out = t.update(&[det(400.0, &[1.0, 0.0])], true);
        assert_eq!(out.len(), 1);
        assert_eq!(out[0].id, 1, "kept its id");
        assert!((out[0].tlwh[0] - 400.0).abs() < 1e-9, "filter restarted at the detection: {:?}", out[0].tlwh);
        // Without one, stage 2 still matches it on appearance, but the filter is updated, not restarted.
        let mut u = FaceTracker::new(cfg(30));
        u.update(&[det(0.0, &[1.0, 0.0])], false);
        u.update(&[det(2.0, &[1.0, 0.0])], false);
        let out = u.update(&[det(400.0, &[1.0, 0.0])], false);
        assert!(out.iter().all(|o| o.id != 1 || (o.tlwh[0] - 400.0).abs() > 1.0));
    }
}

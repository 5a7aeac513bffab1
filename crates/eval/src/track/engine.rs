//! The association engine ByteTrack and BoT-SORT share, with their differences as switches, and
//! the track book every tracker keeps (BoT-FaceSORT's association is in `botfacesort.rs`).
//! Tracks live in one arena; the tracked/lost lists hold handles in the official list order,
//! because that order decides matrix rows, tie-breaks and output order.

use std::collections::HashSet;

use super::assign::linear_assignment;
use super::kalman::{Layout, Mat8, Vec8};
use super::{TrackerConfig, TrackerKind, iou_plus_one};

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) enum State {
    Tracked,
    Lost,
    Removed,
}

#[derive(Clone, Debug)]
pub(super) struct Track {
    pub(super) id: u64,
    pub(super) state: State,
    pub(super) activated: bool,
    pub(super) score: f64,
    pub(super) start_frame: u32,
    pub(super) frame_id: u32,
    pub(super) mean: Vec8,
    pub(super) cov: Mat8,
    pub(super) smooth_feat: Option<Vec<f64>>,
}

/// One detection: `left, top, width, height`, score, and an appearance vector when ReID is on.
#[derive(Clone, Debug, PartialEq)]
pub struct Detection {
    pub tlwh: [f64; 4],
    pub score: f64,
    pub feature: Option<Vec<f64>>,
}

/// A track reported for a frame: its Kalman posterior box and the last matched score.
#[derive(Clone, Debug, PartialEq)]
pub struct TrackOutput {
    pub id: u64,
    pub tlwh: [f64; 4],
    pub score: f64,
}

/// A detection inside one update: its box as the official code holds it, and its feature.
struct Det {
    tlwh: [f64; 4],
    tlbr: [f64; 4],
    score: f64,
    feat: Option<Vec<f64>>,
}

/// Every track a tracker made, and its tracked and lost lists in the official order.
#[derive(Default)]
pub(super) struct Book {
    pub(super) arena: Vec<Track>,
    pub(super) tracked: Vec<usize>,
    pub(super) lost: Vec<usize>,
    /// Ids of removed tracks (the official `removed_stracks`, used only by id).
    /// Ids of removed tracks, indexed by id (ids count up from 1).
    pub(super) removed_ids: Vec<bool>,
    pub(super) frame_id: u32,
    pub(super) next_id: u64,
}

impl Book {
    pub(super) fn is_idle(&self) -> bool {
        self.tracked.is_empty() && self.lost.is_empty()
    }

    pub(super) fn tlwh_of(&self, layout: Layout, h: usize) -> [f64; 4] {
        layout.tlwh(&self.arena[h].mean)
    }

    /// Kalman predict for the pool; a track not tracked has its size velocity zeroed first
    /// (ByteTrack's h velocity; BoT-SORT's w and h velocities), as both official codes do.
    pub(super) fn predict(&mut self, layout: Layout, pool: &[usize]) {
        for &h in pool {
            let t = &mut self.arena[h];
            if t.state != State::Tracked {
                t.mean[7] = 0.0;
                if layout == Layout::Xywh {
                    t.mean[6] = 0.0;
                }
            }
            layout.predict(&mut t.mean, &mut t.cov);
        }
    }

    /// A new track from a detection's measurement `z`, activated at once only on the first frame.
    pub(super) fn birth(&mut self, layout: Layout, z: [f64; 4], score: f64, feat: Option<Vec<f64>>) -> usize {
        self.next_id += 1;
        let (mean, cov) = layout.initiate(z);
        self.arena.push(Track {
            id: self.next_id,
            state: State::Tracked,
            activated: self.frame_id == 1,
            score,
            start_frame: self.frame_id,
            frame_id: self.frame_id,
            mean,
            cov,
            smooth_feat: feat,
        });
        self.arena.len() - 1
    }

    /// Lost tracks (the list as it was before this frame) older than `max_time_lost` become Removed.
    pub(super) fn age_out(&mut self, max_time_lost: u32, newly_removed: &mut Vec<usize>) {
        for &h in &self.lost {
            if self.frame_id - self.arena[h].frame_id > max_time_lost {
                self.arena[h].state = State::Removed;
                newly_removed.push(h);
            }
        }
    }

    /// Merge the lists in the official order. Removed ids of this frame apply to the lost list
    /// only from the next frame on, as in the official code.
    pub(super) fn merge(
        &mut self,
        layout: Layout,
        iou: fn(&[f64; 4], &[f64; 4]) -> f64,
        activated: &[usize],
        refind: &[usize],
        newly_lost: Vec<usize>,
        newly_removed: &[usize],
    ) {
        let mut tracked_now: Vec<usize> = self.tracked.iter().copied().filter(|&h| self.arena[h].state == State::Tracked).collect();
        tracked_now = joint(&self.arena, &tracked_now, activated);
        tracked_now = joint(&self.arena, &tracked_now, refind);
        let mut lost_now = sub(&self.arena, &self.lost, &tracked_now);
        lost_now.extend(newly_lost);
        let removed = &self.removed_ids;
        lost_now.retain(|&h| !removed.get(self.arena[h].id as usize).copied().unwrap_or(false));
        for &h in newly_removed {
            let id = self.arena[h].id as usize;
            if self.removed_ids.len() <= id {
                self.removed_ids.resize(id + 1, false);
            }
            self.removed_ids[id] = true;
        }
        let (t, l) = self.remove_duplicates(layout, iou, &tracked_now, &lost_now);
        self.tracked = t;
        self.lost = l;
    }

    /// Tracked/lost pairs with 1 − IoU < 0.15: the younger one goes (a tie drops the tracked one).
    fn remove_duplicates(&self, layout: Layout, iou: fn(&[f64; 4], &[f64; 4]) -> f64, a: &[usize], b: &[usize]) -> (Vec<usize>, Vec<usize>) {
        let mut drop_a = vec![false; a.len()];
        let mut drop_b = vec![false; b.len()];
        for (p, &ha) in a.iter().enumerate() {
            let ba = tlbr(&self.tlwh_of(layout, ha));
            for (q, &hb) in b.iter().enumerate() {
                if 1.0 - iou(&ba, &tlbr(&self.tlwh_of(layout, hb))) < 0.15 {
                    let (ta, tb) = (&self.arena[ha], &self.arena[hb]);
                    let age_a = i64::from(ta.frame_id) - i64::from(ta.start_frame);
                    let age_b = i64::from(tb.frame_id) - i64::from(tb.start_frame);
                    if age_a > age_b { drop_b[q] = true } else { drop_a[p] = true }
                }
            }
        }
        let keep = |v: &[usize], d: &[bool]| v.iter().zip(d).filter(|(_, x)| !**x).map(|(h, _)| *h).collect();
        (keep(a, &drop_a), keep(b, &drop_b))
    }
}

/// ByteTrack or BoT-SORT.
pub(super) struct Classic {
    cfg: TrackerConfig,
    layout: Layout,
    book: Book,
    max_time_lost: u32,
}

pub(super) fn normalize(v: &mut [f64]) {
    let n = v.iter().map(|x| x * x).sum::<f64>().sqrt();
    if n > 0.0 {
        for x in v {
            *x /= n;
        }
    }
}

pub(super) fn tlbr(t: &[f64; 4]) -> [f64; 4] {
    [t[0], t[1], t[0] + t[2], t[1] + t[3]]
}

impl Classic {
    pub(super) fn new(cfg: TrackerConfig) -> Self {
        let layout = match cfg.kind {
            TrackerKind::ByteTrack => Layout::Xyah,
            _ => Layout::Xywh,
        };
        let max_time_lost = cfg.max_time_lost();
        Self { cfg, layout, book: Book::default(), max_time_lost }
    }

    fn tlwh_of(&self, h: usize) -> [f64; 4] {
        self.book.tlwh_of(self.layout, h)
    }

    fn uses_reid(&self) -> bool {
        self.cfg.kind == TrackerKind::BotSort && self.cfg.reid
    }

    /// Cost rows = tracks, cols = dets: 1 − IoU, optionally fused with scores and ReID.
    fn cost(&self, tracks: &[usize], dets: &[&Det], fuse: bool, reid: bool) -> Vec<f64> {
        let mut c = Vec::with_capacity(tracks.len() * dets.len());
        for &t in tracks {
            let tb = tlbr(&self.tlwh_of(t));
            for d in dets {
                let iou_dist = 1.0 - iou_plus_one(&tb, &d.tlbr);
                let gated = iou_dist > self.cfg.proximity_thresh;
                let mut cost = if fuse { 1.0 - (1.0 - iou_dist) * d.score } else { iou_dist };
                if reid {
                    let emb = match (&self.book.arena[t].smooth_feat, &d.feat) {
                        (Some(a), Some(b)) => {
                            let dot: f64 = a.iter().zip(b).map(|(x, y)| x * y).sum();
                            let na = a.iter().map(|x| x * x).sum::<f64>().sqrt();
                            let nb = b.iter().map(|x| x * x).sum::<f64>().sqrt();
                            (1.0 - dot / (na * nb)).max(0.0) / 2.0
                        }
                        _ => 0.0,
                    };
                    let emb = if emb > self.cfg.appearance_thresh || gated { 1.0 } else { emb };
                    cost = cost.min(emb);
                }
                c.push(cost);
            }
        }
        c
    }

    fn update_track(&mut self, h: usize, d: &Det) {
        let z = self.layout.measure(d.tlwh);
        let frame = self.book.frame_id;
        let t = &mut self.book.arena[h];
        self.layout.update(&mut t.mean, &mut t.cov, z);
        t.state = State::Tracked;
        t.activated = true;
        t.frame_id = frame;
        t.score = d.score;
        if let Some(f) = &d.feat {
            let mut f = f.clone();
            normalize(&mut f);
            match &mut t.smooth_feat {
                Some(s) => {
                    for (x, y) in s.iter_mut().zip(&f) {
                        *x = 0.9 * *x + (1.0 - 0.9) * y;
                    }
                    normalize(s);
                }
                None => t.smooth_feat = Some(f),
            }
        }
    }

    pub(super) fn is_idle(&self) -> bool {
        self.book.is_idle()
    }

    pub(super) fn advance_idle(&mut self, n: u32) {
        self.book.frame_id += n;
    }

    /// One frame. Returns the tracks the official code reports for it.
    pub(super) fn update(&mut self, detections: &[Detection]) -> Vec<TrackOutput> {
        self.book.frame_id += 1;
        let reid = self.uses_reid();
        let cfg = self.cfg.clone();
        let make = |d: &Detection, with_feat: bool| {
            let tlbr = [d.tlwh[0], d.tlwh[1], d.tlwh[0] + d.tlwh[2], d.tlwh[1] + d.tlwh[3]];
            let tlwh = [tlbr[0], tlbr[1], tlbr[2] - tlbr[0], tlbr[3] - tlbr[1]];
            let feat = d.feature.clone().filter(|_| with_feat).map(|mut f| {
                normalize(&mut f);
                normalize(&mut f);
                f
            });
            Det { tlwh, tlbr, score: d.score, feat }
        };
        let high: Vec<Det> = detections.iter().filter(|d| d.score > cfg.high_thresh).map(|d| make(d, reid)).collect();
        let low: Vec<Det> = detections.iter().filter(|d| d.score > cfg.low_thresh && d.score < cfg.high_thresh).map(|d| make(d, false)).collect();

        let mut activated: Vec<usize> = Vec::new();
        let mut refind: Vec<usize> = Vec::new();
        let mut newly_lost: Vec<usize> = Vec::new();
        let mut newly_removed: Vec<usize> = Vec::new();

        let (unconfirmed, tracked): (Vec<usize>, Vec<usize>) = self.book.tracked.iter().partition(|h| !self.book.arena[**h].activated);
        let pool = joint(&self.book.arena, &tracked, &self.book.lost);
        self.book.predict(self.layout, &pool);

        // First association: tracked + lost against high detections.
        let high_refs: Vec<&Det> = high.iter().collect();
        let c1 = self.cost(&pool, &high_refs, cfg.fuse_score, reid);
        let a1 = linear_assignment(&c1, pool.len(), high.len(), cfg.match_thresh);
        for &(ti, di) in &a1.matches {
            let h = pool[ti];
            let was_tracked = self.book.arena[h].state == State::Tracked;
            self.update_track(h, &high[di]);
            if was_tracked { activated.push(h) } else { refind.push(h) }
        }

        // Second association: the still-tracked against low detections, IoU only.
        let r_tracked: Vec<usize> = a1.unmatched_rows.iter().map(|&i| pool[i]).filter(|&h| self.book.arena[h].state == State::Tracked).collect();
        let low_refs: Vec<&Det> = low.iter().collect();
        let c2 = self.cost(&r_tracked, &low_refs, false, false);
        let a2 = linear_assignment(&c2, r_tracked.len(), low.len(), 0.5);
        for &(ti, di) in &a2.matches {
            self.update_track(r_tracked[ti], &low[di]);
            activated.push(r_tracked[ti]);
        }
        for &ti in &a2.unmatched_rows {
            let h = r_tracked[ti];
            if self.book.arena[h].state != State::Lost {
                self.book.arena[h].state = State::Lost;
                newly_lost.push(h);
            }
        }

        // Unconfirmed tracks (born last frame) against the high detections left over.
        let rest: Vec<&Det> = a1.unmatched_cols.iter().map(|&i| &high[i]).collect();
        let c3 = self.cost(&unconfirmed, &rest, cfg.fuse_score, reid);
        let a3 = linear_assignment(&c3, unconfirmed.len(), rest.len(), 0.7);
        for &(ti, di) in &a3.matches {
            self.update_track(unconfirmed[ti], rest[di]);
            activated.push(unconfirmed[ti]);
        }
        for &ti in &a3.unmatched_rows {
            let h = unconfirmed[ti];
            self.book.arena[h].state = State::Removed;
            newly_removed.push(h);
        }

        // New tracks.
        for &di in &a3.unmatched_cols {
            if rest[di].score < cfg.new_track_thresh {
                continue;
            }
            let h = self.book.birth(self.layout, self.layout.measure(rest[di].tlwh), rest[di].score, rest[di].feat.clone());
            activated.push(h);
        }

        self.book.age_out(self.max_time_lost, &mut newly_removed);
        self.book.merge(self.layout, iou_plus_one, &activated, &refind, newly_lost, &newly_removed);

        let book = &self.book;
        book.tracked
            .iter()
            .filter(|&&h| cfg.kind == TrackerKind::BotSort || book.arena[h].activated)
            .map(|&h| TrackOutput { id: book.arena[h].id, tlwh: self.tlwh_of(h), score: book.arena[h].score })
            .collect()
    }
}

/// Below this many id comparisons a scan beats hashing (lists of a few dozen tracks).
const SCAN_MAX: usize = 1024;

/// `a`, then the items of `b` whose id is not in it yet.
pub(super) fn joint(arena: &[Track], a: &[usize], b: &[usize]) -> Vec<usize> {
    let mut out = a.to_vec();
    if (a.len() + b.len()) * b.len() <= SCAN_MAX {
        for &h in b {
            let id = arena[h].id;
            if !out.iter().any(|&o| arena[o].id == id) {
                out.push(h);
            }
        }
        return out;
    }
    let mut seen: HashSet<u64> = a.iter().map(|&h| arena[h].id).collect();
    for &h in b {
        if seen.insert(arena[h].id) {
            out.push(h);
        }
    }
    out
}

/// `a` without the ids in `b`, order kept.
pub(super) fn sub(arena: &[Track], a: &[usize], b: &[usize]) -> Vec<usize> {
    if a.len() * b.len() <= SCAN_MAX {
        return a.iter().copied().filter(|&h| !b.iter().any(|&o| arena[o].id == arena[h].id)).collect();
    }
    let ids: HashSet<u64> = b.iter().map(|&h| arena[h].id).collect();
    a.iter().copied().filter(|&h| !ids.contains(&arena[h].id)).collect()
}

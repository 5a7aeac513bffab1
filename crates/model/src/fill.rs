//! Proposal-guided fill between keyframes: the path through the detector's proposals that best
//! joins two keyframes (VATIC, Vondrick et al. IJCV 2013: a tracker constrained by *both*
//! ends), instead of the straight line of linear interpolation.
//!
//! The path is a shortest path over a DAG whose nodes are the start keyframe, every proposal
//! of the frames in between, and the end keyframe; an edge joins two nodes of increasing frame,
//! `k` frames apart. Its cost says how unlikely it is that one person went from one box to the
//! other (negative log-likelihoods, loosely):
//! - motion: `motion · (1 − IoU) + (d / (σ·s))² / k` — `d` the centres' distance, `s` the boxes'
//!   size (root of the mean area): a random walk of σ box sizes per frame, so a jump to a box
//!   across the image costs hundreds while a fast walker's step costs tenths;
//! - shape and appearance: `size · |ln(area ratio)| + appearance · (1 − cos)/2` (features where
//!   the proposals carry them);
//! - `skip` for every frame jumped over without a proposal (a miss of the detector), scaled
//!   down in gaps shorter than `trust_line_below` frames (between close keyframes the line is
//!   good evidence itself);
//! - for the proposal it lands on, `score · (1 − detector score)` and `line · (1 − IoU)` with
//!   the straight line's box at its frame. Proposals that do not overlap the line's box at all
//!   are no candidates.
//!
//! The line term is what real crowds asked for: on the MOT17 training sequences (MPNTrack's
//! boxes as proposals, `footing effort`) a fill free to follow any consistent chain of boxes
//! followed other people through occlusions and needed several times *more* keyframes than
//! linear interpolation (docs/benchmarks.md, "Annotation effort"). Held near the line it refines the line where proposals agree with it — sway,
//! gait, a hand-held camera — and does not follow a U-turn between two keyframes at one place:
//! that still takes a keyframe. Appearance features (pre-fill with a ReID model) let it follow
//! further.
//!
//! Three corrections make the detector's boxes the annotator's (docs/benchmarks.md has what each
//! was worth): proposals are moved into the keyframes' box convention (`Convention`); a gap
//! whose keyframes the detector does not find at both ends stays linear; the chosen path's
//! offsets from the line are smoothed with a width chosen per gap (`refine`). And a whole track
//! chooses between the fill and the line by its own keyframes ([`proposals_win`]): each keyframe
//! between two others is predicted both ways with itself left out, as cross-validation would.
//!
//! Frames jumped over are interpolated linearly between the two nodes. Between proposals an
//! edge jumps at most `max_skip` frames; from the start keyframe and into the end keyframe any
//! distance is allowed, so the straight line from keyframe to keyframe is always a path and a
//! track may go unseen at either end of the gap.

use crate::model::{BBox, Keyframe, Proposal, Source, Target, Track};

/// The weights of the path cost (see the module documentation).
#[derive(Clone, Debug)]
pub struct FillParams {
    pub motion: f64,
    /// Box sizes per frame a person plausibly moves.
    pub sigma: f64,
    pub size: f64,
    pub appearance: f64,
    pub score: f64,
    /// Weight of `1 − IoU` between a proposal and the straight line's box at its frame.
    pub line: f64,
    pub skip: f64,
    pub max_skip: u32,
    /// Gaps shorter than this many frames scale `skip` down in proportion.
    pub trust_line_below: u32,
    /// Proposals considered per frame, the highest-scoring first.
    pub per_frame: usize,
    /// The largest σ, in frames, of the smoothing of the path's offsets from the line (0: off).
    pub smooth: f64,
    /// Weight of each keyframe (offset 0) in that smoothing, against 1 per proposal.
    pub anchor_weight: f64,
}

impl Default for FillParams {
    fn default() -> Self {
        Self {
            motion: 0.5,
            sigma: 0.25,
            size: 0.5,
            appearance: 0.5,
            score: 0.3,
            line: 3.0,
            skip: 1.0,
            max_skip: 25,
            trust_line_below: 25,
            per_frame: 32,
            smooth: 8.0,
            anchor_weight: 2.0,
        }
    }
}

/// A box the fill may pass through: a proposal's box, score and appearance.
#[derive(Clone, Copy, Debug)]
pub struct Candidate<'a> {
    pub bbox: BBox,
    pub score: f64,
    pub feature: Option<&'a [f32]>,
}

/// One filled frame: its box and how far the fill trusts it — the proposal's score times how
/// well the box continues the path around it; 0 where no proposal supports the frame.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Filled {
    pub frame: u32,
    pub bbox: BBox,
    pub confidence: f64,
}

/// A target's proposals by frame, each frame's highest-scoring first, for repeated fills.
pub struct ProposalIndex<'a> {
    start: u32,
    /// `frames[f - start]` is a range into `items`.
    frames: Vec<std::ops::Range<usize>>,
    items: Vec<Candidate<'a>>,
}

impl<'a> ProposalIndex<'a> {
    pub fn new(proposals: &'a [Proposal], target: Target, per_frame: usize) -> Self {
        let mut mine: Vec<&Proposal> = proposals.iter().filter(|p| p.target == target && p.bbox.w > 0.0 && p.bbox.h > 0.0).collect();
        mine.sort_by(|a, b| a.frame.cmp(&b.frame).then(b.score.total_cmp(&a.score)));
        let Some(first) = mine.first().map(|p| p.frame) else { return Self { start: 0, frames: Vec::new(), items: Vec::new() } };
        let last = mine.last().map_or(first, |p| p.frame);
        let mut frames = vec![0..0; (last - first + 1) as usize];
        let mut items = Vec::with_capacity(mine.len());
        let mut i = 0;
        while i < mine.len() {
            let f = mine[i].frame;
            let begin = items.len();
            let mut j = i;
            while j < mine.len() && mine[j].frame == f {
                if j - i < per_frame {
                    items.push(Candidate { bbox: mine[j].bbox, score: mine[j].score, feature: mine[j].feature.as_deref() });
                }
                j += 1;
            }
            frames[(f - first) as usize] = begin..items.len();
            i = j;
        }
        Self { start: first, frames, items }
    }

    /// The candidates at `frame` (none outside the proposals' span).
    pub fn at(&self, frame: u32) -> &[Candidate<'a>] {
        frame.checked_sub(self.start).and_then(|i| self.frames.get(i as usize)).map_or(&[], |r| &self.items[r.clone()])
    }

    pub fn is_empty(&self) -> bool {
        self.items.is_empty()
    }
}

fn step_cost(a: &Candidate, b: &Candidate, k: u32, p: &FillParams) -> f64 {
    let (aa, ab) = (a.bbox.area(), b.bbox.area());
    let scale = ((aa + ab) / 2.0).sqrt().max(1.0) * p.sigma;
    let (ca, cb) = (a.bbox.center(), b.bbox.center());
    let d = ((ca.0 - cb.0).powi(2) + (ca.1 - cb.1).powi(2)).sqrt() / scale;
    let mut c = p.motion * (1.0 - a.bbox.iou(&b.bbox)) + d * d / f64::from(k.clamp(1, p.max_skip + 1));
    if aa > 0.0 && ab > 0.0 {
        c += p.size * (ab / aa).ln().abs();
    }
    if let (Some(fa), Some(fb)) = (a.feature, b.feature)
        && fa.len() == fb.len()
    {
        c += p.appearance * (1.0 - cosine(fa, fb)) / 2.0;
    }
    c + p.skip * f64::from(k.saturating_sub(1))
}

fn cosine(a: &[f32], b: &[f32]) -> f64 {
    let (mut ab, mut aa, mut bb) = (0.0f64, 0.0f64, 0.0f64);
    for (x, y) in a.iter().zip(b) {
        let (x, y) = (f64::from(*x), f64::from(*y));
        ab += x * y;
        aa += x * x;
        bb += y * y;
    }
    if aa <= 0.0 || bb <= 0.0 { 0.0 } else { ab / (aa.sqrt() * bb.sqrt()) }
}

/// Fill the frames strictly between keyframe boxes `start` (frame `a`) and `end` (frame `b`).
/// Returns one entry per frame `a+1..b`, in order.
pub fn fill_gap(a: u32, start: BBox, b: u32, end: BBox, proposals: &ProposalIndex, p: &FillParams) -> Vec<Filled> {
    if b <= a + 1 {
        return Vec::new();
    }
    // Where the detector does not find the keyframe's person at both ends (hidden, cut by the
    // image border, an amodal box around a half-visible body), its boxes between them are no
    // evidence of that person: the line.
    let (Some(on_a), Some(on_b)) = (on_keyframe(proposals, a, &start), on_keyframe(proposals, b, &end)) else { return linear_gap(a, start, b, end) };
    let convention = Convention::between(a, &start, &on_a, b, &end, &on_b);
    // Nodes in frame order: 0 = start, then each frame's candidates, last = end. A keyframe
    // looks like the proposal on its person.
    let mut nodes: Vec<(u32, Candidate)> = vec![(a, Candidate { bbox: start, score: 1.0, feature: on_a.feature })];
    for f in a + 1..b {
        // A proposal that does not overlap the line's box costs `line` (3) on its own, more
        // than the frame's `skip` (1): not a candidate, which keeps crowded frames small.
        let lin = start.lerp(&end, f64::from(f - a) / f64::from(b - a));
        let annotated = proposals.at(f).iter().map(|c| Candidate { bbox: convention.apply(f, &c.bbox), ..*c });
        nodes.extend(annotated.filter(|c| p.line <= p.skip || c.bbox.iou(&lin) > 0.0).map(|c| (f, c)));
    }
    nodes.push((b, Candidate { bbox: end, score: 1.0, feature: on_b.feature }));
    // Between close keyframes the line itself is good evidence: skipping the proposals there
    // costs less, so they replace the line only where they agree with it well.
    let p = &FillParams { skip: p.skip * (f64::from(b - a) / f64::from(p.trust_line_below.max(1))).min(1.0), ..p.clone() };
    let n = nodes.len();
    let mut dist = vec![f64::INFINITY; n];
    let mut prev = vec![usize::MAX; n];
    dist[0] = 0.0;
    for v in 1..n {
        let (fv, cv) = nodes[v];
        let unary = if v == n - 1 {
            0.0
        } else {
            let lin = start.lerp(&end, f64::from(fv - a) / f64::from(b - a));
            p.score * (1.0 - cv.score.clamp(0.0, 1.0)) + p.line * (1.0 - cv.bbox.iou(&lin))
        };
        // Predecessors: every node within `max_skip + 1` frames (the end keyframe: every node),
        // and the start keyframe from any distance.
        let from = if v == n - 1 { 1 } else { nodes.partition_point(|x| x.0 + p.max_skip + 1 < fv).max(1) };
        let upto = nodes.partition_point(|x| x.0 < fv);
        let mut best = step_cost(&nodes[0].1, &cv, fv - a, p) + unary;
        let mut arg = 0;
        for u in from..upto {
            let (fu, cu) = nodes[u];
            let c = dist[u] + step_cost(&cu, &cv, fv - fu, p) + unary;
            if c < best {
                (best, arg) = (c, u);
            }
        }
        dist[v] = best;
        prev[v] = arg;
    }
    let mut path = vec![n - 1];
    while let Some(&u) = path.last().filter(|&&u| u != 0) {
        path.push(prev[u]);
    }
    path.reverse();
    let mut out = Vec::with_capacity((b - a - 1) as usize);
    for w in 0..path.len() - 1 {
        let (fu, cu) = nodes[path[w]];
        let (fv, cv) = nodes[path[w + 1]];
        for f in fu + 1..fv {
            let t = f64::from(f - fu) / f64::from(fv - fu);
            out.push(Filled { frame: f, bbox: cu.bbox.lerp(&cv.bbox, t), confidence: 0.0 });
        }
        if fv < b {
            // How well the proposal continues the path: against the line from its neighbours.
            let (fn_, cn) = nodes[path[w + 2]];
            let t = f64::from(fv - fu) / f64::from(fn_ - fu);
            let fit = cv.bbox.iou(&cu.bbox.lerp(&cn.bbox, t));
            out.push(Filled { frame: fv, bbox: cv.bbox, confidence: cv.score.clamp(0.0, 1.0) * fit });
        }
    }
    refine(a, start, b, end, &mut out, p);
    out
}

/// The proposal on a keyframe's person: the best overlap at that frame, if it is at least 0.5.
fn on_keyframe<'a>(proposals: &ProposalIndex<'a>, frame: u32, k: &BBox) -> Option<Candidate<'a>> {
    proposals.at(frame).iter().map(|c| (c.bbox.iou(k), c)).filter(|(iou, _)| *iou >= 0.5).max_by(|x, y| x.0.total_cmp(&y.0)).map(|(_, c)| *c)
}

/// Box edges as offsets from a reference box, in units of its width and height.
fn offsets(bbox: &BBox, from: &BBox) -> [f64; 4] {
    let (w, h) = (from.w.max(1.0), from.h.max(1.0));
    [(bbox.x - from.x) / w, (bbox.y - from.y) / h, (bbox.x + bbox.w - from.x - from.w) / w, (bbox.y + bbox.h - from.y - from.h) / h]
}

fn apply(from: &BBox, o: [f64; 4]) -> BBox {
    if o == [0.0; 4] {
        return *from;
    }
    let (w, h) = (from.w.max(1.0), from.h.max(1.0));
    let (x1, y1) = (from.x + o[0] * w, from.y + o[1] * h);
    let (x2, y2) = (from.x + from.w + o[2] * w, from.y + from.h + o[3] * h);
    BBox::new(x1, y1, (x2 - x1).max(1.0), (y2 - y1).max(1.0))
}

/// The detector's box convention is not the annotator's (a looser or tighter box, the feet cut):
/// the keyframes say by how much — the offset of the proposal on the keyframe's person at each
/// end, interpolated across the gap, turns every proposal into the annotator's convention before
/// the path is chosen.
struct Convention {
    a: u32,
    b: u32,
    at_a: [f64; 4],
    at_b: [f64; 4],
}

impl Convention {
    /// From the keyframes at `a` and `b` and the proposals found on them.
    fn between(a: u32, start: &BBox, on_a: &Candidate, b: u32, end: &BBox, on_b: &Candidate) -> Self {
        Self { a, b, at_a: offsets(start, &on_a.bbox), at_b: offsets(end, &on_b.bbox) }
    }

    fn apply(&self, frame: u32, bbox: &BBox) -> BBox {
        let t = f64::from(frame.saturating_sub(self.a)) / f64::from((self.b - self.a).max(1));
        apply(bbox, std::array::from_fn(|i| self.at_a[i] + (self.at_b[i] - self.at_a[i]) * t))
    }
}

/// Detector boxes jitter from frame to frame while people move smoothly: the path's offsets
/// from the straight line are smoothed by a local quadratic fit (Savitzky–Golay with Gaussian
/// weights; the keyframes count as offset 0 with `anchor_weight`, frames no proposal supports
/// barely at all). How much to smooth depends on the detector: exact boxes on a gait sway
/// want none, a jittery detector a lot. So each gap picks its σ from 1/8, 1/4, 1/2 and all of
/// `smooth` by leave-one-out: how well the fit from the *other* frames predicts each proposal
/// (the classic bandwidth choice, here on the gap's own proposals; see `TOLERANCE`).
/// The largest σ whose leave-one-out error is within this factor of the smallest wins: real
/// detector errors are correlated over frames, which makes leave-one-out undersmooth (on the
/// MOT17 and TUD-Campus effort runs the smallest-error σ needed more keyframes: docs/benchmarks.md).
const TOLERANCE: f64 = 1.5;

fn refine(a: u32, start: BBox, b: u32, end: BBox, out: &mut [Filled], p: &FillParams) {
    let line = |f: u32| start.lerp(&end, f64::from(f - a) / f64::from(b - a));
    // Offsets from the line, with each frame's weight in the smoothing.
    let obs: Vec<([f64; 4], f64)> = out.iter().map(|f| (offsets(&f.bbox, &line(f.frame)), if f.confidence > 0.0 { 1.0 } else { 0.05 })).collect();
    let fit_at = |i: usize, sigma: f64, leave_out: bool| {
        let reach = (3.0 * sigma).ceil() as i64;
        let kernel = |d: i64| (-0.5 * (d as f64 / sigma).powi(2)).exp();
        let mut fit = LocalQuadratic::default();
        for j in (i as i64 - reach).max(0)..=(i as i64 + reach).min(obs.len() as i64 - 1) {
            if leave_out && j == i as i64 {
                continue;
            }
            let (o, w) = obs[j as usize];
            fit.add((j - i as i64) as f64, kernel(j - i as i64) * w, o);
        }
        // The keyframes at both ends (obs[i] is frame a + 1 + i): offset 0.
        for d in [-(i as i64) - 1, obs.len() as i64 - i as i64] {
            if d.abs() <= reach {
                fit.add(d as f64, kernel(d) * p.anchor_weight, [0.0; 4]);
            }
        }
        fit.value_at_zero()
    };
    let supported: Vec<usize> = (0..obs.len()).filter(|&i| obs[i].1 >= 1.0).collect();
    let sigma = if p.smooth <= 0.0 || supported.len() < 5 {
        None
    } else {
        let loo = |sigma: f64| supported.iter().map(|&i| fit_at(i, sigma, true).iter().zip(&obs[i].0).map(|(x, y)| (x - y).powi(2)).sum::<f64>()).sum::<f64>();
        let errors: Vec<(f64, f64)> = [p.smooth / 8.0, p.smooth / 4.0, p.smooth / 2.0, p.smooth].into_iter().map(|s| (loo(s), s)).collect();
        let best = errors.iter().map(|e| e.0).fold(f64::INFINITY, f64::min);
        errors.iter().rev().find(|e| e.0 <= TOLERANCE * best).copied()
    };
    let Some((_, sigma)) = sigma else { return };
    for (i, f) in out.iter_mut().enumerate() {
        f.bbox = apply(&line(f.frame), fit_at(i, sigma, false));
    }
}

/// Weighted least squares of `o(d) ≈ c0 + c1·d + c2·d²` for four coordinates at once.
#[derive(Default)]
struct LocalQuadratic {
    /// Σ w·dⁿ for n = 0..4.
    s: [f64; 5],
    /// Σ w·dⁿ·o for n = 0..2, per coordinate.
    t: [[f64; 4]; 3],
}

impl LocalQuadratic {
    fn add(&mut self, d: f64, w: f64, o: [f64; 4]) {
        let mut dn = 1.0;
        for n in 0..5 {
            self.s[n] += w * dn;
            if n < 3 {
                for c in 0..4 {
                    self.t[n][c] += w * dn * o[c];
                }
            }
            dn *= d;
        }
    }

    /// `c0`, the fitted value at d = 0; the weighted mean where the points cannot hold a
    /// parabola (all on one or two frames).
    fn value_at_zero(&self) -> [f64; 4] {
        let s = &self.s;
        let det = |m: [[f64; 3]; 3]| {
            m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
                + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0])
        };
        let a = [[s[0], s[1], s[2]], [s[1], s[2], s[3]], [s[2], s[3], s[4]]];
        let d = det(a);
        if s[0] <= 0.0 {
            return [0.0; 4];
        }
        if d.abs() <= 1e-9 * s[0].powi(3) {
            return std::array::from_fn(|c| self.t[0][c] / s[0]);
        }
        // Cramer's rule for c0: the first column replaced by the right-hand side.
        std::array::from_fn(|c| det([[self.t[0][c], s[1], s[2]], [self.t[1][c], s[2], s[3]], [self.t[2][c], s[3], s[4]]]) / d)
    }
}

/// Linear interpolation between the same two keyframes, in the same shape (confidence 0).
pub fn linear_gap(a: u32, start: BBox, b: u32, end: BBox) -> Vec<Filled> {
    (a + 1..b).map(|f| Filled { frame: f, bbox: start.lerp(&end, f64::from(f - a) / f64::from(b - a)), confidence: 0.0 }).collect()
}

/// How much better the proposals predict the keyframe `mid` than the straight line does, when
/// it is left out: the fill from `prev` to `next` against the line, IoU with `mid`'s box at its
/// frame (negative: the line was closer). `prev.0 < mid.0 < next.0`.
pub fn keyframe_gain(prev: (u32, BBox), mid: (u32, BBox), next: (u32, BBox), proposals: &ProposalIndex, p: &FillParams) -> f64 {
    let filled = fill_gap(prev.0, prev.1, next.0, next.1, proposals, p);
    let line = prev.1.lerp(&next.1, f64::from(mid.0 - prev.0) / f64::from(next.0 - prev.0));
    let fill = filled.get((mid.0 - prev.0 - 1) as usize).map_or(line, |f| f.bbox);
    fill.iou(&mid.1) - line.iou(&mid.1)
}

/// IoU by which the proposals must beat the line per voting keyframe, on average, to fill a
/// track ([`proposals_win`]): a near tie is weak evidence, and where the two predict the
/// keyframes equally well the line is the safer guess (it cannot follow a wrong box). Chosen on
/// the effort cases of docs/benchmarks.md: this margin keeps the line where ties had chosen a
/// straying fill at little of MOT17's gain; much larger ones keep the line where the fill was
/// better.
pub const VOTE_MARGIN: f64 = 0.005;

/// Whether a track's gaps are filled from the proposals (else linearly): the track's own
/// keyframes decide, each between two visible neighbours voting with its [`keyframe_gain`],
/// the proposals winning by [`VOTE_MARGIN`] per vote. No votes (two keyframes only): the
/// proposals are tried.
pub fn proposals_win(gains: impl IntoIterator<Item = f64>) -> bool {
    // One vote for the whole track, not per gap: a gap's own two ends say little (measured on
    // MOT17, TUD-Campus and the sample, a per-gap rule and a mixed one chose no better), and
    // one wrong step on a gap costs a keyframe where the line needed none.
    let (sum, votes) = gains.into_iter().fold((0.0, 0usize), |(s, n), g| (s + g, n + 1));
    sum >= VOTE_MARGIN * votes as f64
}

/// What filling a track did.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct FillStats {
    /// Gaps between keyframes that were filled.
    pub gaps: usize,
    /// Frames given a filled box.
    pub frames: usize,
    /// Of those, frames a proposal supports (confidence > 0).
    pub supported: usize,
    /// Of the gaps, those filled linearly: there the line predicted the track's own keyframes
    /// better than the proposals did ([`proposals_win`]).
    pub linear: usize,
}

/// Fill a track from proposals: every gap between two consecutive keyframes that are not
/// themselves filled (the anchors the annotator, a detector or an import set), both visible,
/// and — when `frames` is given — whose inner frames meet that range. Each inner frame becomes
/// a `Source::Filled` keyframe (flags from the earlier anchor, like interpolation); earlier
/// fills of those gaps are replaced, anchors never move, `outside` spans stay empty. `None`
/// when no gap qualifies.
pub fn fill_track(track: &Track, proposals: &ProposalIndex, frames: Option<(u32, u32)>, p: &FillParams) -> Option<(Track, FillStats)> {
    let anchors: Vec<&Keyframe> = track.keyframes.iter().filter(|k| !k.source.is_filled()).collect();
    let mut stats = FillStats::default();
    // Each anchor between two visible neighbours votes for or against the proposals.
    let from_proposals = proposals_win(
        anchors
            .windows(3)
            .filter(|w| w.iter().all(|k| !k.outside))
            .map(|w| keyframe_gain((w[0].frame, w[0].bbox), (w[1].frame, w[1].bbox), (w[2].frame, w[2].bbox), proposals, p)),
    );
    let mut gaps = Vec::new();
    for w in anchors.windows(2) {
        let (a, b) = (w[0], w[1]);
        let inner = (a.frame + 1, b.frame.saturating_sub(1));
        let wanted = frames.is_none_or(|(lo, hi)| inner.0 <= hi && lo <= inner.1);
        if !a.outside && !b.outside && b.frame > a.frame + 1 && wanted {
            gaps.push((a, b));
        }
    }
    if gaps.is_empty() {
        return None;
    }
    let refilled = |f: u32| gaps.iter().any(|(a, b)| a.frame < f && f < b.frame);
    let mut keyframes: Vec<Keyframe> = track.keyframes.iter().filter(|k| !(k.source.is_filled() && refilled(k.frame))).cloned().collect();
    for (a, b) in &gaps {
        stats.gaps += 1;
        stats.linear += usize::from(!from_proposals);
        let filled = if from_proposals { fill_gap(a.frame, a.bbox, b.frame, b.bbox, proposals, p) } else { linear_gap(a.frame, a.bbox, b.frame, b.bbox) };
        for f in filled {
            stats.frames += 1;
            stats.supported += usize::from(f.confidence > 0.0);
            let confidence = (f.confidence * 1000.0).round() / 1000.0;
            keyframes.push(Keyframe { frame: f.frame, bbox: f.bbox, occluded: a.occluded, outside: false, source: Source::Filled { confidence } });
        }
    }
    Some((Track::new(keyframes), stats))
}

/// The filled frame the annotator should look at first: the lowest confidence, and among
/// equals the one furthest from any supported frame (the middle of the longest unseen stretch).
pub fn least_confident(track: &Track) -> Option<u32> {
    let filled: Vec<(u32, f64)> =
        track.keyframes.iter().filter_map(|k| if let Source::Filled { confidence } = k.source { Some((k.frame, confidence)) } else { None }).collect();
    let lowest = filled.iter().map(|f| f.1).fold(f64::INFINITY, f64::min);
    let supported: Vec<u32> =
        track.keyframes.iter().filter(|k| !matches!(k.source, Source::Filled { confidence } if confidence <= lowest)).map(|k| k.frame).collect();
    let distance = |f: u32| {
        let i = supported.partition_point(|&s| s < f);
        let before = i.checked_sub(1).map(|j| f - supported[j]);
        let after = supported.get(i).map(|&s| s - f);
        before.into_iter().chain(after).min().unwrap_or(u32::MAX)
    };
    filled.iter().filter(|f| f.1 <= lowest).max_by_key(|f| (distance(f.0), std::cmp::Reverse(f.0))).map(|f| f.0)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn prop(frame: u32, x: f64, score: f64) -> Proposal {
        Proposal { target: Target::Body, frame, bbox: BBox::new(x, 100.0, 60.0, 150.0), score, feature: None }
    }

    /// A person sways off the straight line between two keyframes: the line drifts off by a
    /// third of the box, the fill snaps to the proposals on the person.
    #[test]
    fn the_fill_follows_the_proposals_where_the_line_drifts() {
        let truth = |f: u32| 100.0 + 2.0 * f64::from(f) + 10.0 * (std::f64::consts::PI * f64::from(f) / 60.0).sin();
        let mut props = Vec::new();
        for f in 0..=60 {
            if f % 7 != 3 {
                props.push(prop(f, truth(f) + 1.5, 0.9));
            }
            // A bystander standing still, and a false alarm somewhere else now and then.
            props.push(prop(f, 900.0, 0.8));
            if f % 5 == 0 {
                props.push(prop(f, 40.0 + f64::from(f) * 13.0, 0.4));
            }
        }
        let idx = ProposalIndex::new(&props, Target::Body, 32);
        let (s, e) = (BBox::new(truth(0), 100.0, 60.0, 150.0), BBox::new(truth(60), 100.0, 60.0, 150.0));
        let filled = fill_gap(0, s, 60, e, &idx, &FillParams::default());
        assert_eq!(filled.len(), 59);
        assert!(filled.iter().enumerate().all(|(i, f)| f.frame == i as u32 + 1));
        let iou = |v: &[Filled]| v.iter().map(|f| f.bbox.iou(&BBox::new(truth(f.frame), 100.0, 60.0, 150.0))).fold(f64::INFINITY, f64::min);
        assert!(iou(&filled) > 0.9, "worst IoU of the fill {}", iou(&filled));
        assert!(iou(&linear_gap(0, s, 60, e)) < 0.75, "worst IoU of the line {}", iou(&linear_gap(0, s, 60, e)));
        // Frames without a proposal are interpolated and say so; the others are trusted.
        assert!(filled.iter().filter(|f| f.frame % 7 == 3).all(|f| f.confidence == 0.0));
        assert!(filled.iter().filter(|f| f.frame % 7 != 3).all(|f| f.confidence > 0.8));
    }

    /// A detector that draws its boxes 10 % taller than the annotator and jitters them by a few
    /// pixels: the keyframes tell the convention apart, the smoothing takes out the jitter.
    #[test]
    fn jittered_proposals_of_another_box_convention_are_corrected_and_smoothed() {
        let truth = |f: u32| BBox::new(100.0 + 3.0 * f64::from(f) + 6.0 * (f64::from(f) / 9.0).sin(), 100.0, 60.0, 150.0);
        // Deterministic white noise of up to ±4 px on each edge (a hash of frame and edge).
        let jitter = |f: u32, k: u32| {
            let h = (f64::from(f) * 12.9898 + f64::from(k) * 78.233).sin() * 43758.5453;
            4.0 * (2.0 * (h - h.floor()) - 1.0)
        };
        let props: Vec<Proposal> = (0..=60)
            .map(|f| {
                let t = truth(f);
                let bbox = BBox::new(t.x + jitter(f, 0), t.y - 15.0 + jitter(f, 1), t.w + jitter(f, 2), t.h + 15.0 + jitter(f, 3));
                Proposal { target: Target::Body, frame: f, bbox, score: 0.9, feature: None }
            })
            .collect();
        let idx = ProposalIndex::new(&props, Target::Body, 32);
        let worst = |p: &FillParams| fill_gap(0, truth(0), 60, truth(60), &idx, p).iter().map(|f| f.bbox.iou(&truth(f.frame))).fold(f64::INFINITY, f64::min);
        let raw = props[1..60].iter().map(|p| p.bbox.iou(&truth(p.frame))).fold(f64::INFINITY, f64::min);
        let refined = worst(&FillParams::default());
        let mean = |p: &FillParams| fill_gap(0, truth(0), 60, truth(60), &idx, p).iter().map(|f| f.bbox.iou(&truth(f.frame))).sum::<f64>() / 59.0;
        assert!(raw < 0.85, "the raw proposals are off: {raw}");
        let unsmoothed = FillParams { smooth: 0.0, ..FillParams::default() };
        assert!(refined > 0.8, "corrected and smoothed: {refined} (raw {raw})");
        assert!(refined > worst(&unsmoothed) + 0.05, "smoothing lifts the worst frame: {refined} vs {}", worst(&unsmoothed));
        assert!(mean(&FillParams::default()) > 0.88 && mean(&FillParams::default()) > mean(&unsmoothed));
    }

    #[test]
    fn without_proposals_the_fill_is_the_straight_line() {
        let idx = ProposalIndex::new(&[], Target::Body, 32);
        let (s, e) = (BBox::new(0.0, 0.0, 10.0, 10.0), BBox::new(90.0, 0.0, 10.0, 20.0));
        assert_eq!(fill_gap(3, s, 12, e, &idx, &FillParams::default()), linear_gap(3, s, 12, e));
        assert!(fill_gap(3, s, 4, e, &idx, &FillParams::default()).is_empty());
    }

    /// Proposals far from where the person can be (another person crossing the gap) are not
    /// taken: the path would have to jump to them and back.
    #[test]
    fn a_stranger_crossing_the_gap_is_not_followed() {
        let mut props: Vec<Proposal> = (1..30).map(|f| prop(f, 600.0 - f64::from(f) * 5.0, 0.95)).collect();
        // The person is found on both keyframes, so the fill does look between them.
        props.extend([prop(0, 100.0, 0.9), prop(30, 130.0, 0.9)]);
        let idx = ProposalIndex::new(&props, Target::Body, 32);
        let (s, e) = (BBox::new(100.0, 100.0, 60.0, 150.0), BBox::new(130.0, 100.0, 60.0, 150.0));
        assert_eq!(fill_gap(0, s, 30, e, &idx, &FillParams::default()), linear_gap(0, s, 30, e));
    }

    /// A keyframe the detector does not find (an amodal box around a hidden person): its gap
    /// stays on the line whatever the proposals in between say.
    #[test]
    fn a_keyframe_the_detector_misses_keeps_its_gaps_linear() {
        let x = |f: u32| 100.0 + 2.0 * f64::from(f) + 10.0 * (std::f64::consts::PI * f64::from(f) / 40.0).sin();
        let props: Vec<Proposal> = (1..=40).map(|f| prop(f, x(f), 0.9)).collect();
        let idx = ProposalIndex::new(&props, Target::Body, 32);
        let b = |x: f64| BBox::new(x, 100.0, 60.0, 150.0);
        assert_eq!(fill_gap(0, b(x(0)), 40, b(x(40)), &idx, &FillParams::default()), linear_gap(0, b(x(0)), 40, b(x(40))));
        assert_ne!(fill_gap(1, b(x(1)), 40, b(x(40)), &idx, &FillParams::default()), linear_gap(1, b(x(1)), 40, b(x(40))));
    }

    /// Occlusions: a short one is bridged between the proposals on both sides; a long one in
    /// the middle keeps one side's proposals and crosses the rest by the line, unconfident.
    #[test]
    fn occlusions_are_bridged_or_left_unconfident() {
        let x = |f: u32| 100.0 + f64::from(f) * 4.0;
        for (hidden, bridged) in [(40..60, true), (30..90, false)] {
            let props: Vec<Proposal> = (0..=120).filter(|f| !hidden.contains(f)).map(|f| prop(f, x(f), 0.9)).collect();
            let idx = ProposalIndex::new(&props, Target::Body, 32);
            let (s, e) = (BBox::new(x(0), 100.0, 60.0, 150.0), BBox::new(x(120), 100.0, 60.0, 150.0));
            let filled = fill_gap(0, s, 120, e, &idx, &FillParams::default());
            assert_eq!(filled.len(), 119);
            let mid = &filled[(hidden.start + hidden.end) as usize / 2 - 1];
            assert_eq!(mid.confidence, 0.0);
            let supported = filled.iter().filter(|f| f.confidence > 0.0).count();
            if bridged {
                assert_eq!(supported, 119 - hidden.len(), "both sides of a short occlusion follow the proposals");
                assert!((mid.bbox.x - x(mid.frame)).abs() < 1e-9);
            } else {
                assert!(supported >= 29, "one side at least: {supported}");
            }
        }
    }

    /// The track's own keyframes decide between the proposals and the line: where the detector
    /// bulges off a straight walk, the left-out middle keyframe votes for the line and the
    /// track is filled linearly; where the person bulges and the detector follows, the fill.
    #[test]
    fn a_tracks_keyframes_vote_for_the_proposals_or_the_line() {
        let b = |x: f64| BBox::new(x, 100.0, 60.0, 150.0);
        fn line(f: u32) -> f64 {
            100.0 + 3.0 * f64::from(f)
        }
        fn bulge(f: u32) -> f64 {
            line(f) + 10.0 * (std::f64::consts::PI * f64::from(f) / 120.0).sin()
        }
        type Walk = fn(u32) -> f64;
        // (the person, what the detector sees, whether the fill should win)
        let cases: [(Walk, Walk, bool); 2] = [(line, bulge, false), (bulge, bulge, true)];
        for (truth, detector, proposals_win) in cases {
            let props: Vec<Proposal> = (0..=120).map(|f| prop(f, detector(f), 0.9)).collect();
            let idx = ProposalIndex::new(&props, Target::Body, 32);
            let key = |f: u32| (f, b(truth(f)));
            let gain = keyframe_gain(key(0), key(60), key(120), &idx, &FillParams::default());
            assert_eq!(gain > 0.05, proposals_win, "gain {gain}");
            assert_eq!(gain < -0.05, !proposals_win, "gain {gain}");
            assert_eq!(super::proposals_win([gain]), proposals_win);

            let track = Track::new([0, 60, 120].map(|f| Keyframe::new(f, b(truth(f)))).to_vec());
            let (filled, stats) = fill_track(&track, &idx, None, &FillParams::default()).unwrap();
            assert_eq!((stats.gaps, stats.linear), (2, if proposals_win { 0 } else { 2 }));
            let worst = (0..=120).map(|f| filled.box_at(f).unwrap().bbox.iou(&b(truth(f)))).fold(1.0, f64::min);
            assert!(worst > 0.95, "every frame near the truth: worst IoU {worst}");
        }
        // No votes (two keyframes only): the proposals are tried; a near tie keeps the line.
        assert!(super::proposals_win([]));
        assert!(!super::proposals_win([0.004, 0.005]) && super::proposals_win([0.004, 0.007]));
    }

    #[test]
    fn filling_a_track_keeps_its_anchors_and_replaces_earlier_fills() {
        let b = |x: f64| BBox::new(x, 100.0, 60.0, 150.0);
        let x = |f: u32| 100.0 + 3.0 * f64::from(f) + 8.0 * (f64::from(f) / 8.0).sin();
        let props: Vec<Proposal> = (0..80).filter(|f| f % 6 != 2).map(|f| prop(f, x(f), 0.9)).collect();
        let idx = ProposalIndex::new(&props, Target::Body, 32);
        let mut kfs = vec![
            Keyframe::new(0, b(x(0))),
            Keyframe::new(40, b(x(40))),
            Keyframe::outside(50, b(x(50))),
            Keyframe::new(60, b(x(60))),
            Keyframe::new(79, b(x(79))),
        ];
        kfs[1].occluded = true;
        let track = Track::new(kfs);
        let (filled, stats) = fill_track(&track, &idx, None, &FillParams::default()).unwrap();
        // Gaps 0–40 and 60–79; 40–50 ends outside and 50–60 starts outside: not filled.
        assert_eq!(stats.gaps, 2);
        assert_eq!(stats.frames, 39 + 18);
        for k in &track.keyframes {
            assert_eq!(filled.keyframe(k.frame), Some(k), "anchor {} unchanged", k.frame);
        }
        assert!(filled.box_at(55).is_none(), "the outside span stays empty");
        assert!((41..50).all(|f| filled.keyframe(f).is_none()));
        assert!(filled.keyframe(20).unwrap().source.is_filled());
        assert!(filled.keyframes.iter().filter(|k| (61..79).contains(&k.frame)).all(|k| !k.occluded));
        // Only the range asked for; a second fill replaces the first, never stacks.
        let (again, s2) = fill_track(&filled, &idx, Some((65, 66)), &FillParams::default()).unwrap();
        assert_eq!(s2.gaps, 1);
        assert_eq!(again, filled);
        assert!(fill_track(&filled, &idx, Some((45, 55)), &FillParams::default()).is_none());
        // The frames no proposal supports are where to look first.
        let worst = least_confident(&filled).unwrap();
        assert_eq!(worst % 6, 2, "frame {worst} has no proposal");
    }
}

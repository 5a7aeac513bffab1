//! One sequence's boxes as TrackEval holds them: ids relabelled to 0..N in ascending order of
//! the original ids, and per frame the IoUs between ground truth and tracker boxes — kept
//! sparse: TrackEval's matrices are nearly all zeros (a box overlaps a few others), and every
//! metric only ever adds, compares or matches the nonzero entries.

use crate::formats::mot::{BoxRow, MotBenchmark, MotRow};

/// A list per frame, all in one allocation: frame `t`'s items are `items[start[t]..start[t + 1]]`
/// (`frames[t]` gives them as a slice). A sequence has thousands of frames, and a vector each
/// was an allocation and a free each, for every tracker.
#[derive(Clone, Debug, PartialEq)]
pub struct Frames<T> {
    start: Vec<usize>,
    items: Vec<T>,
}

impl<T> Default for Frames<T> {
    fn default() -> Frames<T> {
        Frames { start: Vec::new(), items: Vec::new() }
    }
}

impl<T> Frames<T> {
    /// Room for `frames` frames and `items` items.
    pub fn with_capacity(frames: usize, items: usize) -> Frames<T> {
        let mut start = Vec::with_capacity(frames + 1);
        start.push(0);
        Frames { start, items: Vec::with_capacity(items) }
    }

    /// From the items in frame order and where each frame starts (`start[0] == 0`, one more
    /// entry than frames, the last `items.len()`).
    fn from_parts(start: Vec<usize>, items: Vec<T>) -> Frames<T> {
        debug_assert!(start.first() == Some(&0) && start.last() == Some(&items.len()));
        Frames { start, items }
    }

    /// The next frame's items.
    pub fn push_frame(&mut self, items: impl IntoIterator<Item = T>) {
        if self.start.is_empty() {
            self.start.push(0);
        }
        self.items.extend(items);
        self.start.push(self.items.len());
    }

    /// How many frames.
    pub fn len(&self) -> usize {
        self.start.len().saturating_sub(1)
    }

    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Each frame's items.
    pub fn iter(&self) -> impl Iterator<Item = &[T]> {
        self.ranges().map(|r| &self.items[r])
    }

    /// Where each frame's items are in [`Self::items`].
    fn ranges(&self) -> impl Iterator<Item = std::ops::Range<usize>> + '_ {
        self.start.windows(2).map(|w| w[0]..w[1])
    }

    /// Every frame's items, one after the other.
    pub fn items(&self) -> &[T] {
        &self.items
    }

    pub fn items_mut(&mut self) -> &mut [T] {
        &mut self.items
    }
}

impl<T> std::ops::Index<usize> for Frames<T> {
    type Output = [T];

    fn index(&self, t: usize) -> &[T] {
        &self.items[self.start[t]..self.start[t + 1]]
    }
}

impl<T> From<Vec<Vec<T>>> for Frames<T> {
    fn from(frames: Vec<Vec<T>>) -> Frames<T> {
        let mut out = Frames::with_capacity(frames.len(), frames.iter().map(Vec::len).sum());
        frames.into_iter().for_each(|f| out.push_frame(f));
        out
    }
}

#[derive(Clone, Debug, Default)]
pub struct SequenceData {
    pub num_timesteps: usize,
    /// Shared with the [`GroundTruth`] it came from (every tracker meets the same).
    pub gt_ids: std::sync::Arc<Frames<usize>>,
    pub tracker_ids: Frames<usize>,
    /// Per frame, the nonzero IoUs of TrackEval's `gt × tracker` matrix, in row-major order.
    pub similarity: Frames<Overlap>,
    pub num_gt_ids: usize,
    pub num_tracker_ids: usize,
    pub num_gt_dets: usize,
    pub num_tracker_dets: usize,
    /// Original ids, indexed by the relabelled ones.
    pub gt_original: Vec<i64>,
    pub tracker_original: Vec<i64>,
    /// [`Self::id_counts`], counted once for the metrics that read it (HOTA, Identity).
    pub(crate) counts: std::sync::OnceLock<(Vec<f64>, Vec<f64>)>,
}

/// One nonzero entry of a frame's IoU matrix: indices into that frame's `gt_ids` and
/// `tracker_ids`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Overlap {
    pub gt: u32,
    pub tracker: u32,
    pub iou: f64,
}

impl SequenceData {
    /// The IoU of box `i` of the ground truth and box `j` of the tracker on frame `t` (0 where
    /// they do not overlap).
    pub fn iou(&self, t: usize, i: usize, j: usize) -> f64 {
        let key = (i as u32, j as u32);
        let frame = &self.similarity[t];
        frame.binary_search_by(|o| (o.gt, o.tracker).cmp(&key)).map_or(0.0, |x| frame[x].iou)
    }

    /// How many frames each ground-truth id and each tracker id appears in (counted on the
    /// first call: the data is not to change after).
    pub fn id_counts(&self) -> &(Vec<f64>, Vec<f64>) {
        self.counts.get_or_init(|| {
            let mut gt = vec![0.0; self.num_gt_ids];
            let mut tr = vec![0.0; self.num_tracker_ids];
            for t in 0..self.num_timesteps {
                self.gt_ids[t].iter().for_each(|&g| gt[g] += 1.0);
                self.tracker_ids[t].iter().for_each(|&k| tr[k] += 1.0);
            }
            (gt, tr)
        })
    }
}

/// IoU of `x, y, w, h` boxes as TrackEval's `_calculate_box_ious` (no +1).
pub fn box_iou(a: &[f64; 4], b: &[f64; 4]) -> f64 {
    let (ax1, ay1, bx1, by1) = (a[0] + a[2], a[1] + a[3], b[0] + b[2], b[1] + b[3]);
    let area_a = (ax1 - a[0]) * (ay1 - a[1]);
    let area_b = (bx1 - b[0]) * (by1 - b[1]);
    let mut inter = (ax1.min(bx1) - a[0].max(b[0])).max(0.0) * (ay1.min(by1) - a[1].max(b[1])).max(0.0);
    let mut union = area_a + area_b - inter;
    if area_a <= super::EPS || area_b <= super::EPS {
        inter = 0.0;
    }
    if union <= super::EPS {
        inter = 0.0;
        union = 1.0;
    }
    inter / union
}

/// What the evaluation reads of a MOT row: Footing's [`MotRow`], or the compact [`BoxRow`] the
/// folder mode parses into (a third less memory to fill and read).
pub trait EvalRow {
    /// The row's columns the evaluation uses.
    fn eval_row(&self) -> BoxRow;

    #[inline(always)]
    fn frame(&self) -> u32 {
        self.eval_row().frame
    }
    #[inline(always)]
    fn id(&self) -> i64 {
        self.eval_row().id
    }
    /// left, top, width, height.
    #[inline(always)]
    fn bbox(&self) -> [f64; 4] {
        self.eval_row().bbox
    }
    #[inline(always)]
    fn conf(&self) -> f64 {
        self.eval_row().conf
    }
    /// Column 8 (the class in MOT16/17/20 ground truth), if the row has one.
    #[inline(always)]
    fn class(&self) -> Option<f64> {
        Some(self.eval_row().class).filter(|c| !c.is_nan())
    }
    /// 1-based line in the file.
    fn line(&self) -> usize {
        self.eval_row().line as usize
    }
}

impl EvalRow for MotRow {
    #[inline(always)]
    fn eval_row(&self) -> BoxRow {
        BoxRow {
            frame: self.frame,
            line: u32::try_from(self.line).unwrap_or(u32::MAX),
            id: self.id,
            bbox: [self.bbox.x, self.bbox.y, self.bbox.w, self.bbox.h],
            conf: self.conf,
            class: MotRow::class(self).unwrap_or(f64::NAN),
        }
    }
    fn line(&self) -> usize {
        self.line
    }
}

impl EvalRow for BoxRow {
    #[inline(always)]
    fn eval_row(&self) -> BoxRow {
        *self
    }
}

/// Rows of one file that take part, grouped by frame without a vector per frame:
/// frame `f`'s are `items[start[f]..start[f + 1]]`, in file order.
struct Grouped {
    /// (dense id, box, index of the row in the file's rows).
    frames: Frames<(usize, [f64; 4], usize)>,
    /// The original ids, ascending; the dense id indexes it.
    ids: Vec<i64>,
}

/// The rows `keep` accepts, grouped by frame (counting sort: stable, no per-frame vectors),
/// with the error the reading of file `what` stops at first in file order ([`first_error`]).
/// The rows are read twice only (they are large and many: each pass over them is a pass over
/// memory).
fn group_rows<R: EvalRow>(rows: &[R], t: usize, keep: impl Fn(&R) -> bool, what: &str) -> Result<Grouped, String> {
    // Rows per frame, the first past the sequence, the smallest id.
    let mut start = vec![0usize; t + 1];
    let mut first_past = None;
    let mut min_id = i64::MAX;
    for (k, r) in rows.iter().enumerate() {
        if !keep(r) {
            continue;
        }
        match start.get_mut(r.frame() as usize) {
            Some(n) => *n += 1,
            None => _ = first_past.get_or_insert(k),
        }
        min_id = min_id.min(r.id());
    }
    for f in 1..=t {
        start[f] += start[f - 1];
    }
    // Each kept row into its frame's place, its id as an offset from the smallest for now.
    let mut fill = start.clone();
    let mut items = Vec::with_capacity(start[t]);
    crate::pages::prefer_huge_pages_for(&mut items);
    items.resize(start[t], (0, [0.0; 4], 0));
    for (k, r) in rows.iter().enumerate() {
        if (r.frame() as usize) > t || !keep(r) {
            continue;
        }
        let slot = &mut fill[r.frame() as usize - 1];
        // An unsigned difference: exact for any two i64 (id ≥ min_id).
        items[*slot] = (r.id().wrapping_sub(min_id) as u64 as usize, r.bbox(), k);
        *slot += 1;
    }
    let ids = renumber_ids(&mut items, |i| &mut i.0, min_id);
    let frames = Frames::from_parts(start, items);
    first_error(rows, t, first_past, first_twice(&frames, ids.len(), |x| (frames.items()[x].0, frames.items()[x].2)), what)?;
    Ok(Grouped { frames, ids })
}

/// Of the items grouped by frame (`item(x)` gives item `x`'s dense id and row), the first row
/// in file order whose id its frame already had.
fn first_twice<T>(frames: &Frames<T>, num_ids: usize, item: impl Fn(usize) -> (usize, usize)) -> Option<usize> {
    // The stamp holds the frame an id was last seen in.
    let mut stamp = vec![usize::MAX; num_ids];
    let mut first: Option<usize> = None;
    for (f, range) in frames.ranges().enumerate() {
        for x in range {
            let (id, row) = item(x);
            if stamp[id] == f {
                first = Some(first.map_or(row, |m| m.min(row)));
            }
            stamp[id] = f;
        }
    }
    first
}

/// The error the reading of file `what` stops at first in file order: the row `first_past`
/// past the sequence's `t` frames, or the row `first_twice` of an id twice in one frame.
fn first_error<R: EvalRow>(rows: &[R], t: usize, first_past: Option<usize>, first_twice: Option<usize>, what: &str) -> Result<(), String> {
    match (first_past, first_twice) {
        (Some(p), d) if d.is_none_or(|d| p < d) => Err(format!("{what} line {}: frame {} is past the sequence's {t} frames", rows[p].line(), rows[p].frame())),
        (_, Some(d)) => Err(format!("{what} line {}: id {} appears twice in frame {}", rows[d].line(), rows[d].id(), rows[d].frame())),
        _ => Ok(()),
    }
}

/// Original ids numbered 0..N in ascending order, as TrackEval relabels them: items whose ids
/// are offsets from `min_id` are given their dense numbers; returns the original ids,
/// ascending. Ids are small numbers in practice: over a span up to 4 M a table numbers them,
/// else a sort.
fn renumber_ids<T>(items: &mut [T], id: impl Fn(&mut T) -> &mut usize, min_id: i64) -> Vec<i64> {
    let Some(span) = items.iter_mut().map(|i| *id(i)).max() else { return Vec::new() };
    let original = |offset: usize| min_id.wrapping_add(offset as u64 as i64);
    if span < 1 << 22 {
        let mut table = vec![u32::MAX; span + 1];
        items.iter_mut().for_each(|i| table[*id(i)] = 0);
        let mut sorted = Vec::new();
        for (x, slot) in table.iter_mut().enumerate() {
            if *slot == 0 {
                *slot = sorted.len() as u32;
                sorted.push(original(x));
            }
        }
        items.iter_mut().for_each(|i| *id(i) = table[*id(i)] as usize);
        sorted
    } else {
        let mut offsets: Vec<usize> = items.iter_mut().map(|i| *id(i)).collect();
        offsets.sort_unstable();
        offsets.dedup();
        items.iter_mut().for_each(|i| *id(i) = offsets.binary_search(id(i)).expect("collected above"));
        offsets.into_iter().map(original).collect()
    }
}

/// TrackEval's labels for a sequence's unique ids, given ascending (`mot_challenge_2d_box.py`:
/// `id_map = nan * ones(max + 1); id_map[unique] = arange(len(unique))`, read back as
/// `id_map[ids]`); `None` when every id is ≥ 0 and its label is its rank. NumPy counts a
/// negative index from the end: id u < 0 writes slot u + max + 1, and a larger id of that value
/// overwrites it later — both then read that id's rank (one identity to TrackEval), while u's
/// own rank is counted among the ids but never used. Below −(max + 1), or with no id ≥ 0,
/// NumPy raises an IndexError and TrackEval stops: an error here.
fn trackeval_labels(ascending: &[i64], what: &str) -> Result<Option<Vec<usize>>, String> {
    let (Some(&min), Some(&max)) = (ascending.first(), ascending.last()) else { return Ok(None) };
    if min >= 0 {
        return Ok(None);
    }
    let slots = i128::from(max) + 1;
    if i128::from(min) + slots < 0 {
        return Err(format!(
            "{what} id {min}: TrackEval cannot relabel it (its NumPy table has {} slots, from the largest id {max}, and a negative id counts from the end: IndexError)",
            slots.max(0)
        ));
    }
    let labels = ascending
        .iter()
        .enumerate()
        .map(|(rank, &u)| if u < 0 { ascending.binary_search(&((i128::from(u) + slots) as i64)).unwrap_or(rank) } else { rank })
        .collect();
    Ok(Some(labels))
}

/// The error TrackEval's check after preprocessing gives when its relabelling
/// ([`trackeval_labels`]) made two ids of one frame one: `None` if no frame has a label twice.
fn merged_twice(frames: &Frames<usize>, original: &[i64], labels: &[usize], what: &str) -> Option<String> {
    let mut seen = vec![usize::MAX; original.len()];
    for (f, ids) in frames.iter().enumerate() {
        for &id in ids {
            if seen[id] == f {
                let both: Vec<String> = (0..original.len()).filter(|&k| labels[k] == id).map(|k| original[k].to_string()).collect();
                return Some(format!(
                    "{what} ids {} are one id to TrackEval (NumPy reads a negative index from the end when it relabels ids) and appear together in frame {}",
                    both.join(" and "),
                    f + 1
                ));
            }
            seen[id] = f;
        }
    }
    None
}

/// Every pair of `rows` × `boxes` with a positive IoU, as (row, box, IoU) in row-major order.
/// Up to 64 boxes (every MOT17 frame) are all tried, their edges compared as bits; more are
/// sorted by left edge to bound the search: a box overlaps a row only if it starts left of
/// the row's right edge and no further left than the widest box reaches.
struct Overlaps {
    edges: Edges,
    /// A frame's rows as edges, for [`Edges::overlaps_avx`].
    row_edges: Vec<[f64; 4]>,
    order: Vec<usize>,
    lefts: Vec<f64>,
    row_hits: Vec<(usize, f64)>,
}

impl Overlaps {
    fn new() -> Overlaps {
        Overlaps { edges: Edges::new(), row_edges: Vec::new(), order: Vec::new(), lefts: Vec::new(), row_hits: Vec::new() }
    }

    fn find<R, B>(
        &mut self,
        rows: &[R],
        boxes: &[B],
        row_box: impl Fn(&R) -> &[f64; 4],
        box_box: impl Fn(&B) -> &[f64; 4],
        out: &mut Vec<(usize, usize, f64)>,
    ) {
        out.clear();
        if boxes.len() <= 64 {
            // A frame's few boxes tried against each row without a branch per pair: the pairs
            // whose edges overlap on both axes as bits, then the IoU of those alone. Positive
            // IoUs need finite boxes overlapping on both axes, so no such pair is missed.
            self.edges.load(boxes.iter().map(|b| {
                let b = box_box(b);
                [b[0], b[0] + b[2], b[1], b[1] + b[3]]
            }));
            let row_edges = |a: &[f64; 4]| [a[0], a[0] + a[2], a[1], a[1] + a[3]];
            #[cfg(target_arch = "x86_64")]
            if self.edges.wide {
                self.row_edges.clear();
                self.row_edges.extend(rows.iter().map(|a| row_edges(row_box(a))));
                // SAFETY: `wide` is set only where the CPU has AVX.
                unsafe { self.edges.overlaps_avx(&self.row_edges, out) };
                return;
            }
            for (i, a) in rows.iter().enumerate() {
                let a = row_box(a);
                let mut near = self.edges.near(row_edges(a));
                while near != 0 {
                    let j = near.trailing_zeros() as usize;
                    near &= near - 1;
                    let iou = iou_or_zero(a, box_box(&boxes[j]));
                    if iou > 0.0 {
                        out.push((i, j, iou));
                    }
                }
            }
            return;
        }
        self.order.clear();
        self.order.extend(0..boxes.len());
        // A NaN edge overlaps nothing: sorted last whatever its sign, so that both searches
        // below see ascending numbers.
        let left = |b: &B| {
            let x = box_box(b)[0];
            if x.is_nan() { f64::INFINITY } else { x }
        };
        self.order.sort_unstable_by(|&x, &y| left(&boxes[x]).total_cmp(&left(&boxes[y])));
        self.lefts.clear();
        self.lefts.extend(self.order.iter().map(|&j| left(&boxes[j])));
        let widest = boxes.iter().fold(0.0f64, |w, b| w.max(box_box(b)[2]));
        for (i, a) in rows.iter().enumerate() {
            let a = row_box(a);
            let right = a[0] + a[2];
            // A pixel and a part in 1e9 of slack cover the rounding of `left + width`.
            let reach = a[0] - widest - 1.0 - 1e-9 * (a[0].abs() + widest);
            let lo = self.lefts.partition_point(|&x| x < reach);
            // The right end by walking: a box overlaps few others.
            let hi = lo + self.lefts[lo..].iter().take_while(|&&x| x < right).count();
            self.row_hits.clear();
            for &j in &self.order[lo..hi] {
                let iou = iou_or_zero(a, box_box(&boxes[j]));
                if iou > 0.0 {
                    self.row_hits.push((j, iou));
                }
            }
            self.row_hits.sort_unstable_by_key(|h| h.0);
            out.extend(self.row_hits.iter().map(|&(j, iou)| (i, j, iou)));
        }
    }
}

/// The left, right, top and bottom edges of up to 64 boxes, one array each (padded with NaN,
/// which overlaps nothing, to a multiple of four).
struct Edges {
    sides: [Vec<f64>; 4],
    /// Whether this CPU compares four doubles at once (AVX), looked up once.
    wide: bool,
}

impl Edges {
    fn new() -> Edges {
        #[cfg(target_arch = "x86_64")]
        let wide = std::arch::is_x86_feature_detected!("avx");
        #[cfg(not(target_arch = "x86_64"))]
        let wide = false;
        Edges { sides: Default::default(), wide }
    }

    fn load(&mut self, boxes: impl ExactSizeIterator<Item = [f64; 4]>) {
        let padded = boxes.len().next_multiple_of(4);
        self.sides.iter_mut().for_each(|s| s.clear());
        for b in boxes {
            for (side, v) in self.sides.iter_mut().zip(b) {
                side.push(v);
            }
        }
        self.sides.iter_mut().for_each(|s| s.resize(padded, f64::NAN));
    }

    /// Bit `j` set where box `j` and the box of edges `[left, right, top, bottom]` overlap on
    /// both axes (edges strictly crossing); one box a step ([`Self::overlaps_avx`] does four).
    #[inline]
    fn near(&self, row: [f64; 4]) -> u64 {
        let [l, r, t, b] = &self.sides;
        let mut near = 0u64;
        for j in 0..l.len() {
            near |= u64::from((l[j] < row[1]) & (row[0] < r[j]) & (t[j] < row[3]) & (row[2] < b[j])) << j;
        }
        near
    }

    /// Every pair of `rows` (as edges) × the loaded boxes with a positive IoU, as (row, box, IoU)
    /// in row-major order: [`Self::near`]'s test and [`box_iou`] four boxes a step, the IoUs of
    /// a step computed at once where any of its four overlaps the row (one division for four).
    /// The same operations in the same order as [`box_iou`] on each lane, so the same IoUs: a
    /// box's right edge is `left + width` as `box_iou` adds it, and the areas are differences of
    /// edges as there. (Edges are never NaN but in the padding, which `near` leaves out; the
    /// minimum and maximum of the vectors agree with `f64::min`/`max` on numbers.)
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx")]
    fn overlaps_avx(&self, rows: &[[f64; 4]], out: &mut Vec<(usize, usize, f64)>) {
        use std::arch::x86_64::*;
        let [l, r, t, b] = &self.sides;
        let (zero, one, eps) = (_mm256_setzero_pd(), _mm256_set1_pd(1.0), _mm256_set1_pd(super::EPS));
        // SAFETY (every load): each side holds the same multiple of four values.
        let load = |side: &[f64], k: usize| unsafe { _mm256_loadu_pd(side.as_ptr().add(k)) };
        assert!(l.len() % 4 == 0 && [r.len(), t.len(), b.len()] == [l.len(); 3]);
        for (i, row) in rows.iter().enumerate() {
            let area_a = (row[1] - row[0]) * (row[3] - row[2]);
            if area_a <= super::EPS {
                // box_iou's `area_a <= eps`: every IoU of the row is 0.
                continue;
            }
            let (left, right, top, bottom) = (_mm256_set1_pd(row[0]), _mm256_set1_pd(row[1]), _mm256_set1_pd(row[2]), _mm256_set1_pd(row[3]));
            let area_a = _mm256_set1_pd(area_a);
            for k in (0..l.len()).step_by(4) {
                let (bl, br, bt, bb) = (load(l, k), load(r, k), load(t, k), load(b, k));
                let crossing = _mm256_and_pd(
                    _mm256_and_pd(_mm256_cmp_pd::<_CMP_LT_OQ>(bl, right), _mm256_cmp_pd::<_CMP_LT_OQ>(left, br)),
                    _mm256_and_pd(_mm256_cmp_pd::<_CMP_LT_OQ>(bt, bottom), _mm256_cmp_pd::<_CMP_LT_OQ>(top, bb)),
                );
                let mut near = _mm256_movemask_pd(crossing) as u32;
                if near == 0 {
                    continue;
                }
                // box_iou: (min of right edges − max of left edges).max(0) times the same in y.
                let w = _mm256_max_pd(_mm256_sub_pd(_mm256_min_pd(right, br), _mm256_max_pd(left, bl)), zero);
                let h = _mm256_max_pd(_mm256_sub_pd(_mm256_min_pd(bottom, bb), _mm256_max_pd(top, bt)), zero);
                let inter = _mm256_mul_pd(w, h);
                let area_b = _mm256_mul_pd(_mm256_sub_pd(br, bl), _mm256_sub_pd(bb, bt));
                let union = _mm256_sub_pd(_mm256_add_pd(area_a, area_b), inter);
                // inter is 0 where a box is too small or the union is; the union 1 where it is.
                let b_small = _mm256_cmp_pd::<_CMP_LE_OQ>(area_b, eps);
                let u_small = _mm256_cmp_pd::<_CMP_LE_OQ>(union, eps);
                let inter = _mm256_andnot_pd(_mm256_or_pd(b_small, u_small), inter);
                let union = _mm256_blendv_pd(union, one, u_small);
                let mut ious = [0.0f64; 4];
                // SAFETY: `ious` holds four doubles.
                unsafe { _mm256_storeu_pd(ious.as_mut_ptr(), _mm256_div_pd(inter, union)) };
                while near != 0 {
                    let lane = near.trailing_zeros() as usize;
                    near &= near - 1;
                    if ious[lane] > 0.0 {
                        out.push((i, k + lane, ious[lane]));
                    }
                }
            }
        }
    }
}

/// IoU as [`box_iou`], returning its exact 0 early for boxes apart in x or in y (most pairs).
#[inline]
fn iou_or_zero(a: &[f64; 4], b: &[f64; 4]) -> f64 {
    if (a[0] + a[2]).min(b[0] + b[2]) - a[0].max(b[0]) <= 0.0 || (a[1] + a[3]).min(b[1] + b[3]) - a[1].max(b[1]) <= 0.0 {
        return 0.0;
    }
    box_iou(a, b)
}

/// Build the evaluation data. GT rows with confidence 0 ("ignore") are dropped as TrackEval
/// does; `num_timesteps` defaults to the last frame of either file.
pub fn prepare<R: EvalRow>(gt: &[R], tracker: &[R], num_timesteps: Option<usize>) -> Result<SequenceData, String> {
    prepare_with(gt, tracker, num_timesteps, None)
}

/// [`prepare`] with a benchmark's preprocessing, as TrackEval's `MotChallenge2DBox` runs it
/// (`mot_challenge_2d_box.py`, `get_preprocessed_seq_data`). With a benchmark that has classes
/// (MOT16/17/20), per frame:
/// 1. tracker boxes matched to a distractor-class GT box are removed. The match is an optimal
///    assignment maximising IoU over *all* GT boxes of the frame (every class, zero-marked rows
///    too), with IoU below 0.5 − eps counted as 0 and only pairs above 0 + eps matched;
/// 2. GT keeps the rows with `int(conf) != 0` and class 1;
/// 3. ids are relabelled after that, so a tracker id seen only in removed boxes is gone.
///
/// MOT15 (no class column) and `None` only drop zero-marked GT rows (`int(conf) == 0`).
pub fn prepare_with<R: EvalRow>(gt: &[R], tracker: &[R], num_timesteps: Option<usize>, benchmark: Option<MotBenchmark>) -> Result<SequenceData, String> {
    let last = gt.iter().chain(tracker).map(|r| r.frame() as usize).max().unwrap_or(0);
    let t = num_timesteps.unwrap_or(last);
    GroundTruth::new(gt, t, benchmark)?.against(tracker)
}

/// One ground-truth row as the evaluation of a frame needs it.
#[derive(Clone, Copy, Debug)]
struct GtBox {
    bbox: [f64; 4],
    /// Its place among the frame's kept rows (`u32::MAX`: seen only by the distractor match).
    kept: u32,
    distractor: bool,
}

/// A sequence's ground truth, preprocessed and grouped by frame once, to be scored against any
/// number of trackers with [`GroundTruth::against`]: MOT16/17 ship each ground truth once per
/// public detector (three identical files), and every tracker meets the same ones.
#[derive(Clone, Debug)]
pub struct GroundTruth {
    num_timesteps: usize,
    /// Frame by frame: with classes every row of the frame (the distractor match sees them
    /// all), else the kept ones; in file order.
    boxes: Frames<GtBox>,
    /// Whether frame `f` has a distractor row (only then is a match needed).
    has_distractor: Vec<bool>,
    /// Per frame, the dense ids of the kept rows, in file order.
    ids: std::sync::Arc<Frames<usize>>,
    /// The original ids of the kept rows, ascending.
    original: Vec<i64>,
    /// (frame, line, class) of the rows whose class is none of MOTChallenge's 1–13, in file order.
    invalid_classes: Vec<(u32, usize, i64)>,
}

impl GroundTruth {
    /// The rows of `gt` as a `num_timesteps`-frame sequence under `benchmark`'s preprocessing
    /// ([`prepare_with`]); the error names the first row past the sequence or twice in a frame.
    pub fn new<R: EvalRow>(gt: &[R], num_timesteps: usize, benchmark: Option<MotBenchmark>) -> Result<GroundTruth, String> {
        let t = num_timesteps;
        // `int(conf) == 0` and `int(class)` as TrackEval reads them: casts truncate toward zero
        // as `trunc` does, without its libm call (x86-64's baseline has no rounding instruction).
        let zero_marked = |r: &R| r.conf() > -1.0 && r.conf() < 1.0;
        let classes = benchmark.filter(|b| b.has_classes());
        let class_of = |r: &R| r.class().map_or(-1, |c| c as i64);
        let kept = |r: &R| !zero_marked(r) && classes.is_none_or(|_| class_of(r) == 1);
        // With classes every row of a frame takes part in the distractor match; without, the
        // kept ones only. Both are grouped by frame in one counting sort straight into their
        // final places (the rows are many: each pass and each copy is a pass over fresh memory).
        let seen = |kept: bool| kept || classes.is_some();
        // Per frame, the rows it holds and the kept ones; the first kept row past the sequence
        // and the smallest kept id (rows past the sequence are checked among the kept rows
        // only, as TrackEval does).
        let (mut start, mut kept_start) = (vec![0usize; t + 1], vec![0usize; t + 1]);
        let mut first_past = None;
        let mut min_id = i64::MAX;
        for (k, r) in gt.iter().enumerate() {
            let (f, keep) = (r.frame() as usize, kept(r));
            if keep {
                min_id = min_id.min(r.id());
                if f > t {
                    first_past.get_or_insert(k);
                }
            }
            if f <= t {
                start[f] += usize::from(seen(keep));
                kept_start[f] += usize::from(keep);
            }
        }
        for f in 1..=t {
            start[f] += start[f - 1];
            kept_start[f] += kept_start[f - 1];
        }
        let mut boxes = Vec::with_capacity(start[t]);
        crate::pages::prefer_huge_pages_for(&mut boxes);
        boxes.resize(start[t], GtBox { bbox: [0.0; 4], kept: u32::MAX, distractor: false });
        // The kept rows' ids (as offsets from the smallest for now) and row indices, by frame.
        let (mut kept_ids, mut kept_rows) = (vec![0usize; kept_start[t]], vec![0usize; kept_start[t]]);
        let (mut fill, mut kept_fill) = (start.clone(), kept_start.clone());
        let mut has_distractor = vec![false; t];
        // Classes outside MOTChallenge's 1–13 stop TrackEval's preprocessing, but only on a
        // frame where the tracker has boxes too: kept, in file order, until a tracker is met.
        let mut invalid_classes = Vec::new();
        for (k, r) in gt.iter().enumerate() {
            let (f, keep) = (r.frame() as usize, kept(r));
            if f > t || !seen(keep) {
                continue;
            }
            let place = if keep {
                let slot = kept_fill[f - 1];
                kept_fill[f - 1] += 1;
                // An unsigned difference: exact for any two i64 (id ≥ min_id).
                kept_ids[slot] = r.id().wrapping_sub(min_id) as u64 as usize;
                kept_rows[slot] = k;
                (slot - kept_start[f - 1]) as u32
            } else {
                u32::MAX
            };
            let distractor = match classes {
                Some(b) => {
                    let class = class_of(r);
                    if !(1..=13).contains(&class) {
                        invalid_classes.push((r.frame(), r.line(), class));
                    }
                    b.is_distractor(class)
                }
                None => false,
            };
            has_distractor[f - 1] |= distractor;
            boxes[fill[f - 1]] = GtBox { bbox: r.bbox(), kept: place, distractor };
            fill[f - 1] += 1;
        }
        let original = renumber_ids(&mut kept_ids, |i| i, min_id);
        let mut ids = Frames::from_parts(kept_start, kept_ids);
        first_error(gt, t, first_past, first_twice(&ids, original.len(), |x| (ids.items()[x], kept_rows[x])), "ground truth")?;
        if let Some(labels) = trackeval_labels(&original, "ground-truth")? {
            ids.items_mut().iter_mut().for_each(|id| *id = labels[*id]);
            if let Some(e) = merged_twice(&ids, &original, &labels, "ground-truth") {
                return Err(e);
            }
        }
        let boxes = Frames::from_parts(start, boxes);
        Ok(GroundTruth { num_timesteps: t, boxes, has_distractor, ids: std::sync::Arc::new(ids), original, invalid_classes })
    }

    /// The evaluation data of `tracker`'s rows against this ground truth.
    pub fn against<R: EvalRow>(&self, tracker: &[R]) -> Result<SequenceData, String> {
        let t = self.num_timesteps;
        // TrackEval evaluates the pedestrian class only, and stops at the first frame with a
        // tracker row of a class above 1 (column 8, `astype(int)`), whatever the benchmark.
        let other_class = std::cell::Cell::new(None::<(u32, usize, i64)>);
        let k = group_rows(
            tracker,
            t,
            |r| {
                if let Some(c) = r.class().filter(|&c| c >= 2.0) {
                    let here = (r.frame(), r.line(), c as i64);
                    if other_class.get().is_none_or(|o| here < o) {
                        other_class.set(Some(here));
                    }
                }
                true
            },
            "tracker",
        )?;
        if let Some((frame, line, class)) = other_class.get() {
            return Err(format!(
                "tracker line {line}: class {class} in column 8 (frame {frame}): TrackEval evaluates only the pedestrian class (1) and stops at a tracker row of another"
            ));
        }
        let occupied = |f: u32| f >= 1 && !k.frames[f as usize - 1].is_empty();
        if let Some(&(frame, line, class)) = self.invalid_classes.iter().filter(|c| occupied(c.0)).min_by_key(|c| (c.0, c.1)) {
            return Err(format!(
                "ground truth line {line}: class {class} is none of MOTChallenge's classes 1–13 (TrackEval's preprocessing refuses it on frame {frame}, where the tracker has boxes)"
            ));
        }
        let mut assigner = super::Assigner::default();
        let mut finder = Overlaps::new();
        let (mut overlaps, mut edges, mut chosen) = (Vec::new(), Vec::new(), Vec::new());
        let (mut removed, mut new_col) = (Vec::new(), Vec::new());
        let mut tracker_ids = Frames::with_capacity(t, tracker.len());
        let mut similarity = Frames::with_capacity(t, tracker.len() * 2);
        for f in 0..t {
            let (rows, boxes) = (&self.boxes[f], &k.frames[f]);
            // Each IoU once: the distractor match and the similarity read the same ones.
            finder.find(rows, boxes, |r| &r.bbox, |b| &b.1, &mut overlaps);
            removed.clear();
            removed.resize(boxes.len(), false);
            if self.has_distractor[f] {
                edges.clear();
                edges.extend(overlaps.iter().filter(|o| o.2 >= 0.5 - super::EPS));
                // Only a match with a distractor removes a box: with none among the pairs, no
                // matching can remove one.
                chosen.clear();
                if edges.iter().any(|e: &(usize, usize, f64)| rows[e.0].distractor) {
                    assigner.assign_positive(&edges, rows.len(), boxes.len(), &mut chosen);
                }
                for &e in &chosen {
                    let (i, j, iou) = edges[e];
                    if iou > 0.0 + super::EPS && rows[i].distractor {
                        removed[j] = true;
                    }
                }
            }
            // Positions among what is kept: tracker boxes not removed, GT rows of class 1.
            new_col.clear();
            let mut n = 0;
            new_col.extend(removed.iter().map(|&r| {
                n += usize::from(!r);
                if r { u32::MAX } else { n as u32 - 1 }
            }));
            similarity.push_frame(overlaps.iter().filter(|&&(i, j, _)| rows[i].kept != u32::MAX && new_col[j] != u32::MAX).map(|&(i, j, iou)| Overlap {
                gt: rows[i].kept,
                tracker: new_col[j],
                iou,
            }));
            // Tracker ids as `k` numbers them for now; relabelled below.
            tracker_ids.push_frame(boxes.iter().zip(&removed).filter(|(_, r)| !**r).map(|(&(id, _, _), _)| id));
        }
        // Tracker ids seen only in removed boxes are gone: relabel over what is left.
        let mut used = vec![false; k.ids.len()];
        tracker_ids.items().iter().for_each(|&id| used[id] = true);
        let mut dense = vec![usize::MAX; k.ids.len()];
        let mut tracker_original = Vec::new();
        for (id, &u) in used.iter().enumerate() {
            if u {
                dense[id] = tracker_original.len();
                tracker_original.push(k.ids[id]);
            }
        }
        tracker_ids.items_mut().iter_mut().for_each(|id| *id = dense[*id]);
        if let Some(labels) = trackeval_labels(&tracker_original, "tracker")? {
            tracker_ids.items_mut().iter_mut().for_each(|id| *id = labels[*id]);
            if let Some(e) = merged_twice(&tracker_ids, &tracker_original, &labels, "tracker") {
                return Err(e);
            }
        }
        Ok(SequenceData {
            num_timesteps: t,
            num_gt_dets: self.ids.items().len(),
            num_tracker_dets: tracker_ids.items().len(),
            num_gt_ids: self.original.len(),
            num_tracker_ids: tracker_original.len(),
            gt_ids: self.ids.clone(),
            tracker_ids,
            similarity,
            gt_original: self.original.clone(),
            tracker_original,
            counts: Default::default(),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    fn boxes(raw: &[(i32, i32, i32, i32)], scale: f64) -> Vec<(usize, [f64; 4], usize)> {
        raw.iter().enumerate().map(|(k, &(x, y, w, h))| (0, [f64::from(x) * scale, f64::from(y), f64::from(w) * scale, f64::from(h)], k)).collect()
    }

    proptest! {
        /// The sorted search finds exactly the pairs (and IoUs, in order) that trying all finds,
        /// with few boxes (tried as bits) and many (searched).
        #[test]
        fn the_search_by_left_edge_misses_no_overlap(rows in prop::collection::vec((-50i32..300, -50i32..300, -5i32..120, -5i32..120), 0..30),
                                                      cols in prop::collection::vec((-50i32..300, -50i32..300, -5i32..120, -5i32..120), 0..100),
                                                      big in any::<bool>()) {
            // Also far from the origin, where `left + width` rounds.
            let scale = if big { 1.0e15 } else { 1.0 };
            let (a, b) = (boxes(&rows, scale), boxes(&cols, scale));
            let mut all = Vec::new();
            for (i, (_, p, _)) in a.iter().enumerate() {
                for (j, (_, q, _)) in b.iter().enumerate() {
                    let iou = box_iou(p, q);
                    if iou > 0.0 {
                        all.push((i, j, iou));
                    }
                }
            }
            let mut found = Vec::new();
            Overlaps::new().find(&a, &b, |r| &r.1, |r| &r.1, &mut found);
            prop_assert_eq!(found, all);
        }
    }

    proptest! {
        /// The pairs and IoUs found four boxes a step (AVX) are those found one pair at a time,
        /// to the bit: degenerate, negative, tiny and huge boxes included.
        #[test]
        fn overlaps_found_four_at_a_time_or_one_agree(cols in prop::collection::vec((-50i32..300, -50i32..300, -5i32..120, -5i32..120), 0..=64),
                                                      rows in prop::collection::vec((-50i32..300, -50i32..300, -5i32..120, -5i32..120), 0..8),
                                                      scale in prop::sample::select(vec![1.0, 1e-9, 0.37, 1e150, 3e305])) {
            let (rows, cols) = (boxes(&rows, scale), boxes(&cols, scale));
            let mut finder = Overlaps::new();
            let (mut wide, mut narrow) = (Vec::new(), Vec::new());
            finder.find(&rows, &cols, |r| &r.1, |b| &b.1, &mut wide);
            finder.edges.wide = false;
            finder.find(&rows, &cols, |r| &r.1, |b| &b.1, &mut narrow);
            let bits = |v: &[(usize, usize, f64)]| v.iter().map(|&(i, j, x)| (i, j, x.to_bits())).collect::<Vec<_>>();
            prop_assert_eq!(bits(&wide), bits(&narrow));
        }
    }

    /// Boxes with a NaN left edge (either sign) hide no overlap of the others.
    #[test]
    fn a_nan_edge_hides_no_overlap() {
        let row = [(0usize, [0.0, 0.0, 100.0, 100.0], 0usize)];
        for nan in [f64::NAN, -f64::NAN] {
            let mut cols: Vec<(usize, [f64; 4], usize)> = (0..9).map(|x| (0, [f64::from(x), 0.0, 10.0, 10.0], 0)).collect();
            cols.insert(4, (0, [nan, 0.0, 10.0, 10.0], 0));
            let mut found = Vec::new();
            Overlaps::new().find(&row, &cols, |r| &r.1, |r| &r.1, &mut found);
            let want: Vec<usize> = (0..10).filter(|&j| j != 4).collect();
            assert_eq!(found.iter().map(|o| o.1).collect::<Vec<_>>(), want, "{nan}");
        }
    }

    /// TrackEval's `id_map[ids]`: a negative id reads the slot counted from the end of a table
    /// sized by the largest id, which a larger id of that value overwrites (checked against
    /// NumPy by hand: `m = nan * ones(5); m[[-1, 1, 2, 4]] = arange(4); m[[-1, 4]] == [3, 3]`).
    #[test]
    fn negative_ids_are_labelled_as_trackevals_numpy_table_reads_them() {
        assert_eq!(trackeval_labels(&[1, 2, 9], "t").unwrap(), None);
        // -2 writes slot 3, which no id overwrites: it keeps its own rank.
        assert_eq!(trackeval_labels(&[-2, 1, 2, 4], "t").unwrap(), Some(vec![0, 1, 2, 3]));
        // -1 writes slot 4, overwritten by id 4: one identity, rank 0 counted but unused.
        assert_eq!(trackeval_labels(&[-1, 1, 2, 4], "t").unwrap(), Some(vec![3, 1, 2, 3]));
        for beyond in [&[-6i64, 1, 4][..], &[-3, -1], &[-1]] {
            assert!(trackeval_labels(beyond, "tracker").unwrap_err().contains("IndexError"), "{beyond:?}");
        }
    }

    fn row(frame: u32, id: i64, x: f64) -> MotRow {
        MotRow { frame, id, bbox: crate::model::BBox::new(x, 0.0, 50.0, 100.0), conf: 1.0, tail: Default::default(), line: frame as usize }
    }

    #[test]
    fn merged_ids_count_among_the_ids_and_together_in_a_frame_are_an_error() {
        let gt = [row(1, 1, 0.0), row(2, 2, 200.0)];
        // -1 and 0: a table of one slot, which both read.
        let d = prepare(&gt, &[row(1, -1, 0.0), row(2, 0, 200.0)], None).unwrap();
        assert_eq!((d.tracker_ids.clone(), d.num_tracker_ids), (Frames::from(vec![vec![1], vec![1]]), 2));
        let err = prepare(&gt, &[row(1, -1, 0.0), row(1, 0, 200.0)], None).unwrap_err();
        assert!(err.contains("tracker ids -1 and 0 are one id to TrackEval") && err.contains("frame 1"), "{err}");
        let err = prepare(&[row(1, -1, 0.0), row(1, 0, 200.0)], &[], None).unwrap_err();
        assert!(err.contains("ground-truth ids -1 and 0"), "{err}");
    }

    /// TrackEval stops at a tracker row of a class above 1 (any benchmark), and with MOT17's
    /// preprocessing at a ground-truth class outside 1–13 — only on a frame the tracker has boxes in.
    #[test]
    fn classes_trackeval_refuses_are_errors_naming_the_line() {
        let classed = |r: MotRow, class: f64| MotRow { tail: crate::formats::mot::Tail::from_slice(&[class, 1.0]), ..r };
        let gt = [classed(row(1, 1, 0.0), 1.0), classed(row(2, 1, 0.0), 14.0)];
        let car = [row(1, 1, 0.0), classed(row(1, 2, 90.0), 2.0)];
        let err = prepare(&gt[..1], &car, None).unwrap_err();
        assert!(err.contains("tracker line 1: class 2 in column 8"), "{err}");
        let err = prepare_with(&gt, &[row(2, 1, 0.0)], None, Some(MotBenchmark::Mot17)).unwrap_err();
        assert!(err.contains("ground truth line 2: class 14") && err.contains("frame 2"), "{err}");
        assert!(prepare_with(&gt, &[row(1, 1, 0.0)], None, Some(MotBenchmark::Mot17)).is_ok());
        assert!(prepare_with(&gt, &[row(2, 1, 0.0)], None, Some(MotBenchmark::Mot15)).is_ok());
    }

    #[test]
    fn ids_are_numbered_in_ascending_order_by_table_or_search() {
        for ids in [vec![7, 3, 3, 12, -2], vec![i64::MIN, 5, i64::MAX, 5]] {
            let min = *ids.iter().min().unwrap();
            let mut items: Vec<_> = ids.iter().map(|&id| (id.wrapping_sub(min) as u64 as usize, [0.0; 4], 0)).collect();
            let original = renumber_ids(&mut items, |i| &mut i.0, min);
            let mut sorted = ids.clone();
            sorted.sort_unstable();
            sorted.dedup();
            assert_eq!(original, sorted);
            for (id, item) in ids.iter().zip(&items) {
                assert_eq!(original[item.0], *id);
            }
        }
    }
}

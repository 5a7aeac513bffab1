//! `footing compare A B`: how far two annotations of the same sequences agree — two annotators'
//! projects, or a project and an imported CVAT/MOT file. Per sequence and target, B is scored
//! against A through TrackEval's code path (`eval`: HOTA, DetA, AssA, IDF1, MOTA), and the CLEAR
//! matching (IoU ≥ 0.5, identities kept where they can be) says the rest: the IoU of matched
//! boxes, the boxes only one side has, and the identity disagreements — the frames where A's
//! person goes over to another of B's persons (the ID switches between annotators; a swap of
//! two identities is one disagreement). Failure tags are compared per category: frame-level
//! Cohen's κ and the F1 of tagged spans.

use std::collections::{BTreeMap, BTreeSet};

use serde::Serialize;

use crate::eval::{self, Clear, SequenceData};
use crate::grid::gt_rows;
use crate::model::{Dataset, Sequence, TagCategory, Target};

/// Two tagged spans of one category are the same event when their frame ranges overlap by at
/// least this IoU.
pub const SPAN_IOU: f64 = 0.5;

/// Upper edges of the matched-IoU histogram's bins (the first bin starts at CLEAR's 0.5).
pub const IOU_BINS: [f64; 6] = [0.6, 0.7, 0.8, 0.9, 0.95, 1.0];

#[derive(Clone, Debug, Serialize, PartialEq)]
pub struct IouStats {
    pub matched: u64,
    pub mean: f64,
    pub median: f64,
    pub min: f64,
    /// Matched boxes per bin: [0.5, 0.6), [0.6, 0.7), … [0.95, 1.0].
    pub histogram: Vec<u64>,
}

/// A's persons going over to other B persons at one frame.
#[derive(Clone, Debug, Serialize, PartialEq)]
pub struct Disagreement {
    /// 1-based, as MOT files and the app's frame counter.
    pub frame: u32,
    /// `swap` (B's identities exchanged among these persons) or `switch`.
    pub kind: &'static str,
    pub a_persons: Vec<i64>,
    /// B's person matched to each of `a_persons` before and from `frame` on.
    pub b_before: Vec<i64>,
    pub b_after: Vec<i64>,
    /// For each of `a_persons`, the last frame (1-based) it stays with its new B person.
    pub until: Vec<u32>,
    /// For each, whether its new B person belonged to another of A's persons just before.
    pub takeover: Vec<bool>,
}

/// Boxes one side has where the other has none that matches, per person.
#[derive(Clone, Debug, Serialize, PartialEq)]
pub struct OneSided {
    pub person: i64,
    pub boxes: u64,
    pub first_frame: u32,
}

#[derive(Clone, Debug, Serialize)]
pub struct TargetAgreement {
    pub target: Target,
    /// B scored against A: TrackEval's field names, fractions 0..1.
    pub hota: f64,
    pub det_a: f64,
    pub ass_a: f64,
    pub idf1: f64,
    pub mota: f64,
    pub idsw: i64,
    pub boxes_a: u64,
    pub boxes_b: u64,
    pub iou: IouStats,
    pub only_a: Vec<OneSided>,
    pub only_b: Vec<OneSided>,
    pub disagreements: Vec<Disagreement>,
}

#[derive(Clone, Debug, Serialize, PartialEq)]
pub struct TagAgreement {
    pub category: String,
    pub frames_a: u32,
    pub frames_b: u32,
    /// Frame-level Cohen's κ over the sequence's frames (1 when both sides tag the same frames).
    pub kappa: f64,
    pub spans_a: usize,
    pub spans_b: usize,
    /// Spans paired one to one (same category, frame IoU ≥ `SPAN_IOU`).
    pub spans_matched: usize,
    pub span_f1: f64,
}

#[derive(Clone, Debug, Serialize)]
pub struct SequenceAgreement {
    pub name: String,
    /// B's sequence when its name differs (a one-sequence file paired with a one-sequence project).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub b_name: Option<String>,
    pub frames: u32,
    pub targets: Vec<TargetAgreement>,
    pub tags: Vec<TagAgreement>,
}

#[derive(Clone, Debug, Serialize)]
pub struct Comparison {
    pub format: &'static str,
    pub sequences: Vec<SequenceAgreement>,
    /// Sequences only one side has (by name).
    pub only_in_a: Vec<String>,
    pub only_in_b: Vec<String>,
}

/// Pair the sequences by name; two one-sequence datasets pair whatever their names.
fn pairs<'a>(a: &'a Dataset, b: &'a Dataset) -> (Vec<(&'a Sequence, &'a Sequence)>, Vec<String>, Vec<String>) {
    if let ([sa], [sb]) = (a.sequences.as_slice(), b.sequences.as_slice()) {
        return (vec![(sa, sb)], vec![], vec![]);
    }
    let by_name: BTreeMap<&str, &Sequence> = b.sequences.iter().map(|s| (s.name.as_str(), s)).collect();
    let paired: Vec<_> = a.sequences.iter().filter_map(|sa| by_name.get(sa.name.as_str()).map(|sb| (sa, *sb))).collect();
    let names_b: BTreeSet<&str> = by_name.keys().copied().collect();
    let names_a: BTreeSet<&str> = a.sequences.iter().map(|s| s.name.as_str()).collect();
    let only_a = names_a.difference(&names_b).map(|s| s.to_string()).collect();
    let only_b = names_b.difference(&names_a).map(|s| s.to_string()).collect();
    (paired, only_a, only_b)
}

pub fn compare(a: &Dataset, b: &Dataset) -> Result<Comparison, String> {
    let (paired, only_in_a, only_in_b) = pairs(a, b);
    let mut sequences = Vec::new();
    for (sa, sb) in paired {
        let frames = sa.frame_count.max(sb.frame_count);
        let mut targets = Vec::new();
        for target in [Target::Body, Target::Face] {
            let (ra, rb) = (gt_rows(sa, target), gt_rows(sb, target));
            if ra.is_empty() && rb.is_empty() {
                continue;
            }
            let d = eval::prepare(&ra, &rb, Some(frames as usize)).map_err(|e| format!("{} ({target}): {e}", sa.name))?;
            targets.push(target_agreement(target, &d));
        }
        let tags = tag_agreement(sa, sb, frames);
        let b_name = (sb.name != sa.name).then(|| sb.name.clone());
        sequences.push(SequenceAgreement { name: sa.name.clone(), b_name, frames, targets, tags });
    }
    Ok(Comparison { format: "footing-compare", sequences, only_in_a, only_in_b })
}

fn target_agreement(target: Target, d: &SequenceData) -> TargetAgreement {
    let result = eval::evaluate("compare", d);
    // Per frame, A's (relabelled) person → B's person and the IoU of the pair.
    let mut matched: Vec<Vec<(usize, usize, f64)>> = vec![Vec::new(); d.num_timesteps];
    Clear::eval_with(d, |t, pairs| {
        matched[t] = pairs.iter().map(|&(i, j)| (d.gt_ids[t][i], d.tracker_ids[t][j], d.iou(t, i, j))).collect();
    });
    let mut ious: Vec<f64> = matched.iter().flatten().map(|x| x.2).collect();
    ious.sort_by(f64::total_cmp);
    let mut histogram = vec![0u64; IOU_BINS.len()];
    for v in &ious {
        let bin = IOU_BINS.iter().position(|edge| v < edge).unwrap_or(IOU_BINS.len() - 1);
        histogram[bin] += 1;
    }
    let n = ious.len();
    let median = match n {
        0 => 0.0,
        _ if n % 2 == 1 => ious[n / 2],
        _ => (ious[n / 2 - 1] + ious[n / 2]) / 2.0,
    };
    let iou = IouStats {
        matched: n as u64,
        mean: if n == 0 { 0.0 } else { ious.iter().sum::<f64>() / n as f64 },
        median,
        min: ious.first().copied().unwrap_or(0.0),
        histogram,
    };
    let one_sided = |ids: &eval::Frames<usize>, original: &[i64], side: usize| {
        let mut by: BTreeMap<i64, (u64, u32)> = BTreeMap::new();
        for (t, frame_ids) in ids.iter().enumerate() {
            for &x in frame_ids {
                let hit = matched[t].iter().any(|m| if side == 0 { m.0 == x } else { m.1 == x });
                if !hit {
                    let e = by.entry(original[x]).or_insert((0, t as u32 + 1));
                    e.0 += 1;
                }
            }
        }
        by.into_iter().map(|(person, (boxes, first_frame))| OneSided { person, boxes, first_frame }).collect::<Vec<_>>()
    };
    let only_a = one_sided(d.gt_ids.as_ref(), &d.gt_original, 0);
    let only_b = one_sided(&d.tracker_ids, &d.tracker_original, 1);
    let disagreements = disagreements(&result.idsw_events, &matched, d);
    // The very fields `footing eval` prints.
    let summary = result.summary();
    let field = |k: &str| summary.get(k).and_then(serde_json::Value::as_f64).unwrap_or(0.0);
    TargetAgreement {
        target,
        hota: field("HOTA"),
        det_a: field("DetA"),
        ass_a: field("AssA"),
        idf1: field("IDF1"),
        mota: field("MOTA"),
        idsw: result.clear.idsw,
        boxes_a: d.num_gt_dets as u64,
        boxes_b: d.num_tracker_dets as u64,
        iou,
        only_a,
        only_b,
        disagreements,
    }
}

/// CLEAR's ID switches of one frame as disagreements: switches whose B persons are exchanged
/// among themselves are one swap, the others one switch each.
fn disagreements(events: &[eval::IdSwitch], matched: &[Vec<(usize, usize, f64)>], d: &SequenceData) -> Vec<Disagreement> {
    let mut by_frame: BTreeMap<u32, Vec<&eval::IdSwitch>> = BTreeMap::new();
    for e in events {
        by_frame.entry(e.frame).or_default().push(e);
    }
    // How long A's person `a` (original id) stays with B's `b` from frame `from` (1-based).
    let until = |a: i64, b: i64, from: u32| -> u32 {
        let mut last = from;
        for t in from as usize..d.num_timesteps {
            match matched[t].iter().find(|m| d.gt_original[m.0] == a) {
                Some(m) if d.tracker_original[m.1] == b => last = t as u32 + 1,
                Some(_) => break,
                None => {}
            }
        }
        last
    };
    let mut out = Vec::new();
    for (frame, evs) in by_frame {
        let before: BTreeSet<i64> = evs.iter().map(|e| e.from).collect();
        let after: BTreeSet<i64> = evs.iter().map(|e| e.to).collect();
        let groups: Vec<Vec<&eval::IdSwitch>> = if evs.len() > 1 && before == after { vec![evs] } else { evs.into_iter().map(|e| vec![e]).collect() };
        for g in groups {
            out.push(Disagreement {
                frame,
                kind: if g.len() > 1 { "swap" } else { "switch" },
                a_persons: g.iter().map(|e| e.person).collect(),
                b_before: g.iter().map(|e| e.from).collect(),
                b_after: g.iter().map(|e| e.to).collect(),
                until: g.iter().map(|e| until(e.person, e.to, frame)).collect(),
                takeover: g.iter().map(|e| e.takeover).collect(),
            });
        }
    }
    out
}

/// One category's tags on one side: per frame whether it is tagged, and the tagged spans.
type Tagged = (Vec<bool>, Vec<(u32, u32)>);

/// Per category: which frames each side tags, and its spans.
fn tagged(seq: &Sequence, frames: u32) -> BTreeMap<String, Tagged> {
    let mut out: BTreeMap<String, Tagged> = BTreeMap::new();
    for t in &seq.tags {
        let e = out.entry(t.category.name().to_string()).or_insert_with(|| (vec![false; frames as usize], Vec::new()));
        for f in t.first_frame..=t.last_frame.min(frames.saturating_sub(1)) {
            e.0[f as usize] = true;
        }
        e.1.push((t.first_frame, t.last_frame));
    }
    out
}

fn span_iou(a: (u32, u32), b: (u32, u32)) -> f64 {
    let inter = (a.1.min(b.1) + 1).saturating_sub(a.0.max(b.0));
    let union = (a.1 - a.0 + 1) + (b.1 - b.0 + 1) - inter;
    f64::from(inter) / f64::from(union.max(1))
}

/// Cohen's κ of two frame labellings; 1 when they are identical (κ's 0/0 included).
pub fn kappa(a: &[bool], b: &[bool]) -> f64 {
    let n = a.len() as f64;
    if n == 0.0 || a == b {
        return 1.0;
    }
    let agree = a.iter().zip(b).filter(|(x, y)| x == y).count() as f64 / n;
    let (pa, pb) = (a.iter().filter(|x| **x).count() as f64 / n, b.iter().filter(|x| **x).count() as f64 / n);
    let chance = pa * pb + (1.0 - pa) * (1.0 - pb);
    if (1.0 - chance).abs() < 1e-12 { 0.0 } else { (agree - chance) / (1.0 - chance) }
}

fn tag_agreement(sa: &Sequence, sb: &Sequence, frames: u32) -> Vec<TagAgreement> {
    let (ta, tb) = (tagged(sa, frames), tagged(sb, frames));
    let categories: BTreeSet<&String> = ta.keys().chain(tb.keys()).collect();
    let none = (vec![false; frames as usize], Vec::new());
    let mut order: Vec<&String> = categories.into_iter().collect();
    // The study's categories first, in its order; then the user's.
    let rank = |c: &str| TagCategory::PRESETS.iter().position(|p| p.name() == c).unwrap_or(usize::MAX);
    order.sort_by_key(|c| (rank(c), (*c).clone()));
    order
        .into_iter()
        .map(|c| {
            let (fa, spans_a) = ta.get(c).unwrap_or(&none);
            let (fb, spans_b) = tb.get(c).unwrap_or(&none);
            // Greedy one-to-one by IoU, best pairs first.
            let mut cands: Vec<(f64, usize, usize)> = Vec::new();
            for (i, x) in spans_a.iter().enumerate() {
                for (j, y) in spans_b.iter().enumerate() {
                    let v = span_iou(*x, *y);
                    if v >= SPAN_IOU {
                        cands.push((v, i, j));
                    }
                }
            }
            cands.sort_by(|p, q| q.0.total_cmp(&p.0).then((p.1, p.2).cmp(&(q.1, q.2))));
            let (mut used_a, mut used_b, mut m) = (BTreeSet::new(), BTreeSet::new(), 0);
            for (_, i, j) in cands {
                if !used_a.contains(&i) && !used_b.contains(&j) {
                    used_a.insert(i);
                    used_b.insert(j);
                    m += 1;
                }
            }
            let total = spans_a.len() + spans_b.len();
            TagAgreement {
                category: c.clone(),
                frames_a: fa.iter().filter(|x| **x).count() as u32,
                frames_b: fb.iter().filter(|x| **x).count() as u32,
                kappa: kappa(fa, fb),
                spans_a: spans_a.len(),
                spans_b: spans_b.len(),
                spans_matched: m,
                span_f1: if total == 0 { 1.0 } else { 2.0 * m as f64 / total as f64 },
            }
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn kappa_is_one_for_identical_labels_and_zero_for_chance() {
        let a = [true, true, false, false];
        assert_eq!(kappa(&a, &a), 1.0);
        // Half the frames agree, each side tags half: chance agreement exactly.
        assert!((kappa(&a, &[true, false, true, false]) - 0.0).abs() < 1e-12);
        assert!(kappa(&a, &[false, false, true, true]) < 0.0);
    }

    #[test]
    fn span_iou_counts_frames_inclusively() {
        assert_eq!(span_iou((0, 9), (0, 9)), 1.0);
        assert_eq!(span_iou((0, 9), (5, 14)), 5.0 / 15.0);
        assert_eq!(span_iou((0, 4), (5, 9)), 0.0);
    }
}

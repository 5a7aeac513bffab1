//! What the report shows, as tables and bar charts built from the grid's results and the
//! dataset: no drawing and no files here.

use std::collections::BTreeMap;

use super::charts::{Bars, PALETTE, Series};
use super::tables::Table;
use crate::eval::SequenceResult;
use crate::grid::{DetectorSource, GridResult};
use crate::model::{Dataset, TagCategory, Target, Track};
use crate::track::TrackerKind;

fn pct(r: &SequenceResult, k: &str) -> String {
    format!("{:.1}", 100.0 * r.summary().get(k).and_then(serde_json::Value::as_f64).unwrap_or(0.0))
}

/// The categories of the failure table: the study's six, then any the grid's results add.
fn categories(results: &[GridResult]) -> Vec<TagCategory> {
    let mut cats: Vec<TagCategory> = TagCategory::PRESETS.to_vec();
    for g in results {
        for (c, _) in &g.failures.by_category {
            if !cats.contains(c) {
                cats.push(c.clone());
            }
        }
    }
    cats
}

fn group_rules(results: &[GridResult]) -> Vec<usize> {
    (1..results.len()).filter(|&i| results[i].cell.target != results[i - 1].cell.target).map(|i| i - 1).collect()
}

/// Table II (every configuration, combined over sequences), Table III (by sequence category)
/// and the failure table (ID switches inside each tagged category).
pub fn grid_tables(results: &[GridResult]) -> Vec<Table> {
    let grid = Table {
        name: "grid",
        caption: "Tracking results by configuration [Target]-[Detector]-[Tracker]-[Buffer], combined over sequences (HOTA, IDF1, MOTA in %)".into(),
        header: ["configuration", "target", "HOTA", "IDF1", "MOTA", "IDSW"].map(String::from).to_vec(),
        numeric: vec![false, false, true, true, true, true],
        rows: results
            .iter()
            .map(|g| {
                vec![
                    g.cell.name(),
                    g.cell.target.name().into(),
                    pct(&g.combined, "HOTA"),
                    pct(&g.combined, "IDF1"),
                    pct(&g.combined, "MOTA"),
                    g.combined.clear.idsw.to_string(),
                ]
            })
            .collect(),
        rules_after: group_rules(results),
    };
    let reference: Vec<&GridResult> = results
        .iter()
        .filter(|g| g.cell.source == DetectorSource::GroundTruth && g.cell.tracker.kind == TrackerKind::ByteTrack && g.cell.tracker.buffer == 2500)
        .collect();
    let mut by_cat: BTreeMap<&String, Vec<(&GridResult, &SequenceResult)>> = BTreeMap::new();
    for g in &reference {
        for (c, r) in &g.by_category {
            by_cat.entry(c).or_default().push((g, r));
        }
    }
    let mut rows = Vec::new();
    for (c, list) in &by_cat {
        for (g, r) in list {
            rows.push(vec![(*c).clone(), g.cell.name(), pct(r, "HOTA"), pct(r, "IDF1"), pct(r, "MOTA"), r.clear.idsw.to_string()]);
        }
    }
    let categories_table = Table {
        name: "categories",
        caption: "Results by sequence category (ground-truth boxes, ByteTrack, buffer 2500)".into(),
        header: ["category", "configuration", "HOTA", "IDF1", "MOTA", "IDSW"].map(String::from).to_vec(),
        numeric: vec![false, false, true, true, true, true],
        rows,
        rules_after: vec![],
    };
    let cats = categories(results);
    let mut header = vec!["configuration".to_string()];
    header.extend(cats.iter().map(|c| c.name().to_string()));
    header.extend(["untagged".to_string(), "IDSW".to_string()]);
    let failures = Table {
        name: "failures",
        caption: "ID switches inside tagged failure events, per configuration (a switch inside two categories counts in both)".into(),
        numeric: std::iter::once(false).chain(std::iter::repeat_n(true, cats.len() + 2)).collect(),
        header,
        rows: results
            .iter()
            .map(|g| {
                let mut r = vec![g.cell.name()];
                r.extend(cats.iter().map(|c| g.failures.of(c).to_string()));
                r.extend([g.failures.untagged.to_string(), g.failures.total.to_string()]);
                r
            })
            .collect(),
        rules_after: group_rules(results),
    };
    vec![grid, categories_table, failures]
}

/// The study's failure figure: per configuration, its ID switches stacked by the tagged category
/// they fall in (and those no tag explains).
pub fn failure_figure(results: &[GridResult]) -> Bars {
    let cats = categories(results);
    let mut series: Vec<Series> = cats
        .iter()
        .enumerate()
        .map(|(i, c)| Series {
            name: c.name().into(),
            color: PALETTE[i % (PALETTE.len() - 1)],
            values: results.iter().map(|g| g.failures.of(c) as f64).collect(),
        })
        .collect();
    series.push(Series { name: "untagged".into(), color: PALETTE[PALETTE.len() - 1], values: results.iter().map(|g| g.failures.untagged as f64).collect() });
    series.retain(|s| s.values.iter().any(|v| *v > 0.0));
    Bars {
        name: "failures",
        title: "ID switches by failure category and configuration".into(),
        bars: results.iter().map(|g| g.cell.name()).collect(),
        series,
        value_label: "ID switches".into(),
        horizontal: true,
    }
}

const LENGTH_BINS: [(u64, u64, &str); 5] = [(1, 30, "1-30"), (31, 100, "31-100"), (101, 300, "101-300"), (301, 1000, "301-1000"), (1001, u64::MAX, ">1000")];
const GAP_BINS: [(u64, u64, &str); 6] = [(1, 5, "1-5"), (6, 10, "6-10"), (11, 30, "11-30"), (31, 60, "31-60"), (61, 120, "61-120"), (121, u64::MAX, ">120")];

fn bin(bins: &[(u64, u64, &str)], v: u64) -> Option<usize> {
    bins.iter().position(|(lo, hi, _)| v >= *lo && v <= *hi)
}

/// Runs of frames inside a track's span where the person is not seen unoccluded: left view or
/// hidden behind someone (the study's occlusion gaps; > 30 frames is a Prolonged Occlusion).
pub fn occlusion_gaps(t: &Track) -> Vec<u64> {
    let Some((first, last)) = t.span() else { return vec![] };
    let (mut gaps, mut run) = (Vec::new(), 0u64);
    for f in first..=last {
        let seen = t.box_at(f).is_some_and(|b| !b.occluded) && t.is_present(f);
        if seen {
            if run > 0 {
                gaps.push(run);
            }
            run = 0;
        } else {
            run += 1;
        }
    }
    gaps
}

fn histogram(ds: &Dataset, bins: &[(u64, u64, &str)], values: impl Fn(&Track) -> Vec<u64>) -> Vec<Series> {
    [Target::Body, Target::Face]
        .iter()
        .enumerate()
        .map(|(k, &target)| {
            let mut counts = vec![0.0; bins.len()];
            for p in ds.sequences.iter().flat_map(|s| &s.persons) {
                for v in p.track(target).map(&values).unwrap_or_default() {
                    if let Some(i) = bin(bins, v) {
                        counts[i] += 1.0;
                    }
                }
            }
            Series { name: target.name().into(), color: PALETTE[k], values: counts }
        })
        .collect()
}

/// Every figure of the report: the failure figure, track lengths, occlusion gaps.
pub fn figures(ds: &Dataset, results: &[GridResult]) -> Vec<Bars> {
    vec![
        failure_figure(results),
        Bars {
            name: "track_lengths",
            title: "Track lengths (frames a person is in view)".into(),
            bars: LENGTH_BINS.iter().map(|b| b.2.to_string()).collect(),
            series: histogram(ds, &LENGTH_BINS, |t| vec![t.present_frames()]),
            value_label: "tracks".into(),
            horizontal: false,
        },
        Bars {
            name: "occlusion_gaps",
            title: "Occlusion gaps (frames a tracked person is hidden or out of view)".into(),
            bars: GAP_BINS.iter().map(|b| b.2.to_string()).collect(),
            series: histogram(ds, &GAP_BINS, occlusion_gaps),
            value_label: "gaps".into(),
            horizontal: false,
        },
    ]
}

/// The dataset card: per sequence its size and how often the face is seen, and the failure
/// events tagged per category in each sequence category.
pub fn card_tables(ds: &Dataset) -> Vec<Table> {
    let mut rows = Vec::new();
    let mut total = [0u64; 6];
    for s in &ds.sequences {
        let boxes = |t: Target| s.persons.iter().filter_map(|p| p.track(t)).map(Track::present_frames).sum::<u64>();
        // Of the frames a person's body is in view, those where their face is too.
        let (mut body_frames, mut with_face) = (0u64, 0u64);
        for p in &s.persons {
            let Some(body) = p.track(Target::Body) else { continue };
            for b in body.boxes().filter(|b| body.is_present(b.frame)) {
                body_frames += 1;
                with_face += u64::from(p.track(Target::Face).is_some_and(|f| f.is_present(b.frame) && f.box_at(b.frame).is_some_and(|x| !x.occluded)));
            }
        }
        let (nb, nf) = (boxes(Target::Body), boxes(Target::Face));
        let share = if body_frames == 0 { "-".to_string() } else { format!("{:.1}", 100.0 * with_face as f64 / body_frames as f64) };
        let cat = if s.meta.category.is_empty() { "(none)".to_string() } else { s.meta.category.clone() };
        rows.push(vec![
            s.name.clone(),
            cat,
            s.frame_count.to_string(),
            s.persons.len().to_string(),
            nb.to_string(),
            nf.to_string(),
            share,
            s.tags.len().to_string(),
        ]);
        for (i, v) in [u64::from(s.frame_count), s.persons.len() as u64, nb, nf, body_frames, with_face].into_iter().enumerate() {
            total[i] += v;
        }
    }
    let share = if total[4] == 0 { "-".to_string() } else { format!("{:.1}", 100.0 * total[5] as f64 / total[4] as f64) };
    let tags: usize = ds.sequences.iter().map(|s| s.tags.len()).sum();
    rows.push(vec![
        "all".into(),
        String::new(),
        total[0].to_string(),
        total[1].to_string(),
        total[2].to_string(),
        total[3].to_string(),
        share,
        tags.to_string(),
    ]);
    let n = rows.len();
    let dataset = Table {
        name: "dataset",
        caption: "The dataset: sequences, frames, persons, boxes and the share of body frames where the face is seen (%)".into(),
        header: ["sequence", "category", "frames", "persons", "body boxes", "face boxes", "face visible", "tags"].map(String::from).to_vec(),
        numeric: vec![false, false, true, true, true, true, true, true],
        rows,
        rules_after: vec![n.saturating_sub(2)],
    };
    let mut seq_cats: Vec<String> =
        ds.sequences.iter().map(|s| if s.meta.category.is_empty() { "(none)".to_string() } else { s.meta.category.clone() }).collect();
    seq_cats.sort();
    seq_cats.dedup();
    let mut tag_cats: Vec<TagCategory> = TagCategory::PRESETS.to_vec();
    for t in ds.sequences.iter().flat_map(|s| &s.tags) {
        if !tag_cats.contains(&t.category) {
            tag_cats.push(t.category.clone());
        }
    }
    let events = Table {
        name: "events",
        caption: "Failure events tagged, per failure category and sequence category".into(),
        header: std::iter::once("failure event".to_string()).chain(seq_cats.iter().cloned()).chain(std::iter::once("all".to_string())).collect(),
        numeric: std::iter::once(false).chain(std::iter::repeat_n(true, seq_cats.len() + 1)).collect(),
        rows: tag_cats
            .iter()
            .map(|c| {
                let count = |cat: Option<&String>| {
                    ds.sequences
                        .iter()
                        .filter(|s| cat.is_none_or(|k| (if s.meta.category.is_empty() { "(none)" } else { s.meta.category.as_str() }) == k))
                        .flat_map(|s| &s.tags)
                        .filter(|t| &t.category == c)
                        .count()
                };
                std::iter::once(c.name().to_string())
                    .chain(seq_cats.iter().map(|k| count(Some(k)).to_string()))
                    .chain(std::iter::once(count(None).to_string()))
                    .collect()
            })
            .collect(),
        rules_after: vec![],
    };
    vec![dataset, events]
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::{BBox, Keyframe};

    #[test]
    fn occlusion_gaps_are_runs_not_seen_inside_the_span() {
        let b = BBox::new(0.0, 0.0, 10.0, 10.0);
        // Seen 0-9, occluded 10-14 (5 frames), seen 15-19, out of view 20-39 (20), seen 40.
        let t =
            Track::new(vec![Keyframe::new(0, b), Keyframe::new(10, b).occluded(true), Keyframe::new(15, b), Keyframe::outside(20, b), Keyframe::new(40, b)]);
        assert_eq!(occlusion_gaps(&t), vec![5, 20]);
    }
}

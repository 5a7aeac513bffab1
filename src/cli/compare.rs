use std::path::PathBuf;
use std::process::ExitCode;

use crate::compare::{Comparison, compare};

/// Two annotations of the same sequences: projects, CVAT XML, MOT files or folders (anything
/// `footing open` reads; MOT files are read as body boxes with the rule their columns imply).
#[derive(clap::Args, Debug)]
pub struct Args {
    /// The reference (e.g. the first annotator).
    pub a: PathBuf,
    /// Compared against A.
    pub b: PathBuf,
    /// Print the comparison as JSON.
    #[arg(long)]
    pub json: bool,
    /// List at most this many identity disagreements per sequence and target (JSON: all).
    #[arg(long, default_value_t = 20)]
    pub max_listed: usize,
}

fn read(path: &std::path::Path) -> anyhow::Result<crate::model::Dataset> {
    let opened = crate::open::open(path, &crate::formats::LabelMap::default()).map_err(|e| anyhow::anyhow!("{}: {e}", path.display()))?;
    Ok(opened.dataset)
}

pub fn run(a: Args) -> super::CliResult {
    let (da, db) = (read(&a.a)?, read(&a.b)?);
    let c = compare(&da, &db).map_err(anyhow::Error::msg)?;
    anyhow::ensure!(
        !c.sequences.is_empty(),
        "no sequence of {} has a namesake in {} (A: {}; B: {})",
        a.a.display(),
        a.b.display(),
        c.only_in_a.join(", "),
        c.only_in_b.join(", ")
    );
    if a.json {
        println!("{}", serde_json::to_string_pretty(&c)?);
    } else {
        print_text(&c, a.max_listed);
    }
    Ok(ExitCode::SUCCESS)
}

fn print_text(c: &Comparison, max_listed: usize) {
    for s in &c.sequences {
        let b = s.b_name.as_ref().map_or(String::new(), |n| format!(" (B: {n})"));
        println!("{}{b}: {} frames", s.name, s.frames);
        for t in &s.targets {
            println!(
                "  {:<4}  HOTA {:5.1}  DetA {:5.1}  AssA {:5.1}  IDF1 {:5.1}  MOTA {:5.1}  | boxes A {} B {}, matched {} (IoU mean {:.3}, median {:.3}), only A {}, only B {}, identity disagreements {}",
                t.target.to_string(),
                100.0 * t.hota,
                100.0 * t.det_a,
                100.0 * t.ass_a,
                100.0 * t.idf1,
                100.0 * t.mota,
                t.boxes_a,
                t.boxes_b,
                t.iou.matched,
                t.iou.mean,
                t.iou.median,
                t.only_a.iter().map(|o| o.boxes).sum::<u64>(),
                t.only_b.iter().map(|o| o.boxes).sum::<u64>(),
                t.disagreements.len()
            );
            for d in t.disagreements.iter().take(max_listed) {
                let who: Vec<String> = d.a_persons.iter().zip(&d.b_before).zip(&d.b_after).map(|((p, x), y)| format!("A{p}: B{x} -> B{y}")).collect();
                let last = d.until.iter().max().copied().unwrap_or(d.frame);
                println!("        frame {:>5} to {:>5}  {:<6} {}", d.frame, last, d.kind, who.join(", "));
            }
            if t.disagreements.len() > max_listed {
                println!("        ... {} more (--json lists all)", t.disagreements.len() - max_listed);
            }
        }
        for g in &s.tags {
            println!(
                "  tag {:<20} frames A {:>5} B {:>5}  kappa {:6.3}  spans A {} B {} matched {}  F1 {:.3}",
                g.category, g.frames_a, g.frames_b, g.kappa, g.spans_a, g.spans_b, g.spans_matched, g.span_f1
            );
        }
    }
    if !c.only_in_a.is_empty() || !c.only_in_b.is_empty() {
        println!("unpaired: only in A [{}], only in B [{}]", c.only_in_a.join(", "), c.only_in_b.join(", "));
    }
}

use std::path::PathBuf;
use std::process::ExitCode;

use crate::grid::{self, DetectorSource, GridResult};
use crate::model::{TagCategory, Target};
use crate::track::TrackerKind;

#[derive(clap::Args, Debug)]
pub struct Args {
    pub project: PathBuf,
    /// One JSON object: every cell with per-sequence, combined and per-category results.
    #[arg(long, conflicts_with = "csv")]
    pub json: bool,
    /// CSV: one row per cell and sequence (plus COMBINED).
    #[arg(long, conflicts_with = "latex")]
    pub csv: bool,
    /// Table II alone as a LaTeX `booktabs` table, ready to `\input`.
    #[arg(long, conflicts_with = "json")]
    pub latex: bool,
    /// Only these configurations (names such as B-GT-BT-30; `*` matches any run of characters).
    #[arg(long, value_delimiter = ',')]
    pub configs: Vec<String>,
}

/// Run the grid (with a progress bar unless quiet), keeping the configurations `configs` names
/// (all when empty); an unmatched pattern is an error that lists the names.
pub(crate) fn run_grid(ds: &crate::model::Dataset, base: &std::path::Path, quiet: bool, configs: &[String]) -> anyhow::Result<Vec<GridResult>> {
    let chosen = grid::select(grid::cells(ds), configs).map_err(anyhow::Error::msg)?;
    let bar = if quiet { indicatif::ProgressBar::hidden() } else { indicatif::ProgressBar::new(0) };
    let results = grid::run_cells(ds, base, chosen, |i, n| {
        bar.set_length(n as u64);
        bar.set_position(i as u64);
    });
    bar.finish_and_clear();
    Ok(results)
}

fn pct(r: &crate::eval::SequenceResult, k: &str) -> f64 {
    100.0 * r.summary()[k].as_f64().unwrap_or(0.0)
}

pub fn run(a: Args, quiet: bool) -> super::CliResult {
    let ds = super::load_project(&a.project)?;
    let base = a.project.parent().map(std::path::Path::to_path_buf).unwrap_or_default();
    let results = run_grid(&ds, &base, quiet, &a.configs)?;
    if a.latex {
        print!("{}", crate::report::grid_tables(&results)[0].to_latex());
    } else if a.json {
        let cells: Vec<serde_json::Value> = results
            .iter()
            .map(|g| {
                serde_json::json!({
                    "name": g.cell.name(),
                    "combined": g.combined.to_json(),
                    "sequences": g.sequences.iter().map(|s| (s.name.clone(), s.to_json())).collect::<serde_json::Map<_, _>>(),
                    "by_category": g.by_category.iter().map(|(k, v)| (k.clone(), v.to_json())).collect::<serde_json::Map<_, _>>(),
                    "failures": g.failures.to_json(),
                })
            })
            .collect();
        println!("{}", serde_json::to_string_pretty(&cells)?);
    } else if a.csv {
        println!("configuration,sequence,HOTA,IDF1,MOTA,IDSW");
        for g in &results {
            for r in g.sequences.iter().chain(std::iter::once(&g.combined)) {
                let s = r.summary();
                println!("{},{},{},{},{},{}", g.cell.name(), r.name, s["HOTA"], s["IDF1"], s["MOTA"], s["IDSW"]);
            }
        }
    } else {
        print_tables(&results);
    }
    Ok(ExitCode::SUCCESS)
}

fn print_tables(results: &[GridResult]) {
    println!("Table II — results by configuration (combined over sequences)");
    println!("{:<16} {:>7} {:>7} {:>6}", "configuration", "HOTA", "IDF1", "IDSW");
    for target in Target::ALL {
        println!("-- {target} --");
        for g in results.iter().filter(|g| g.cell.target == target) {
            println!("{:<16} {:>7.1} {:>7.1} {:>6}", g.cell.name(), pct(&g.combined, "HOTA"), pct(&g.combined, "IDF1"), g.combined.clear.idsw);
        }
    }
    println!();
    println!("Table III — by sequence category (GT boxes, ByteTrack, buffer 2500)");
    println!("{:<24} {:<6} {:>7} {:>7} {:>6}", "category", "target", "HOTA", "IDF1", "IDSW");
    let cells: Vec<&GridResult> = results
        .iter()
        .filter(|g| g.cell.source == DetectorSource::GroundTruth && g.cell.tracker.kind == TrackerKind::ByteTrack && g.cell.tracker.buffer == 2500)
        .collect();
    let mut categories: Vec<&String> = cells.iter().flat_map(|g| g.by_category.keys()).collect();
    categories.sort();
    categories.dedup();
    for cat in categories {
        for g in &cells {
            if let Some(r) = g.by_category.get(cat) {
                println!("{:<24} {:<6} {:>7.1} {:>7.1} {:>6}", cat, g.cell.target.name(), pct(r, "HOTA"), pct(r, "IDF1"), r.clear.idsw);
            }
        }
    }
    print_failures(results);
}

/// The study's failure-mode figure as a table: each configuration's IDSW by tagged category.
fn print_failures(results: &[GridResult]) {
    let mut categories: Vec<TagCategory> = TagCategory::PRESETS.to_vec();
    for g in results {
        for (c, _) in &g.failures.by_category {
            if !categories.contains(c) {
                categories.push(c.clone());
            }
        }
    }
    println!();
    println!("Failure modes - IDSW inside tagged events (a switch inside two categories counts in both)");
    let mut header = format!("{:<16}", "configuration");
    for c in &categories {
        header += &format!(" {:>8}", c.short());
    }
    println!("{header} {:>8} {:>6}", "untagged", "IDSW");
    for g in results {
        let mut row = format!("{:<16}", g.cell.name());
        for c in &categories {
            row += &format!(" {:>8}", g.failures.of(c));
        }
        println!("{row} {:>8} {:>6}", g.failures.untagged, g.failures.total);
    }
    println!("({})", crate::model::SHORT_LEGEND);
}

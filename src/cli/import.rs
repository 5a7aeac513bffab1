use std::path::PathBuf;
use std::process::ExitCode;

use crate::formats::{ImportOptions, LabelMap, MotBenchmark};
use crate::model::Target;
use crate::project;

#[derive(clap::Args, Debug)]
pub struct Args {
    /// CVAT XML (video or images; a task, job or project export), MOT gt/results/det file, MOT
    /// sequence folder, TrackEval GT folder, or a folder of sequences.
    pub input: PathBuf,
    /// The project file to write (`*.footing.json`).
    #[arg(short, long)]
    pub output: PathBuf,
    /// What the boxes of a MOT file are.
    #[arg(long, default_value = "body", value_parser = ["body", "face"])]
    pub target: String,
    /// What a CVAT label becomes: `NAME=body|face|skip` (the name as written in the file,
    /// case-sensitive; repeatable). Labels called body or face need none.
    #[arg(long = "label", value_name = "NAME=body|face|skip")]
    pub labels: Vec<String>,
    /// The ground-truth rule for MOT files, as TrackEval's BENCHMARK: MOT15 has no class
    /// column; MOT16/17/20 keep class 1 rows not marked zero. Default: chosen from the columns.
    #[arg(long, value_name = "MOT15|MOT16|MOT17|MOT20", value_parser = parse_benchmark)]
    pub mot_benchmark: Option<MotBenchmark>,
    /// Write the project even when no box was read from a file that holds rows or shapes.
    #[arg(long)]
    pub allow_empty: bool,
}

pub(crate) fn parse_benchmark(s: &str) -> Result<MotBenchmark, String> {
    MotBenchmark::parse(s).ok_or_else(|| format!("'{s}' is not one of {}", MotBenchmark::NAMES.join(", ")))
}

pub fn run(a: Args, g: super::Global) -> super::CliResult {
    let quiet = g.quiet;
    let target = Target::parse(&a.target).expect("clap checked the value");
    let labels = LabelMap::from_args(&a.labels).map_err(anyhow::Error::msg)?;
    let opts = ImportOptions { target, labels, mot_benchmark: a.mot_benchmark, allow_empty: a.allow_empty };
    let bar = super::spinner(quiet, format!("reading {}", a.input.display()));
    let imported = crate::open::import(&a.input, &opts);
    bar.finish_and_clear();
    let mut imported = imported?;
    // Media found beside the annotations is stored the way the app stores it.
    let out_dir = a.output.parent().filter(|d| !d.as_os_str().is_empty()).unwrap_or(std::path::Path::new("."));
    crate::open::relative_media(&mut imported.dataset, std::path::Path::new(""), out_dir);
    let _lock = super::lock_project(&a.output, "footing import", g.force)?;
    let bar = super::spinner(quiet, format!("writing {}", a.output.display()));
    project::save(&imported.dataset, &a.output)?;
    bar.finish_and_clear();
    for n in &imported.notes {
        eprintln!("note: {n}");
    }
    let ds = &imported.dataset;
    let persons: usize = ds.sequences.iter().map(|s| s.persons.len()).sum();
    let boxes: u64 = ds.sequences.iter().map(|s| s.box_count()).sum();
    println!("imported {:?}: {} sequence(s), {persons} persons, {boxes} boxes → {}", imported.kind, ds.sequences.len(), a.output.display());
    Ok(ExitCode::SUCCESS)
}

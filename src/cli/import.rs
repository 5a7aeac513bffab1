use std::path::PathBuf;
use std::process::ExitCode;

use crate::formats;
use crate::model::Target;
use crate::project;

#[derive(clap::Args, Debug)]
pub struct Args {
    /// CVAT XML (video or images 1.1), MOT gt/results/det file, MOT sequence folder, or TrackEval GT folder.
    pub input: PathBuf,
    /// The project file to write (`*.footing.json`).
    #[arg(short, long)]
    pub output: PathBuf,
    /// What the boxes of a MOT file are.
    #[arg(long, default_value = "body", value_parser = ["body", "face"])]
    pub target: String,
}

pub fn run(a: Args, quiet: bool) -> super::CliResult {
    let target = Target::parse(&a.target).expect("clap checked the value");
    let bar = super::spinner(quiet, format!("reading {}", a.input.display()));
    let imported = formats::import(&a.input, target)?;
    bar.set_message(format!("writing {}", a.output.display()));
    project::save(&imported.dataset, &a.output)?;
    bar.finish_and_clear();
    for n in &imported.notes {
        eprintln!("note: {n}");
    }
    let ds = &imported.dataset;
    let persons: usize = ds.sequences.iter().map(|s| s.persons.len()).sum();
    let boxes: u64 = ds.sequences.iter().map(|s| s.box_count()).sum();
    println!(
        "imported {:?}: {} sequence(s), {persons} persons, {boxes} boxes → {}",
        imported.kind,
        ds.sequences.len(),
        a.output.display()
    );
    Ok(ExitCode::SUCCESS)
}

use std::path::PathBuf;
use std::process::ExitCode;

use crate::generate::{Spec, dataset};

/// Generated annotations (no pixels) for tests, benchmarks and format checks.
#[derive(clap::Args, Debug)]
pub struct Args {
    #[arg(short, long)]
    pub output: PathBuf,
    #[arg(long, default_value_t = 1)]
    pub sequences: u32,
    #[arg(long, default_value_t = 1000)]
    pub frames: u32,
    #[arg(long, default_value_t = 5)]
    pub persons: u32,
    /// Keyframe spacing (1 = a keyframe on every frame, as detector output).
    #[arg(long, default_value_t = 5)]
    pub key_every: u32,
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
}

pub fn run(a: Args, g: super::Global) -> super::CliResult {
    let spec = Spec { sequences: a.sequences, frames: a.frames, persons: a.persons, key_every: a.key_every, seed: a.seed, ..Spec::default() };
    let ds = dataset(&spec);
    let _lock = super::lock_project(&a.output, "footing generate", g.force)?;
    crate::project::save(&ds, &a.output)?;
    let boxes: u64 = ds.sequences.iter().map(|s| s.box_count()).sum();
    println!("generated {} sequence(s), {boxes} boxes → {}", ds.sequences.len(), a.output.display());
    Ok(ExitCode::SUCCESS)
}

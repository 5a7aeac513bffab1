use std::path::PathBuf;
use std::process::ExitCode;

use crate::formats::{self, ExportFormat};

#[derive(clap::Args, Debug)]
pub struct Args {
    /// The project file.
    pub project: PathBuf,
    #[arg(long, value_parser = ["mot", "cvat-video", "cvat-images"])]
    pub format: String,
    /// Output: a folder (MOT: TrackEval's GT folder; CVAT: one XML per sequence) or, for CVAT and a
    /// single sequence, an `.xml` file.
    #[arg(short, long)]
    pub output: PathBuf,
    /// Benchmark name in the MOT layout (`<bench>-body`, `<bench>-face`).
    #[arg(long, default_value = "footing")]
    pub bench: String,
}

pub fn run(a: Args, quiet: bool) -> super::CliResult {
    let format = match a.format.as_str() {
        "mot" => ExportFormat::Mot,
        "cvat-video" => ExportFormat::CvatVideo,
        _ => ExportFormat::CvatImages,
    };
    let ds = super::load_project(&a.project)?;
    let bar = super::spinner(quiet, format!("writing {}", a.output.display()));
    let summary = formats::export(&ds, format, &a.output, &a.bench)?;
    bar.finish_and_clear();
    println!("exported {} tracks, {} boxes → {}", summary.tracks, summary.boxes, a.output.display());
    Ok(ExitCode::SUCCESS)
}

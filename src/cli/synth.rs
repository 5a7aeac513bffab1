use std::path::PathBuf;
use std::process::ExitCode;

use crate::synth;

/// Render the synthetic sample scene with exact ground truth.
#[derive(clap::Args, Debug)]
pub struct Args {
    #[arg(short, long)]
    pub output: PathBuf,
    /// Varies the actors' looks and sway; the same seed gives the same bytes.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Length; the choreography stretches to fit (500 = 20 s at 25 fps).
    #[arg(long, default_value_t = 500)]
    pub frames: u32,
    /// Write the frames as JPEG images in img1/ (the MOT layout).
    #[arg(long)]
    pub images: bool,
    /// Write an H.264 mp4 (needs ffmpeg; see `footing setup`). Default when --images is not given.
    #[arg(long)]
    pub video: bool,
}

pub fn run(a: Args, quiet: bool) -> super::CliResult {
    if a.frames < 50 {
        anyhow::bail!("--frames {}: the scene needs at least 50 frames to play its events", a.frames);
    }
    let script = synth::sample_script(a.seed, a.frames);
    let bar = if quiet { indicatif::ProgressBar::hidden() } else { indicatif::ProgressBar::new(u64::from(a.frames)) };
    let output = synth::Output { frames: a.images, video: a.video || !a.images };
    let written = synth::write(&script, &a.output, output, |i, _| bar.set_position(u64::from(i)))?;
    bar.finish_and_clear();
    println!("{} frames, {} boxes → {}", written.frames, written.boxes, written.project.display());
    Ok(ExitCode::SUCCESS)
}

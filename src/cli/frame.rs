use std::path::PathBuf;
use std::process::ExitCode;

/// Write one decoded frame as PNG (0-based index), exactly as decoded.
#[derive(clap::Args, Debug)]
pub struct Args {
    pub media: PathBuf,
    pub index: u32,
    #[arg(short, long)]
    pub output: PathBuf,
}

pub fn run(a: Args) -> super::CliResult {
    let src = crate::media::open(&a.media)?;
    let img = src.frame(a.index)?;
    let mut bytes = Vec::new();
    img.write_to(&mut std::io::Cursor::new(&mut bytes), image::ImageFormat::Png)?;
    crate::project::write_atomic(&a.output, &bytes)?;
    println!("frame {} of {} → {}", a.index, src.describe(), a.output.display());
    Ok(ExitCode::SUCCESS)
}

use std::process::ExitCode;

/// Fetch the programs Footing runs but does not build (ffmpeg) into its cache.
#[derive(clap::Args, Debug)]
pub struct Args {
    /// Download again even when one is found.
    #[arg(long)]
    pub force: bool,
}

pub fn run(a: Args) -> super::CliResult {
    println!("{}", crate::setup::ensure_ffmpeg(a.force)?);
    Ok(ExitCode::SUCCESS)
}

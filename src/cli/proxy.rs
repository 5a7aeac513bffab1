//! `footing proxy VIDEO`: build (or find) the video's intra-frame proxy in the cache, as the
//! app does in the background when the video opens.

use std::path::PathBuf;
use std::process::ExitCode;
use std::sync::atomic::AtomicBool;

use crate::media::{FrameSource, ProxyConfig, proxy};

#[derive(clap::Args, Debug)]
pub struct Args {
    pub video: PathBuf,
    /// Longest edge of the proxy's frames in pixels (larger videos are scaled down for display).
    #[arg(long, default_value_t = 1920)]
    pub max_edge: u32,
    /// MJPEG quality, ffmpeg's -q:v (2 best .. 31 worst).
    #[arg(long, default_value_t = 4, value_parser = clap::value_parser!(u32).range(2..=31))]
    pub quality: u32,
}

pub fn run(a: Args, quiet: bool) -> super::CliResult {
    let video = crate::media::Video::open(&a.video)?;
    let cfg = ProxyConfig { max_edge: a.max_edge, quality: a.quality, ..ProxyConfig::default() };
    let bar = if quiet { indicatif::ProgressBar::hidden() } else { indicatif::ProgressBar::new(u64::from(video.len())) };
    bar.set_style(indicatif::ProgressStyle::with_template("proxy {bar:40} {pos}/{len} frames  {per_sec}  eta {eta}").expect("valid template"));
    let t = std::time::Instant::now();
    let p = proxy::build(&a.video, video.len(), video.fps(), &cfg, &AtomicBool::new(false), |d, _| bar.set_position(u64::from(d)))?;
    bar.finish_and_clear();
    let (w, h) = p.size();
    println!("{}: {} frames, {w}x{h}, {:.1} MiB, {:.1} s", p.path().display(), p.len(), p.bytes() as f64 / (1 << 20) as f64, t.elapsed().as_secs_f64());
    Ok(ExitCode::SUCCESS)
}

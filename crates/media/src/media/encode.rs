//! Writing video: raw RGB frames piped into the `ffmpeg` program, which encodes them as the
//! caller's arguments say (the sample's bit-exact H.264, the anonymised export's near-lossless one).

use std::path::Path;
use std::process::{Child, Command, Stdio};

use anyhow::Context;

/// An ffmpeg that reads `width`×`height` RGB24 frames at `fps` on its stdin and writes `path`
/// with `encode` (codec, filters and muxer options, separated by spaces); its stderr is kept
/// for the error.
pub fn rgb_encoder(path: &Path, width: u32, height: u32, fps: f64, encode: &str) -> anyhow::Result<Child> {
    let ffmpeg = super::find_ffmpeg().ok_or_else(|| anyhow::anyhow!(super::NO_FFMPEG))?;
    Command::new(&ffmpeg)
        .args(["-v", "error", "-nostdin", "-y", "-f", "rawvideo", "-pix_fmt", "rgb24", "-s", &format!("{width}x{height}"), "-r", &format!("{fps}"), "-i", "-"])
        .args(encode.split_ascii_whitespace())
        .arg(path)
        .stdin(Stdio::piped())
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .with_context(|| format!("starting {}", ffmpeg.display()))
}

//! Writing video: raw RGB frames piped into the `ffmpeg` program, which encodes them as the
//! caller's arguments say (the sample's bit-exact H.264, the anonymised export's near-lossless one).

use std::path::Path;
use std::process::{Child, Command, Stdio};

/// An ffmpeg that reads `width`×`height` RGB24 frames at `fps` on its stdin and writes `path`
/// with `encode` (codec, filters and muxer options, separated by spaces); its stderr is kept
/// for the error.
pub fn rgb_encoder(path: &Path, width: u32, height: u32, fps: f64, encode: &str) -> Result<Child, EncodeError> {
    let ffmpeg = super::find_ffmpeg().ok_or(EncodeError::NoFfmpeg)?;
    Command::new(&ffmpeg)
        .args(["-v", "error", "-nostdin", "-y", "-f", "rawvideo", "-pix_fmt", "rgb24", "-s", &format!("{width}x{height}"), "-r", &format!("{fps}"), "-i", "-"])
        .args(encode.split_ascii_whitespace())
        .arg(path)
        .stdin(Stdio::piped())
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .map_err(|source| EncodeError::Start { program: ffmpeg, source })
}

/// Why no encoder runs.
#[derive(Debug, thiserror::Error)]
pub enum EncodeError {
    #[error("{}", super::NO_FFMPEG)]
    NoFfmpeg,
    #[error("starting {}: {source}", program.display())]
    Start { program: std::path::PathBuf, source: std::io::Error },
}

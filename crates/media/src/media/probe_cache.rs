//! The packet index of a video, kept beside its proxy: probing a long recording (every packet's
//! presentation time, `ffmpeg -f framecrc`) reads the whole file, so its result is stored under
//! the video's content key (`proxy::content_key`) and the ffmpeg that made it — another build
//! can time an AVI's frames differently — and a reopen reads it back instead of probing.
//! A cache file that is missing, unreadable or of another layout is simply probed again.

use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};

/// What the probe found: enough to open the video without running ffmpeg.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Probe {
    pub width: u32,
    pub height: u32,
    pub fps: f64,
    pub codec: String,
    /// Presentation times in seconds, ascending.
    pub pts: Vec<f64>,
    /// The keyframes' frame numbers, ascending.
    pub keys: Vec<u32>,
    pub indexed: bool,
}

/// The layout of the cache files; another is probed again.
const VERSION: u32 = 1;

#[derive(Serialize, Deserialize)]
struct Stored {
    version: u32,
    probe: Probe,
}

/// Where the probe of `video` (decoded by `ffmpeg`) is kept in `dir`, if the two can be keyed.
pub fn path_for(dir: &Path, video: &Path, ffmpeg: &Path) -> Option<PathBuf> {
    use sha2::Digest as _;
    let content = super::proxy::content_key(video).ok()?;
    // The ffmpeg by where it is, its size and its time: a different build is another key.
    let meta = std::fs::metadata(ffmpeg).ok()?;
    let modified = meta.modified().ok().and_then(|t| t.duration_since(std::time::UNIX_EPOCH).ok()).map_or(0, |d| d.as_secs());
    let mut h = sha2::Sha256::new();
    h.update(ffmpeg.to_string_lossy().as_bytes());
    h.update(meta.len().to_le_bytes());
    h.update(modified.to_le_bytes());
    let tool: String = h.finalize()[..6].iter().map(|b| format!("{b:02x}")).collect();
    Some(dir.join(format!("{content}-{tool}.probe.json")))
}

/// The stored probe at `path`, if there is a good one.
pub fn read(path: &Path) -> Option<Probe> {
    let bytes = std::fs::read(path).ok()?;
    let stored: Stored = serde_json::from_slice(&bytes).ok()?;
    let p = stored.probe;
    let sane = stored.version == VERSION
        && p.width > 0
        && p.height > 0
        && !p.pts.is_empty()
        && p.pts.windows(2).all(|w| w[0] <= w[1])
        && p.keys.iter().all(|&k| (k as usize) < p.pts.len());
    sane.then_some(p)
}

/// Keep `probe` at `path` (atomically; a failure only means the next open probes again).
pub fn write(path: &Path, probe: &Probe) {
    if let Ok(bytes) = serde_json::to_vec(&Stored { version: VERSION, probe: probe.clone() }) {
        let _ = crate::atomic::write_atomic(path, &bytes);
    }
}

/// The folder probes are kept in.
pub fn folder() -> PathBuf {
    super::proxy::cache_folder()
}

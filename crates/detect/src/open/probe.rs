//! A sequence over media alone: size, length and rate read from the video or the frames (and,
//! for a MOT sequence folder, its `seqinfo.ini`'s frame rate), the media path absolute until a
//! project takes it in (see [`super::relative_media`]).

use std::path::Path;

use crate::formats::seqinfo::SeqInfo;
use crate::model::{MediaRef, Sequence};

/// What the media says about itself.
#[derive(Clone, Debug, PartialEq)]
pub struct MediaInfo {
    pub width: u32,
    pub height: u32,
    pub frames: u32,
    pub fps: f64,
    pub describe: String,
}

/// Probe a video or a folder of frames (`<dir>/img1/` or `<dir>/` itself).
pub fn probe(path: &Path) -> Result<MediaInfo, String> {
    let src = crate::media::open(path).map_err(|e| e.to_string())?;
    let (width, height) = src.size();
    // Frames carry no rate; a MOT sequence folder states it in seqinfo.ini.
    let fps = if path.is_dir() { SeqInfo::read(&path.join("seqinfo.ini")).map_or(src.fps(), |i| i.frame_rate) } else { src.fps() };
    Ok(MediaInfo { width, height, frames: src.len(), fps, describe: src.describe() })
}

/// A new, empty sequence over `path`, named after the file or folder.
pub fn sequence_over(path: &Path) -> Result<Sequence, String> {
    let info = probe(path)?;
    let name = if path.is_dir() { path.file_name() } else { path.file_stem() };
    let name = name.map(|n| n.to_string_lossy().into_owned()).filter(|n| !n.is_empty()).unwrap_or_else(|| "sequence".into());
    let mut seq = Sequence::new(name, info.width, info.height, info.frames, info.fps);
    let abs = super::abs(path);
    seq.media = if path.is_dir() {
        let img1 = path.join("img1");
        MediaRef::ImageFolder { path: if img1.is_dir() { super::abs(&img1) } else { abs } }
    } else {
        MediaRef::Video { path: abs }
    };
    Ok(seq)
}

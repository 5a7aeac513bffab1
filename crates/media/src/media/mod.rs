//! Frame sources: one trait, several kinds of media; a memory-bounded LRU cache and a prefetch
//! thread so the UI never waits on decoding.

mod cache;
pub mod encode;
mod folder;
#[cfg(libav)]
mod libav;
pub mod probe_cache;
pub mod proxy;
mod video;

pub use cache::{FrameCache, Prefetcher, frame_cache_bytes};
pub use folder::ImageFolder;
pub use proxy::{Proxy, ProxyConfig};
pub use video::{Backend, NO_FFMPEG, Video, find_ffmpeg};

use std::path::{Path, PathBuf};
use std::sync::Arc;

/// A decoded frame: RGB, 8 bits per channel, row-major.
pub type Frame = Arc<image::RgbImage>;

#[derive(Debug, Clone, thiserror::Error)]
pub enum MediaError {
    #[error("{path}: {message}")]
    Open { path: PathBuf, message: String },
    #[error("{path}: frame {index}: {message}")]
    Frame { path: PathBuf, index: u32, message: String },
}

/// Anything that yields numbered frames of one size.
pub trait FrameSource: Send + Sync {
    fn len(&self) -> u32;
    fn is_empty(&self) -> bool {
        self.len() == 0
    }
    fn size(&self) -> (u32, u32);
    fn fps(&self) -> f64;
    /// Frame `index` (0-based), decoded.
    fn frame(&self, index: u32) -> Result<image::RgbImage, MediaError>;
    fn describe(&self) -> String;
}

/// Open a video file, or a folder of images (a MOT sequence folder with `img1/`, or frames).
/// Frames carry no rate: a folder reports 25 fps (`crate::open::probe` reads a MOT folder's
/// `seqinfo.ini`; the sequence's own rate is what playback and exports use).
pub fn open(path: &Path) -> Result<Box<dyn FrameSource>, MediaError> {
    if path.is_dir() {
        let img1 = path.join("img1");
        let dir = if img1.is_dir() { img1 } else { path.to_path_buf() };
        return Ok(Box::new(ImageFolder::open(&dir, 25.0)?));
    }
    Ok(Box::new(Video::open(path)?))
}

/// A grey frame with a dark cross, shown where a frame cannot be decoded.
pub fn placeholder(width: u32, height: u32) -> image::RgbImage {
    let mut img = image::RgbImage::from_pixel(width.max(1), height.max(1), image::Rgb([90, 90, 90]));
    let (w, h) = (f64::from(width.max(1)), f64::from(height.max(1)));
    for x in 0..width {
        for d in [-1i64, 0, 1] {
            let y1 = (f64::from(x) * h / w) as i64 + d;
            let y2 = ((w - f64::from(x)) * h / w) as i64 + d;
            for y in [y1, y2] {
                if (0..i64::from(height)).contains(&y) {
                    img.put_pixel(x, y as u32, image::Rgb([40, 40, 40]));
                }
            }
        }
    }
    img
}

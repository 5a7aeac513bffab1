//! Frames: video files (FFmpeg's libraries in-process through `libav.c`, else the ffmpeg
//! program), image folders, the MJPEG proxy, the frame cache and its prefetch thread.

pub mod media;

// The layer below, under the name the modules use (`crate::paths`).
pub use footing_fs::{atomic, paths};

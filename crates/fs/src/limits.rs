//! Limits that match reality, so that 30 bytes cannot ask for hours of work: a one-line MOT
//! file may declare frame 3,000,000,000, and every tracker and metric loops over frames.
//! The study's longest sequence has ~12,000 frames and MOT20's ~3,300; 10 million frames is
//! over four days of 25 fps video. Each limit can be raised with an environment variable.

/// Frames per sequence (`FOOTING_MAX_FRAMES`).
pub const DEFAULT_MAX_FRAMES: u32 = 10_000_000;
/// Boxes of one target on one frame (`FOOTING_MAX_BOXES_PER_FRAME`): a crowd of MOT20 has ~250.
pub const DEFAULT_MAX_BOXES_PER_FRAME: usize = 20_000;
/// Bytes of a file read into memory (`FOOTING_MAX_FILE_BYTES`): 4 GiB.
pub const DEFAULT_MAX_FILE_BYTES: u64 = 4 << 30;

fn env_or<T: std::str::FromStr>(key: &str, default: T) -> T {
    std::env::var(key).ok().and_then(|v| v.trim().parse().ok()).unwrap_or(default)
}

/// Read once: the parsers ask for every row.
pub fn max_frames() -> u32 {
    static V: std::sync::OnceLock<u32> = std::sync::OnceLock::new();
    *V.get_or_init(|| env_or("FOOTING_MAX_FRAMES", DEFAULT_MAX_FRAMES))
}

pub fn max_boxes_per_frame() -> usize {
    static V: std::sync::OnceLock<usize> = std::sync::OnceLock::new();
    *V.get_or_init(|| env_or("FOOTING_MAX_BOXES_PER_FRAME", DEFAULT_MAX_BOXES_PER_FRAME))
}

pub fn max_file_bytes() -> u64 {
    env_or("FOOTING_MAX_FILE_BYTES", DEFAULT_MAX_FILE_BYTES)
}

/// The message for a sequence of `frames` frames past the limit, or `None`.
pub fn frames_error(frames: u64) -> Option<String> {
    let max = max_frames();
    if frames <= u64::from(max) {
        return None;
    }
    (frames > u64::from(max)).then(|| format!("{frames} frames is past Footing's limit of {max} frames per sequence (raise it with FOOTING_MAX_FRAMES)"))
}

/// The error for a file of `len` bytes past the limit of a file read into memory.
pub fn check_file_len(len: u64) -> std::io::Result<()> {
    let max = max_file_bytes();
    if len > max {
        return Err(std::io::Error::new(
            std::io::ErrorKind::InvalidData,
            format!("{len} bytes is past Footing's limit of {max} bytes for a file read into memory (raise it with FOOTING_MAX_FILE_BYTES)"),
        ));
    }
    Ok(())
}

/// Read a whole file, refusing one larger than the limit before reading it.
pub fn read_file(path: &std::path::Path) -> std::io::Result<Vec<u8>> {
    let len = std::fs::metadata(path)?.len();
    check_file_len(len)?;
    // As `std::fs::read`, with the buffer on huge pages: large files are read whole.
    let mut file = std::fs::File::open(path)?;
    let mut bytes = Vec::new();
    bytes.try_reserve_exact(len as usize + 1).map_err(|e| std::io::Error::new(std::io::ErrorKind::OutOfMemory, e))?;
    crate::pages::prefer_huge_pages_for(&mut bytes);
    std::io::Read::read_to_end(&mut file, &mut bytes)?;
    Ok(bytes)
}

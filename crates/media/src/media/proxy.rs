//! An intra-frame proxy of a video, for display: every frame re-encoded as its own JPEG (ffmpeg's
//! MJPEG encoder, at source size up to a longest edge of [`ProxyConfig::max_edge`]), stored as one
//! file of concatenated JPEGs plus an index of offsets, in the cache folder under the video's
//! content key. Any frame then decodes alone and in-process (the `image` crate's JPEG decoder):
//! a seek costs one file read and one JPEG decode, with no ffmpeg process to start and no GOP to
//! decode forward through. The original stays the reference for pre-fill and exports.
//!
//! Why MJPEG: every frame is a keyframe by construction, ffmpeg encodes it fast (slice threads),
//! and a JPEG decodes without the FFmpeg libraries. Why one file and an index: one open file per
//! video rather than tens of thousands of small ones, and a frame is `pread` at a known offset.

use std::io::{Read, Write};
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::sync::atomic::{AtomicBool, Ordering};

use super::{FrameSource, MediaError};

/// How proxies are built and how much disk they may take.
#[derive(Clone, Debug)]
pub struct ProxyConfig {
    /// Longest edge in pixels; larger videos are scaled down (display only).
    pub max_edge: u32,
    /// ffmpeg's `-q:v` for MJPEG (2 = best, 31 = worst).
    pub quality: u32,
    /// Total size of the proxy cache; the least recently used proxies go first.
    pub cache_limit: u64,
}

impl Default for ProxyConfig {
    fn default() -> Self {
        let gib = std::env::var("FOOTING_PROXY_CACHE_GB").ok().and_then(|v| v.parse::<u64>().ok()).unwrap_or(20);
        Self { max_edge: 1920, quality: 4, cache_limit: gib << 30 }
    }
}

/// The folder proxies live in.
pub fn cache_folder() -> PathBuf {
    crate::paths::cache_dir().join("proxy")
}

/// A key for the video's content: sha256 over its size and 17 evenly spaced 64 KiB blocks
/// (first and last included), so a re-encoded or edited file never meets an old proxy while a
/// multi-GB file is keyed in milliseconds, not a full read.
pub fn content_key(video: &Path) -> std::io::Result<String> {
    use sha2::Digest as _;
    let mut f = std::fs::File::open(video)?;
    let len = f.metadata()?.len();
    let mut h = sha2::Sha256::new();
    h.update(len.to_le_bytes());
    let block = 64 * 1024u64;
    let mut buf = vec![0u8; block as usize];
    for i in 0..=16u64 {
        let at = (len.saturating_sub(block)) * i / 16;
        std::io::Seek::seek(&mut f, std::io::SeekFrom::Start(at))?;
        let n = f.read(&mut buf)?;
        h.update(&buf[..n]);
    }
    Ok(h.finalize()[..12].iter().map(|b| format!("{b:02x}")).collect())
}

fn paths_for(key: &str, cfg: &ProxyConfig) -> (PathBuf, PathBuf) {
    let stem = format!("{key}-{}-q{}", cfg.max_edge, cfg.quality);
    let dir = cache_folder();
    (dir.join(format!("{stem}.mjpeg")), dir.join(format!("{stem}.idx")))
}

/// A finished proxy: its frames and where each one starts.
pub struct Proxy {
    path: PathBuf,
    file: std::fs::File,
    /// Offsets of frame k's JPEG: `offsets[k]..offsets[k + 1]`.
    offsets: Vec<u64>,
    size: (u32, u32),
    fps: f64,
}

impl Proxy {
    /// The proxy of `video` if one was built (and completed) with `cfg`.
    pub fn find(video: &Path, cfg: &ProxyConfig, fps: f64) -> Option<Proxy> {
        let key = content_key(video).ok()?;
        let (data, idx) = paths_for(&key, cfg);
        let proxy = Self::open(&data, &idx, fps).ok()?;
        // Recently used: pruning removes the oldest first.
        let _ = std::fs::File::open(&idx).and_then(|f| f.set_modified(std::time::SystemTime::now()));
        Some(proxy)
    }

    fn open(data: &Path, idx: &Path, fps: f64) -> Result<Proxy, MediaError> {
        let err = |m: String| MediaError::Open { path: data.to_path_buf(), message: m };
        let raw = std::fs::read(idx).map_err(|e| err(format!("proxy index: {e}")))?;
        if raw.len() < 16 || raw.len() % 8 != 0 {
            return Err(err("proxy index is damaged".into()));
        }
        let words: Vec<u64> = raw.chunks_exact(8).map(|c| u64::from_le_bytes(c.try_into().expect("8 bytes"))).collect();
        let (w, h) = ((words[0] >> 32) as u32, (words[0] & 0xffff_ffff) as u32);
        let offsets = words[1..].to_vec();
        let file = std::fs::File::open(data).map_err(|e| err(e.to_string()))?;
        let len = file.metadata().map_err(|e| err(e.to_string()))?.len();
        if offsets.windows(2).any(|p| p[0] > p[1]) || offsets.last() != Some(&len) {
            return Err(err("proxy index does not match its frames".into()));
        }
        Ok(Proxy { path: data.to_path_buf(), file, offsets, size: (w, h), fps })
    }

    pub fn path(&self) -> &Path {
        &self.path
    }

    /// Bytes on disk.
    pub fn bytes(&self) -> u64 {
        self.offsets.last().copied().unwrap_or(0)
    }
}

impl FrameSource for Proxy {
    fn len(&self) -> u32 {
        (self.offsets.len() - 1) as u32
    }

    fn size(&self) -> (u32, u32) {
        self.size
    }

    fn fps(&self) -> f64 {
        self.fps
    }

    fn frame(&self, index: u32) -> Result<image::RgbImage, MediaError> {
        let ferr = |message: String| MediaError::Frame { path: self.path.clone(), index, message };
        if index >= self.len() {
            return Err(ferr(format!("past the last frame ({})", self.len())));
        }
        let (a, b) = (self.offsets[index as usize], self.offsets[index as usize + 1]);
        let mut buf = vec![0u8; (b - a) as usize];
        read_at(&self.file, &mut buf, a).map_err(|e| ferr(e.to_string()))?;
        let img = image::load_from_memory_with_format(&buf, image::ImageFormat::Jpeg).map_err(|e| ferr(format!("proxy frame: {e}")))?;
        Ok(img.to_rgb8())
    }

    fn describe(&self) -> String {
        format!("{} (MJPEG proxy, {} frames, {}x{})", self.path.display(), self.len(), self.size.0, self.size.1)
    }
}

#[cfg(unix)]
fn read_at(f: &std::fs::File, buf: &mut [u8], at: u64) -> std::io::Result<()> {
    std::os::unix::fs::FileExt::read_exact_at(f, buf, at)
}

#[cfg(not(unix))]
fn read_at(f: &std::fs::File, buf: &mut [u8], at: u64) -> std::io::Result<()> {
    let mut f = f.try_clone()?;
    std::io::Seek::seek(&mut f, std::io::SeekFrom::Start(at))?;
    f.read_exact(buf)
}

/// Split a stream of concatenated JPEGs: the length of the first one in `buf`, if complete.
/// Walks the marker segments (their lengths) to the scan, then the entropy-coded data, where
/// 0xFF is always followed by 0x00 (stuffing) or a restart marker — so EOI is found exactly,
/// whatever bytes the tables or comments hold.
fn first_jpeg_len(buf: &[u8]) -> Result<Option<usize>, String> {
    if buf.len() < 2 {
        return Ok(None);
    }
    if buf[0] != 0xFF || buf[1] != 0xD8 {
        return Err("the encoder's output is not a JPEG stream".into());
    }
    let mut i = 2;
    loop {
        // A marker segment: FF xx LEN(2) ...
        while i < buf.len() && buf[i] == 0xFF && buf.get(i + 1) == Some(&0xFF) {
            i += 1; // fill bytes
        }
        if i + 4 > buf.len() {
            return Ok(None);
        }
        if buf[i] != 0xFF {
            return Err("a JPEG marker was expected".into());
        }
        let marker = buf[i + 1];
        let len = usize::from(u16::from_be_bytes([buf[i + 2], buf[i + 3]]));
        i += 2 + len;
        if marker == 0xDA {
            break; // start of scan: entropy-coded data follows
        }
    }
    while i + 1 < buf.len() {
        if buf[i] == 0xFF {
            match buf[i + 1] {
                0x00 | 0xD0..=0xD7 => i += 2,
                0xD9 => return Ok(Some(i + 2)),
                0xFF => i += 1,
                _ => return Err("a JPEG with more than one scan (not what ffmpeg's MJPEG writes)".into()),
            }
        } else {
            i += 1;
        }
    }
    Ok(None)
}

/// Build (or find) the proxy of `video`, which has `frames` frames at `fps`; `progress(done,
/// total)` per frame. Stopped by `cancel`, nothing is left behind.
pub fn build(video: &Path, frames: u32, fps: f64, cfg: &ProxyConfig, cancel: &AtomicBool, mut progress: impl FnMut(u32, u32)) -> Result<Proxy, MediaError> {
    let err = |m: String| MediaError::Open { path: video.to_path_buf(), message: format!("building the proxy: {m}") };
    if let Some(p) = Proxy::find(video, cfg, fps) {
        return Ok(p);
    }
    let ffmpeg = super::find_ffmpeg().ok_or_else(|| err(super::NO_FFMPEG.into()))?;
    let key = content_key(video).map_err(|e| err(e.to_string()))?;
    let (data, idx) = paths_for(&key, cfg);
    std::fs::create_dir_all(cache_folder()).map_err(|e| err(e.to_string()))?;
    let part = data.with_extension(format!("mjpeg.part{}", std::process::id()));
    let scale = format!("scale='if(gt(iw,ih),min({m},iw),-2)':'if(gt(iw,ih),-2,min({m},ih))'", m = cfg.max_edge);
    let mut child = Command::new(&ffmpeg)
        .args(["-v", "error", "-nostdin", "-noautorotate", "-i"])
        .arg(video)
        .args(["-map", "0:v:0", "-fps_mode", "passthrough", "-vf", &scale, "-pix_fmt", "yuvj420p", "-c:v", "mjpeg", "-q:v", &cfg.quality.to_string()])
        .args(["-f", "image2pipe", "-"])
        .stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .map_err(|e| err(format!("could not run {}: {e}", ffmpeg.display())))?;
    let mut out = child.stdout.take().expect("piped");
    let result = (|| -> Result<(Vec<u64>, (u32, u32)), String> {
        let mut file = std::io::BufWriter::new(std::fs::File::create(&part).map_err(|e| e.to_string())?);
        let (mut offsets, mut pending, mut chunk) = (vec![0u64], Vec::<u8>::new(), vec![0u8; 1 << 20]);
        let mut size = (0, 0);
        loop {
            if cancel.load(Ordering::Relaxed) {
                return Err("cancelled".into());
            }
            let n = out.read(&mut chunk).map_err(|e| e.to_string())?;
            if n == 0 {
                break;
            }
            pending.extend_from_slice(&chunk[..n]);
            let mut start = 0;
            while let Some(len) = first_jpeg_len(&pending[start..])? {
                let jpeg = &pending[start..start + len];
                if size == (0, 0) {
                    size = image::load_from_memory_with_format(jpeg, image::ImageFormat::Jpeg).map(|i| (i.width(), i.height())).map_err(|e| e.to_string())?;
                }
                file.write_all(jpeg).map_err(|e| e.to_string())?;
                offsets.push(offsets.last().expect("starts with 0") + len as u64);
                start += len;
                progress(offsets.len() as u32 - 1, frames);
            }
            pending.drain(..start);
        }
        file.flush().map_err(|e| e.to_string())?;
        file.get_ref().sync_all().map_err(|e| e.to_string())?;
        Ok((offsets, size))
    })();
    if result.is_err() {
        let _ = child.kill();
    }
    let status = child.wait().map_err(|e| err(e.to_string()));
    let stderr = child.stderr.take().map(|mut s| {
        let mut t = String::new();
        let _ = s.read_to_string(&mut t);
        t
    });
    let fail = |m: String| {
        let _ = std::fs::remove_file(&part);
        Err(err(m))
    };
    let (offsets, size) = match result {
        Ok(r) => r,
        Err(m) => return fail(m),
    };
    if !status?.success() {
        return fail(stderr.unwrap_or_default().lines().next().unwrap_or("ffmpeg failed").to_string());
    }
    // Frame n of the proxy must be frame n of the video: the same count, in presentation order.
    if offsets.len() as u32 - 1 != frames {
        return fail(format!("the encoder wrote {} frames, the video has {frames}", offsets.len() - 1));
    }
    std::fs::rename(&part, &data).map_err(|e| err(e.to_string()))?;
    let mut words = vec![(u64::from(size.0) << 32) | u64::from(size.1)];
    words.extend(&offsets);
    let bytes: Vec<u8> = words.iter().flat_map(|w| w.to_le_bytes()).collect();
    // The index is written last and atomically: its presence means the proxy is complete.
    crate::atomic::write_atomic(&idx, &bytes).map_err(|e| err(e.to_string()))?;
    prune(cfg.cache_limit, &data);
    Proxy::open(&data, &idx, fps)
}

/// Remove the least recently used proxies until the folder holds at most `limit` bytes (never
/// `keep`, the one just built).
pub fn prune(limit: u64, keep: &Path) {
    let Ok(entries) = std::fs::read_dir(cache_folder()) else { return };
    let mut proxies: Vec<(std::time::SystemTime, u64, PathBuf)> = entries
        .flatten()
        .map(|e| e.path())
        .filter(|p| p.extension().is_some_and(|x| x == "mjpeg"))
        .filter_map(|p| {
            let idx = p.with_extension("idx");
            let used = std::fs::metadata(&idx).and_then(|m| m.modified()).ok()?;
            Some((used, std::fs::metadata(&p).ok()?.len(), p))
        })
        .collect();
    proxies.sort();
    let mut total: u64 = proxies.iter().map(|p| p.1).sum();
    for (_, bytes, p) in proxies {
        if total <= limit {
            break;
        }
        if p != keep {
            let _ = std::fs::remove_file(p.with_extension("idx"));
            let _ = std::fs::remove_file(&p);
            total -= bytes;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::first_jpeg_len;

    #[test]
    fn jpegs_split_at_their_end_marker_and_not_at_bytes_that_look_like_one() {
        let mut img = image::RgbImage::new(16, 16);
        for (x, y, p) in img.enumerate_pixels_mut() {
            *p = image::Rgb([(x * 16) as u8, (y * 16) as u8, 255]);
        }
        let mut one = Vec::new();
        image::codecs::jpeg::JpegEncoder::new_with_quality(&mut one, 90).encode_image(&img).unwrap();
        let two = [one.clone(), one.clone()].concat();
        assert_eq!(first_jpeg_len(&two).unwrap(), Some(one.len()));
        assert_eq!(first_jpeg_len(&one[..one.len() - 1]).unwrap(), None, "incomplete: wait for more");
        assert!(first_jpeg_len(b"not a jpeg").is_err());
    }
}

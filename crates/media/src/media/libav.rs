//! The in-process video decoder: FFmpeg's libraries through the small C shim `libav.c`
//! (compiled by `build.rs` when FFmpeg's development files are installed; the libraries are
//! loaded at run time, on the first frame decoded).
//!
//! Why in-process as well as the `ffmpeg` program: a far seek through a new process pays the
//! program's start, the file's opening and a 6 MB pipe per 1080p frame before any decoding;
//! a decoder kept open seeks to the keyframe and decodes on, as OpenCV's
//! `VideoCapture` does (docs/media.md has the numbers). The shim takes plain integers and
//! pointers only, so no FFmpeg struct layout is written down on the Rust side.

use std::ffi::{CString, c_char, c_int};
use std::path::Path;
use std::ptr::NonNull;

#[repr(C)]
struct FtDecoder {
    _private: [u8; 0],
}

unsafe extern "C" {
    fn ft_load(err: *mut c_char, errlen: usize) -> c_int;
    fn ft_open(url: *const c_char, threads: c_int, err: *mut c_char, errlen: usize) -> *mut FtDecoder;
    fn ft_close(d: *mut FtDecoder);
    fn ft_info(d: *const FtDecoder, width: *mut c_int, height: *mut c_int, tb_num: *mut c_int, tb_den: *mut c_int, start_us: *mut i64);
    fn ft_seek(d: *mut FtDecoder, ts: i64, err: *mut c_char, errlen: usize) -> c_int;
    fn ft_skip_before(d: *mut FtDecoder, skip_before: i64);
    fn ft_next(d: *mut FtDecoder, ts: *mut i64, err: *mut c_char, errlen: usize) -> c_int;
    fn ft_rgb(d: *mut FtDecoder, out: *mut u8, width: c_int, height: c_int, err: *mut c_char, errlen: usize) -> c_int;
    fn ft_version() -> u32;
}

/// Load FFmpeg's libraries (once per process, the first time a frame is decoded): the loaded
/// libavcodec's version as `major.minor.micro`, or why they could not be loaded.
pub fn load() -> Result<&'static str, &'static str> {
    static LOADED: std::sync::OnceLock<Result<String, String>> = std::sync::OnceLock::new();
    let loaded = LOADED.get_or_init(|| {
        let mut err = ErrText::new();
        // SAFETY: err is 256 bytes; OnceLock runs this once, on one thread.
        if unsafe { ft_load(err.ptr(), 256) } < 0 {
            return Err(err.text());
        }
        // SAFETY: the libraries are loaded.
        let v = unsafe { ft_version() };
        Ok(format!("{}.{}.{}", v >> 16, (v >> 8) & 0xff, v & 0xff))
    });
    loaded.as_deref().map_err(String::as_str)
}

/// One open file's first video stream and its decoder.
pub struct Decoder {
    raw: NonNull<FtDecoder>,
    /// The stream's time base (seconds per tick) and the file's start time in seconds, which
    /// the `ffmpeg` program subtracts from every timestamp (so do the frame times `Video` probed).
    tick: f64,
    start: f64,
}

// SAFETY: the decoder's state belongs to it alone and it is used from one thread at a time
// (`&mut self` on every call that touches it; `Video` keeps it behind a mutex).
unsafe impl Send for Decoder {}

impl Drop for Decoder {
    fn drop(&mut self) {
        // SAFETY: opened by ft_open, closed once.
        unsafe { ft_close(self.raw.as_ptr()) }
    }
}

/// A buffer for the shim's error text.
struct ErrText([u8; 256]);

impl ErrText {
    fn new() -> ErrText {
        ErrText([0; 256])
    }
    fn ptr(&mut self) -> *mut c_char {
        self.0.as_mut_ptr().cast()
    }
    fn text(&self) -> String {
        let end = self.0.iter().position(|&b| b == 0).unwrap_or(self.0.len());
        String::from_utf8_lossy(&self.0[..end]).into_owned()
    }
}

impl Decoder {
    pub fn open(path: &Path, threads: u32) -> Result<Decoder, String> {
        load().map_err(str::to_string)?;
        // `file:` so that a name with a colon is never read as another protocol.
        let absolute = std::path::absolute(path).map_err(|e| e.to_string())?;
        let url = CString::new(format!("file:{}", absolute.to_string_lossy())).map_err(|_| "the path holds a NUL byte".to_string())?;
        let mut err = ErrText::new();
        // SAFETY: url is NUL-terminated, err is 256 bytes.
        let raw = unsafe { ft_open(url.as_ptr(), threads as c_int, err.ptr(), 256) };
        let raw = NonNull::new(raw).ok_or_else(|| err.text())?;
        // The coded size is not needed: frames are converted to the size the probe found.
        let (mut w, mut h, mut num, mut den, mut start_us) = (0, 0, 0, 0, 0i64);
        // SAFETY: raw is an open decoder; the out-pointers are locals.
        unsafe { ft_info(raw.as_ptr(), &mut w, &mut h, &mut num, &mut den, &mut start_us) };
        let decoder = Decoder { raw, tick: f64::from(num) / f64::from(den.max(1)), start: start_us as f64 / 1e6 };
        if num <= 0 || den <= 0 {
            return Err(format!("the stream's time base {num}/{den} is unusable"));
        }
        Ok(decoder)
    }

    /// A time in seconds as the `ffmpeg` program prints it (from the file's start) → the
    /// stream's ticks.
    pub fn ticks(&self, seconds: f64) -> i64 {
        ((seconds + self.start) / self.tick).round() as i64
    }

    /// Ticks → seconds from the file's start.
    pub fn seconds(&self, ticks: i64) -> f64 {
        ticks as f64 * self.tick - self.start
    }

    /// Go to the keyframe at or before `ticks` (`None`: the file's start).
    pub fn seek(&mut self, ticks: Option<i64>) -> Result<(), String> {
        let mut err = ErrText::new();
        // SAFETY: an open decoder; err is 256 bytes.
        let ret = unsafe { ft_seek(self.raw.as_ptr(), ticks.unwrap_or(i64::MIN), err.ptr(), 256) };
        if ret < 0 { Err(err.text()) } else { Ok(()) }
    }

    /// Frames before `skip_before` ticks will not be shown: decode them only as references.
    pub fn skip_before(&mut self, skip_before: i64) {
        // SAFETY: an open decoder.
        unsafe { ft_skip_before(self.raw.as_ptr(), skip_before) }
    }

    /// The next frame's timestamp in ticks (`Some(None)`: a frame without one), `None` at the
    /// end of the stream.
    pub fn next(&mut self) -> Result<Option<Option<i64>>, String> {
        let mut err = ErrText::new();
        let mut ts = 0i64;
        // SAFETY: an open decoder; ts is a local, err 256 bytes.
        match unsafe { ft_next(self.raw.as_ptr(), &mut ts, err.ptr(), 256) } {
            1 => Ok(Some((ts != i64::MIN).then_some(ts))),
            0 => Ok(None),
            _ => Err(err.text()),
        }
    }

    /// The frame `next` returned last, as RGB of `width`×`height`.
    pub fn rgb(&mut self, width: u32, height: u32) -> Result<image::RgbImage, String> {
        let mut buf = vec![0u8; width as usize * height as usize * 3];
        let mut err = ErrText::new();
        // SAFETY: buf holds width*height*3 bytes, what ft_rgb writes.
        let ret = unsafe { ft_rgb(self.raw.as_ptr(), buf.as_mut_ptr(), width as c_int, height as c_int, err.ptr(), 256) };
        if ret < 0 {
            return Err(err.text());
        }
        image::RgbImage::from_raw(width, height, buf).ok_or_else(|| "short frame".to_string())
    }
}

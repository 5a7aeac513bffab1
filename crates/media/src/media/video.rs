//! Video files through the `ffmpeg` program on a pipe (raw RGB frames on stdout).
//!
//! Why a pipe and not the FFmpeg libraries: nothing to build against, one static binary from
//! a registry package (`footing setup`), fast enough for sequential decode and seeks
//! (docs/media.md has the measurements). Frame accuracy comes from probing every
//! packet's presentation time once (`-f framecrc`, no decoding) and seeking to the midpoint
//! before the wanted frame in two stages (input seek to the GOP's keyframe, output seek to the
//! frame), which was exact on mp4, mkv, mpegts, avi (MPEG-4 with B-frames, MJPEG) and
//! variable-frame-rate files.

use std::io::Read;
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::sync::Mutex;
use std::sync::atomic::{AtomicU32, Ordering};

use super::{FrameSource, MediaError};

/// The in-process decoder and the frame it will show next, when FFmpeg's libraries are linked.
#[cfg(libav)]
struct Native {
    decoder: super::libav::Decoder,
    /// The frame the decoder shows next, when known (it is after a frame was placed).
    next: Option<u32>,
}

/// What became of a frame asked of the in-process decoder.
#[cfg(libav)]
enum NativeOutcome {
    Frame(image::RgbImage),
    /// This request failed (a read error, the file ends early): the `ffmpeg` program tries it
    /// and reports its own cause.
    Failed,
    /// The decoder's frames cannot be placed in the probed index on this file: the `ffmpeg`
    /// program decodes it from now on.
    Unplaceable,
}

/// Where to find ffmpeg: `$FOOTING_FFMPEG`, then what `footing setup` installed, then `PATH`.
pub fn find_ffmpeg() -> Option<PathBuf> {
    if let Some(p) = std::env::var_os("FOOTING_FFMPEG").map(PathBuf::from).filter(|p| p.is_file()) {
        return Some(p);
    }
    let cached = crate::paths::cache_dir().join("bin").join("ffmpeg");
    if cached.is_file() {
        return Some(cached);
    }
    let path = std::env::var_os("PATH")?;
    std::env::split_paths(&path).map(|d| d.join("ffmpeg")).find(|p| p.is_file())
}

pub const NO_FFMPEG: &str = "no ffmpeg found to decode video: run `footing setup` (fetches a static ffmpeg from the PyPI package imageio-ffmpeg), install ffmpeg, or set FOOTING_FFMPEG";

struct Streamer {
    child: Child,
    next: u32,
}

/// Running estimates (exponential averages, milliseconds) of what the decoder costs on this
/// file: a frame streamed through the pipe, and a new decoder's start before its first frame
/// (process, open, the GOP's frames decoded inside ffmpeg, which cost about `INSIDE` of a
/// streamed frame because they skip the RGB conversion and the pipe).
#[derive(Clone, Copy, Debug)]
struct Costs {
    frame_ms: f64,
    start_ms: f64,
}

const INSIDE: f64 = 0.6;

impl Costs {
    /// Whether decoding on from `next` to `index` is cheaper than a new decoder from keyframe `kf`.
    fn decode_on(&self, next: u32, index: u32, kf: u32) -> bool {
        f64::from(index - next) * self.frame_ms <= self.start_ms + f64::from(index - kf) * INSIDE * self.frame_ms
    }

    fn observe(value: &mut f64, sample: f64) {
        *value = 0.7 * *value + 0.3 * sample;
    }
}

impl Drop for Streamer {
    fn drop(&mut self) {
        let _ = self.child.kill();
        let _ = self.child.wait();
    }
}

pub struct Video {
    path: PathBuf,
    ffmpeg: PathBuf,
    width: u32,
    height: u32,
    fps: f64,
    codec: String,
    /// Presentation times in seconds, ascending: frame k is the k-th.
    pts: Vec<f64>,
    /// The keyframes' frame numbers, ascending.
    keys: Vec<u32>,
    /// The demuxer seeks through a per-frame index (MP4/MOV, Matroska/WebM): a seek lands on
    /// exactly the keyframe asked for, so one stage is enough (see `spawn`).
    indexed: bool,
    stream: Mutex<Option<Streamer>>,
    /// What decoding has cost so far, to choose between decoding on and a new seek.
    costs: Mutex<Costs>,
    /// Seeks: ffmpeg processes started, or in-process seeks, for benchmarks and tests.
    starts: AtomicU32,
    /// Frames the `ffmpeg` program decoded (all of them without the in-process decoder).
    program_frames: AtomicU32,
    /// The in-process decoder (FFmpeg's libraries), used first when there is one.
    #[cfg(libav)]
    native: Mutex<NativeSlot>,
}

/// The in-process decoder is opened on the first frame asked for, not with the video: a
/// dataset's videos are all probed when it opens, and only the ones looked at need a decoder
/// (threads, buffers).
#[cfg(libav)]
enum NativeSlot {
    Unopened,
    Open(Native),
    /// The program alone: asked for, the libraries could not open the file, or its frames
    /// proved unplaceable.
    Off,
}

fn run(ffmpeg: &Path, args: &[&str]) -> std::io::Result<std::process::Output> {
    Command::new(ffmpeg).args(args).stdin(Stdio::null()).output()
}

/// The first line of ffmpeg's stderr that says what went wrong.
fn cause(stderr: &str) -> String {
    let lines: Vec<&str> = stderr.lines().map(str::trim).filter(|l| !l.is_empty()).collect();
    let pick = lines
        .iter()
        .find(|l| {
            l.contains("No such file")
                || l.contains("moov atom not found")
                || l.contains("no decoder found")
                || l.contains("Invalid data")
                || l.contains("matches no streams")
        })
        .or(lines.last())
        .copied()
        .unwrap_or("ffmpeg failed without a message");
    // Drop the "[in#0 @ 0x…]" prefix.
    match pick.find("] ") {
        Some(i) if pick.starts_with('[') => pick[i + 2..].to_string(),
        _ => pick.to_string(),
    }
}

impl Video {
    /// Open with the fastest decoder there is (`Backend::Best`).
    pub fn open(path: &Path) -> Result<Video, MediaError> {
        Video::open_with(path, Backend::Best)
    }

    pub fn open_with(path: &Path, backend: Backend) -> Result<Video, MediaError> {
        Video::open_cached(path, backend, Some(&super::probe_cache::folder()))
    }

    /// [`Video::open_with`], with the packet index read from and kept in `probes` (`None`:
    /// always probe).
    pub fn open_cached(path: &Path, backend: Backend, probes: Option<&Path>) -> Result<Video, MediaError> {
        let err = |message: String| MediaError::Open { path: path.to_path_buf(), message };
        if !path.is_file() {
            return Err(err("no such file".into()));
        }
        let ffmpeg = find_ffmpeg().ok_or_else(|| err(NO_FFMPEG.into()))?;
        let cached = probes.and_then(|dir| super::probe_cache::path_for(dir, path, &ffmpeg));
        let probe = match cached.as_deref().and_then(super::probe_cache::read) {
            Some(p) => p,
            None => {
                let p = Video::probe(path, &ffmpeg)?;
                if let Some(c) = &cached {
                    super::probe_cache::write(c, &p);
                }
                p
            }
        };
        Ok(Video::from_probe(path, ffmpeg, probe, backend))
    }

    /// Every packet's presentation time and keyframe flag, by the `ffmpeg` program.
    fn probe(path: &Path, ffmpeg: &Path) -> Result<super::probe_cache::Probe, MediaError> {
        let err = |message: String| MediaError::Open { path: path.to_path_buf(), message };
        let ffmpeg = ffmpeg.to_path_buf();
        let p = path.to_string_lossy();
        let out = run(&ffmpeg, &["-hide_banner", "-nostdin", "-nostats", "-i", &p, "-map", "0:v:0", "-c", "copy", "-f", "framecrc", "-"])
            .map_err(|e| err(format!("could not run {}: {e}", ffmpeg.display())))?;
        let stderr = String::from_utf8_lossy(&out.stderr);
        if !out.status.success() {
            return Err(err(cause(&stderr)));
        }
        let table = String::from_utf8_lossy(&out.stdout);
        let (mut width, mut height, mut tb, mut codec) = (0, 0, (1i64, 1i64), String::new());
        // (pts, keyframe) in demuxer order.
        let mut packets: Vec<(i64, bool)> = Vec::new();
        let (mut nopts, mut seen_key) = (false, false);
        for line in table.lines() {
            if let Some(rest) = line.strip_prefix("#dimensions 0: ") {
                let (w, h) = rest.trim().split_once('x').unwrap_or(("0", "0"));
                width = w.parse().unwrap_or(0);
                height = h.parse().unwrap_or(0);
            } else if let Some(rest) = line.strip_prefix("#tb 0: ") {
                let (a, b) = rest.trim().split_once('/').unwrap_or(("1", "1"));
                tb = (a.parse().unwrap_or(1), b.parse().unwrap_or(1));
            } else if let Some(rest) = line.strip_prefix("#codec_id 0: ") {
                codec = rest.trim().to_string();
            } else if !line.starts_with('#') {
                let cols: Vec<&str> = line.split(',').map(str::trim).collect();
                if cols.len() >= 6 {
                    // framecrc prints `F=0x…` when the flags are not exactly "keyframe".
                    let flags = cols.iter().skip(6).find_map(|c| c.strip_prefix("F=0x")).map_or(PKT_KEY, |f| u32::from_str_radix(f, 16).unwrap_or(0));
                    let key_seen = seen_key;
                    seen_key |= flags & PKT_KEY != 0;
                    if flags & PKT_DISCARD != 0 {
                        // Outside the container's edit list: decoded for reference, never shown.
                        continue;
                    }
                    if !key_seen && flags & PKT_KEY == 0 {
                        // A stream that starts mid-GOP (a cut recording): the decoder shows
                        // nothing before the first keyframe, so neither does the index.
                        continue;
                    }
                    let pts: i64 = cols[2].parse().unwrap_or(i64::MIN);
                    nopts |= pts == i64::MIN;
                    packets.push((pts, flags & PKT_KEY != 0));
                }
            }
        }
        if width == 0 || height == 0 {
            return Err(err(format!("no video stream found ({})", cause(&stderr))));
        }
        if nopts {
            // AVI packets carry no presentation times: take them from a decode without pixels.
            // The demuxer's time base is `demux` since ffmpeg 6 and `-1` before (Debian 12 ships 5.1).
            let decode = |tb: &str| {
                run(
                    &ffmpeg,
                    &[
                        "-v",
                        "error",
                        "-nostdin",
                        "-i",
                        &p,
                        "-map",
                        "0:v:0",
                        "-fps_mode",
                        "passthrough",
                        "-enc_time_base",
                        tb,
                        "-c:v",
                        "wrapped_avframe",
                        "-f",
                        "framecrc",
                        "-",
                    ],
                )
            };
            let mut out = decode("demux").map_err(|e| err(e.to_string()))?;
            if !out.status.success() {
                out = decode("-1").map_err(|e| err(e.to_string()))?;
            }
            if !out.status.success() {
                return Err(err(format!("reading frame times: {}", cause(&String::from_utf8_lossy(&out.stderr)))));
            }
            let table = String::from_utf8_lossy(&out.stdout);
            let keys: Vec<bool> = packets.iter().map(|p| p.1).collect();
            packets = table
                .lines()
                .filter(|l| !l.starts_with('#'))
                .filter_map(|l| l.split(',').nth(2).and_then(|v| v.trim().parse().ok()))
                .enumerate()
                .map(|(i, pts)| (pts, keys.get(i).copied().unwrap_or(false)))
                .collect();
            if let Some(rest) = table.lines().find_map(|l| l.strip_prefix("#tb 0: ")) {
                let (a, b) = rest.trim().split_once('/').unwrap_or(("1", "1"));
                tb = (a.parse().unwrap_or(1), b.parse().unwrap_or(1));
            }
        }
        packets.sort_by_key(|p| p.0);
        if packets.is_empty() {
            return Err(err("the video stream has no frames".into()));
        }
        let secs = |t: i64| t as f64 * tb.0 as f64 / tb.1 as f64;
        let pts: Vec<f64> = packets.iter().map(|p| secs(p.0)).collect();
        let keys: Vec<u32> = packets.iter().enumerate().filter(|p| p.1.1).map(|p| p.0 as u32).collect();
        // "Input #0, mov,mp4,m4a,3gp,3g2,mj2, from '…'": the demuxer's names.
        let demuxer = stderr.lines().find_map(|l| l.trim().strip_prefix("Input #0, ")).and_then(|l| l.split(" from ").next()).unwrap_or("");
        let indexed = demuxer.starts_with("mov,") || demuxer.starts_with("matroska");
        let fps = stderr
            .lines()
            .find(|l| l.contains("Video:"))
            .and_then(|l| l.split(',').find_map(|c| c.trim().strip_suffix(" fps").and_then(|v| v.trim().parse::<f64>().ok())))
            .unwrap_or_else(|| if pts.len() > 1 { (pts.len() - 1) as f64 / (pts[pts.len() - 1] - pts[0]).max(1e-9) } else { 25.0 });
        Ok(super::probe_cache::Probe { width, height, fps, codec, pts, keys, indexed })
    }

    fn from_probe(path: &Path, ffmpeg: PathBuf, p: super::probe_cache::Probe, backend: Backend) -> Video {
        #[cfg(not(libav))]
        let _ = backend;
        let super::probe_cache::Probe { width, height, fps, codec, pts, keys, indexed } = p;
        Video {
            path: path.to_path_buf(),
            ffmpeg,
            width,
            height,
            fps,
            codec,
            pts,
            keys,
            indexed,
            stream: Mutex::new(None),
            costs: Mutex::new(Costs { frame_ms: 2.0, start_ms: 60.0 }),
            starts: AtomicU32::new(0),
            program_frames: AtomicU32::new(0),
            #[cfg(libav)]
            native: Mutex::new(if backend.allows_in_process() { NativeSlot::Unopened } else { NativeSlot::Off }),
        }
    }

    /// Which decoder serves frame requests: the in-process one (FFmpeg's libraries) or the
    /// `ffmpeg` program.
    pub fn decoder(&self) -> String {
        #[cfg(libav)]
        if self.native.lock().is_ok_and(|n| !matches!(*n, NativeSlot::Off))
            && let Ok(version) = super::libav::load()
        {
            return format!("in-process (libavcodec {version})");
        }
        "the ffmpeg program".to_string()
    }

    pub fn codec(&self) -> &str {
        &self.codec
    }

    /// How many decoder processes frame requests have started so far (each one is a seek).
    pub fn decoder_starts(&self) -> u32 {
        self.starts.load(Ordering::Relaxed)
    }

    /// How many frame requests the `ffmpeg` program served (with the in-process decoder:
    /// the ones it could not, a truncated file's end say).
    pub fn program_frames(&self) -> u32 {
        self.program_frames.load(Ordering::Relaxed)
    }

    /// The last keyframe at or before frame k (0 when the index holds none before it).
    fn keyframe_before(&self, k: u32) -> u32 {
        match self.keys.binary_search(&k) {
            Ok(i) => self.keys[i],
            Err(0) => 0,
            Err(i) => self.keys[i - 1],
        }
    }

    /// The seek time for frame k: midway between frames k−1 and k (0 for the first).
    fn seek_time(&self, k: u32) -> f64 {
        if k == 0 { 0.0 } else { (self.pts[k as usize - 1] + self.pts[k as usize]) / 2.0 }
    }

    /// Start a decoder that streams frames from `k` on.
    ///
    /// Indexed containers (MP4/MOV, Matroska) seek in one stage: to frame `k`'s seek time,
    /// which lands on its GOP's keyframe, frames before `k` decoded and dropped inside ffmpeg;
    /// a keyframe itself is reached by seeking just past it without dropping. Other containers
    /// (MPEG-TS, AVI, …) seek in two stages — the input to before the GOP's keyframe, then the
    /// output to the frame — because their seeks land only near a time (docs/media.md); that
    /// decodes up to one GOP more.
    fn spawn(&self, k: u32) -> Result<Streamer, MediaError> {
        let kf = self.keyframe_before(k);
        self.starts.fetch_add(1, Ordering::Relaxed);
        let (t0, t) = (self.seek_time(kf), self.seek_time(k));
        let mut args: Vec<String> = vec!["-v".into(), "error".into(), "-nostdin".into(), "-noautorotate".into()];
        let input = ["-i".into(), self.path.to_string_lossy().into_owned(), "-map".into(), "0:v:0".into()];
        if self.indexed && k > 0 && self.pts[kf as usize] >= 0.0 {
            if k == kf {
                let at = self.pts[k as usize];
                let next = self.pts.get(k as usize + 1).copied().unwrap_or(at + 0.002);
                args.extend(["-noaccurate_seek".into(), "-ss".into(), format!("{:.6}", (at + next) / 2.0)]);
            } else {
                args.extend(["-ss".into(), format!("{t:.6}")]);
            }
            args.extend(input);
        } else {
            if kf > 0 {
                args.extend(["-ss".into(), format!("{t0:.6}")]);
            }
            args.extend(input);
            if k > 0 {
                args.extend(["-ss".into(), format!("{:.6}", t - t0)]);
            }
        }
        args.extend(["-fps_mode", "passthrough", "-enc_time_base", "1/1000000", "-f", "rawvideo", "-pix_fmt", "rgb24", "-"].map(String::from));
        let child = Command::new(&self.ffmpeg)
            .args(&args)
            .stdin(Stdio::null())
            .stdout(Stdio::piped())
            .stderr(Stdio::null())
            .spawn()
            .map_err(|e| MediaError::Frame { path: self.path.clone(), index: k, message: format!("could not run ffmpeg: {e}") })?;
        Ok(Streamer { child, next: k })
    }
}

/// Which decoder serves frames.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Backend {
    /// The in-process decoder when FFmpeg's libraries load and open the file, else the
    /// `ffmpeg` program; `FOOTING_DECODER=process` in the environment asks for the program.
    Best,
    /// The `ffmpeg` program alone.
    Program,
}

#[cfg(libav)]
impl Backend {
    fn allows_in_process(self) -> bool {
        self == Backend::Best && std::env::var("FOOTING_DECODER").map_or(true, |v| v != "process")
    }
}

/// The frame whose probed time is `t` seconds, if any: the nearest, within a quarter of its
/// gaps to its neighbours (a frame the index leaves out, before an edit list's start say,
/// matches none).
#[cfg(any(libav, test))]
fn index_at(pts: &[f64], t: f64) -> Option<u32> {
    let i = pts.partition_point(|&p| p < t);
    let c = match (i.checked_sub(1), (i < pts.len()).then_some(i)) {
        (Some(a), Some(b)) => {
            if t - pts[a] <= pts[b] - t {
                a
            } else {
                b
            }
        }
        (Some(a), None) => a,
        (None, Some(b)) => b,
        (None, None) => return None,
    };
    let gaps = [c.checked_sub(1).map(|p| pts[c] - pts[p]), pts.get(c + 1).map(|n| n - pts[c])];
    let gap = gaps.into_iter().flatten().fold(f64::INFINITY, f64::min);
    let tolerance = if gap.is_finite() { gap / 4.0 } else { 0.01 };
    ((pts[c] - t).abs() <= tolerance.max(1e-7)).then_some(c as u32)
}

/// The frame a decoded picture at `t` seconds is, when the decoder shows frame `next` next
/// (if known): `next` itself where `t` lies between its neighbours' times — so frames whose
/// times tie, or that two FFmpeg versions time a tick apart, follow each other in order — or
/// where the picture has no time (the last of an AVI's B-frame stream, drained from the
/// decoder), else the frame at `t` (`index_at`; a skipped frame makes the decoder jump ahead).
#[cfg(any(libav, test))]
fn place(pts: &[f64], next: Option<u32>, t: Option<f64>) -> Option<u32> {
    let next = next.filter(|&n| (n as usize) < pts.len());
    let Some(t) = t else { return next };
    if let Some(n) = next.map(|n| n as usize) {
        let after_previous = n == 0 || t > pts[n - 1] || pts[n - 1] == pts[n];
        let before_following = pts.get(n + 1).is_none_or(|&f| t < f);
        if after_previous && before_following && index_at(pts, t).is_none_or(|i| i as usize == n || pts[i as usize] == pts[n]) {
            return Some(n as u32);
        }
    }
    index_at(pts, t)
}

#[cfg(libav)]
impl Video {
    /// The in-process decoder for this file, once its first picture proved to place as frame 0;
    /// else the program decodes it.
    fn open_native(&self) -> NativeSlot {
        let threads = std::thread::available_parallelism().map_or(2, |n| n.get().min(4)) as u32;
        let Ok(decoder) = super::libav::Decoder::open(&self.path, threads) else { return NativeSlot::Off };
        let mut n = Native { decoder, next: None };
        if self.starts_at_frame_zero(&mut n) { NativeSlot::Open(n) } else { NativeSlot::Off }
    }

    /// Whether the in-process decoder's first picture from the file's start places as frame 0:
    /// a check that its FFmpeg and the probe's agree on where the file starts (the start time
    /// subtracted, an edit list's hidden frames), so that no frame would be placed one off.
    fn starts_at_frame_zero(&self, n: &mut Native) -> bool {
        n.decoder.skip_before(i64::MIN);
        if n.decoder.seek(None).is_err() {
            return false;
        }
        // Pictures without a time cannot be placed before one is: give up after a GOP's worth.
        for _ in 0..256 {
            match n.decoder.next() {
                Ok(Some(ts)) => {
                    if let Some(i) = place(&self.pts, None, ts.map(|t| n.decoder.seconds(t))) {
                        n.next = Some(i + 1);
                        return i == 0;
                    }
                }
                Ok(None) | Err(_) => return false,
            }
        }
        false
    }

    /// Frame `index` from the in-process decoder: decode on when it stands between the frame's
    /// keyframe and the frame, else seek to that keyframe; every decoded frame is placed in the
    /// probed index by its timestamp, so the frame returned is the one asked for whatever the
    /// demuxer's seek did (landing past it, the seek is retried from earlier keyframes).
    fn native_frame(&self, n: &mut Native, index: u32) -> NativeOutcome {
        let kf = self.keyframe_before(index);
        let skip = if index == 0 { i64::MIN } else { n.decoder.ticks(self.seek_time(index)) };
        let mut from = match n.next {
            Some(next) if (kf..=index).contains(&next) => None,
            _ => Some(kf),
        };
        n.decoder.skip_before(skip);
        // Frames were placed on the way: the file's times fit the index, only this frame will
        // not come (a damaged GOP); the program tries it, the decoder stays.
        let mut placed_any = false;
        for attempt in 0..4 {
            if let Some(k) = from {
                self.starts.fetch_add(1, Ordering::Relaxed);
                n.next = None;
                let at = (k > 0).then(|| n.decoder.ticks(self.pts[k as usize]));
                if n.decoder.seek(at).is_err() {
                    return NativeOutcome::Unplaceable;
                }
            }
            let mut placed = false;
            loop {
                let ts = match n.decoder.next() {
                    Ok(Some(ts)) => ts,
                    Ok(None) | Err(_) => {
                        n.next = None;
                        // Nothing placed since the seek: the timestamps do not fit the index.
                        return if placed || from.is_none() { NativeOutcome::Failed } else { NativeOutcome::Unplaceable };
                    }
                };
                let Some(i) = place(&self.pts, n.next, ts.map(|t| n.decoder.seconds(t))) else { continue };
                placed = true;
                placed_any = true;
                n.next = Some(i + 1);
                match i.cmp(&index) {
                    std::cmp::Ordering::Less => continue,
                    std::cmp::Ordering::Equal => {
                        return match n.decoder.rgb(self.width, self.height) {
                            Ok(img) => NativeOutcome::Frame(img),
                            Err(_) => NativeOutcome::Failed,
                        };
                    }
                    std::cmp::Ordering::Greater => break,
                }
            }
            // Past the frame: decoding on, the decoder stood elsewhere than thought (seek);
            // seeking, the demuxer landed after the keyframe (go back further).
            let Some(k) = from else {
                from = Some(kf);
                continue;
            };
            if k == 0 {
                break;
            }
            from = Some(if attempt >= 2 { 0 } else { self.keyframe_before(k - 1) });
        }
        if placed_any { NativeOutcome::Failed } else { NativeOutcome::Unplaceable }
    }
}

/// `AVPacket` flags as framecrc prints them.
const PKT_KEY: u32 = 0x1;
const PKT_DISCARD: u32 = 0x4;

impl FrameSource for Video {
    fn len(&self) -> u32 {
        self.pts.len() as u32
    }

    fn size(&self) -> (u32, u32) {
        (self.width, self.height)
    }

    fn fps(&self) -> f64 {
        self.fps
    }

    fn frame(&self, index: u32) -> Result<image::RgbImage, MediaError> {
        let ferr = |message: String| MediaError::Frame { path: self.path.clone(), index, message };
        if index >= self.len() {
            return Err(ferr(format!("past the last frame ({})", self.len())));
        }
        #[cfg(libav)]
        {
            let mut native = self.native.lock().map_err(|_| ferr("decoder lock poisoned".into()))?;
            if matches!(*native, NativeSlot::Unopened) {
                *native = self.open_native();
            }
            if let NativeSlot::Open(n) = &mut *native {
                match self.native_frame(n, index) {
                    NativeOutcome::Frame(img) => return Ok(img),
                    NativeOutcome::Failed => {}
                    NativeOutcome::Unplaceable => *native = NativeSlot::Off,
                }
            }
        }
        let mut guard = self.stream.lock().map_err(|_| ferr("decoder lock poisoned".into()))?;
        let mut costs = *self.costs.lock().map_err(|_| ferr("cost lock poisoned".into()))?;
        let kf = self.keyframe_before(index);
        // The running decoder goes on forward when that measures cheaper than a new one.
        self.program_frames.fetch_add(1, Ordering::Relaxed);
        let reuse = guard.as_ref().is_some_and(|s| s.next <= index && costs.decode_on(s.next, index, kf));
        let started = std::time::Instant::now();
        if !reuse {
            *guard = Some(self.spawn(index)?);
        }
        let s = guard.as_mut().expect("set above");
        let size = (self.width * self.height * 3) as usize;
        let mut buf = vec![0u8; size];
        let stdout = s.child.stdout.as_mut().expect("piped");
        let from = s.next;
        while s.next <= index {
            if let Err(e) = stdout.read_exact(&mut buf) {
                *guard = None;
                return Err(ferr(format!("the decoder stopped before this frame ({e}): truncated or damaged file?")));
            }
            s.next += 1;
        }
        let ms = started.elapsed().as_secs_f64() * 1e3;
        if reuse {
            Costs::observe(&mut costs.frame_ms, ms / f64::from(index - from + 1));
        } else {
            Costs::observe(&mut costs.start_ms, (ms - f64::from(index - kf) * INSIDE * costs.frame_ms).max(0.0));
        }
        if let Ok(mut c) = self.costs.lock() {
            *c = costs;
        }
        image::RgbImage::from_raw(self.width, self.height, buf).ok_or_else(|| ferr("short frame".into()))
    }

    fn describe(&self) -> String {
        format!(
            "{} ({}, {} frames, {}x{}, {:.3} fps; decoded {})",
            self.path.display(),
            self.codec,
            self.len(),
            self.width,
            self.height,
            self.fps,
            self.decoder()
        )
    }
}

#[cfg(test)]
mod tests {
    use super::{index_at, place};

    #[test]
    fn decoded_pictures_are_placed_by_time_then_by_order() {
        let pts = [0.0, 0.04, 0.08, 0.16, 0.2];
        // By time, within a quarter of the gaps; between frames, nothing.
        assert_eq!(index_at(&pts, 0.08), Some(2));
        assert_eq!(index_at(&pts, 0.0899), Some(2));
        assert_eq!(index_at(&pts, 0.12), None);
        assert_eq!(index_at(&pts, -0.04), None, "before the first frame: an edit list's hidden frame");
        assert_eq!(index_at(&pts, 0.3), None);
        assert_eq!(index_at(&[], 0.0), None);
        // Decoding on, the next frame is the next one, also where the time is a tick off.
        assert_eq!(place(&pts, Some(3), Some(0.161)), Some(3));
        // A frame skipped (a non-reference one before a seek's target): placed by time.
        assert_eq!(place(&pts, Some(1), Some(0.16)), Some(3));
        // Unknown position: by time.
        assert_eq!(place(&pts, None, Some(0.2)), Some(4));
        // A picture without a time: the next one, if the position is known and inside.
        assert_eq!(place(&pts, Some(4), None), Some(4));
        assert_eq!(place(&pts, Some(5), None), None);
        assert_eq!(place(&pts, None, None), None);
        // Two frames with one time (a muxer's rounding): shown in order, one after the other.
        let tied = [0.0, 1.12, 1.12, 1.2];
        assert_eq!(place(&tied, None, Some(1.12)), Some(1));
        assert_eq!(place(&tied, Some(2), Some(1.12)), Some(2));
        // One FFmpeg times the second 1.121, another 1.120: the same frame either way.
        assert_eq!(place(&tied, Some(2), Some(1.121)), Some(2));
        assert_eq!(place(&tied, Some(3), Some(1.2)), Some(3));
    }
}

//! Frame sources: image folders and videos (through ffmpeg) are frame-accurate, whether a frame
//! is reached by stepping or by seeking; bad media gives clear errors. Video tests need ffmpeg
//! (`footing setup` installs one; CI runs it).

use std::io::Write;
use std::path::Path;
use std::process::{Command, Stdio};

use footing::media::{self, FrameSource};

const W: u32 = 320;
const H: u32 = 240;

/// A frame whose 12 blocks of 80×80 spell its index in binary (white = 1).
fn index_frame(i: u32) -> image::RgbImage {
    image::RgbImage::from_fn(W, H, |x, y| {
        let bit = (y / 80) * 4 + x / 80;
        if (i >> bit) & 1 == 1 { image::Rgb([235, 235, 235]) } else { image::Rgb([20, 20, 20]) }
    })
}

fn read_index(img: &image::RgbImage) -> u32 {
    (0..12)
        .map(|bit| {
            let (cx, cy) = ((bit % 4) * 80 + 40, (bit / 4) * 80 + 40);
            u32::from(img.get_pixel(cx, cy).0[1] > 128) << bit
        })
        .sum()
}

/// ffmpeg for the video tests: the one found, or the pinned one `footing setup` fetches.
fn ffmpeg() -> std::path::PathBuf {
    if media::find_ffmpeg().is_none() {
        footing::setup::ensure_ffmpeg(false).expect("fetching ffmpeg for the video tests (footing setup)");
    }
    media::find_ffmpeg().expect("ffmpeg after setup")
}

fn encode(path: &Path, frames: u32, codec_args: &[&str]) {
    encode_with_inputs(path, frames, &[], codec_args);
}

/// Both decoders: the in-process one (FFmpeg's libraries, when linked) and the `ffmpeg` program.
const BACKENDS: [media::Backend; 2] = [media::Backend::Best, media::Backend::Program];

/// With the in-process decoder linked, it placed every frame itself: the program (its fallback)
/// decoded none.
fn assert_served_in_process(v: &media::Video, backend: media::Backend, name: &str) {
    if backend == media::Backend::Best && v.decoder().starts_with("in-process") {
        assert_eq!(v.program_frames(), 0, "{name}: frames the in-process decoder left to the program");
    }
}

fn check_accuracy(path: &Path, frames: u32) {
    for backend in BACKENDS {
        check_accuracy_with(path, frames, backend);
    }
}

fn check_accuracy_with(path: &Path, frames: u32, backend: media::Backend) {
    ffmpeg();
    let name = format!("{} ({backend:?})", path.display());
    let v = media::Video::open_with(path, backend).unwrap();
    assert_eq!(v.len(), frames, "{}: frame count from the container", path.display());
    assert_eq!(v.size(), (W, H));
    // Stepping.
    for k in 0..frames {
        assert_eq!(read_index(&v.frame(k).unwrap()), k, "{name}: step to {k}");
    }
    assert_served_in_process(&v, backend, &name);
    // Seeking, across keyframe boundaries, backwards and forwards.
    let v = media::Video::open_with(path, backend).unwrap();
    let mut order: Vec<u32> = (0..frames).collect();
    let mut rng = footing::generate::Rng::new(3);
    for i in (1..order.len()).rev() {
        order.swap(i, rng.below(0, i as u32 + 1) as usize);
    }
    for &k in order.iter().take(40).chain([0, frames - 1, 12, 11, 13, 24, 1].iter()) {
        assert_eq!(read_index(&v.frame(k).unwrap()), k, "{name}: seek to {k}");
    }
    assert_served_in_process(&v, backend, &name);
}

#[test]
fn h264_with_b_frames_is_frame_accurate() {
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().join("idx.mp4");
    encode(&p, 60, &["-c:v", "libx264", "-g", "12", "-bf", "2", "-pix_fmt", "yuv420p"]);
    check_accuracy(&p, 60);
}

#[test]
fn a_reopened_video_reads_its_packet_index_from_the_cache_instead_of_probing() {
    let dir = tempfile::tempdir().unwrap();
    let probes = dir.path().join("probes");
    let p = dir.path().join("idx.mp4");
    encode(&p, 40, &["-c:v", "libx264", "-g", "10", "-bf", "2", "-pix_fmt", "yuv420p"]);
    let first = media::Video::open_cached(&p, media::Backend::Best, Some(&probes)).unwrap();
    let stored: Vec<_> = std::fs::read_dir(&probes).unwrap().flatten().map(|e| e.path()).collect();
    assert_eq!(stored.len(), 1, "the first open keeps its probe");
    // The second open reads it: a probe edited on disk is what it reports (no ffmpeg ran).
    let text = std::fs::read_to_string(&stored[0]).unwrap();
    let mut json: serde_json::Value = serde_json::from_str(&text).unwrap();
    assert_eq!(json["probe"]["pts"].as_array().unwrap().len(), 40);
    json["probe"]["fps"] = serde_json::json!(12.5);
    std::fs::write(&stored[0], serde_json::to_vec(&json).unwrap()).unwrap();
    let again = media::Video::open_cached(&p, media::Backend::Best, Some(&probes)).unwrap();
    assert_eq!((again.fps(), again.len(), again.size()), (12.5, first.len(), first.size()));
    for k in [0, 17, 39] {
        assert_eq!(read_index(&again.frame(k).unwrap()), k, "frame {k} through the cached index");
    }
    // Other content is another key; a broken cache file is probed again, not an error.
    encode(&p, 30, &["-c:v", "libx264", "-g", "10", "-pix_fmt", "yuv420p"]);
    assert_eq!(media::Video::open_cached(&p, media::Backend::Best, Some(&probes)).unwrap().len(), 30);
    assert_eq!(std::fs::read_dir(&probes).unwrap().count(), 2);
    for f in std::fs::read_dir(&probes).unwrap().flatten() {
        std::fs::write(f.path(), b"{not json").unwrap();
    }
    let reprobed = media::Video::open_cached(&p, media::Backend::Best, Some(&probes)).unwrap();
    assert_eq!((reprobed.len(), reprobed.fps()), (30, 25.0));
}

#[test]
fn mpeg4_avi_with_b_frames_and_mjpeg_are_frame_accurate() {
    let dir = tempfile::tempdir().unwrap();
    let a = dir.path().join("idx.avi");
    encode(&a, 50, &["-c:v", "mpeg4", "-q:v", "3", "-g", "12", "-bf", "2"]);
    check_accuracy(&a, 50);
    let m = dir.path().join("idx_mjpeg.avi");
    encode(&m, 40, &["-c:v", "mjpeg", "-q:v", "3"]);
    check_accuracy(&m, 40);
}

#[test]
fn variable_frame_rate_is_frame_accurate() {
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().join("vfr.mp4");
    // Every third frame lasts twice as long.
    encode(
        &p,
        45,
        &[
            "-vf",
            "setpts=(N+floor(N/3))/25/TB",
            "-fps_mode",
            "passthrough",
            "-c:v",
            "libx264",
            "-g",
            "10",
            "-bf",
            "2",
            "-pix_fmt",
            "yuv420p",
            "-video_track_timescale",
            "1000",
        ],
    );
    check_accuracy(&p, 45);
}

#[test]
fn frame_command_writes_exactly_the_decoded_frame() {
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().join("idx.mp4");
    encode(&p, 30, &["-c:v", "libx264", "-g", "10", "-pix_fmt", "yuv420p"]);
    let png = dir.path().join("f17.png");
    let out = Command::new(env!("CARGO_BIN_EXE_footing")).args(["frame", p.to_str().unwrap(), "17", "-o", png.to_str().unwrap()]).output().unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let written = image::open(&png).unwrap().into_rgb8();
    assert_eq!(written, media::Video::open(&p).unwrap().frame(17).unwrap());
    assert_eq!(read_index(&written), 17);
}

#[test]
fn broken_videos_give_clear_errors() {
    ffmpeg();
    let dir = tempfile::tempdir().unwrap();
    let text = dir.path().join("notes.mp4");
    std::fs::write(&text, b"this is not a video").unwrap();
    let e = media::Video::open(&text).err().expect("not a video").to_string();
    assert!(e.contains("notes.mp4") && (e.contains("Invalid data") || e.contains("moov atom not found")), "{e}");
    let missing = media::Video::open(&dir.path().join("nope.mp4")).err().unwrap().to_string();
    assert!(missing.contains("no such file"), "{missing}");
    // A file cut in half (index at the front): the frames past the cut fail, the others decode.
    let p = dir.path().join("idx.mp4");
    encode(&p, 60, &["-c:v", "libx264", "-g", "12", "-pix_fmt", "yuv420p", "-movflags", "+faststart"]);
    let bytes = std::fs::read(&p).unwrap();
    let cut = dir.path().join("cut.mp4");
    std::fs::write(&cut, &bytes[..bytes.len() / 2]).unwrap();
    match media::Video::open(&cut) {
        Err(e) => assert!(e.to_string().contains("cut.mp4"), "{e}"),
        Ok(v) => {
            assert_eq!(read_index(&v.frame(0).unwrap()), 0);
            let last = v.frame(v.len() - 1);
            assert!(v.len() < 60 || last.is_err(), "a truncated file must not pretend to be whole");
        }
    }
    // Damaged in the middle (a bad sector, a broken copy): every frame asked of either decoder,
    // stepped and sought, is a frame of the right size or an error naming the file — no crash.
    let mut damaged = bytes.clone();
    let mut rng = footing::generate::Rng::new(11);
    for _ in 0..400 {
        let at = rng.below(bytes.len() as u32 / 4, bytes.len() as u32) as usize;
        damaged[at] = rng.below(0, 256) as u8;
    }
    let bad = dir.path().join("damaged.mp4");
    std::fs::write(&bad, &damaged).unwrap();
    for backend in BACKENDS {
        let Ok(v) = media::Video::open_with(&bad, backend) else { continue };
        for k in (0..v.len()).chain([v.len() / 2, 3, v.len().saturating_sub(1), 0]) {
            match v.frame(k) {
                Ok(img) => assert_eq!(img.dimensions(), v.size()),
                Err(e) => assert!(e.to_string().contains("damaged.mp4"), "{e}"),
            }
        }
    }
}

#[test]
fn image_folders_sort_numerically_and_report_bad_frames() {
    let dir = tempfile::tempdir().unwrap();
    for i in [1u32, 2, 9, 10, 11] {
        index_frame(i).save(dir.path().join(format!("frame_{i}.png"))).unwrap();
    }
    let f = media::ImageFolder::open(dir.path(), 25.0).unwrap();
    let seen: Vec<u32> = (0..f.len()).map(|k| read_index(&f.frame(k).unwrap())).collect();
    assert_eq!(seen, vec![1, 2, 9, 10, 11]);
    image::RgbImage::new(10, 10).save(dir.path().join("frame_12.png")).unwrap();
    std::fs::write(dir.path().join("frame_13.png"), b"broken").unwrap();
    let f = media::ImageFolder::open(dir.path(), 25.0).unwrap();
    let mixed = f.frame(5).unwrap_err().to_string();
    assert!(mixed.contains("frame_12.png is 10x10, the sequence is 320x240"), "{mixed}");
    assert!(f.frame(6).unwrap_err().to_string().contains("frame_13.png"));
    let empty = tempfile::tempdir().unwrap();
    assert!(media::ImageFolder::open(empty.path(), 25.0).err().unwrap().to_string().contains("no jpg or png frames"));
}

#[test]
fn the_prefetcher_fills_the_cache_ahead_of_the_playhead() {
    let dir = tempfile::tempdir().unwrap();
    for i in 0..30u32 {
        index_frame(i).save(dir.path().join(format!("{:06}.png", i + 1))).unwrap();
    }
    let src: std::sync::Arc<dyn FrameSource> = std::sync::Arc::new(media::ImageFolder::open(dir.path(), 25.0).unwrap());
    let p = media::Prefetcher::new(src, 64 << 20, 10);
    p.request(5, 1);
    let start = std::time::Instant::now();
    while p.try_get(15).is_none() && start.elapsed() < std::time::Duration::from_secs(20) {
        std::thread::sleep(std::time::Duration::from_millis(5));
    }
    for k in 5..=15 {
        assert_eq!(read_index(&p.try_get(k).expect("decoded ahead").unwrap()), k);
    }
}

/// Build the proxy of `path` and check that frame n of the proxy is frame n of the video.
fn check_proxy(path: &Path, frames: u32) {
    let v = media::Video::open(path).unwrap();
    let cfg = media::ProxyConfig::default();
    let p = media::proxy::build(path, v.len(), v.fps(), &cfg, &std::sync::atomic::AtomicBool::new(false), |_, _| {}).unwrap();
    assert_eq!(p.len(), frames, "{}: proxy frame count", path.display());
    assert_eq!(p.size(), (W, H));
    for k in (0..frames).rev() {
        assert_eq!(read_index(&p.frame(k).unwrap()), k, "{}: proxy frame {k}", path.display());
    }
    // Found again by content, not rebuilt; a changed file is not its proxy any more.
    let again = media::Proxy::find(path, &cfg, v.fps()).expect("the proxy is cached");
    assert_eq!(again.path(), p.path());
}

#[test]
fn the_proxy_holds_frame_n_of_the_video_at_n_for_every_container() {
    ffmpeg();
    let dir = tempfile::tempdir().unwrap();
    let cases: [(&str, u32, &[&str]); 5] = [
        ("h264_bframes.mp4", 60, &["-c:v", "libx264", "-g", "12", "-bf", "2", "-pix_fmt", "yuv420p"]),
        ("h264.avi", 40, &["-c:v", "libx264", "-g", "10", "-bf", "0", "-pix_fmt", "yuv420p"]),
        ("mpeg4_bframes.avi", 50, &["-c:v", "mpeg4", "-q:v", "3", "-g", "12", "-bf", "2"]),
        ("mjpeg.avi", 30, &["-c:v", "mjpeg", "-q:v", "3"]),
        ("h264.mkv", 45, &["-c:v", "libx264", "-g", "15", "-bf", "3", "-pix_fmt", "yuv420p"]),
    ];
    for (name, frames, args) in cases {
        let p = dir.path().join(name);
        encode(&p, frames, args);
        check_proxy(&p, frames);
    }
    // The same bytes with one more frame: another key, another proxy.
    let a = dir.path().join("a.mp4");
    encode(&a, 20, &["-c:v", "libx264", "-g", "5", "-pix_fmt", "yuv420p"]);
    let b = dir.path().join("b.mp4");
    encode(&b, 21, &["-c:v", "libx264", "-g", "5", "-pix_fmt", "yuv420p"]);
    assert_ne!(media::proxy::content_key(&a).unwrap(), media::proxy::content_key(&b).unwrap());
}

#[test]
fn a_cancelled_proxy_build_leaves_nothing_behind() {
    ffmpeg();
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().join("c.mp4");
    encode(&p, 30, &["-c:v", "libx264", "-g", "10", "-pix_fmt", "yuv420p", "-metadata", "title=cancel-test"]);
    let key = media::proxy::content_key(&p).unwrap();
    let cancel = std::sync::atomic::AtomicBool::new(true);
    let e = media::proxy::build(&p, 30, 25.0, &media::ProxyConfig::default(), &cancel, |_, _| {}).err().expect("cancelled");
    assert!(e.to_string().contains("cancelled"), "{e}");
    let left: Vec<_> =
        std::fs::read_dir(media::proxy::cache_folder()).into_iter().flatten().flatten().filter(|e| e.file_name().to_string_lossy().starts_with(&key)).collect();
    assert!(left.is_empty(), "{left:?}");
}

/// The frame numbers a plain sequential decode of `path` shows, in order: the reference for
/// what frame k of a file is (ffmpeg's own decode, no seeking, nothing from Footing).
fn plain_decode(path: &Path) -> Vec<u32> {
    let out = Command::new(ffmpeg())
        .args([
            "-v",
            "error",
            "-nostdin",
            "-i",
            path.to_str().unwrap(),
            "-map",
            "0:v:0",
            "-fps_mode",
            "passthrough",
            "-f",
            "rawvideo",
            "-pix_fmt",
            "rgb24",
            "-",
        ])
        .output()
        .unwrap();
    assert!(out.status.success(), "{}: {}", path.display(), String::from_utf8_lossy(&out.stderr));
    out.stdout.chunks_exact((W * H * 3) as usize).map(|c| read_index(&image::RgbImage::from_raw(W, H, c.to_vec()).unwrap())).collect()
}

/// Frame k through Footing, stepped and sought in shuffled order, is frame k of a plain decode.
fn check_against_plain_decode(path: &Path) -> Vec<u32> {
    let reference = plain_decode(path);
    for backend in BACKENDS {
        check_against_with(path, &reference, backend);
    }
    reference
}

fn check_against_with(path: &Path, reference: &[u32], backend: media::Backend) {
    let name = format!("{} ({backend:?})", path.display());
    let v = media::Video::open_with(path, backend).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(v.len() as usize, reference.len(), "{name}: frames in the index vs a plain decode");
    let stepped: Vec<u32> = (0..v.len()).map(|k| read_index(&v.frame(k).unwrap())).collect();
    assert_eq!(stepped, reference, "{name}: stepping");
    assert_served_in_process(&v, backend, &name);
    let v = media::Video::open_with(path, backend).unwrap();
    let mut order: Vec<u32> = (0..v.len()).collect();
    let mut rng = footing::generate::Rng::new(5);
    for i in (1..order.len()).rev() {
        order.swap(i, rng.below(0, i as u32 + 1) as usize);
    }
    for &k in order.iter().take(30).chain([0, v.len() - 1].iter()) {
        assert_eq!(read_index(&v.frame(k).unwrap()), reference[k as usize], "{name}: seek to {k}");
    }
    assert_served_in_process(&v, backend, &name);
}

/// Encode with extra inputs before the raw frames (which become the last input).
fn encode_with_inputs(path: &Path, frames: u32, inputs: &[&str], args: &[&str]) {
    let size = format!("{W}x{H}");
    let mut child = Command::new(ffmpeg())
        .args(["-v", "error", "-nostdin", "-y"])
        .args(inputs)
        .args(["-f", "rawvideo", "-pix_fmt", "rgb24", "-s", &size, "-r", "25", "-i", "-"])
        .args(args)
        .arg(path)
        .stdin(Stdio::piped())
        .spawn()
        .unwrap();
    let stdin = child.stdin.as_mut().unwrap();
    for i in 0..frames {
        stdin.write_all(index_frame(i).as_raw()).unwrap();
    }
    drop(child.stdin.take());
    assert!(child.wait().unwrap().success(), "encoding {}", path.display());
}

#[test]
fn real_world_containers_match_a_plain_decode() {
    ffmpeg();
    let dir = tempfile::tempdir().unwrap();
    let x264 = |g: &'static str, bf: &'static str| ["-c:v", "libx264", "-g", g, "-bf", bf, "-pix_fmt", "yuv420p"];
    // H.264 with B-frames in AVI: packets carry dts only (OpenCV's VideoWriter writes AVI).
    let avi = dir.path().join("h264_bframes.avi");
    encode(&avi, 50, &x264("12", "2"));
    assert_eq!(check_against_plain_decode(&avi), (0..50).collect::<Vec<_>>());
    // Matroska with 3 B-frames, and an MPEG transport stream with B-frames (a broadcast or
    // camera recording: its demuxer seeks near a time, not to a frame).
    let mkv = dir.path().join("h264_bframes.mkv");
    encode(&mkv, 45, &x264("15", "3"));
    assert_eq!(check_against_plain_decode(&mkv), (0..45).collect::<Vec<_>>());
    let mpegts = dir.path().join("h264_bframes.ts");
    encode(&mpegts, 60, &["-c:v", "libx264", "-g", "12", "-bf", "2", "-pix_fmt", "yuv420p", "-f", "mpegts"]);
    assert_eq!(check_against_plain_decode(&mpegts), (0..60).collect::<Vec<_>>());
    // QuickTime, as phones and cameras write it.
    let mov = dir.path().join("h264.mov");
    encode(&mov, 40, &x264("10", "2"));
    assert_eq!(check_against_plain_decode(&mov), (0..40).collect::<Vec<_>>());
    // An MP4 whose first stream is audio: the video is stream 1.
    let audio_first = dir.path().join("audio_first.mp4");
    encode_with_inputs(
        &audio_first,
        30,
        &["-f", "lavfi", "-i", "sine=frequency=440:sample_rate=8000:duration=1.2"],
        &["-map", "0:a", "-map", "1:v", "-c:a", "aac", "-c:v", "libx264", "-g", "10", "-bf", "2", "-pix_fmt", "yuv420p"],
    );
    assert_eq!(check_against_plain_decode(&audio_first), (0..30).collect::<Vec<_>>());
    // A cut without re-encoding that starts between keyframes: MP4 keeps the GOP's earlier
    // frames behind an edit list, the decoder shows from the cut on.
    let whole = dir.path().join("whole.mp4");
    encode(&whole, 60, &x264("12", "2"));
    let cut = dir.path().join("edit_list.mp4");
    let st = Command::new(ffmpeg()).args(["-v", "error", "-y", "-ss", "0.62", "-i"]).arg(&whole).args(["-c", "copy"]).arg(&cut).status().unwrap();
    assert!(st.success());
    let shown = check_against_plain_decode(&cut);
    assert!(shown.len() < 60 && shown[0] > 0, "the cut starts after frame 0: {shown:?}");
    // A transport stream that begins mid-GOP (a recording joined late): nothing before the
    // first keyframe can be decoded.
    let ts = dir.path().join("whole.ts");
    encode(&ts, 60, &["-c:v", "libx264", "-g", "12", "-bf", "0", "-pix_fmt", "yuv420p", "-f", "mpegts"]);
    let bytes = std::fs::read(&ts).unwrap();
    let late = dir.path().join("late.ts");
    std::fs::write(&late, &bytes[188 * (bytes.len() / 188 / 5)..]).unwrap();
    let shown = check_against_plain_decode(&late);
    assert!(!shown.is_empty() && shown[0] > 0, "{shown:?}");
}

#[test]
fn stepping_backwards_decodes_runs_not_a_gop_per_frame() {
    ffmpeg();
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().join("gop60.mp4");
    encode(&p, 60, &["-c:v", "libx264", "-g", "60", "-bf", "2", "-pix_fmt", "yuv420p"]);
    let video = std::sync::Arc::new(media::Video::open(&p).unwrap());
    let src: std::sync::Arc<dyn FrameSource> = video.clone();
    let pre = media::Prefetcher::new(src, 256 << 20, 4);
    let wait = |k: u32| {
        let start = std::time::Instant::now();
        loop {
            if let Some(f) = pre.try_get(k) {
                return read_index(&f.unwrap());
            }
            assert!(start.elapsed() < std::time::Duration::from_secs(30), "frame {k} never decoded");
            std::thread::sleep(std::time::Duration::from_millis(2));
        }
    };
    pre.request(55, 0);
    assert_eq!(wait(55), 55);
    for k in (10..55).rev() {
        pre.request(k, -1);
        assert_eq!(wait(k), k, "stepping back to {k}");
    }
    // 45 steps back through one 60-frame GOP: a decoder start per run of frames, not per step.
    let starts = video.decoder_starts();
    assert!(starts <= 6, "{starts} decoder starts for 45 backward steps");
}

/// The two decoders give the same pixels (up to the rounding of two FFmpeg versions' colour
/// conversion): plain H.264, an odd size in 4:4:4, full-range MJPEG, and a BT.709-tagged stream.
#[test]
fn both_decoders_give_the_same_pixels() {
    ffmpeg();
    let dir = tempfile::tempdir().unwrap();
    let cases: [(&str, &[&str]); 4] = [
        ("plain.mp4", &["-c:v", "libx264", "-g", "8", "-pix_fmt", "yuv420p"]),
        ("odd.mkv", &["-vf", "scale=333:197,format=yuv444p", "-c:v", "libx264", "-g", "8"]),
        ("full.avi", &["-c:v", "mjpeg", "-q:v", "2", "-pix_fmt", "yuvj422p"]),
        ("bt709.mp4", &["-c:v", "libx264", "-g", "8", "-pix_fmt", "yuv420p", "-colorspace", "bt709", "-color_primaries", "bt709", "-color_trc", "bt709"]),
    ];
    for (name, args) in cases {
        let p = dir.path().join(name);
        // Colour bars and gradients: flat grey index frames would convert alike under any matrix.
        let st = Command::new(ffmpeg())
            .args(["-v", "error", "-nostdin", "-y", "-f", "lavfi", "-i", "testsrc2=size=320x240:rate=25", "-frames:v", "20"])
            .args(args)
            .arg(&p)
            .status()
            .unwrap();
        assert!(st.success(), "encoding {name}");
        let best = media::Video::open(&p).unwrap();
        let program = media::Video::open_with(&p, media::Backend::Program).unwrap();
        assert_eq!(best.size(), program.size(), "{name}");
        for k in [0, 13, 5, 19] {
            let (a, b) = (best.frame(k).unwrap(), program.frame(k).unwrap());
            let diffs: Vec<u8> = a.as_raw().iter().zip(b.as_raw()).map(|(x, y)| x.abs_diff(*y)).collect();
            let max = diffs.iter().copied().max().unwrap_or(0);
            let mean = diffs.iter().map(|&d| f64::from(d)).sum::<f64>() / diffs.len() as f64;
            assert!(max <= 2 && mean < 0.05, "{name} frame {k}: the decoders differ (max {max}, mean {mean:.3})");
        }
        assert_served_in_process(&best, media::Backend::Best, name);
    }
}

/// Where the build was told FFmpeg's libraries are required (`FOOTING_LIBAV=1`, as CI sets it),
/// they also load and decode at run time: otherwise the checks above would quietly test the
/// program twice.
#[test]
fn the_in_process_decoder_serves_where_it_is_required() {
    if std::env::var("FOOTING_LIBAV").as_deref() != Ok("1") {
        println!("skipped the_in_process_decoder_serves_where_it_is_required: FOOTING_LIBAV=1 not set (the libraries are optional)");
        return;
    }
    ffmpeg();
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().join("idx.mp4");
    encode(&p, 12, &["-c:v", "libx264", "-g", "6", "-pix_fmt", "yuv420p"]);
    let v = media::Video::open(&p).unwrap();
    assert_eq!(read_index(&v.frame(7).unwrap()), 7);
    assert!(v.decoder().starts_with("in-process (libavcodec "), "decoded by {}", v.decoder());
    assert_eq!(v.program_frames(), 0);
}

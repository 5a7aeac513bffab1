use std::path::PathBuf;
use std::process::ExitCode;
use std::time::Instant;

use crate::formats::{self, ExportFormat};
use crate::generate::{Spec, dataset};
use crate::model::Target;

/// Time the file formats on a generated dataset (default: 45,000 frames, 10 persons with body
/// and face, a keyframe on every frame ≈ 900k boxes). Best of `--repeats`.
#[derive(clap::Args, Debug)]
pub struct Args {
    #[arg(long, default_value_t = 45_000)]
    pub frames: u32,
    #[arg(long, default_value_t = 10)]
    pub persons: u32,
    #[arg(long, default_value_t = 3)]
    pub repeats: u32,
    /// Keep the files here (default: a temporary folder).
    #[arg(long)]
    pub dir: Option<PathBuf>,
    #[arg(long)]
    pub json: bool,
    /// Time decoding this video or image folder instead: sequential fps, random seek latency,
    /// next frame from the cache.
    #[arg(long)]
    pub media: Option<PathBuf>,
    /// Time pre-fill (YOLOX-nano bodies + RetinaFace faces) on this video or image folder:
    /// frames per second and the share of wall time inside `Session::run`.
    #[arg(long)]
    pub prefill: Option<PathBuf>,
    /// Pre-fill bench: frames to run (from the first).
    #[arg(long, default_value_t = 200)]
    pub prefill_frames: u32,
    /// Time UI frames of the app (layout, painting, tessellation; needs the `gui` feature). With a
    /// 640x480 video: playing it with 30 boxes on screen. Without: the generated 45,000-frame
    /// dataset (20 sequences of 2,250 frames, 10 persons, a keyframe on every frame) with every
    /// panel open and a tracker preview shown, stepping one frame per UI frame.
    #[arg(long, num_args = 0..=1, value_name = "VIDEO")]
    pub ui: Option<Option<PathBuf>>,
    /// Pre-fill bench: ONNX Runtime intra-op threads per model.
    #[arg(long, default_value_t = 2)]
    pub threads: usize,
}

fn prefill_bench(a: &Args, path: &std::path::Path) -> super::CliResult {
    use crate::detect::{model, prefill};
    let src = crate::media::open(path)?;
    let choice = prefill::ModelChoice {
        body: Some(model::resolve(model::DEFAULT_BODY_MODEL, None)?),
        face: Some(model::resolve(model::DEFAULT_FACE_MODEL, None)?),
        ..Default::default()
    };
    let mut models = prefill::Models::load(&choice, a.threads)?;
    let frames: Vec<u32> = (0..a.prefill_frames.min(src.len())).collect();
    let cancel = std::sync::atomic::AtomicBool::new(false);
    // One warm-up frame: the first run of a session allocates its arenas.
    prefill::detect(src.as_ref(), &frames[..1], &mut models, &cancel, |_, _, _| {})?;
    let mut best: Option<prefill::RunStats> = None;
    let mut boxes = 0;
    for _ in 0..a.repeats.max(1) {
        let (dets, stats) = prefill::detect(src.as_ref(), &frames, &mut models, &cancel, |_, _, _| {})?;
        boxes = dets.iter().map(|d| d.body.len() + d.face.len()).sum::<usize>();
        if best.as_ref().is_none_or(|b| stats.wall < b.wall) {
            best = Some(stats);
        }
    }
    let s = best.expect("ran at least once");
    let (w, h) = src.size();
    let fps = s.frames as f64 / s.wall.as_secs_f64();
    let share = s.in_run.as_secs_f64() / s.wall.as_secs_f64();
    if a.json {
        println!(
            "{}",
            serde_json::json!({"media": path, "width": w, "height": h, "frames": s.frames, "threads": a.threads, "wall_s": s.wall.as_secs_f64(), "fps": fps, "in_run_share": share, "boxes": boxes})
        );
    } else {
        println!("pre-fill {} ({w}x{h}), {} frames, yolox-nano + retinaface-mnet025, {} intra-op threads per model", path.display(), s.frames, a.threads);
        println!("  {fps:.2} frames/s ({:.1} ms/frame), {:.1}% of wall time inside Session::run, {boxes} boxes", 1e3 / fps, 100.0 * share);
    }
    Ok(ExitCode::SUCCESS)
}

fn best<T>(repeats: u32, mut f: impl FnMut() -> anyhow::Result<T>) -> anyhow::Result<(f64, T)> {
    let mut best = f64::INFINITY;
    let mut last = None;
    for _ in 0..repeats.max(1) {
        let t = Instant::now();
        let v = f()?;
        best = best.min(t.elapsed().as_secs_f64());
        last = Some(v);
    }
    Ok((best, last.expect("ran at least once")))
}

fn media_bench(path: &std::path::Path, json: bool) -> super::CliResult {
    use crate::media::{self, FrameSource};
    let src: std::sync::Arc<dyn FrameSource> = std::sync::Arc::from(media::open(path)?);
    let n = src.len();
    let (w, h) = src.size();
    // Sequential: every frame in order (the decoder streams).
    let frames = n.min(1000);
    let t = Instant::now();
    for k in 0..frames {
        src.frame(k)?;
    }
    let seq_fps = f64::from(frames) / t.elapsed().as_secs_f64();
    // Random seeks: a fixed pseudo-random order (the same for the original and the proxy).
    let seek_times = |src: &dyn FrameSource| -> anyhow::Result<Vec<f64>> {
        let mut rng = crate::generate::Rng::new(42);
        let mut v: Vec<f64> = (0..40)
            .map(|_| {
                let k = rng.below(0, n);
                let t = Instant::now();
                src.frame(k).map(|_| t.elapsed().as_secs_f64() * 1e3)
            })
            .collect::<Result<_, _>>()?;
        v.sort_by(f64::total_cmp);
        Ok(v)
    };
    let seeks = seek_times(src.as_ref())?;
    // The intra-frame proxy of a video: built from scratch (timed), then the same seeks.
    let proxy = if path.is_dir() {
        None
    } else {
        let cfg = media::ProxyConfig::default();
        let key = media::proxy::content_key(path)?;
        for e in std::fs::read_dir(media::proxy::cache_folder()).into_iter().flatten().flatten() {
            if e.file_name().to_string_lossy().starts_with(&key) {
                let _ = std::fs::remove_file(e.path());
            }
        }
        let t = Instant::now();
        let p = media::proxy::build(path, n, src.fps(), &cfg, &std::sync::atomic::AtomicBool::new(false), |_, _| {})?;
        let build_s = t.elapsed().as_secs_f64();
        Some((build_s, seek_times(&p)?))
    };
    // Cached next frame: what the UI does while playing, once the prefetcher is ahead.
    let pre = media::Prefetcher::new(src.clone(), 512 << 20, 32);
    pre.request(0, 1);
    let start = Instant::now();
    while pre.try_get(31.min(n - 1)).is_none() && start.elapsed().as_secs() < 30 {
        std::thread::sleep(std::time::Duration::from_millis(2));
    }
    let mut cached: Vec<f64> = (1..32.min(n))
        .map(|k| {
            let t = Instant::now();
            let hit = pre.try_get(k).is_some();
            (hit, t.elapsed().as_secs_f64() * 1e3)
        })
        .filter(|(hit, _)| *hit)
        .map(|(_, ms)| ms)
        .collect();
    cached.sort_by(f64::total_cmp);
    // Stepping backwards frame by frame from the middle, as an annotator does with the left
    // arrow key: each step waits until the prefetcher has the frame (no proxy).
    let back = {
        let pre = media::Prefetcher::new(src.clone(), 512 << 20, 8);
        let from = n / 2 + n.min(60) / 2;
        let wait = |k: u32| {
            let t = Instant::now();
            while pre.try_get(k).is_none() && t.elapsed().as_secs() < 30 {
                std::thread::sleep(std::time::Duration::from_micros(200));
            }
            t.elapsed().as_secs_f64() * 1e3
        };
        pre.request(from, 0);
        wait(from);
        let mut v: Vec<f64> = (1..=from.min(30))
            .map(|i| {
                pre.request(from - i, -1);
                wait(from - i)
            })
            .collect();
        v.sort_by(f64::total_cmp);
        v
    };
    let median = |v: &[f64]| v.get(v.len() / 2).copied().unwrap_or(f64::NAN);
    let p95 = |v: &[f64]| v.get((v.len() * 95 / 100).min(v.len().saturating_sub(1))).copied().unwrap_or(f64::NAN);
    let max = |v: &[f64]| v.last().copied().unwrap_or(f64::NAN);
    let stats = |v: &[f64]| serde_json::json!({"p50": median(v), "p95": p95(v), "max": max(v)});
    if json {
        println!(
            "{}",
            serde_json::json!({"media": src.describe(), "sequential_fps": seq_fps, "seek_ms": stats(&seeks),
                "seek_proxy_ms": proxy.as_ref().map(|p| stats(&p.1)), "proxy_build_s": proxy.as_ref().map(|p| p.0),
                "cached_next_ms": stats(&cached), "step_back_ms": stats(&back)})
        );
    } else {
        println!("{} ({w}x{h})", src.describe());
        println!("sequential decode     {seq_fps:>8.0} fps  ({frames} frames)");
        let line = |v: &[f64]| format!("{:>8.1} ms p50, {:.1} ms p95, {:.1} ms max ({} seeks)", median(v), p95(v), max(v), v.len());
        println!("random seek           {}", line(&seeks));
        if let Some((build_s, ps)) = &proxy {
            println!("proxy build           {build_s:>8.1} s   ({:.2}x real time)", f64::from(n) / src.fps().max(1e-9) / build_s);
            println!("random seek (proxy)   {}", line(ps));
        }
        println!("cached next frame     {:>8.4} ms median, {:.4} ms max", median(&cached), max(&cached));
        println!("step back (no proxy)  {:>8.1} ms p50, {:.1} ms p95, {:.1} ms max ({} steps)", median(&back), p95(&back), max(&back), back.len());
    }
    Ok(ExitCode::SUCCESS)
}

pub fn run(a: Args) -> super::CliResult {
    if let Some(m) = &a.media {
        return media_bench(m, a.json);
    }
    if let Some(p) = &a.prefill {
        return prefill_bench(&a, p);
    }
    if let Some(p) = &a.ui {
        return ui_bench(p.as_deref(), a.json);
    }
    let tmp = tempfile::tempdir()?;
    let dir = a.dir.clone().unwrap_or_else(|| tmp.path().to_path_buf());
    std::fs::create_dir_all(&dir)?;
    let ds = dataset(&Spec { sequences: 1, frames: a.frames, persons: a.persons, key_every: 1, seed: 1, ..Spec::default() });
    let boxes: u64 = ds.sequences.iter().map(|s| s.box_count()).sum();
    let project = dir.join("bench.footing.json");
    let xml = dir.join("bench.xml");
    let mot = dir.join("mot");
    let mut rows: Vec<(&str, f64, String)> = Vec::new();
    let (t, _) = best(a.repeats, || Ok(crate::project::save(&ds, &project)?))?;
    rows.push(("project save", t, format!("{} MB", std::fs::metadata(&project)?.len() >> 20)));
    let (t, loaded) = best(a.repeats, || Ok(crate::project::load(&project)?))?;
    anyhow::ensure!(loaded == ds, "the loaded project differs from the saved one");
    rows.push(("project load", t, String::new()));
    let (t, _) = best(a.repeats, || Ok(formats::export(&ds, ExportFormat::CvatVideo, &xml, "bench")?))?;
    rows.push(("CVAT video export", t, format!("{} MB", std::fs::metadata(&xml)?.len() >> 20)));
    let (t, imported) = best(a.repeats, || Ok(formats::import(&xml, Target::Body)?))?;
    anyhow::ensure!(imported.dataset.sequences[0].box_count() == boxes, "CVAT import lost boxes");
    rows.push(("CVAT video import", t, String::new()));
    let (t, _) = best(a.repeats, || Ok(formats::export(&ds, ExportFormat::Mot, &mot, "bench")?))?;
    rows.push(("MOT export", t, String::new()));
    if a.json {
        let v: serde_json::Map<String, serde_json::Value> = rows.iter().map(|(k, t, _)| (k.to_string(), serde_json::json!(t))).collect();
        println!("{}", serde_json::json!({"frames": a.frames, "persons": a.persons, "boxes": boxes, "seconds": v}));
    } else {
        println!("{} frames, {} persons, {boxes} boxes (best of {})", a.frames, a.persons, a.repeats);
        for (k, t, note) in rows {
            println!("{k:<20} {:>8.3} s  {note}", t);
        }
    }
    Ok(ExitCode::SUCCESS)
}

#[cfg(feature = "gui")]
fn ui_bench(video: Option<&std::path::Path>, json: bool) -> super::CliResult {
    let (t, what) = match video {
        Some(v) => (crate::gui::bench::run(v, 300)?, format!("{} with 30 boxes", v.display())),
        None => (crate::gui::bench::run_dataset(300)?, "the 45,000-frame generated dataset (20 sequences), every panel open".to_string()),
    };
    let ms = |d: std::time::Duration| d.as_secs_f64() * 1e3;
    if json {
        println!(
            "{}",
            serde_json::json!({"frames": t.frames, "mean_ms": ms(t.mean), "p95_ms": ms(t.p95), "max_ms": ms(t.max), "texture_updates": t.texture_updates})
        );
    } else {
        println!("UI frame (layout + paint + tessellate), {} frames of {what}, new video frame in {} of them:", t.frames, t.texture_updates);
        println!("  mean {:.2} ms, p95 {:.2} ms, max {:.2} ms", ms(t.mean), ms(t.p95), ms(t.max));
    }
    Ok(ExitCode::SUCCESS)
}

#[cfg(not(feature = "gui"))]
fn ui_bench(_video: Option<&std::path::Path>, _json: bool) -> super::CliResult {
    anyhow::bail!("--ui needs the desktop app (feature `gui`)")
}

use std::path::PathBuf;
use std::process::ExitCode;

use crate::formats::mot;
use crate::track::{self, EmptyFrames, TrackerConfig, TrackerKind};

#[derive(clap::Args, Debug)]
pub struct Args {
    /// Detections in MOT det/gt layout (the id column is ignored).
    pub dets: PathBuf,
    /// Results file to write (MOT results layout, full precision).
    #[arg(short, long)]
    pub output: PathBuf,
    /// bytetrack, botsort, or botfacesort (the study's face tracker: needs face embeddings).
    #[arg(long, default_value = "bytetrack", value_parser = ["bytetrack", "botsort", "botfacesort"])]
    pub tracker: String,
    /// Frames a lost track is kept (ByteTrack/BoT-SORT: at 30 fps, scaled by the frame rate;
    /// BoT-FaceSORT: tracker calls, unscaled).
    #[arg(long, default_value_t = 30)]
    pub buffer: u32,
    /// BoT-SORT: associate with appearance embeddings (from --emb-file).
    #[arg(long)]
    pub reid: bool,
    /// BoT-SORT, BoT-FaceSORT: no spatial gating of ReID matches (proximity threshold 1.0).
    #[arg(long)]
    pub no_gating: bool,
    /// BoT-FaceSORT: frames that are shot changes: a FILE of 1-based frame numbers (one per
    /// line), `auto` (histograms of --media, as BoT-FaceSORT's track.py --sc), or `off`.
    #[arg(long, default_value = "off", value_name = "FILE|auto|off")]
    pub shot_changes: String,
    /// The video or frame folder of DETS, for `--shot-changes auto`.
    #[arg(long)]
    pub media: Option<PathBuf>,
    /// Embeddings as `frame,-1,x,y,w,h,score,e0,…` lines, one per detection line of DETS.
    #[arg(long)]
    pub emb_file: Option<PathBuf>,
    /// Print how long reading, tracking and writing took (stderr), tracking also per frame.
    #[arg(long)]
    pub timings: bool,
    #[arg(long)]
    pub track_thresh: Option<f64>,
    #[arg(long)]
    pub new_track_thresh: Option<f64>,
    #[arg(long)]
    pub match_thresh: Option<f64>,
    #[arg(long)]
    pub proximity_thresh: Option<f64>,
    #[arg(long)]
    pub appearance_thresh: Option<f64>,
    #[arg(long, default_value_t = 25.0)]
    pub frame_rate: f64,
    /// Skip frames without detections (as the official eval scripts do) instead of updating on them.
    #[arg(long)]
    pub skip_empty: bool,
}

pub fn config(a: &Args) -> TrackerConfig {
    let mut cfg = match a.tracker.as_str() {
        "botsort" => TrackerConfig::botsort(),
        "botfacesort" => TrackerConfig::botfacesort(),
        _ => TrackerConfig::bytetrack(),
    };
    cfg.reid = match cfg.kind {
        TrackerKind::BotSort => a.reid,
        TrackerKind::BotFaceSort => true,
        TrackerKind::ByteTrack => false,
    };
    if let Some(t) = a.track_thresh {
        cfg = cfg.with_track_thresh(t);
    }
    cfg.new_track_thresh = a.new_track_thresh.unwrap_or(cfg.new_track_thresh);
    cfg.match_thresh = a.match_thresh.unwrap_or(cfg.match_thresh);
    cfg.proximity_thresh = a.proximity_thresh.unwrap_or(cfg.proximity_thresh);
    if a.no_gating {
        cfg.proximity_thresh = 1.0;
    }
    cfg.appearance_thresh = a.appearance_thresh.unwrap_or(cfg.appearance_thresh);
    cfg.buffer = a.buffer;
    cfg.frame_rate = a.frame_rate;
    cfg
}

pub fn run(a: Args) -> super::CliResult {
    let cfg = config(&a);
    if a.reid && a.tracker == "bytetrack" {
        anyhow::bail!("--reid needs --tracker botsort (botfacesort always uses appearance)");
    }
    if a.shot_changes != "off" && cfg.kind != TrackerKind::BotFaceSort {
        anyhow::bail!("--shot-changes is BoT-FaceSORT's (--tracker botfacesort)");
    }
    let clock = std::time::Instant::now();
    let source = a.emb_file.as_ref().unwrap_or(&a.dets);
    let rows = mot::MotReader::footing().read::<mot::MotRow>(source)?;
    if a.emb_file.is_some() {
        let dets = mot::MotReader::footing().read::<mot::MotRow>(&a.dets)?;
        if dets.len() != rows.len() {
            anyhow::bail!(
                "{}: {} lines, but {} has {}: an embedding file needs one line per detection",
                source.display(),
                rows.len(),
                a.dets.display(),
                dets.len()
            );
        }
    }
    if cfg.reid && !rows.iter().any(|r| r.tail.len() > 3) {
        anyhow::bail!(
            "{}: {} has no embedding columns (frame,-1,x,y,w,h,score,e0,…); pass --emb-file",
            if cfg.kind == TrackerKind::BotFaceSort { "botfacesort" } else { "--reid" },
            source.display()
        );
    }
    let mut frames = track::group_by_frame(&rows, cfg.reid);
    // Given back now: the results and their text reuse the memory (fresh pages cost a fault and
    // zeroing each; the headless allocator keeps freed memory, `cli::main`).
    drop(rows);
    for f in shot_change_frames(&a, frames.len())? {
        if let Some(fr) = frames.get_mut(f as usize - 1) {
            fr.shot_change = true;
        }
    }
    let read = clock.elapsed();
    let empty = if a.skip_empty { EmptyFrames::Skip } else { EmptyFrames::Update };
    let out = track::run(&cfg, &frames, empty);
    let tracked = clock.elapsed();
    crate::project::write_atomic(&a.output, mot::results_text(&out).as_bytes())?;
    if a.timings {
        let t = (tracked - read).as_secs_f64();
        eprintln!(
            "read {:.3} s, track {t:.3} s ({:.2} µs/frame over {} frames), write {:.3} s",
            read.as_secs_f64(),
            t * 1e6 / frames.len().max(1) as f64,
            frames.len(),
            (clock.elapsed() - tracked).as_secs_f64()
        );
    }
    let ids: std::collections::BTreeSet<i64> = out.iter().map(|r| r.1).collect();
    println!("{} rows, {} tracks over {} frames → {}", out.len(), ids.len(), frames.len(), a.output.display());
    Ok(ExitCode::SUCCESS)
}

/// The 1-based frames `--shot-changes` names.
fn shot_change_frames(a: &Args, frames: usize) -> anyhow::Result<Vec<u32>> {
    match a.shot_changes.as_str() {
        "off" => Ok(Vec::new()),
        "auto" => {
            let media = a.media.as_ref().ok_or_else(|| anyhow::anyhow!("--shot-changes auto needs --media VIDEO|FOLDER"))?;
            let src = crate::media::open(media)?;
            let n = src.len().min(frames as u32);
            let flags = track::shot::shot_changes((0..n).map(|i| src.frame(i)))?;
            Ok(flags.iter().enumerate().filter(|(_, c)| **c).map(|(i, _)| i as u32 + 1).collect())
        }
        file => {
            let text = std::fs::read_to_string(file).map_err(|e| anyhow::anyhow!("{file}: {e}"))?;
            track::shot::parse_frame_list(&text).map_err(|e| anyhow::anyhow!("{file}: {e}"))
        }
    }
}

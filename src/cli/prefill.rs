//! `footing prefill`: detector proposals for a sequence, linked into persons, written atomically.
//! Resumable: detections are checkpointed beside the output, and a re-run with the same
//! settings continues where an interrupted one stopped.

use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::sync::atomic::AtomicBool;

use anyhow::Context;
use serde::{Deserialize, Serialize};


use crate::detect::model::{self, ModelFile, ModelKind};
use crate::detect::prefill::{self, FrameDets, Landing, ModelChoice, Models};
use crate::model::{Dataset, MediaRef, Sequence};
use crate::project;

#[derive(clap::Args, Debug)]
pub struct Args {
    /// A project (updated in place unless -o is given), or a video / image folder (a new project).
    pub input: PathBuf,
    /// Project to write (default: the input project; for media, `<name>.footing.json` beside it).
    #[arg(short, long)]
    pub output: Option<PathBuf>,
    /// Which sequence of the project, by name or 1-based number (default: the first).
    #[arg(long)]
    pub sequence: Option<String>,
    /// Body detector: a known model name or an .onnx path.
    #[arg(long, default_value = model::DEFAULT_BODY_MODEL)]
    pub body_model: String,
    /// Face detector: a known model name (retinaface-mnet025, yunet) or an .onnx path.
    #[arg(long, default_value = model::DEFAULT_FACE_MODEL)]
    pub face_model: String,
    /// What an unknown body model file is: yolox, yolox-bytetrack.
    #[arg(long, value_parser = kind_parser)]
    pub body_format: Option<ModelKind>,
    /// What an unknown face model file is: retinaface, yunet.
    #[arg(long, value_parser = kind_parser)]
    pub face_format: Option<ModelKind>,
    #[arg(long)]
    pub no_body: bool,
    #[arg(long)]
    pub no_face: bool,
    /// Store SFace embeddings on face proposals (for BoT-FaceSORT, or BoT-SORT with ReID on faces).
    #[arg(long)]
    pub face_embeddings: bool,
    /// Your face embedding model instead of SFace (.onnx, N x 3 x 112 x 112 -> N x D, e.g. an
    /// AdaFace or ArcFace export); faces are aligned by the detector's 5 landmarks.
    #[arg(long)]
    pub face_embedding_model: Option<PathBuf>,
    /// How that model wants its aligned face: arcface (RGB, (x-127.5)/127.5), adaface (BGR,
    /// the same scaling), raw (RGB 0..255).
    #[arg(long, default_value = "arcface", value_parser = ["arcface", "adaface", "raw"])]
    pub face_embedding_norm: String,
    /// A person ReID model (.onnx, N x 3 x H x W -> N x D, e.g. OSNet) for body proposal embeddings.
    /// Footing ships none.
    #[arg(long)]
    pub reid_model: Option<PathBuf>,
    /// Frames to detect in, 1-based and inclusive as the app shows them: `A..B`, `A..` or `..B`.
    #[arg(long)]
    pub frames: Option<String>,
    /// Detect every Nth frame; boxes between are interpolated.
    #[arg(long, default_value_t = 1)]
    pub every: u32,
    /// ONNX Runtime intra-op threads per model.
    #[arg(long, default_value_t = 2)]
    pub threads: usize,
    /// Keep body detections scoring above this (default: the model's, 0.1 for YOLOX).
    #[arg(long)]
    pub body_min_score: Option<f64>,
    /// Keep face detections scoring above this (default: the model's, 0.5).
    #[arg(long)]
    pub face_min_score: Option<f64>,
    /// Drop linked tracks with fewer detections than this (default: 2, or 1 when a single
    /// frame is detected: a photo or a folder of unrelated images keeps every detection).
    #[arg(long)]
    pub min_track_len: Option<usize>,
    /// Write the detections so far to `<output>.prefill-checkpoint.json` every N frames.
    #[arg(long, default_value_t = 200)]
    pub checkpoint_every: usize,
    /// Ignore a checkpoint of an interrupted run and start again.
    #[arg(long)]
    pub restart: bool,
}

fn kind_parser(s: &str) -> Result<ModelKind, String> {
    ModelKind::parse(s).ok_or_else(|| {
        format!("unknown model format `{s}`; one of: {}", ModelKind::NAMES.iter().map(|(n, _)| *n).collect::<Vec<_>>().join(", "))
    })
}

/// `A..B` (1-based, inclusive) → 0-based `(first, last)` clamped to the sequence.
pub fn parse_frames(spec: Option<&str>, frame_count: u32) -> anyhow::Result<(u32, u32)> {
    let last_frame = frame_count.saturating_sub(1);
    let Some(spec) = spec else { return Ok((0, last_frame)) };
    let (a, b) = spec.split_once("..").ok_or_else(|| anyhow::anyhow!("--frames {spec}: expected A..B (1-based, inclusive)"))?;
    let num = |s: &str, default: u32| -> anyhow::Result<u32> {
        if s.is_empty() {
            return Ok(default);
        }
        let n: u32 = s.trim().parse().map_err(|_| anyhow::anyhow!("--frames {spec}: `{s}` is not a frame number"))?;
        anyhow::ensure!(n >= 1, "--frames {spec}: frames count from 1");
        Ok(n - 1)
    };
    let (first, last) = (num(a, 0)?, num(b, last_frame)?.min(last_frame));
    anyhow::ensure!(first <= last, "--frames {spec}: the range holds no frame of this {frame_count}-frame sequence");
    Ok((first, last))
}

/// Detections of an interrupted run, with what they were computed with.
#[derive(Deserialize)]
struct Checkpoint {
    key: String,
    frames: Vec<FrameDets>,
}

#[derive(Serialize)]
struct CheckpointRef<'a> {
    key: &'a str,
    frames: &'a [FrameDets],
}

fn checkpoint_path(output: &Path) -> PathBuf {
    let mut s = output.as_os_str().to_owned();
    s.push(".prefill-checkpoint.json");
    PathBuf::from(s)
}

struct Input {
    /// The project file as loaded, when the input was one (its save checks it is unchanged).
    loaded: Option<project::Fingerprint>,
    ds: Dataset,
    /// Folder media paths are relative to.
    base: PathBuf,
    output: PathBuf,
}

fn base_of(p: &Path) -> PathBuf {
    p.parent().filter(|d| !d.as_os_str().is_empty()).unwrap_or(Path::new(".")).to_path_buf()
}

/// The project pre-fill writes: `-o`, else the input project itself, else `<media stem>.footing.json`
/// beside the media.
fn output_of(a: &Args) -> PathBuf {
    if let Some(o) = &a.output {
        return o.clone();
    }
    if a.input.to_string_lossy().ends_with(project::EXTENSION) {
        return a.input.clone();
    }
    let name = a.input.file_stem().map(|s| s.to_string_lossy().into_owned()).unwrap_or_else(|| "sequence".into());
    base_of(&a.input).join(format!("{name}{}", project::EXTENSION))
}

fn open_input(a: &Args) -> anyhow::Result<Input> {
    if a.input.to_string_lossy().ends_with(project::EXTENSION) {
        let (ds, fingerprint) = project::load_with_fingerprint(&a.input)?;
        let output = output_of(a);
        let loaded = (output == a.input).then_some(fingerprint);
        return Ok(Input { ds, base: base_of(&a.input), output, loaded });
    }
    let source = crate::media::open(&a.input)?;
    let name = a.input.file_stem().map(|s| s.to_string_lossy().into_owned()).unwrap_or_else(|| "sequence".into());
    let output = output_of(a);
    let (w, h) = source.size();
    let mut seq = Sequence::new(name.clone(), w, h, source.len(), source.fps());
    // Media is stored relative to the project file, as the app does.
    let out_dir = std::path::absolute(base_of(&output))?;
    let media_abs = std::path::absolute(&a.input)?;
    let rel = media_abs.strip_prefix(&out_dir).map(Path::to_path_buf).unwrap_or(media_abs.clone()).to_string_lossy().into_owned();
    seq.media = if a.input.is_dir() { MediaRef::ImageFolder { path: rel } } else { MediaRef::Video { path: rel } };
    Ok(Input { ds: Dataset { name, sequences: vec![seq] }, base: out_dir, output, loaded: None })
}

fn pick_sequence(ds: &Dataset, which: Option<&str>) -> anyhow::Result<usize> {
    let Some(w) = which else {
        anyhow::ensure!(!ds.sequences.is_empty(), "the project has no sequence");
        return Ok(0);
    };
    if let Some(i) = ds.sequences.iter().position(|s| s.name == w) {
        return Ok(i);
    }
    match w.parse::<usize>() {
        Ok(n) if n >= 1 && n <= ds.sequences.len() => Ok(n - 1),
        _ => anyhow::bail!("no sequence `{w}` (the project has: {})", ds.sequences.iter().map(|s| s.name.as_str()).collect::<Vec<_>>().join(", ")),
    }
}

pub fn run(a: Args, quiet: bool) -> super::CliResult {
    anyhow::ensure!(a.every >= 1, "--every must be at least 1");
    anyhow::ensure!(!(a.no_body && a.no_face), "--no-body and --no-face leave nothing to detect");
    // The project is held from before it is read until it is saved: a pre-fill runs for minutes.
    let _lock = super::lock_project(&output_of(&a), "footing prefill")?;
    let mut input = open_input(&a)?;
    let seq_index = pick_sequence(&input.ds, a.sequence.as_deref())?;
    let seq = &input.ds.sequences[seq_index];
    let media = match &seq.media {
        MediaRef::Video { path } | MediaRef::ImageFolder { path } => input.base.join(path),
        MediaRef::None => anyhow::bail!("sequence `{}` has no media to detect in", seq.name),
    };
    let (first, last) = parse_frames(a.frames.as_deref(), seq.frame_count)?;
    let frames = prefill::frame_list(first, last, a.every);

    let choice = ModelChoice {
        body: (!a.no_body).then(|| model::resolve(&a.body_model, a.body_format)).transpose()?,
        face: (!a.no_face).then(|| model::resolve(&a.face_model, a.face_format)).transpose()?,
        face_embedder: match (&a.face_embedding_model, a.face_embeddings && !a.no_face) {
            (Some(p), _) if !a.no_face => {
                let norm = model::FaceNorm::parse(&a.face_embedding_norm).expect("clap checked the value");
                Some(model::resolve(&p.to_string_lossy(), Some(ModelKind::FaceEmbedding(norm)))?)
            }
            (_, true) => Some(model::resolve(model::DEFAULT_FACE_EMBEDDER, None)?),
            _ => None,
        },
        reid: a.reid_model.as_ref().map(|p| model::resolve(&p.to_string_lossy(), Some(ModelKind::Reid))).transpose()?,
    };
    let mut models = Models::load(&choice, a.threads)?;
    if let (Some(m), Some(s)) = (models.body.as_mut(), a.body_min_score) {
        m.min_score = s;
    }
    if let (Some(m), Some(s)) = (models.face.as_mut(), a.face_min_score) {
        m.min_score = s;
    }
    let source = crate::media::open(&media).with_context(|| format!("sequence `{}`", seq.name))?;

    // Resume: detections of an interrupted run with the same settings are reused.
    let key = checkpoint_key(seq, &choice, &models, &frames);
    let ckpt_path = checkpoint_path(&input.output);
    let mut done: Vec<FrameDets> = Vec::new();
    if !a.restart {
        if let Ok(bytes) = std::fs::read(&ckpt_path) {
            match serde_json::from_slice::<Checkpoint>(&bytes) {
                Ok(c) if c.key == key => done = c.frames,
                _ => eprintln!("note: {} is from other settings; starting again", ckpt_path.display()),
            }
        }
    }
    let todo: Vec<u32> = frames.iter().copied().filter(|f| !done.iter().any(|d| d.frame == *f)).collect();
    if !done.is_empty() {
        eprintln!("resuming: {} of {} frames already detected ({})", done.len(), frames.len(), ckpt_path.display());
    }

    let bar = if quiet { indicatif::ProgressBar::hidden() } else { indicatif::ProgressBar::new(frames.len() as u64) };
    bar.set_style(indicatif::ProgressStyle::with_template("{msg} {bar:40} {pos}/{len} frames  {per_sec}  eta {eta}").expect("valid template"));
    bar.set_message("pre-fill");
    bar.set_position(done.len() as u64);
    let cancel = AtomicBool::new(false);
    let save_checkpoint = |frames: &[FrameDets]| -> bool {
        let c = CheckpointRef { key: &key, frames };
        serde_json::to_vec(&c).is_ok_and(|b| project::write_atomic(&ckpt_path, &b).is_ok())
    };
    let mut all = done;
    let result = prefill::detect(source.as_ref(), &todo, &mut models, &cancel, |fd, n, _| {
        bar.inc(1);
        all.push(fd.clone());
        if n % a.checkpoint_every.max(1) == 0 {
            save_checkpoint(&all);
        }
    });
    bar.finish_and_clear();
    let stats = match result {
        Ok((_, stats)) => stats,
        Err(e) => {
            if !all.is_empty() && save_checkpoint(&all) {
                eprintln!("{} frames kept in {}; run the same command again to resume", all.len(), ckpt_path.display());
            }
            return Err(e.into());
        }
    };
    all.sort_by_key(|d| d.frame);

    let mut landing = Landing::new(seq_index, first, last, a.every, &models);
    landing.min_track_len = a.min_track_len.unwrap_or_else(|| prefill::default_min_track_len(frames.len()));
    let (cmds, summary) = prefill::land(&input.ds.sequences[seq_index], &all, &landing);
    for c in cmds {
        crate::edit::apply(&mut input.ds, c).map_err(|e| anyhow::anyhow!("pre-fill could not land: {e}"))?;
    }
    if input.loaded.is_some() {
        super::save_project(&input.ds, &input.output, input.loaded.as_ref())?;
    } else {
        project::save(&input.ds, &input.output)?;
    }
    let _ = std::fs::remove_file(&ckpt_path);

    let secs = stats.wall.as_secs_f64();
    println!(
        "{}: {} frames detected ({:.1} fps, {:.0}% of the time in inference); {} new persons ({} with body and face), {} detector keyframes, {} proposals",
        input.output.display(),
        stats.frames,
        if secs > 0.0 { stats.frames as f64 / secs } else { 0.0 },
        if secs > 0.0 { 100.0 * stats.in_run.as_secs_f64() / secs } else { 0.0 },
        summary.new_persons,
        summary.paired,
        summary.keyframes,
        summary.proposals
    );
    if summary.replaced > 0 || summary.kept_manual > 0 {
        println!("  replaced {} earlier detector keyframes; left {} detections out where an annotator's box already was", summary.replaced, summary.kept_manual);
    }
    Ok(ExitCode::SUCCESS)
}

fn checkpoint_key(seq: &Sequence, choice: &ModelChoice, models: &Models, frames: &[u32]) -> String {
    let sha = |f: &Option<ModelFile>| f.as_ref().map_or("-".to_string(), |f| f.sha256[..16].to_string());
    let score = |m: &Option<crate::detect::Model>| m.as_ref().map_or("-".to_string(), |m| m.min_score.to_string());
    format!(
        "{}|{}x{}x{}|{}|{}|{}|{}|{}|{}|{}..{}/{}",
        seq.name,
        seq.width,
        seq.height,
        seq.frame_count,
        sha(&choice.body),
        sha(&choice.face),
        sha(&choice.face_embedder),
        sha(&choice.reid),
        score(&models.body),
        score(&models.face),
        frames.first().unwrap_or(&0),
        frames.last().unwrap_or(&0),
        frames.len()
    )
}

//! `footing effort`: keyframes a simulated annotator needs with linear interpolation and with
//! the proposal fill (`crate::effort`).

use std::path::{Path, PathBuf};
use std::process::ExitCode;

use crate::fill::{FillParams, ProposalIndex};
use crate::model::{Dataset, Proposal, Target};

#[derive(clap::Args, Debug)]
pub struct Args {
    /// A project (its ground truth and stored proposals), or a MOT GT file / sequence folder / dataset folder (each sequence's `det/det.txt`, or --proposals).
    pub input: PathBuf,
    /// Proposals from a MOT detection or tracker-results file (ids ignored) instead of the project's stored ones
    /// (default for a MOT sequence: MOTChallenge's public detections, `<seq>/det/det.txt`, where present).
    #[arg(long)]
    pub proposals: Option<PathBuf>,
    #[arg(long, default_value = "body", value_parser = ["body", "face"])]
    pub target: String,
    /// Every filled box must reach this IoU with the ground truth.
    #[arg(long, default_value_t = 0.7)]
    pub iou: f64,
    /// Print `{"linear": {"keyframes", "per_100"}, "proposals": {…}, "ratio", …}`.
    #[arg(long)]
    pub json: bool,
}

fn is_project(input: &Path) -> bool {
    input.to_string_lossy().ends_with(".footing.json")
}

fn load(a: &Args, target: Target) -> anyhow::Result<Dataset> {
    if is_project(&a.input) {
        return super::load_project(&a.input);
    }
    Ok(crate::open::import(&a.input, &crate::formats::ImportOptions::new(target))?.dataset)
}

/// MOTChallenge's public detections beside a sequence's ground truth (`<seq>/det/det.txt`, for
/// the sequence folder or its `gt/gt.txt`): the proposals a MOT sequence brings with it.
fn public_detections(input: &Path) -> Option<PathBuf> {
    let seq = if input.is_dir() { input.to_path_buf() } else { input.parent().filter(|p| p.ends_with("gt"))?.parent()?.to_path_buf() };
    Some(seq.join("det").join("det.txt")).filter(|d| d.is_file())
}

pub fn run(a: Args) -> super::CliResult {
    anyhow::ensure!(a.iou > 0.0 && a.iou <= 1.0, "--iou {}: a threshold in (0, 1]", a.iou);
    let target = Target::parse(&a.target).expect("clap checked the value");
    let mut ds = load(&a, target)?;
    // The file each sequence's proposals come from: --proposals (one sequence), else for MOT
    // input each sequence's public detections (a sequence folder's, or in a dataset folder the
    // sequence's own folder's), else a project's stored proposals.
    let files: Vec<Option<PathBuf>> = match &a.proposals {
        Some(path) => {
            anyhow::ensure!(ds.sequences.len() == 1, "{}: {} sequences; --proposals gives one sequence's proposals", a.input.display(), ds.sequences.len());
            vec![Some(path.clone())]
        }
        None if is_project(&a.input) => vec![None; ds.sequences.len()],
        None if ds.sequences.len() == 1 => vec![public_detections(&a.input)],
        None => ds.sequences.iter().map(|s| public_detections(&a.input.join(&s.name))).collect(),
    };
    if a.proposals.is_none() {
        for path in files.iter().flatten() {
            eprintln!("proposals: {} (MOTChallenge's public detections; --proposals FILE for others)", path.display());
        }
    }
    for (seq, path) in ds.sequences.iter_mut().zip(&files) {
        let Some(path) = path else { continue };
        let rows = crate::formats::mot::read(path)?;
        // MOT frames are 1-based; confidences of some detectors exceed 1 (DPM): clamped.
        seq.proposals = rows
            .iter()
            .filter(|r| r.frame >= 1 && r.bbox.w > 0.0 && r.bbox.h > 0.0)
            .map(|r| {
                // Columns past MOT's three after the confidence are an appearance vector
                // (`frame,-1,x,y,w,h,score,e0,…`, what `footing track --emb-file` reads).
                let feature = (r.tail.len() > 3).then(|| r.tail.iter().map(|&x| x as f32).collect());
                Proposal { target, frame: r.frame - 1, bbox: r.bbox, score: r.conf.clamp(0.0, 1.0), feature }
            })
            .collect();
    }
    let params = FillParams::default();
    let indexed: Vec<_> = ds.sequences.iter().map(|s| (s, ProposalIndex::new(&s.proposals, target, params.per_frame))).collect();
    if indexed.iter().all(|(_, i)| i.is_empty()) {
        if let [Some(path)] = files.as_slice() {
            anyhow::bail!("{}: no boxes to fill from (a MOT file: frame ≥ 1, width and height > 0)", path.display());
        }
        anyhow::bail!(
            "{}: no {} proposals to fill from (pre-fill the project, give --proposals FILE, or keep MOTChallenge's det/det.txt in each sequence's folder)",
            a.input.display(),
            target.name()
        );
    }
    let e = crate::effort::measure(&indexed, target, a.iou, &params);
    anyhow::ensure!(e.boxes > 0, "{}: no {} ground-truth boxes", a.input.display(), target.name());
    if a.json {
        let mut v = serde_json::to_value(&e)?;
        v["target"] = target.name().into();
        println!("{}", serde_json::to_string_pretty(&v)?);
    } else {
        println!("effort at IoU {:.2} ({}): {} ground-truth boxes in {} visible runs", e.iou, target.name(), e.boxes, e.tracks);
        println!("  floor (run ends)      {:>8} keyframes  {:>7.2} per 100 boxes", e.floor.keyframes, e.floor.per_100);
        println!("  linear interpolation  {:>8} keyframes  {:>7.2} per 100 boxes", e.linear.keyframes, e.linear.per_100);
        println!("  proposal fill         {:>8} keyframes  {:>7.2} per 100 boxes", e.proposals.keyframes, e.proposals.per_100);
        println!(
            "  {:.2}x fewer keyframes with the proposals (at most {:.2}x: linear over the floor)",
            e.ratio,
            e.linear.keyframes as f64 / e.floor.keyframes.max(1) as f64
        );
    }
    Ok(ExitCode::SUCCESS)
}

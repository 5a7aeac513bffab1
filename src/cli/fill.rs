//! `footing fill`: fill tracks between their keyframes from the proposals pre-fill stored.

use std::path::PathBuf;
use std::process::ExitCode;

use crate::edit::{self, Command};
use crate::fill::{FillParams, ProposalIndex, fill_track};
use crate::model::Target;

#[derive(clap::Args, Debug)]
pub struct Args {
    pub project: PathBuf,
    /// Only this person (id as the app shows it, P3 → 3).
    #[arg(long)]
    pub person: Option<u32>,
    /// Only this target (default: body and face).
    #[arg(long, value_parser = ["body", "face"])]
    pub target: Option<String>,
    /// Only the gaps between keyframes that meet these frames, 1-based and inclusive: `A..B`.
    #[arg(long)]
    pub frames: Option<String>,
    /// Only the sequence of this name.
    #[arg(long)]
    pub sequence: Option<String>,
    /// Where to save (default: the project itself).
    #[arg(short, long)]
    pub output: Option<PathBuf>,
    /// Report what would be filled without saving.
    #[arg(long)]
    pub dry_run: bool,
}

pub fn run(a: Args, g: super::Global) -> super::CliResult {
    let out = a.output.clone().unwrap_or_else(|| a.project.clone());
    let _lock = if a.dry_run { None } else { Some(super::lock_project(&out, "footing fill", g.force)?) };
    let (mut ds, loaded) = crate::project::load_with_fingerprint(&a.project)?;
    let targets: Vec<Target> = match a.target.as_deref() {
        Some(t) => vec![Target::parse(t).expect("clap checked the value")],
        None => Target::ALL.to_vec(),
    };
    if let Some(name) = &a.sequence {
        anyhow::ensure!(ds.sequences.iter().any(|s| &s.name == name), "{}: no sequence named {name}", a.project.display());
    }
    let params = FillParams::default();
    let (mut gaps, mut frames, mut supported, mut linear, mut without_proposals) = (0usize, 0usize, 0usize, 0usize, 0usize);
    for si in 0..ds.sequences.len() {
        let seq = &ds.sequences[si];
        if a.sequence.as_ref().is_some_and(|n| n != &seq.name) {
            continue;
        }
        let range = match &a.frames {
            Some(spec) => Some(super::prefill::parse_frames(Some(spec), seq.frame_count)?),
            None => None,
        };
        if let Some(id) = a.person {
            anyhow::ensure!(seq.person(id).is_some(), "{}: sequence {} has no person P{id}", a.project.display(), seq.name);
        }
        let indexes: Vec<(Target, ProposalIndex)> = targets.iter().map(|&t| (t, ProposalIndex::new(&seq.proposals, t, params.per_frame))).collect();
        without_proposals += indexes.iter().filter(|(_, idx)| idx.is_empty()).count();
        // Each changed person once, with all its filled tracks: one step per sequence.
        let mut persons = Vec::new();
        for p in seq.persons.iter().filter(|p| a.person.is_none_or(|id| p.id == id)) {
            let mut filled = p.clone();
            for (target, idx) in indexes.iter().filter(|(_, idx)| !idx.is_empty()) {
                let Some((t, s)) = p.track(*target).and_then(|track| fill_track(track, idx, range, &params)) else { continue };
                (gaps, frames, supported, linear) = (gaps + s.gaps, frames + s.frames, supported + s.supported, linear + s.linear);
                *filled.track_mut(*target) = t;
            }
            if &filled != p {
                persons.push((p.id, Some(filled)));
            }
        }
        if !persons.is_empty() {
            edit::apply(&mut ds, Command::Restore { seq: si, persons, tags: None })?;
        }
    }
    if without_proposals > 0 && gaps == 0 {
        anyhow::bail!("{}: no proposals stored to fill from: run `footing prefill` first", a.project.display());
    }
    let share = if frames == 0 { 0.0 } else { 100.0 * supported as f64 / frames as f64 };
    eprintln!("filled {frames} frame(s) in {gaps} gap(s) between keyframes; {supported} ({share:.1} %) supported by a proposal, the rest interpolated");
    if linear > 0 {
        eprintln!("  {linear} gap(s) filled linearly: there the line predicted the track's own keyframes better than the proposals");
    }
    if !a.dry_run && gaps > 0 {
        super::save_loaded(&ds, &a.project, &out, &loaded, g.force)?;
        eprintln!("saved {}", out.display());
    }
    Ok(ExitCode::SUCCESS)
}

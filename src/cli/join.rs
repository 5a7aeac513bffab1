use std::path::PathBuf;
use std::process::ExitCode;

use crate::edit::{self, actions};

/// Join face-only persons to the body-only persons whose head they sit in (what pre-fill's own
/// pairing left, or what corrections made pairable).
#[derive(clap::Args, Debug)]
pub struct Args {
    pub project: PathBuf,
    /// A face joins a body when it sits in the body's head on at least this share of the frames
    /// both are seen.
    #[arg(long, default_value_t = 0.8)]
    pub min_share: f64,
    /// And on at least this many of those frames.
    #[arg(long, default_value_t = 3)]
    pub min_frames: u32,
    /// Join them (one merge each, through the edit layer) and save the project.
    #[arg(long)]
    pub apply: bool,
    /// Where `--apply` saves (default: the project itself; the previous file is kept as .bak).
    #[arg(short, long, requires = "apply")]
    pub output: Option<PathBuf>,
}

pub fn run(a: Args, g: super::Global) -> super::CliResult {
    anyhow::ensure!((0.0..=1.0).contains(&a.min_share), "--min-share {}: a share between 0 and 1", a.min_share);
    let out = a.output.clone().unwrap_or_else(|| a.project.clone());
    let _lock = if a.apply { Some(super::lock_project(&out, "footing join --apply", g.force)?) } else { None };
    let (mut ds, loaded) = crate::project::load_with_fingerprint(&a.project)?;
    let found: Vec<(usize, Vec<actions::Join>)> =
        ds.sequences.iter().enumerate().map(|(i, s)| (i, actions::face_body_joins(s, a.min_share, a.min_frames))).collect();
    let total: usize = found.iter().map(|(_, j)| j.len()).sum();
    for (i, joins) in &found {
        for j in joins {
            println!(
                "{}: P{}'s face into P{} (in its head on {} of {} shared frames, {:.0} %)",
                ds.sequences[*i].name,
                j.face,
                j.body,
                j.in_head,
                j.shared,
                100.0 * j.share()
            );
        }
    }
    if a.apply {
        for (seq, joins) in &found {
            for j in joins {
                edit::apply(&mut ds, j.command(*seq))?;
            }
        }
        super::save_loaded(&ds, &a.project, &out, &loaded, g.force)?;
        eprintln!("joined {total} face(s) to their bodies -> {}", out.display());
    } else {
        eprintln!("{total} join(s); `--apply` makes each face and body one person");
    }
    Ok(ExitCode::SUCCESS)
}

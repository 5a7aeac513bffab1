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

pub fn run(a: Args) -> super::CliResult {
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

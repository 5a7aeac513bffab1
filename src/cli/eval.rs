use std::path::PathBuf;
use std::process::ExitCode;

use crate::eval;
use crate::formats::mot;

#[derive(clap::Args, Debug)]
pub struct Args {
    /// Pairs of files: GT RESULTS [GT RESULTS …], each in MOT layout.
    #[arg(required = true, num_args = 2..)]
    pub files: Vec<PathBuf>,
    /// Print one JSON object with TrackEval's field names, per sequence and COMBINED.
    #[arg(long)]
    pub json: bool,
    /// Frames in each sequence (default: the last frame in either file; seqinfo.ini beside gt/ wins).
    #[arg(long)]
    pub frames: Option<usize>,
}

pub fn run(a: Args) -> super::CliResult {
    if a.files.len() % 2 != 0 {
        anyhow::bail!("eval takes pairs GT RESULTS; got {} paths", a.files.len());
    }
    let mut results = Vec::new();
    for pair in a.files.chunks(2) {
        let (gt_path, tr_path) = (&pair[0], &pair[1]);
        let gt = mot::read(gt_path)?;
        let tr = mot::read(tr_path)?;
        let info = gt_path.parent().and_then(|p| p.parent()).map(|p| p.join("seqinfo.ini")).filter(|p| p.exists());
        let info = info.map(|p| crate::formats::seqinfo::SeqInfo::read(&p)).transpose()?;
        let frames = a.frames.or(info.as_ref().map(|i| i.length as usize));
        let name = info.map(|i| i.name).unwrap_or_else(|| tr_path.file_stem().map_or("seq".into(), |s| s.to_string_lossy().into_owned()));
        let data = eval::prepare(&gt, &tr, frames).map_err(|e| anyhow::anyhow!("{} vs {}: {e}", gt_path.display(), tr_path.display()))?;
        results.push(eval::evaluate(&name, &data));
    }
    let combined = eval::combine(&results);
    if a.json {
        let mut out = serde_json::Map::new();
        for r in &results {
            out.insert(r.name.clone(), r.to_json());
        }
        out.insert("COMBINED".into(), combined.to_json());
        println!("{}", serde_json::to_string_pretty(&out)?);
    } else {
        println!("{:<24} {:>7} {:>7} {:>7} {:>7} {:>7} {:>6}", "sequence", "HOTA", "DetA", "AssA", "IDF1", "MOTA", "IDSW");
        for r in results.iter().chain(std::iter::once(&combined)) {
            let s = r.summary();
            let pct = |k: &str| 100.0 * s[k].as_f64().unwrap_or(0.0);
            println!("{:<24} {:>7.3} {:>7.3} {:>7.3} {:>7.3} {:>7.3} {:>6}", r.name, pct("HOTA"), pct("DetA"), pct("AssA"), pct("IDF1"), pct("MOTA"), s["IDSW"]);
        }
        for r in &results {
            for e in &r.idsw_events {
                let takeover = if e.takeover { "  (ID takeover)" } else { "" };
                println!("IDSW {}  frame {:>6}  person {:>4}  {:>4} → {:<4}{takeover}", r.name, e.frame, e.person, e.from, e.to);
            }
        }
    }
    Ok(ExitCode::SUCCESS)
}

use std::path::PathBuf;
use std::process::ExitCode;

#[derive(clap::Args, Debug)]
pub struct Args {
    pub project: PathBuf,
    #[arg(long)]
    pub json: bool,
}

pub fn run(a: Args) -> super::CliResult {
    let ds = super::load_project(&a.project)?;
    let rows: Vec<serde_json::Value> = ds
        .sequences
        .iter()
        .map(|s| {
            serde_json::json!({
                "name": s.name, "frames": s.frame_count, "fps": s.fps, "width": s.width, "height": s.height,
                "category": s.meta.category, "persons": s.persons.len(), "boxes": s.box_count(),
                "keyframes": s.keyframe_count(), "tags": s.tags.len(),
            })
        })
        .collect();
    if a.json {
        println!("{}", serde_json::to_string_pretty(&rows)?);
        return Ok(ExitCode::SUCCESS);
    }
    println!("{:<24} {:>7} {:>9} {:>8} {:>9} {:>5}  category", "sequence", "frames", "size", "persons", "boxes", "tags");
    for s in &ds.sequences {
        println!(
            "{:<24} {:>7} {:>9} {:>8} {:>9} {:>5}  {}",
            s.name,
            s.frame_count,
            format!("{}x{}", s.width, s.height),
            s.persons.len(),
            s.box_count(),
            s.tags.len(),
            s.meta.category
        );
    }
    Ok(ExitCode::SUCCESS)
}

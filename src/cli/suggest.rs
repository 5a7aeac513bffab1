use std::path::PathBuf;
use std::process::ExitCode;

use crate::edit::{self, Command};

#[derive(clap::Args, Debug)]
pub struct Args {
    pub project: PathBuf,
    /// Print the suggestions as a JSON array (sequence, category, frames 0-based, persons, target, note).
    #[arg(long)]
    pub json: bool,
    /// Add every suggestion as a tag (through the edit layer) and save the project.
    #[arg(long)]
    pub apply: bool,
    /// Where `--apply` saves (default: the project itself; the previous file is kept as .bak).
    #[arg(short, long, requires = "apply")]
    pub output: Option<PathBuf>,
}

pub fn run(a: Args, g: super::Global) -> super::CliResult {
    // --apply writes: hold the lock from before the load, so nobody saves in between.
    let out = a.output.clone().unwrap_or_else(|| a.project.clone());
    let _lock = if a.apply { Some(super::lock_project(&out, "footing suggest --apply", g.force)?) } else { None };
    let (mut ds, loaded) = crate::project::load_with_fingerprint(&a.project)?;
    let found: Vec<(usize, Vec<crate::model::Tag>)> = ds.sequences.iter().enumerate().map(|(i, s)| (i, crate::suggest::suggest(s))).collect();
    if a.json {
        let rows: Vec<serde_json::Value> = found
            .iter()
            .flat_map(|(i, tags)| {
                let seq = ds.sequences[*i].name.clone();
                tags.iter().map(move |t| {
                    serde_json::json!({
                        "sequence": seq, "category": t.category.name(), "first_frame": t.first_frame,
                        "last_frame": t.last_frame, "persons": t.persons, "target": t.target.name(), "note": t.note,
                    })
                })
            })
            .collect();
        println!("{}", serde_json::to_string_pretty(&rows)?);
    } else {
        for (i, tags) in &found {
            for t in tags {
                let persons: Vec<String> = t.persons.iter().map(|p| format!("P{p}")).collect();
                println!(
                    "{}: frames {}..={}: {} ({}, {}): {}",
                    ds.sequences[*i].name,
                    t.first_frame + 1,
                    t.last_frame + 1,
                    t.category,
                    persons.join(" "),
                    t.target.name(),
                    t.note
                );
            }
        }
    }
    let total: usize = found.iter().map(|(_, t)| t.len()).sum();
    if a.apply {
        for (seq, tags) in found {
            for mut tag in tags {
                tag.id = ds.sequences[seq].next_tag_id();
                edit::apply(&mut ds, Command::AddTag { seq, tag })?;
            }
        }
        super::save_loaded(&ds, &a.project, &out, &loaded, g.force)?;
        eprintln!("added {total} tag(s) -> {}", out.display());
    } else {
        eprintln!("{total} suggestion(s); frames are 1-based here, `--apply` adds them as tags");
    }
    Ok(ExitCode::SUCCESS)
}

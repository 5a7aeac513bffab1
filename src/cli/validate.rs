use std::path::PathBuf;
use std::process::ExitCode;

use crate::qa;

#[derive(clap::Args, Debug)]
pub struct Args {
    pub project: PathBuf,
    /// Print the findings as a JSON array.
    #[arg(long)]
    pub json: bool,
}

pub fn run(a: Args) -> super::CliResult {
    let ds = crate::project::load_unchecked(&a.project)?;
    let findings = qa::check_dataset(&ds);
    if a.json {
        println!("{}", serde_json::to_string_pretty(&findings)?);
    } else {
        for f in &findings {
            let frames =
                if f.first_frame == f.last_frame { format!("frame {}", f.first_frame) } else { format!("frames {}..={}", f.first_frame, f.last_frame) };
            println!("{}: {frames}: {}", f.sequence, f.message);
        }
        eprintln!("{} finding(s)", findings.len());
    }
    Ok(if findings.is_empty() { ExitCode::SUCCESS } else { ExitCode::from(1) })
}

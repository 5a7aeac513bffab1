use std::path::PathBuf;
use std::process::ExitCode;

/// The study's tables and figures in one folder: index.html (self-contained), figures as SVG
/// and PNG, tables as CSV, Markdown and LaTeX.
#[derive(clap::Args, Debug)]
pub struct Args {
    pub project: PathBuf,
    /// The report's folder.
    #[arg(short, long)]
    pub output: PathBuf,
    /// Only these configurations (names such as B-GT-BT-30; `*` matches any run of characters, e.g. 'F-*-2500').
    #[arg(long, value_delimiter = ',')]
    pub configs: Vec<String>,
}

pub fn run(a: Args, quiet: bool) -> super::CliResult {
    let ds = super::load_project(&a.project)?;
    let base = a.project.parent().map(std::path::Path::to_path_buf).unwrap_or_default();
    let results = super::grid::run_grid(&ds, &base, quiet, &a.configs)?;
    let written = crate::report::write(&ds, &results, &a.output)?;
    println!("report: {} ({} files, {} configurations)", a.output.join("index.html").display(), written.files.len(), results.len());
    Ok(ExitCode::SUCCESS)
}

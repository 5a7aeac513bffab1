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

/// `*`-glob match of a whole name.
pub(crate) fn glob(pattern: &str, name: &str) -> bool {
    let parts: Vec<&str> = pattern.split('*').collect();
    if parts.len() == 1 {
        return pattern == name;
    }
    let (first, last) = (parts[0], parts[parts.len() - 1]);
    if !name.starts_with(first) || !name[first.len()..].ends_with(last) || name.len() < first.len() + last.len() {
        return false;
    }
    let mut rest = &name[first.len()..name.len() - last.len()];
    for p in &parts[1..parts.len() - 1] {
        match rest.find(p) {
            Some(i) => rest = &rest[i + p.len()..],
            None => return false,
        }
    }
    true
}

pub fn run(a: Args, quiet: bool) -> super::CliResult {
    let ds = super::load_project(&a.project)?;
    let base = a.project.parent().map(std::path::Path::to_path_buf).unwrap_or_default();
    let results = super::grid::run_grid(&ds, &base, quiet, &a.configs)?;
    let written = crate::report::write(&ds, &results, &a.output)?;
    println!("report: {} ({} files, {} configurations)", a.output.join("index.html").display(), written.files.len(), results.len());
    Ok(ExitCode::SUCCESS)
}

#[cfg(test)]
mod tests {
    #[test]
    fn globs_match_whole_names() {
        assert!(super::glob("B-GT-BT-30", "B-GT-BT-30"));
        assert!(!super::glob("B-GT-BT-30", "B-GT-BT-300"));
        assert!(super::glob("F-*-2500", "F-GT-BS-2500"));
        assert!(!super::glob("F-*-2500", "B-GT-BS-2500"));
        assert!(super::glob("*BT*", "B-YX-BT-30"));
    }
}

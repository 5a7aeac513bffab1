//! `footing report`: the study's results from one command — the experiment grid (Table II), the
//! grid by sequence category (Table III), ID switches per failure category per configuration
//! (the failure figure) and a dataset card — as a self-contained HTML page, SVG/PNG figures and
//! CSV/Markdown/LaTeX tables. The numbers are `grid::run`'s, the same `footing grid --json` prints.

pub mod charts;
mod content;
mod html;
pub mod tables;

use std::path::{Path, PathBuf};

pub use content::{card_tables, failure_figure, figures, grid_tables};

use crate::grid::GridResult;
use crate::model::Dataset;

/// What was written, relative to the output folder.
#[derive(Debug, Default)]
pub struct Written {
    pub files: Vec<PathBuf>,
}

/// Write the report of `ds` and its grid results into `out` (created if needed; existing report
/// files in it are replaced, each atomically).
/// Why the report was not written.
#[derive(Debug, thiserror::Error)]
pub enum ReportError {
    #[error("{}: {cause}", path.display())]
    Io { path: PathBuf, cause: String },
    /// A figure that could not be drawn (plotters' own words).
    #[error("{0}")]
    Figure(String),
}

pub fn write(ds: &Dataset, results: &[GridResult], out: &Path) -> Result<Written, ReportError> {
    std::fs::create_dir_all(out).map_err(|e| ReportError::Io { path: out.to_path_buf(), cause: e.to_string() })?;
    let mut tables = grid_tables(results);
    tables.extend(card_tables(ds));
    let figs: Vec<charts::Figure> = figures(ds, results).iter().map(|b| b.render().map_err(ReportError::Figure)).collect::<Result<_, _>>()?;
    let mut written = Written::default();
    let mut put = |name: String, bytes: &[u8]| -> Result<(), ReportError> {
        let path = out.join(&name);
        crate::project::write_atomic(&path, bytes).map_err(|e| ReportError::Io { path, cause: e.to_string() })?;
        written.files.push(PathBuf::from(name));
        Ok(())
    };
    for t in &tables {
        put(format!("{}.csv", t.name), t.to_csv().as_bytes())?;
        put(format!("{}.md", t.name), t.to_markdown().as_bytes())?;
        put(format!("{}.tex", t.name), t.to_latex().as_bytes())?;
    }
    for f in &figs {
        put(format!("{}.svg", f.name), f.svg.as_bytes())?;
        put(format!("{}.png", f.name), &f.png)?;
    }
    put("index.html".into(), html::page(ds, &tables, &figs).as_bytes())?;
    Ok(written)
}

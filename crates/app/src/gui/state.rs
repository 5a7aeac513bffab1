//! What the app's background jobs are doing and what they left: a leaf the panels read (through
//! `PanelCtx`) and the command handlers write, so that neither needs the `App` itself.

use crate::jobs::Job;

use super::{anonymize_job, compare_view, grid_job, prefill_job, preview};

/// Background jobs in flight.
#[derive(Default)]
pub struct Jobs {
    pub preview: Option<Job<preview::Outcome>>,
    pub grid: Option<Job<grid_job::Outcome>>,
    pub prefill: Option<Job<Result<prefill_job::Finished, String>>>,
    pub anonymize: Option<Job<Result<anonymize_job::Outcome, String>>>,
    /// The autosave being written (serialised off the UI thread).
    pub autosave: Option<Job<super::document::Written>>,
}

/// What finished jobs left to show.
#[derive(Default)]
pub struct Results {
    pub preview: Option<preview::Outcome>,
    pub grid: Option<grid_job::Outcome>,
    /// What the last pre-fill did (or why it failed).
    pub prefill_report: Option<String>,
    /// The last anonymised export (or why it failed).
    pub anonymize: Option<Result<anonymize_job::Outcome, String>>,
    /// A second annotation compared with the document ("Compare with...").
    pub compare: Option<compare_view::Loaded>,
}

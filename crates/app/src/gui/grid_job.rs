//! The study's experiment grid on the open dataset, as a background job: every configuration's
//! HOTA / IDF1 / IDSW and its ID switches by tagged failure event (Table II and the failure figure).

use crate::grid::{self, GridResult};
use crate::jobs::{Job, Waker};
use crate::model::Dataset;

pub struct Outcome {
    pub results: Vec<GridResult>,
    /// The annotation revision it was computed on.
    pub revision: u64,
}

pub fn start(ds: Dataset, base: std::path::PathBuf, revision: u64, wake: Option<Waker>) -> std::io::Result<Job<Outcome>> {
    Job::spawn("grid", 0, wake, move |progress| {
        let results = grid::run(&ds, &base, |i, n| progress.set(i, n));
        Outcome { results, revision }
    })
}

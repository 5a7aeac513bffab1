//! "Export anonymised…" from the app: `anonymize::publish` (write, move into place, leak check,
//! report) as a background job with progress and cancel; its report stays for the window to
//! list the leaks (each one a click from its frame).

use std::collections::BTreeSet;
use std::path::PathBuf;
use std::sync::atomic::Ordering;

use crate::anonymize::publish::{LeakOptions, Stage, publish};
use crate::anonymize::write::Report;
use crate::anonymize::{Method, Params};
use crate::jobs::{Job, Waker};
use crate::model::{Dataset, PersonId};

#[derive(Clone, Debug, PartialEq)]
pub struct Settings {
    pub method: Method,
    /// Of the face box's size, on each side.
    pub margin: f64,
    pub dilate: u32,
    /// Persons kept besides those whose consent is recorded.
    pub keep: BTreeSet<PersonId>,
    /// A folder that does not exist yet, or an empty one.
    pub out: PathBuf,
    /// `None`: no leak check.
    pub leak: Option<LeakOptions>,
    /// Cover the faces a detector finds too (`anonymize::Params::detector_pass`).
    pub detector_pass: Option<String>,
}

impl Default for Settings {
    fn default() -> Self {
        Self {
            method: Method::Pixelate,
            margin: 0.2,
            dilate: 3,
            keep: BTreeSet::new(),
            out: PathBuf::new(),
            leak: Some(LeakOptions::default()),
            detector_pass: None,
        }
    }
}

/// What a finished export left: where it is and its report.
pub struct Outcome {
    pub out: PathBuf,
    pub report: Report,
}

/// A running export's stage (0 writing, 1 checking), readable by the window.
pub type StageFlag = std::sync::Arc<std::sync::atomic::AtomicU8>;

pub fn start(ds: Dataset, base: PathBuf, s: &Settings, stage: StageFlag, wake: Option<Waker>) -> std::io::Result<Job<Result<Outcome, String>>> {
    let s = s.clone();
    Job::spawn("anonymize", 0, wake, move |progress| {
        let params = Params { method: s.method, margin: s.margin, dilate: s.dilate, keep: s.keep.clone(), detector_pass: s.detector_pass.clone() };
        let report = publish(&ds, &base, &s.out, &params, s.leak.as_ref(), progress.cancel_flag(), |st, done, total| {
            stage.store(u8::from(st == Stage::Checking), Ordering::Relaxed);
            progress.set(done as usize, total as usize);
        });
        report.map(|report| Outcome { out: s.out.clone(), report }).map_err(|e| format!("{e:#}"))
    })
}

//! The anonymised export from end to end, as `footing export --anonymize` and the app's
//! "Export anonymised…" both run it: the detectors load first (a missing model is an error
//! before a byte is written), the export is written and moved into place, the leak check reads
//! it back, and the report lands beside it.

use std::path::Path;
use std::sync::atomic::AtomicBool;

use super::error::{AnonymizeError, Step as _};

use super::write::{self, Report};
use super::{Params, leaks};
use crate::model::Dataset;

/// The leak check's settings.
#[derive(Clone, Debug, PartialEq)]
pub struct LeakOptions {
    pub detectors: Vec<String>,
    /// Detections at or above this score count.
    pub threshold: f64,
    /// Check every N-th frame.
    pub every: u32,
}

impl Default for LeakOptions {
    fn default() -> Self {
        Self { detectors: leaks::DEFAULT_DETECTORS.map(String::from).to_vec(), threshold: 0.8, every: 1 }
    }
}

/// Where a running export is, for a progress bar.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Stage {
    /// Frames written, over all sequences.
    Writing,
    /// Frames checked, over all sequences.
    Checking,
}

/// Write the anonymised export of `ds` (relative media resolved against `base`) into `out`, check
/// it when `leak` says so, and write `anonymize-report.json`. `progress(stage, done, total)`.
pub fn publish(
    ds: &Dataset,
    base: &Path,
    out: &Path,
    p: &Params,
    leak: Option<&LeakOptions>,
    cancel: &AtomicBool,
    mut progress: impl FnMut(Stage, u64, u64),
) -> Result<Report, AnonymizeError> {
    let mut checker = leak.map(|l| leaks::Checker::load(&l.detectors, l.threshold)).transpose()?;
    let (mut report, published) = write::export(ds, base, out, p, cancel, |d, t| progress(Stage::Writing, d, t))?;
    if let (Some(checker), Some(leak)) = (checker.as_mut(), leak) {
        let every = u64::from(leak.every.max(1));
        let total: u64 = report.sequences.iter().map(|s| u64::from(s.frames).div_ceil(every)).sum();
        let mut before = 0u64;
        for (seq, rep) in published.sequences.iter().zip(&mut report.sequences) {
            let source = crate::media::open(&out.join(&rep.media)).step(|| format!("leak check: reading back {}", rep.media))?;
            let kept = super::kept(seq, p);
            let covered = super::plan(seq, p);
            let check = checker
                .check(seq, source.as_ref(), &kept, &covered, leak.every, cancel, &mut |n| progress(Stage::Checking, before + u64::from(n), total))
                .step(|| format!("{} holds the export without its leak check", out.display()))?;
            before += u64::from(check.frames_checked);
            report.leaks += check.leaks.len();
            rep.leak_check = Some(check);
        }
    }
    write::write_report(out, &report)?;
    Ok(report)
}

//! Evaluation exactly as TrackEval (12c8791, = PyPI trackeval 1.3.0) computes it for one class
//! without preprocessing: HOTA, CLEAR (with every ID switch as an event), Identity and Count,
//! per sequence and combined with TrackEval's rules.

mod assign;
mod clear;
mod data;
pub mod folder;
mod hota;
mod identity;
pub mod layout;
pub mod numpy;
mod report;
pub mod trackeval_files;
mod vace;

pub use assign::Assigner;
pub use clear::{Clear, IdSwitch};
pub use data::{Frames, GroundTruth, Overlap, SequenceData, prepare, prepare_with};
pub use hota::{ALPHAS, Hota};
pub use identity::Identity;
pub use report::{Count, Json, MetricTimes, SequenceResult, combine, evaluate, evaluate_timed};
pub use vace::Vace;

/// `np.finfo(float).eps`, the tolerance TrackEval puts on its thresholds.
pub(crate) const EPS: f64 = f64::EPSILON;

/// scipy's `linear_sum_assignment` minimising `cost` (row-major `rows × cols`): pairs in
/// ascending row order. One-off calls; loops keep an [`Assigner`].
pub fn lsa(cost: &[f64], rows: usize, cols: usize) -> Vec<(usize, usize)> {
    let mut out = Vec::new();
    Assigner::default().minimise(cost, rows, cols, &mut out);
    out
}

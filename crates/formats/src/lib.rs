//! Files: MOT and CVAT read and write, seqinfo, labels, the sidecar (`formats`), and the
//! project store — save, autosave, the lock and the fingerprint (`project`).

pub mod formats;
pub mod project;

// The layers below, under the names the modules use (`crate::model::…`).
pub use footing_fs::{atomic, limits, pages, paths};
pub use footing_model::{edit, generate, model, names};

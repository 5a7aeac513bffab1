//! The desktop app (egui/eframe): panels over a narrow context, one command queue drained once
//! per frame, background jobs (`jobs`).

pub mod gui;
pub mod jobs;

// The layers below, under the names the modules use (`crate::model::…`).
pub use footing_detect::{anonymize, detect, open, setup, synth};
pub use footing_eval::{compare, eval, failures, grid, report, track};
pub use footing_formats::{formats, project};
pub use footing_fs::paths;
pub use footing_media::media;
pub use footing_model::{edit, fill, generate, model, qa, suggest};

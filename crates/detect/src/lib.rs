//! What runs models and touches the outside world: detectors through ONNX Runtime and pre-fill
//! (`detect`), fetching what Footing runs but does not build (`setup`), the anonymised export
//! (`anonymize`), the synthetic sample scene (`synth`), and opening anything a user points at
//! (`open`).

pub mod anonymize;
pub mod detect;
pub mod open;
pub mod setup;
pub mod synth;

// The layers below, under the names the modules use (`crate::model::…`).
pub use footing_eval::{eval, track};
pub use footing_formats::{formats, project};
pub use footing_fs::paths;
pub use footing_media::media;
pub use footing_model::{edit, generate, model, names, suggest};

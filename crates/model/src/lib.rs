//! The data and the only way to change it. `model` holds the dataset; `edit` is the one
//! way annotations change (commands with inverses, history, invariants, the actions the app's
//! keys run); `fill` is the proposal fill those actions use; `names` turns names into path
//! components; `generate`, `suggest` and `qa` read the model only.

pub mod edit;
pub mod fill;
pub mod generate;
pub mod model;
pub mod names;
pub mod qa;
pub mod suggest;

// The layer below, under the name the modules use (`crate::limits`).
pub use footing_fs::limits;

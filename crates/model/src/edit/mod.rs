//! The edit layer: the only way annotations change. Commands carry their inverse (undo/redo),
//! and the invariants are checked before a change lands.

pub mod actions;
mod commands;
mod history;
pub mod invariants;

pub use commands::{Command, EditError, apply};
pub use history::History;

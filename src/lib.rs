//! Footing: ground truth for tracking people's bodies and faces in egocentric robot video.
//!
//! The library is GUI-free. `model` holds the data, `edit` is the only way to change it,
//! `project` and `formats` read and write files, `track` and `eval` run and score trackers.

pub mod anonymize;
pub mod cli;
pub mod compare;
pub mod detect;
pub mod edit;
pub mod effort;
pub mod eval;
pub mod failures;
pub mod fill;
pub mod formats;
pub mod generate;
pub mod grid;
#[cfg(feature = "gui")]
pub mod gui;
pub mod jobs;
pub mod limits;
pub mod media;
pub mod model;
pub mod names;
pub mod open;
pub mod pages;
pub mod paths;
pub mod project;
pub mod qa;
pub mod report;
pub mod setup;
pub mod suggest;
pub mod synth;
pub mod track;

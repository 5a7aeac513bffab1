//! The end-to-end tests: one binary (linking 25 was most of CI's build time), one module per
//! area, sharing `common`. `cargo test --test main AREA::` runs one area.

mod common;

mod anonymize;
mod architecture;
mod cli;
mod compare;
mod cvat_images;
mod detect;
mod discover;
mod edit_layer;
mod eval_cases;
mod eval_reference;
mod fault_drills;
mod fill;
mod gui;
mod gui_snapshot;
mod hostile_names;
mod lap_reference;
mod malformed;
mod media;
mod no_panic;
mod outside;
mod prefill;
mod report;
mod roundtrips;
mod sample_data;
mod schema;
mod suggest;
mod tracker_reference;

//! What an autosave costs the UI thread and what its writer thread does, on a project:
//! `cargo run --release --example autosave_cost -- PROJECT` (docs/benchmarks.md). The app's
//! autosave copies the dataset on the UI thread and serialises and writes the copy on another.

use std::time::Instant;

fn main() {
    let path = std::env::args().nth(1).expect("usage: autosave_cost PROJECT");
    let ds = footing::project::load(std::path::Path::new(&path)).expect("a project");
    let boxes: u64 = ds.sequences.iter().map(|s| s.box_count()).sum();
    let mut best = [f64::MAX; 2];
    for _ in 0..3 {
        let t = Instant::now();
        let copy = ds.clone();
        best[0] = best[0].min(t.elapsed().as_secs_f64());
        let t = Instant::now();
        let bytes = footing::project::to_json(&copy);
        let out = std::env::temp_dir().join("footing-autosave-cost.autosave");
        footing::project::write_atomic(&out, &bytes).expect("written");
        best[1] = best[1].min(t.elapsed().as_secs_f64());
        let _ = std::fs::remove_file(out);
    }
    println!("{path}: {boxes} boxes; UI thread (the copy) {:.0} ms, writer thread (serialise + write) {:.0} ms, best of 3", best[0] * 1e3, best[1] * 1e3);
}

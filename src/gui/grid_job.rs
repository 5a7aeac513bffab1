//! The study's experiment grid on the open dataset, on a background thread: every configuration's
//! HOTA / IDF1 / IDSW and its ID switches by tagged failure event (Table II and the failure figure).

use std::sync::Arc;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::mpsc::{Receiver, channel};

use crate::grid::{self, GridResult};
use crate::model::Dataset;

pub struct Outcome {
    pub results: Vec<GridResult>,
    /// The annotation revision it was computed on.
    pub revision: u64,
}

pub struct Job {
    rx: Receiver<Outcome>,
    /// Configurations finished and in all (0 until the thread has counted them).
    pub done: Arc<AtomicUsize>,
    pub total: Arc<AtomicUsize>,
}

impl Job {
    pub fn start(ds: Dataset, base: std::path::PathBuf, revision: u64, ctx: Option<egui::Context>) -> Job {
        let (tx, rx) = channel();
        let (done, total) = (Arc::new(AtomicUsize::new(0)), Arc::new(AtomicUsize::new(0)));
        let (d, t) = (done.clone(), total.clone());
        std::thread::Builder::new()
            .name("footing-grid".into())
            .spawn(move || {
                let results = grid::run(&ds, &base, |i, n| {
                    d.store(i, Ordering::Relaxed);
                    t.store(n, Ordering::Relaxed);
                    if let Some(ctx) = &ctx {
                        ctx.request_repaint();
                    }
                });
                let _ = tx.send(Outcome { results, revision });
                if let Some(ctx) = ctx {
                    ctx.request_repaint();
                }
            })
            .expect("spawn grid thread");
        Job { rx, done, total }
    }

    pub fn poll(&self) -> Option<Outcome> {
        self.rx.try_recv().ok()
    }

    pub fn progress(&self) -> (usize, usize) {
        (self.done.load(Ordering::Relaxed), self.total.load(Ordering::Relaxed))
    }
}

//! Background work in one place: a job runs a closure on its own thread, reports progress,
//! can be cancelled, and hands back its result (or the panic that ended it). The app's tracker
//! preview, experiment grid and pre-fill all run as jobs; a waker (the GUI passes "repaint")
//! is called on every progress step and once at the end, so nobody polls on a timer.

use std::sync::Arc;
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::sync::mpsc::{Receiver, TryRecvError, channel};

/// Called from the job's thread when there is something new to show.
pub type Waker = Arc<dyn Fn() + Send + Sync>;

/// What a running job shares with whoever started it.
pub struct Progress {
    done: AtomicUsize,
    total: AtomicUsize,
    cancel: AtomicBool,
    wake: Option<Waker>,
}

impl Progress {
    fn new(wake: Option<Waker>) -> Self {
        Self { done: AtomicUsize::new(0), total: AtomicUsize::new(0), cancel: AtomicBool::new(false), wake }
    }

    /// `done` of `total` steps finished; wakes the UI.
    pub fn set(&self, done: usize, total: usize) {
        self.total.store(total, Ordering::Relaxed);
        self.done.store(done, Ordering::Relaxed);
        self.wake();
    }

    pub fn get(&self) -> (usize, usize) {
        (self.done.load(Ordering::Relaxed), self.total.load(Ordering::Relaxed))
    }

    pub fn is_cancelled(&self) -> bool {
        self.cancel.load(Ordering::Relaxed)
    }

    /// The flag itself, for library code that takes `&AtomicBool` (pre-fill's detector loop).
    pub fn cancel_flag(&self) -> &AtomicBool {
        &self.cancel
    }

    pub fn wake(&self) {
        if let Some(w) = &self.wake {
            w();
        }
    }
}

/// A job's end: its value, or the message of the panic that stopped it.
pub type Finished<T> = Result<T, String>;

pub struct Job<T> {
    rx: Receiver<Finished<T>>,
    progress: Arc<Progress>,
    name: &'static str,
}

impl<T: Send + 'static> Job<T> {
    /// Run `work` on a thread named `footing-<name>`; `total` is the step count known up front
    /// (0 when the job counts for itself).
    pub fn spawn(name: &'static str, total: usize, wake: Option<Waker>, work: impl FnOnce(&Progress) -> T + Send + 'static) -> std::io::Result<Self> {
        let (tx, rx) = channel();
        let progress = Arc::new(Progress::new(wake));
        progress.total.store(total, Ordering::Relaxed);
        let p = progress.clone();
        std::thread::Builder::new().name(format!("footing-{name}")).spawn(move || {
            // A panic in the work is the job's failure, shown to the user, not a job that never ends.
            let out = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| work(&p))).map_err(|e| panic_message(&*e));
            let _ = tx.send(out);
            p.wake();
        })?;
        Ok(Self { rx, progress, name })
    }
}

impl<T> Job<T> {
    /// The result once the job has ended (once: later calls give `None`).
    pub fn poll(&self) -> Option<Finished<T>> {
        match self.rx.try_recv() {
            Ok(v) => Some(v),
            Err(TryRecvError::Empty) => None,
            Err(TryRecvError::Disconnected) => Some(Err(format!("{}: the job ended without a result", self.name))),
        }
    }

    /// Block until the job ends (the CLI, tests and benchmarks).
    pub fn wait(self) -> Finished<T> {
        self.rx.recv().unwrap_or_else(|_| Err(format!("{}: the job ended without a result", self.name)))
    }

    /// Steps done and in all.
    pub fn progress(&self) -> (usize, usize) {
        self.progress.get()
    }

    /// Ask the job to stop; it decides where (pre-fill: after the current frame).
    pub fn cancel(&self) {
        self.progress.cancel.store(true, Ordering::Relaxed);
    }

    pub fn name(&self) -> &'static str {
        self.name
    }
}

fn panic_message(e: &(dyn std::any::Any + Send)) -> String {
    if let Some(s) = e.downcast_ref::<&str>() {
        return format!("internal error: {s}");
    }
    if let Some(s) = e.downcast_ref::<String>() {
        return format!("internal error: {s}");
    }
    "internal error (panic)".into()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_job_reports_progress_its_result_and_wakes_the_caller() {
        let wakes = Arc::new(AtomicUsize::new(0));
        let w = wakes.clone();
        let job = Job::spawn("t", 3, Some(Arc::new(move || _ = w.fetch_add(1, Ordering::Relaxed))), |p| {
            for i in 1..=3 {
                p.set(i, 3);
            }
            7
        })
        .unwrap();
        assert_eq!(job.wait(), Ok(7));
        // The last wake comes just after the result is sent (so a woken UI finds it).
        let deadline = std::time::Instant::now() + std::time::Duration::from_secs(5);
        while wakes.load(Ordering::Relaxed) < 4 && std::time::Instant::now() < deadline {
            std::thread::yield_now();
        }
        assert_eq!(wakes.load(Ordering::Relaxed), 4, "three steps and the end");
    }

    #[test]
    fn cancel_is_seen_by_the_work() {
        let (go_tx, go_rx) = channel::<()>();
        let job = Job::spawn("t", 0, None, move |p| {
            go_rx.recv().unwrap();
            p.is_cancelled()
        })
        .unwrap();
        assert_eq!(job.poll(), None, "still running");
        job.cancel();
        go_tx.send(()).unwrap();
        assert_eq!(job.wait(), Ok(true));
    }

    #[test]
    fn a_panic_is_the_jobs_error_not_a_job_that_never_ends() {
        let job = Job::<u32>::spawn("t", 0, None, |_| panic!("boom")).unwrap();
        let e = job.wait().unwrap_err();
        assert!(e.contains("boom"), "{e}");
    }
}

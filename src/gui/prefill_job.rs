//! Pre-fill from the app: the detectors run on a background thread (progress, cancel); their
//! detections land through the edit layer on the UI thread when they arrive, against the
//! annotations as they are then, so edits made meanwhile are respected.

use std::path::PathBuf;
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::sync::mpsc::{Receiver, channel};

use crate::detect::model::{self, ModelKind};
use crate::detect::prefill::{self, FrameDets, Landing, ModelChoice, Models, RunStats};

#[derive(Clone, Debug, PartialEq)]
pub struct Settings {
    pub body: bool,
    pub face: bool,
    /// Registry name of the face detector (RetinaFace or YuNet).
    pub face_model: String,
    pub face_embeddings: bool,
    pub every: u32,
    /// Only the timeline selection (else the whole sequence).
    pub selection_only: bool,
    pub threads: usize,
}

impl Default for Settings {
    fn default() -> Self {
        Self {
            body: true,
            face: true,
            face_model: model::DEFAULT_FACE_MODEL.into(),
            face_embeddings: false,
            every: 1,
            selection_only: false,
            threads: 2,
        }
    }
}

/// What the thread hands back.
pub struct Finished {
    pub frames: Vec<FrameDets>,
    pub stats: RunStats,
    /// How to land them (model names, range, step).
    pub landing: Landing,
}

pub struct Job {
    rx: Receiver<Result<Finished, String>>,
    cancel: Arc<AtomicBool>,
    done: Arc<AtomicUsize>,
    pub total: usize,
    pub seq: usize,
}

impl Job {
    /// Start detecting on `media` frames `first..=last` of sequence `seq`.
    pub fn start(media: PathBuf, seq: usize, first: u32, last: u32, s: &Settings, ctx: Option<egui::Context>) -> Job {
        let (tx, rx) = channel();
        let cancel = Arc::new(AtomicBool::new(false));
        let done = Arc::new(AtomicUsize::new(0));
        let frames = prefill::frame_list(first, last, s.every);
        let total = frames.len();
        let s = s.clone();
        let (cancel2, done2) = (cancel.clone(), done.clone());
        let wake = move || {
            if let Some(c) = &ctx {
                c.request_repaint();
            }
        };
        std::thread::Builder::new()
            .name("footing-prefill".into())
            .spawn(move || {
                let run = || -> Result<Finished, String> {
                    let resolve = |name: &str| model::resolve(name, None).map_err(|e| e.to_string());
                    let choice = ModelChoice {
                        body: s.body.then(|| resolve(model::DEFAULT_BODY_MODEL)).transpose()?,
                        face: s.face.then(|| resolve(&s.face_model)).transpose()?,
                        face_embedder: (s.face && s.face_embeddings).then(|| resolve(model::DEFAULT_FACE_EMBEDDER)).transpose()?,
                        reid: None,
                    };
                    if let Some(f) = &choice.face {
                        if f.kind == ModelKind::SFace {
                            return Err("the face model must be a detector".into());
                        }
                    }
                    let mut models = Models::load(&choice, s.threads).map_err(|e| e.to_string())?;
                    let source = crate::media::open(&media).map_err(|e| e.to_string())?;
                    let (dets, stats) = prefill::detect(source.as_ref(), &frames, &mut models, &cancel2, |_, n, _| {
                        done2.store(n, Ordering::Relaxed);
                        wake();
                    })
                    .map_err(|e| e.to_string())?;
                    let mut landing = Landing::new(seq, first, last, s.every, &models);
                    landing.min_track_len = crate::detect::prefill::default_min_track_len(frames.len());
                    Ok(Finished { frames: dets, stats, landing })
                };
                let _ = tx.send(run());
                wake();
            })
            .expect("spawning a thread");
        Job { rx, cancel, done, total, seq }
    }

    pub fn progress(&self) -> (usize, usize) {
        (self.done.load(Ordering::Relaxed), self.total)
    }

    pub fn cancel(&self) {
        self.cancel.store(true, Ordering::Relaxed);
    }

    pub fn poll(&self) -> Option<Result<Finished, String>> {
        self.rx.try_recv().ok()
    }
}

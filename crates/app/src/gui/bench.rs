//! `footing bench --ui`: the CPU cost of one UI frame of the real app — layout, painting and
//! tessellation (everything but the GPU upload) — while it plays a 640×480 video with 30 boxes
//! on screen. The frame's texture changes on every UI frame, as in playback.

use std::path::Path;
use std::time::{Duration, Instant};

use crate::model::{BBox, Dataset, Keyframe, MediaRef, Person, Sequence, Track};

use super::{App, Document};

pub struct UiFrameTimes {
    pub frames: usize,
    pub mean: Duration,
    pub p95: Duration,
    pub max: Duration,
    /// UI frames in which a newly decoded video frame was uploaded.
    pub texture_updates: usize,
}

/// 15 persons with a body and a face each over `video` (640×480 expected).
fn doc(video: &Path, frames: u32) -> Document {
    let mut seq = Sequence::new("bench", 640, 480, frames, 25.0);
    seq.media = MediaRef::Video { path: video.to_string_lossy().into_owned() };
    for id in 1..=15u32 {
        let x = f64::from(id % 5) * 120.0 + 10.0;
        let y = f64::from(id / 5) * 140.0 + 10.0;
        let mut p = Person::new(id);
        let body = |dx: f64| BBox::new(x + dx, y, 60.0, 120.0);
        p.body = Some(Track::new(vec![Keyframe::new(0, body(0.0)), Keyframe::new(frames - 1, body(40.0))]));
        let face = |dx: f64| BBox::new(x + 20.0 + dx, y + 5.0, 20.0, 24.0);
        p.face = Some(Track::new(vec![Keyframe::new(0, face(0.0)), Keyframe::new(frames - 1, face(40.0))]));
        seq.persons.push(p);
    }
    Document::new(Dataset { name: "bench".into(), sequences: vec![seq] }, None, std::path::PathBuf::new())
}

/// The generated 45,000-frame dataset: 20 sequences of 2,250 frames, 10 persons with a body and
/// a face, a keyframe on every frame (as imported MOT ground truth has).
fn generated() -> Document {
    let spec = crate::generate::Spec { sequences: 20, frames: 2_250, persons: 10, key_every: 1, ..Default::default() };
    Document::new(crate::generate::dataset(&spec), None, std::path::PathBuf::new())
}

/// UI frames over [`generated`] with every panel and window open and a tracker preview shown,
/// one frame further on each UI frame (what playback or holding → does).
pub fn run_dataset(frames: usize) -> Result<UiFrameTimes, super::AppError> {
    let mut app = App::new(generated());
    app.open_all_panels();
    // The tracker preview shown, run as the panel runs it and landed as the frame loop lands it.
    app.push(super::UiCommand::RunPreview(Default::default()));
    app.drain();
    let deadline = Instant::now() + Duration::from_secs(120);
    while app.jobs.preview.is_some() && Instant::now() < deadline {
        std::thread::sleep(Duration::from_millis(5));
        app.poll_jobs();
    }
    if app.results.preview.is_none() {
        return Err(super::AppError::Bench(format!("the tracker preview did not finish: {}", app.status)));
    }
    // The suggested-tags list open too (it is drawn on the timeline as well).
    app.push(super::UiCommand::ShowSuggestions(true));
    let n = app.sequence_len();
    time_frames(&mut app, frames, |app, k| seek(app, (k as u32 + 1) % n), false)
}

/// Go to `frame` before the next UI frame, through the command a key would push.
fn seek(app: &mut App, frame: u32) {
    app.push(super::UiCommand::Seek(frame));
    app.drain();
}

fn time_frames(app: &mut App, frames: usize, mut step: impl FnMut(&mut App, usize), paced: bool) -> Result<UiFrameTimes, super::AppError> {
    let ctx = egui::Context::default();
    let input = || egui::RawInput { screen_rect: Some(egui::Rect::from_min_size(egui::Pos2::ZERO, egui::vec2(1400.0, 900.0))), ..Default::default() };
    let frame_once = |app: &mut App| {
        let out = ctx.run_ui(input(), |ui| app.ui(ui));
        let prims = ctx.tessellate(out.shapes, out.pixels_per_point);
        std::hint::black_box(prims);
    };
    // Warm up: fonts, the first decoded frame.
    for _ in 0..10 {
        frame_once(app);
    }
    let deadline = Instant::now() + Duration::from_secs(30);
    while app.frames.media.is_some() && !app.texture_is_current() && Instant::now() < deadline {
        std::thread::sleep(Duration::from_millis(5));
        frame_once(app);
    }
    let mut times = Vec::with_capacity(frames);
    let mut texture_updates = 0;
    for k in 0..frames {
        if paced {
            // Playback pace: 25 fps, so the decoder (another thread) keeps ahead as in the app.
            std::thread::sleep(Duration::from_millis(40));
        }
        step(app, k);
        let t = Instant::now();
        frame_once(app);
        times.push(t.elapsed());
        texture_updates += usize::from(app.frames.media.is_some() && app.texture_is_current());
    }
    times.sort();
    let mean = times.iter().sum::<Duration>() / times.len().max(1) as u32;
    Ok(UiFrameTimes { frames, mean, p95: times[(times.len() * 95 / 100).min(times.len() - 1)], max: *times.last().unwrap_or(&Duration::ZERO), texture_updates })
}

pub fn run(video: &Path, frames: usize) -> Result<UiFrameTimes, super::AppError> {
    let n = crate::media::open(video)?.len();
    let mut app = App::new(doc(video, n));
    time_frames(&mut app, frames, |app, k| seek(app, (k as u32 + 1) % n), true)
}

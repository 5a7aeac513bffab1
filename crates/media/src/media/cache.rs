//! A memory-bounded LRU of decoded frames, filled by a background thread that decodes ahead of
//! the playhead (and around seeks), so the UI thread only ever looks up.

use std::collections::{HashMap, VecDeque};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, Condvar, Mutex};
use std::thread::JoinHandle;

use super::{Frame, FrameSource, MediaError};

/// The decoded-frame cache's budget: `FOOTING_FRAME_CACHE_MB` (at least 16), default 512 MiB —
/// 85 frames of 1080p RGB, 580 of 640×480.
pub fn frame_cache_bytes() -> usize {
    std::env::var("FOOTING_FRAME_CACHE_MB").ok().and_then(|v| v.trim().parse::<usize>().ok()).map_or(512, |mb| mb.max(16)) << 20
}

pub struct FrameCache {
    budget: usize,
    used: usize,
    frames: HashMap<u32, Result<Frame, MediaError>>,
    /// Least recently used first.
    order: VecDeque<u32>,
}

fn cost(f: &Result<Frame, MediaError>) -> usize {
    f.as_ref().map_or(64, |img| img.as_raw().len())
}

impl FrameCache {
    pub fn new(budget_bytes: usize) -> Self {
        Self { budget: budget_bytes, used: 0, frames: HashMap::new(), order: VecDeque::new() }
    }

    pub fn get(&mut self, index: u32) -> Option<Result<Frame, MediaError>> {
        let hit = self.frames.get(&index).cloned()?;
        self.touch(index);
        Some(hit)
    }

    pub fn contains(&self, index: u32) -> bool {
        self.frames.contains_key(&index)
    }

    /// The decoded frame closest to `index` (the earlier one on a tie), without touching the
    /// LRU order: what the canvas shows while scrubbing until the exact frame arrives.
    pub fn nearest(&self, index: u32) -> Option<(u32, Frame)> {
        self.frames.iter().filter_map(|(&k, f)| f.as_ref().ok().map(|f| (k, f))).min_by_key(|(k, _)| (k.abs_diff(index), *k)).map(|(k, f)| (k, f.clone()))
    }

    fn touch(&mut self, index: u32) {
        if let Some(pos) = self.order.iter().position(|&i| i == index) {
            self.order.remove(pos);
        }
        self.order.push_back(index);
    }

    pub fn insert(&mut self, index: u32, frame: Result<Frame, MediaError>) {
        if let Some(old) = self.frames.insert(index, frame) {
            self.used -= cost(&old);
        }
        self.used += cost(&self.frames[&index]);
        self.touch(index);
        while self.used > self.budget && self.order.len() > 1 {
            let victim = self.order.pop_front().expect("len > 1");
            if let Some(old) = self.frames.remove(&victim) {
                self.used -= cost(&old);
            }
        }
    }

    pub fn used_bytes(&self) -> usize {
        self.used
    }

    pub fn len(&self) -> usize {
        self.frames.len()
    }

    pub fn is_empty(&self) -> bool {
        self.frames.is_empty()
    }
}

struct Shared {
    cache: Mutex<FrameCache>,
    /// (playhead, direction): where to decode around; nothing is decoded before the first
    /// request (a sequence opened at frame 180 does not decode frames 0… first).
    want: Mutex<Option<(u32, i32)>>,
    wake: Condvar,
    stop: AtomicBool,
}

/// Owns a frame source and a thread that keeps the cache filled around the playhead.
pub struct Prefetcher {
    shared: Arc<Shared>,
    source: Arc<dyn FrameSource>,
    thread: Option<JoinHandle<()>>,
    /// Frames decoded ahead of the playhead in the play direction.
    pub ahead: u32,
}

impl Prefetcher {
    pub fn new(source: Arc<dyn FrameSource>, budget_bytes: usize, ahead: u32) -> Self {
        let shared =
            Arc::new(Shared { cache: Mutex::new(FrameCache::new(budget_bytes)), want: Mutex::new(None), wake: Condvar::new(), stop: AtomicBool::new(false) });
        let (s, src) = (shared.clone(), source.clone());
        let thread = std::thread::Builder::new().name("footing-prefetch".into()).spawn(move || worker(&s, src.as_ref(), ahead)).expect("spawn prefetch thread");
        Self { shared, source, thread: Some(thread), ahead }
    }

    pub fn source(&self) -> &Arc<dyn FrameSource> {
        &self.source
    }

    /// Tell the decoder where the playhead is and which way it moves (+1, -1, or 0 for a seek).
    pub fn request(&self, index: u32, direction: i32) {
        *self.shared.want.lock().expect("want lock") = Some((index, direction));
        self.shared.wake.notify_one();
    }

    /// The frame if it is decoded already; never blocks on decoding.
    pub fn try_get(&self, index: u32) -> Option<Result<Frame, MediaError>> {
        self.shared.cache.lock().expect("cache lock").get(index)
    }

    /// The decoded frame nearest to `index` (see `FrameCache::nearest`).
    pub fn nearest(&self, index: u32) -> Option<(u32, Frame)> {
        self.shared.cache.lock().expect("cache lock").nearest(index)
    }

    /// Decode on this thread if needed (for the CLI and tests; the UI uses `try_get`).
    pub fn get_blocking(&self, index: u32) -> Result<Frame, MediaError> {
        if let Some(f) = self.try_get(index) {
            return f;
        }
        let f = self.source.frame(index).map(Arc::new);
        self.shared.cache.lock().expect("cache lock").insert(index, f.clone());
        f
    }

    pub fn cached(&self) -> (usize, usize) {
        let c = self.shared.cache.lock().expect("cache lock");
        (c.len(), c.used_bytes())
    }
}

impl Drop for Prefetcher {
    fn drop(&mut self) {
        self.shared.stop.store(true, Ordering::Relaxed);
        self.shared.wake.notify_all();
        if let Some(t) = self.thread.take() {
            let _ = t.join();
        }
    }
}

/// Frames to have around the playhead, most urgent first.
fn wanted(index: u32, direction: i32, ahead: u32, len: u32) -> Vec<u32> {
    let mut out = vec![index];
    let step = if direction < 0 { -1i64 } else { 1 };
    for k in 1..=i64::from(ahead) {
        out.push((i64::from(index) + step * k).clamp(0, i64::from(len) - 1) as u32);
        if direction == 0 && k <= 4 {
            out.push((i64::from(index) - k).max(0) as u32);
        }
    }
    out.dedup();
    out
}

/// Frames decoded in one forward run to fill the frames behind the playhead, at most: stepping
/// backwards then starts one decoder per run, not one per frame (each start decodes from the
/// GOP's keyframe). Bounded by a quarter of the cache so a run never evicts itself.
const BACK_RUN: u32 = 24;

/// The next frames to decode, `first..=last` in forward order: the first wanted frame not in the
/// cache, alone when it is at or ahead of the playhead (the running decoder streams on), with
/// the frames before it when it is behind.
fn next_run(index: u32, direction: i32, ahead: u32, len: u32, back_run: u32, cached: impl Fn(u32) -> bool) -> Option<(u32, u32)> {
    let missing = wanted(index, direction, ahead, len).into_iter().find(|&i| !cached(i))?;
    if missing >= index {
        return Some((missing, missing));
    }
    let mut first = missing.saturating_sub(back_run.max(1) - 1);
    while first < missing && cached(first) {
        first += 1;
    }
    Some((first, missing))
}

fn worker(shared: &Shared, source: &dyn FrameSource, ahead: u32) {
    let len = source.len();
    if len == 0 {
        return;
    }
    let (w, h) = source.size();
    let frame_bytes = (w as usize * h as usize * 3).max(1);
    let budget = shared.cache.lock().expect("cache lock").budget;
    let back_run = BACK_RUN.min((budget / 4 / frame_bytes) as u32).max(1);
    while !shared.stop.load(Ordering::Relaxed) {
        let want = *shared.want.lock().expect("want lock");
        let run = want.and_then(|(index, direction)| {
            next_run(index.min(len - 1), direction, ahead, len, back_run, |i| shared.cache.lock().expect("cache lock").contains(i))
        });
        let index = want.map_or(0, |w| w.0.min(len - 1));
        match run {
            Some((first, last)) => {
                for i in first..=last {
                    if i < last && shared.cache.lock().expect("cache lock").contains(i) {
                        continue;
                    }
                    let f = source.frame(i).map(Arc::new);
                    shared.cache.lock().expect("cache lock").insert(i, f);
                    // The playhead jumped away from this run: serve it first.
                    let now = shared.want.lock().expect("want lock").map_or(index, |w| w.0);
                    if shared.stop.load(Ordering::Relaxed) || (now != index && !(first..=last.saturating_add(ahead)).contains(&now)) {
                        break;
                    }
                }
            }
            None => {
                let guard = shared.want.lock().expect("want lock");
                if *guard == want && !shared.stop.load(Ordering::Relaxed) {
                    let _ = shared.wake.wait_timeout(guard, std::time::Duration::from_millis(200));
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_cache_stays_within_its_budget_and_evicts_the_oldest() {
        let frame = |v: u8| Ok(Arc::new(image::RgbImage::from_pixel(10, 10, image::Rgb([v, v, v]))));
        let mut c = FrameCache::new(3 * 300);
        for i in 0..3 {
            c.insert(i, frame(i as u8));
        }
        c.get(0); // 0 becomes the most recent
        c.insert(3, frame(3));
        assert!(c.used_bytes() <= 900);
        assert!(c.contains(0) && !c.contains(1) && c.contains(3));
    }

    #[test]
    fn prefetch_looks_ahead_in_the_play_direction() {
        assert_eq!(wanted(10, 1, 3, 100), vec![10, 11, 12, 13]);
        assert_eq!(wanted(10, -1, 2, 100), vec![10, 9, 8]);
        assert_eq!(wanted(99, 1, 2, 100), vec![99]);
    }

    #[test]
    fn frames_behind_the_playhead_come_as_one_forward_run() {
        let none = |_| false;
        assert_eq!(next_run(50, 1, 3, 100, 24, none), Some((50, 50)));
        // Stepping back from 50 with 50 cached: 26..=49 in one run.
        assert_eq!(next_run(50, -1, 3, 100, 24, |i| i == 50), Some((26, 49)));
        // Frames already cached at the start of the run are not decoded again.
        assert_eq!(next_run(50, -1, 3, 100, 24, |i| i == 50 || i <= 40), Some((41, 49)));
        assert_eq!(next_run(5, -1, 8, 100, 24, |i| i == 5), Some((0, 4)));
        // Everything wanted is there: nothing to do.
        assert_eq!(next_run(5, 1, 2, 100, 24, |i| (5..=7).contains(&i)), None);
    }

    #[test]
    fn the_nearest_decoded_frame_stands_in_while_scrubbing() {
        let frame = |v: u8| Ok(Arc::new(image::RgbImage::from_pixel(2, 2, image::Rgb([v, v, v]))));
        let mut c = FrameCache::new(1 << 20);
        assert!(c.nearest(3).is_none());
        c.insert(10, frame(10));
        c.insert(20, frame(20));
        c.insert(14, Err(MediaError::Frame { path: "v".into(), index: 14, message: "bad".into() }));
        assert_eq!(c.nearest(14).map(|f| f.0), Some(10));
        assert_eq!(c.nearest(15).map(|f| f.0), Some(10));
        assert_eq!(c.nearest(16).map(|f| f.0), Some(20));
        assert_eq!(c.nearest(99).map(|f| f.0), Some(20));
    }
}

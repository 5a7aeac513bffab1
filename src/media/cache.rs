//! A memory-bounded LRU of decoded frames, filled by a background thread that decodes ahead of
//! the playhead (and around seeks), so the UI thread only ever looks up.

use std::collections::{HashMap, VecDeque};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, Condvar, Mutex};
use std::thread::JoinHandle;

use super::{Frame, FrameSource, MediaError};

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
    /// (playhead, direction): where to decode around.
    want: Mutex<(u32, i32)>,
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
            Arc::new(Shared { cache: Mutex::new(FrameCache::new(budget_bytes)), want: Mutex::new((0, 1)), wake: Condvar::new(), stop: AtomicBool::new(false) });
        let (s, src) = (shared.clone(), source.clone());
        let thread = std::thread::Builder::new().name("footing-prefetch".into()).spawn(move || worker(&s, src.as_ref(), ahead)).expect("spawn prefetch thread");
        Self { shared, source, thread: Some(thread), ahead }
    }

    pub fn source(&self) -> &Arc<dyn FrameSource> {
        &self.source
    }

    /// Tell the decoder where the playhead is and which way it moves (+1, -1, or 0 for a seek).
    pub fn request(&self, index: u32, direction: i32) {
        *self.shared.want.lock().expect("want lock") = (index, direction);
        self.shared.wake.notify_one();
    }

    /// The frame if it is decoded already; never blocks on decoding.
    pub fn try_get(&self, index: u32) -> Option<Result<Frame, MediaError>> {
        self.shared.cache.lock().expect("cache lock").get(index)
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

fn worker(shared: &Shared, source: &dyn FrameSource, ahead: u32) {
    let len = source.len();
    if len == 0 {
        return;
    }
    while !shared.stop.load(Ordering::Relaxed) {
        let (index, direction) = *shared.want.lock().expect("want lock");
        let next = wanted(index.min(len - 1), direction, ahead, len).into_iter().find(|i| !shared.cache.lock().expect("cache lock").contains(*i));
        match next {
            Some(i) => {
                let f = source.frame(i).map(Arc::new);
                shared.cache.lock().expect("cache lock").insert(i, f);
            }
            None => {
                let guard = shared.want.lock().expect("want lock");
                if *guard == (index, direction) && !shared.stop.load(Ordering::Relaxed) {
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
}

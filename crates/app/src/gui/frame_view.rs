//! The current frame on screen: the sequence's media behind a prefetcher, the texture the
//! canvas draws, and the video's intra-frame proxy (`media::proxy`) — found in the cache or
//! built as a background job when a video opens, then used for display so seeks are one JPEG
//! decode. The original stays the reference for pre-fill and exports.

use std::sync::Arc;

use crate::jobs::{Job, Waker};
use crate::media::{self, FrameSource, Prefetcher, Proxy, ProxyConfig};

#[derive(Default)]
pub struct FrameView {
    pub media: Option<Prefetcher>,
    pub error: Option<String>,
    /// Whether the frames come from the proxy.
    pub from_proxy: bool,
    /// The proxy being built.
    pub proxy_job: Option<Job<Result<Proxy, media::MediaError>>>,
    texture: Option<egui::TextureHandle>,
    /// (sequence, frame) the texture shows.
    shown: Option<(usize, u32)>,
    /// What the shown texture's covers were made from (`Cover::key`); None: no covers.
    covered: Option<u64>,
    /// Rectangles painted on the shown texture.
    painted: usize,
}

/// Rectangles painted over the frame before it is shown (the anonymised preview), and a key
/// that changes whenever they may have (the document's revision and the frame).
pub struct Cover {
    pub key: u64,
    pub regions: Vec<crate::model::BBox>,
    pub method: crate::anonymize::Method,
}

impl Cover {
    /// The anonymised preview of `frame`: the export's defaults and the persons' consent.
    pub fn preview(seq: &crate::model::Sequence, frame: u32, revision: u64) -> Cover {
        let params = crate::anonymize::Params::default();
        let regions = crate::anonymize::regions_at(seq, &params, frame).into_iter().map(|r| r.bbox).collect();
        Cover { key: revision.wrapping_mul(1_000_003) ^ u64::from(frame), regions, method: params.method }
    }
}

impl FrameView {
    /// Open the media at `path` (None: the sequence has none) for a sequence of `frames` frames;
    /// a length mismatch comes back as a note for the status line. A video shows its proxy when
    /// one is cached, else the original while the proxy is built (when `proxies` is on).
    pub fn load(path: Option<std::path::PathBuf>, frames: u32, proxies: bool, wake: Option<Waker>) -> (Self, Option<String>) {
        let Some(path) = path else { return (Self { error: Some("no media linked to this sequence".into()), ..Default::default() }, None) };
        let src = match media::open(&path) {
            Ok(src) => src,
            Err(e) => return (Self { error: Some(e.to_string()), ..Default::default() }, None),
        };
        let note = (src.len() != frames).then(|| format!("media has {} frames, the sequence {frames}", src.len()));
        let (n, fps) = (src.len(), src.fps());
        let is_video = !path.is_dir();
        let cfg = ProxyConfig::default();
        if let Some(p) = (proxies && is_video).then(|| Proxy::find(&path, &cfg, fps)).flatten().filter(|p| p.len() == n) {
            return (Self { media: Some(Prefetcher::new(Arc::new(p), media::frame_cache_bytes(), 24)), from_proxy: true, ..Default::default() }, note);
        }
        let proxy_job = (proxies && is_video)
            .then(|| {
                Job::spawn("proxy", n as usize, wake, move |progress| {
                    // Every 10th frame: the UI repaints on each progress step.
                    media::proxy::build(&path, n, fps, &cfg, progress.cancel_flag(), |d, t| {
                        if d % 10 == 0 || d == t {
                            progress.set(d as usize, t as usize)
                        }
                    })
                })
                .ok()
            })
            .flatten();
        (Self { media: Some(Prefetcher::new(Arc::from(src), media::frame_cache_bytes(), 24)), proxy_job, ..Default::default() }, note)
    }

    /// A finished proxy build: display from it from now on. Returns a note for the status line.
    pub fn poll_proxy(&mut self) -> Option<String> {
        let done = self.proxy_job.as_ref()?.poll()?;
        self.proxy_job = None;
        match done {
            Ok(Ok(p)) => {
                let note = format!("proxy ready ({} frames, {} MiB): seeks decode one JPEG", p.len(), p.bytes() >> 20);
                self.media = Some(Prefetcher::new(Arc::new(p), media::frame_cache_bytes(), 24));
                self.from_proxy = true;
                self.shown = None;
                Some(note)
            }
            Ok(Err(e)) => Some(format!("proxy not built: {e}")),
            Err(e) => Some(format!("proxy not built: {e}")),
        }
    }

    /// Upload frame `(seq, frame)` when it has been decoded. Until then the nearest decoded frame
    /// stands in (scrubbing shows pictures continuously; the canvas marks it as not exact).
    /// A frame that does not decode shows a placeholder; its error comes back for the status line.
    pub fn update(&mut self, ctx: &egui::Context, key: (usize, u32), playing: i32, cover: Option<&Cover>) -> Option<String> {
        let m = self.media.as_ref()?;
        m.request(key.1, playing);
        if self.shown == Some(key) && self.covered == cover.map(|c| c.key) {
            return None;
        }
        self.covered = cover.map(|c| c.key);
        let Some(f) = m.try_get(key.1) else {
            ctx.request_repaint_after(std::time::Duration::from_millis(5));
            let closer = |k: u32| self.shown.is_none_or(|(s, n)| s != key.0 || k.abs_diff(key.1) < n.abs_diff(key.1));
            // The nearest frame's faces are elsewhere: the anonymised preview waits for the exact one.
            if let Some((k, img)) = m.nearest(key.1).filter(|(k, _)| cover.is_none() && closer(*k)) {
                self.upload(ctx, &img, None);
                self.shown = Some((key.0, k));
            }
            return None;
        };
        let (img, error) = match f {
            Ok(img) => (img, None),
            Err(e) => {
                let (w, h) = m.source().size();
                (Arc::new(media::placeholder(w, h)), Some(e.to_string()))
            }
        };
        self.upload(ctx, &img, cover);
        self.shown = Some(key);
        error
    }

    fn upload(&mut self, ctx: &egui::Context, img: &image::RgbImage, cover: Option<&Cover>) {
        let painted;
        self.painted = cover.map_or(0, |c| c.regions.len());
        let img = match cover {
            Some(c) => {
                let mut copy = img.clone();
                for r in &c.regions {
                    crate::anonymize::paint::cover(&mut copy, r, c.method);
                }
                painted = copy;
                &painted
            }
            None => img,
        };
        let ci = egui::ColorImage::from_rgb([img.width() as usize, img.height() as usize], img.as_raw());
        match &mut self.texture {
            Some(t) => t.set(ci, egui::TextureOptions::LINEAR),
            None => self.texture = Some(ctx.load_texture("frame", ci, egui::TextureOptions::LINEAR)),
        }
    }

    /// How many rectangles the anonymised preview painted on the shown frame.
    pub fn covers_shown(&self) -> usize {
        self.painted
    }

    /// The frame number the texture shows, when it is of sequence `seq`.
    pub fn shown_frame(&self, seq: usize) -> Option<u32> {
        self.shown.filter(|s| s.0 == seq).map(|s| s.1)
    }

    pub fn texture(&self) -> Option<egui::TextureId> {
        self.texture.as_ref().map(egui::TextureHandle::id)
    }

    /// Whether the texture shows `key` (false while decoding: the canvas says so).
    pub fn is_current(&self, key: (usize, u32)) -> bool {
        self.shown == Some(key)
    }

    /// Frames and bytes held by the decoded-frame cache.
    pub fn cached(&self) -> Option<(usize, usize)> {
        self.media.as_ref().map(Prefetcher::cached)
    }
}

//! The current frame on screen: the sequence's media behind a prefetcher, the texture the
//! canvas draws, and playback that waits for the decoder rather than the UI waiting for it.

use std::sync::Arc;

use crate::media::{self, Prefetcher};

#[derive(Default)]
pub struct FrameView {
    pub media: Option<Prefetcher>,
    pub error: Option<String>,
    texture: Option<egui::TextureHandle>,
    /// (sequence, frame) the texture shows.
    shown: Option<(usize, u32)>,
    /// Set when the decoder reported an error for the shown frame.
    pub decode_error: Option<String>,
}

impl FrameView {
    /// Open the media at `path` (None: the sequence has none) for a sequence of `frames` frames;
    /// a length mismatch comes back as a note for the status line.
    pub fn load(path: Option<std::path::PathBuf>, frames: u32) -> (Self, Option<String>) {
        let Some(path) = path else { return (Self { error: Some("no media linked to this sequence".into()), ..Default::default() }, None) };
        match media::open(&path) {
            Ok(src) => {
                let note = (src.len() != frames).then(|| format!("media has {} frames, the sequence {frames}", src.len()));
                (Self { media: Some(Prefetcher::new(Arc::from(src), 512 << 20, 24)), ..Default::default() }, note)
            }
            Err(e) => (Self { error: Some(e.to_string()), ..Default::default() }, None),
        }
    }

    /// Upload frame `(seq, frame)` when it has been decoded; until then the last texture stays.
    pub fn update(&mut self, ctx: &egui::Context, key: (usize, u32), playing: i32) {
        let Some(m) = &self.media else { return };
        m.request(key.1, playing);
        if self.shown == Some(key) {
            return;
        }
        let Some(f) = m.try_get(key.1) else {
            ctx.request_repaint_after(std::time::Duration::from_millis(5));
            return;
        };
        let img = match f {
            Ok(img) => {
                self.decode_error = None;
                img
            }
            Err(e) => {
                self.decode_error = Some(e.to_string());
                let (w, h) = m.source().size();
                Arc::new(media::placeholder(w, h))
            }
        };
        let ci = egui::ColorImage::from_rgb([img.width() as usize, img.height() as usize], img.as_raw());
        match &mut self.texture {
            Some(t) => t.set(ci, egui::TextureOptions::LINEAR),
            None => self.texture = Some(ctx.load_texture("frame", ci, egui::TextureOptions::LINEAR)),
        }
        self.shown = Some(key);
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

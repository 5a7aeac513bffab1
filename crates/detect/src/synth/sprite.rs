//! The person sprite: the astronaut photo with a soft silhouette mask (head, collar ring, torso)
//! and the face box, both defined in the photo's own pixel coordinates.

use crate::model::BBox;

use super::Placement;

/// Silhouette of the person in the 512×512 photo: a union of ellipses (cx, cy, rx, ry).
const SILHOUETTE: [(f64, f64, f64, f64); 3] = [(226.0, 102.0, 72.0, 88.0), (208.0, 226.0, 98.0, 72.0), (192.0, 470.0, 176.0, 232.0)];
/// The face in the photo (RetinaFace's box on it, rounded).
const FACE: (f64, f64, f64, f64) = (178.0, 57.0, 273.0, 177.0);

pub struct Sprite {
    rgb: image::RgbImage,
    /// Mask in 0..=1, same size as `rgb`.
    mask: Vec<f32>,
    bounds: (f64, f64, f64, f64),
}

fn ellipse_inside(x: f64, y: f64, (cx, cy, rx, ry): (f64, f64, f64, f64)) -> f64 {
    // Signed distance-ish: > 0 inside; a 1.5 px feather at the edge.
    let d = (((x - cx) / rx).powi(2) + ((y - cy) / ry).powi(2)).sqrt();
    ((1.0 - d) * rx.min(ry) / 1.5).clamp(0.0, 1.0)
}

impl Sprite {
    pub fn load_default() -> image::ImageResult<Sprite> {
        let bytes = include_bytes!("../../../../assets/people/astronaut.png");
        let rgb = image::load_from_memory(bytes)?.into_rgb8();
        Ok(Self::from_image(rgb))
    }

    pub fn from_image(rgb: image::RgbImage) -> Sprite {
        let (w, h) = rgb.dimensions();
        let mut mask = vec![0.0f32; (w * h) as usize];
        for y in 0..h {
            for x in 0..w {
                let (fx, fy) = (f64::from(x) + 0.5, f64::from(y) + 0.5);
                let m = SILHOUETTE.iter().map(|e| ellipse_inside(fx, fy, *e)).fold(0.0, f64::max);
                mask[(y * w + x) as usize] = m as f32;
            }
        }
        let hf = f64::from(h);
        let x0 = SILHOUETTE.iter().map(|e| e.0 - e.2).fold(f64::MAX, f64::min).max(0.0);
        let x1 = SILHOUETTE.iter().map(|e| e.0 + e.2).fold(f64::MIN, f64::max).min(f64::from(w));
        let y0 = SILHOUETTE.iter().map(|e| e.1 - e.3).fold(f64::MAX, f64::min).max(0.0);
        let y1 = SILHOUETTE.iter().map(|e| e.1 + e.3).fold(f64::MIN, f64::max).min(hf);
        Sprite { rgb, mask, bounds: (x0, y0, x1, y1) }
    }

    pub fn height(&self) -> f64 {
        f64::from(self.rgb.height())
    }

    fn map_box(&self, p: &Placement, (x0, y0, x1, y1): (f64, f64, f64, f64)) -> BBox {
        let w = f64::from(self.rgb.width());
        let (a, b) = if p.flip { (w - x1, w - x0) } else { (x0, x1) };
        BBox::new(p.left + a * p.scale, p.top + y0 * p.scale, (b - a) * p.scale, (y1 - y0) * p.scale)
    }

    /// The amodal body box: the silhouette's extent, wherever the image edge cuts it.
    pub fn body_box(&self, p: &Placement) -> BBox {
        self.map_box(p, self.bounds)
    }

    pub fn face_box(&self, p: &Placement) -> BBox {
        self.map_box(p, FACE)
    }

    /// Sprite coordinates of image point (x, y), if it falls on the sprite.
    fn to_sprite(&self, p: &Placement, x: f64, y: f64) -> Option<(f64, f64)> {
        let (w, h) = (f64::from(self.rgb.width()), self.height());
        let mut u = (x - p.left) / p.scale;
        let v = (y - p.top) / p.scale;
        if p.flip {
            u = w - u;
        }
        (u >= 0.0 && v >= 0.0 && u < w && v < h).then_some((u, v))
    }

    fn mask_at(&self, u: f64, v: f64) -> f32 {
        let w = self.rgb.width();
        self.mask[(v as u32 * w + u as u32) as usize]
    }

    fn color_at(&self, u: f64, v: f64) -> [f64; 3] {
        // Bilinear sampling with clamped edges.
        let (w, h) = (self.rgb.width() as i64, self.rgb.height() as i64);
        let (fu, fv) = (u - 0.5, v - 0.5);
        let (x0, y0) = (fu.floor() as i64, fv.floor() as i64);
        let (tx, ty) = (fu - fu.floor(), fv - fv.floor());
        let px = |x: i64, y: i64| self.rgb.get_pixel(x.clamp(0, w - 1) as u32, y.clamp(0, h - 1) as u32).0;
        let (a, b, c, d) = (px(x0, y0), px(x0 + 1, y0), px(x0, y0 + 1), px(x0 + 1, y0 + 1));
        let mut out = [0.0; 3];
        for k in 0..3 {
            let top = f64::from(a[k]) * (1.0 - tx) + f64::from(b[k]) * tx;
            let bottom = f64::from(c[k]) * (1.0 - tx) + f64::from(d[k]) * tx;
            out[k] = top * (1.0 - ty) + bottom * ty;
        }
        out
    }

    /// Composite the actor onto `img`, colour-multiplied by `tint`.
    pub fn draw(&self, img: &mut image::RgbImage, p: &Placement, tint: [f64; 3]) {
        let b = self.body_box(p);
        let (iw, ih) = (img.width() as i64, img.height() as i64);
        let (x0, x1) = ((b.x.floor() as i64).max(0), (b.right().ceil() as i64).min(iw));
        let (y0, y1) = ((b.y.floor() as i64).max(0), (b.bottom().ceil() as i64).min(ih));
        for y in y0..y1 {
            for x in x0..x1 {
                let Some((u, v)) = self.to_sprite(p, x as f64 + 0.5, y as f64 + 0.5) else { continue };
                let m = f64::from(self.mask_at(u, v));
                if m <= 0.0 {
                    continue;
                }
                let c = self.color_at(u, v);
                let dst = img.get_pixel_mut(x as u32, y as u32);
                for k in 0..3 {
                    let src = (c[k] * tint[k]).clamp(0.0, 255.0);
                    dst.0[k] = (f64::from(dst.0[k]) * (1.0 - m) + src * m).round() as u8;
                }
            }
        }
    }

    fn covered(&self, nearer: &[&Placement], x: f64, y: f64) -> bool {
        nearer.iter().any(|q| self.to_sprite(q, x, y).is_some_and(|(u, v)| self.mask_at(u, v) > 0.5))
    }

    /// Share of the body's in-image silhouette not covered by `nearer` actors (1 when nothing
    /// of it is in the image, so leaving the frame is never mistaken for occlusion).
    pub fn visible_share(&self, p: &Placement, nearer: &[&Placement], width: u32, height: u32) -> f64 {
        let b = self.body_box(p);
        let (mut total, mut seen) = (0u32, 0u32);
        let step = 4.0;
        let mut y = b.y.max(0.0) + step / 2.0;
        while y < b.bottom().min(f64::from(height)) {
            let mut x = b.x.max(0.0) + step / 2.0;
            while x < b.right().min(f64::from(width)) {
                if self.to_sprite(p, x, y).is_some_and(|(u, v)| self.mask_at(u, v) > 0.5) {
                    total += 1;
                    if !self.covered(nearer, x, y) {
                        seen += 1;
                    }
                }
                x += step;
            }
            y += step;
        }
        if total == 0 { 1.0 } else { f64::from(seen) / f64::from(total) }
    }

    /// Whether the face centre is behind a nearer actor.
    pub fn face_hidden(&self, p: &Placement, nearer: &[&Placement]) -> bool {
        let (cx, cy) = self.face_box(p).center();
        self.covered(nearer, cx, cy)
    }
}

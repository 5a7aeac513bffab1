//! The pixel work in front of the models: bilinear resize, affine warp and the similarity fit
//! that aligns a face. Written out by hand (not `image::imageops`) because the golden outputs of
//! `scripts/detector_golden.py` are only reproducible when every step is the same f64 arithmetic
//! in the same order: OpenCV's INTER_LINEAR geometry, no antialiasing, no rounding to u8.

use image::RgbImage;

/// Bilinear interpolation of channel `c` at source coordinates (`sx`, `sy`), pixel centres at
/// integers. `tap` returns the pixel value (or the border value) for integer coordinates.
#[inline]
fn bilinear(sx: f64, sy: f64, tap: impl Fn(i64, i64) -> f64) -> f64 {
    let x0 = sx.floor();
    let y0 = sy.floor();
    let fx = sx - x0;
    let fy = sy - y0;
    let (x0, y0) = (x0 as i64, y0 as i64);
    let top = (1.0 - fx) * tap(x0, y0) + fx * tap(x0 + 1, y0);
    let bottom = (1.0 - fx) * tap(x0, y0 + 1) + fx * tap(x0 + 1, y0 + 1);
    (1.0 - fy) * top + fy * bottom
}

/// Resize `src` to `new_w`×`new_h` and hand every output pixel (x, y, [r, g, b]) to `put`.
/// Source taps past the last row/column are clamped to it.
pub fn resize_bilinear(src: &RgbImage, new_w: u32, new_h: u32, mut put: impl FnMut(u32, u32, [f32; 3])) {
    let (w, h) = src.dimensions();
    if w == 0 || h == 0 {
        return;
    }
    let (wf, hf) = (f64::from(w), f64::from(h));
    let scale_x = wf / f64::from(new_w);
    let scale_y = hf / f64::from(new_h);
    let raw = src.as_raw();
    let stride = w as usize * 3;
    let (max_x, max_y) = (i64::from(w) - 1, i64::from(h) - 1);
    let xs: Vec<f64> = (0..new_w).map(|dx| ((f64::from(dx) + 0.5) * scale_x - 0.5).clamp(0.0, wf - 1.0)).collect();
    for dy in 0..new_h {
        let sy = ((f64::from(dy) + 0.5) * scale_y - 0.5).clamp(0.0, hf - 1.0);
        for (dx, &sx) in xs.iter().enumerate() {
            let mut px = [0f32; 3];
            for (c, out) in px.iter_mut().enumerate() {
                let tap = |x: i64, y: i64| f64::from(raw[y.min(max_y) as usize * stride + x.min(max_x) as usize * 3 + c]);
                *out = bilinear(sx, sy, tap) as f32;
            }
            put(dx as u32, dy, px);
        }
    }
}

/// A 2×3 affine map `[a b tx; c d ty]` taking source to destination coordinates.
pub type Affine = [[f64; 3]; 2];

/// `dst(x, y) = src(M⁻¹ [x, y, 1])` for an `out_w`×`out_h` output, zero outside the source
/// (cv2.warpAffine with INTER_LINEAR and a constant black border). Returns RGB, HWC, f32 0..255.
pub fn warp_affine(src: &RgbImage, m: &Affine, out_w: u32, out_h: u32) -> Vec<f32> {
    let inv = invert(m);
    let (w, h) = (i64::from(src.width()), i64::from(src.height()));
    let raw = src.as_raw();
    let stride = src.width() as usize * 3;
    let mut out = Vec::with_capacity(out_w as usize * out_h as usize * 3);
    for y in 0..out_h {
        for x in 0..out_w {
            let (xf, yf) = (f64::from(x), f64::from(y));
            let sx = inv[0][0] * xf + inv[0][1] * yf + inv[0][2];
            let sy = inv[1][0] * xf + inv[1][1] * yf + inv[1][2];
            for c in 0..3 {
                let tap = |xx: i64, yy: i64| {
                    if xx < 0 || yy < 0 || xx >= w || yy >= h { 0.0 } else { f64::from(raw[yy as usize * stride + xx as usize * 3 + c]) }
                };
                out.push(bilinear(sx, sy, tap) as f32);
            }
        }
    }
    out
}

/// The inverse of an affine map (as the top two rows of the 3×3 inverse).
fn invert(m: &Affine) -> Affine {
    let [[a, b, tx], [c, d, ty]] = *m;
    let det = a * d - b * c;
    let (ia, ib, ic, id) = (d / det, -b / det, -c / det, a / det);
    [[ia, ib, -(ia * tx + ib * ty)], [ic, id, -(ic * tx + id * ty)]]
}

/// The least-squares similarity (rotation, uniform scale, translation, no reflection) taking
/// `src` points onto `dst` points: Umeyama's fit, in the closed form it has in two dimensions.
pub fn similarity_fit(src: &[[f64; 2]], dst: &[[f64; 2]]) -> Affine {
    let n = src.len().min(dst.len()) as f64;
    let mean = |p: &[[f64; 2]]| {
        let (sx, sy) = p.iter().fold((0.0, 0.0), |(x, y), q| (x + q[0], y + q[1]));
        [sx / n, sy / n]
    };
    let (ms, md) = (mean(src), mean(dst));
    let (mut sxu, mut sxv, mut norm) = (0.0, 0.0, 0.0);
    for (s, d) in src.iter().zip(dst) {
        let (x, y) = (s[0] - ms[0], s[1] - ms[1]);
        let (u, v) = (d[0] - md[0], d[1] - md[1]);
        sxu += x * u + y * v;
        sxv += x * v - y * u;
        norm += x * x + y * y;
    }
    let (a, b) = (sxu / norm, sxv / norm);
    [[a, -b, md[0] - (a * ms[0] - b * ms[1])], [b, a, md[1] - (b * ms[0] + a * ms[1])]]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn similarity_fit_recovers_a_known_map() {
        let m: Affine = [[0.8, -0.3, 12.0], [0.3, 0.8, -7.0]];
        let src = [[1.0, 2.0], [30.0, 4.0], [15.0, 20.0], [5.0, 33.0], [28.0, 31.0]];
        let dst: Vec<[f64; 2]> = src.iter().map(|p| [m[0][0] * p[0] + m[0][1] * p[1] + m[0][2], m[1][0] * p[0] + m[1][1] * p[1] + m[1][2]]).collect();
        let fit = similarity_fit(&src, &dst);
        for r in 0..2 {
            for c in 0..3 {
                assert!((fit[r][c] - m[r][c]).abs() < 1e-9, "{fit:?}");
            }
        }
    }

    #[test]
    fn identity_resize_and_warp_give_the_image_back() {
        let img = RgbImage::from_fn(7, 5, |x, y| image::Rgb([(x * 30) as u8, (y * 40) as u8, (x + y) as u8]));
        let mut seen = 0;
        resize_bilinear(&img, 7, 5, |x, y, px| {
            let p = img.get_pixel(x, y).0;
            assert_eq!(px, [f32::from(p[0]), f32::from(p[1]), f32::from(p[2])]);
            seen += 1;
        });
        assert_eq!(seen, 35);
        let warped = warp_affine(&img, &[[1.0, 0.0, 0.0], [0.0, 1.0, 0.0]], 7, 5);
        assert_eq!(warped[3 * (2 * 7 + 3)], 90.0);
        // Shifted right by one: the first column samples outside the image, which is black.
        let shifted = warp_affine(&img, &[[1.0, 0.0, 1.0], [0.0, 1.0, 0.0]], 7, 5);
        assert_eq!(&shifted[0..3], &[0.0, 0.0, 0.0]);
        assert_eq!(shifted[3], 0.0);
        assert_eq!(shifted[6], 30.0);
    }
}

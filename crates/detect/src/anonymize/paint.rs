//! Covering a rectangle of a frame: pixelate, blur, fill.

use image::RgbImage;

use super::Method;
use crate::model::BBox;

/// A pixelated face is at most this many blocks across its larger side.
pub const PIXELATE_BLOCKS: u32 = 6;

/// The integer pixel rectangle `[x0, x1) × [y0, y1)` a box touches, inside the image.
fn pixels(b: &BBox, img: &RgbImage) -> Option<(u32, u32, u32, u32)> {
    let (w, h) = img.dimensions();
    let x0 = b.x.floor().max(0.0) as u32;
    let y0 = b.y.floor().max(0.0) as u32;
    let x1 = (b.right().ceil().max(0.0) as u32).min(w);
    let y1 = (b.bottom().ceil().max(0.0) as u32).min(h);
    (x1 > x0 && y1 > y0).then_some((x0, y0, x1, y1))
}

pub fn cover(img: &mut RgbImage, b: &BBox, method: Method) {
    let Some(r) = pixels(b, img) else { return };
    match method {
        Method::Fill => fill(img, r),
        Method::Pixelate => pixelate(img, r, PIXELATE_BLOCKS),
        Method::Blur => {
            let radius = ((r.2 - r.0).max(r.3 - r.1) / 3).max(2);
            for _ in 0..3 {
                box_blur(img, r, radius);
            }
            // A blur alone can be partly undone (deconvolution); blocks of its means cannot.
            pixelate(img, r, PIXELATE_BLOCKS * 2);
        }
    }
}

fn fill(img: &mut RgbImage, (x0, y0, x1, y1): (u32, u32, u32, u32)) {
    for y in y0..y1 {
        for x in x0..x1 {
            img.put_pixel(x, y, image::Rgb([0, 0, 0]));
        }
    }
}

/// Each block becomes the mean of its pixels.
fn pixelate(img: &mut RgbImage, (x0, y0, x1, y1): (u32, u32, u32, u32), blocks: u32) {
    let side = (x1 - x0).max(y1 - y0);
    let block = side.div_ceil(blocks).max(2);
    let mut by = y0;
    while by < y1 {
        let ey = (by + block).min(y1);
        let mut bx = x0;
        while bx < x1 {
            let ex = (bx + block).min(x1);
            let mut sum = [0u64; 3];
            for y in by..ey {
                for x in bx..ex {
                    let p = img.get_pixel(x, y).0;
                    for c in 0..3 {
                        sum[c] += u64::from(p[c]);
                    }
                }
            }
            let n = u64::from((ex - bx) * (ey - by));
            let mean = image::Rgb(sum.map(|s| ((s + n / 2) / n) as u8));
            for y in by..ey {
                for x in bx..ex {
                    img.put_pixel(x, y, mean);
                }
            }
            bx = ex;
        }
        by = ey;
    }
}

/// One box-filter pass of `radius` over the rectangle (rows, then columns), edges clamped to
/// the rectangle so nothing outside it changes.
fn box_blur(img: &mut RgbImage, (x0, y0, x1, y1): (u32, u32, u32, u32), radius: u32) {
    let (w, h) = ((x1 - x0) as usize, (y1 - y0) as usize);
    let mut buf: Vec<[f32; 3]> = Vec::with_capacity(w * h);
    for y in y0..y1 {
        for x in x0..x1 {
            let p = img.get_pixel(x, y).0;
            buf.push([f32::from(p[0]), f32::from(p[1]), f32::from(p[2])]);
        }
    }
    let r = radius as isize;
    let pass = |buf: &Vec<[f32; 3]>, len: usize, lines: usize, at: &dyn Fn(usize, usize) -> usize| -> Vec<[f32; 3]> {
        let mut out = buf.clone();
        for line in 0..lines {
            for i in 0..len {
                let (lo, hi) = ((i as isize - r).max(0) as usize, ((i as isize + r) as usize).min(len - 1));
                let mut s = [0.0f32; 3];
                for j in lo..=hi {
                    let p = buf[at(line, j)];
                    for c in 0..3 {
                        s[c] += p[c];
                    }
                }
                let n = (hi - lo + 1) as f32;
                out[at(line, i)] = s.map(|v| v / n);
            }
        }
        out
    };
    let rows = pass(&buf, w, h, &|line, i| line * w + i);
    let cols = pass(&rows, h, w, &|line, i| i * w + line);
    for (k, p) in cols.iter().enumerate() {
        let (x, y) = (x0 + (k % w) as u32, y0 + (k / w) as u32);
        img.put_pixel(x, y, image::Rgb(p.map(|v| v.round().clamp(0.0, 255.0) as u8)));
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn noise(w: u32, h: u32) -> RgbImage {
        RgbImage::from_fn(w, h, |x, y| {
            let v = ((x * 37 + y * 91) % 251) as u8;
            image::Rgb([v, v.wrapping_mul(3), 255 - v])
        })
    }

    #[test]
    fn every_method_changes_only_the_rectangle_and_leaves_few_distinct_values() {
        for method in [Method::Pixelate, Method::Blur, Method::Fill] {
            let before = noise(120, 100);
            let mut img = before.clone();
            let b = BBox::new(20.5, 10.0, 60.0, 72.0);
            cover(&mut img, &b, method);
            for (x, y, p) in img.enumerate_pixels() {
                let inside = (20..81).contains(&x) && (10..82).contains(&y);
                if !inside {
                    assert_eq!(p, before.get_pixel(x, y), "{method:?} changed ({x},{y}) outside");
                }
            }
            // Inside, at most as many distinct colours as blocks: nothing of the face's detail.
            let mut colours: Vec<[u8; 3]> = (10..82).flat_map(|y| (20..81).map(move |x| (x, y))).map(|(x, y)| img.get_pixel(x, y).0).collect();
            colours.sort();
            colours.dedup();
            let limit = match method {
                Method::Fill => 1,
                Method::Pixelate => (PIXELATE_BLOCKS * PIXELATE_BLOCKS) as usize,
                Method::Blur => (4 * PIXELATE_BLOCKS * PIXELATE_BLOCKS) as usize,
            };
            assert!(colours.len() <= limit, "{method:?}: {} colours", colours.len());
        }
    }
}

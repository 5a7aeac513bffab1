//! Shot changes as BoT-FaceSORT's `track.py --sc` finds them (`utils/histogram.py`): per colour
//! channel a 64-bin histogram over [0, 256), each L2-normalised, compared with the previous
//! decoded frame's by `0.5 · Σ (a − b)² / (a + b + 1e-10)` (its own chi-square, not OpenCV's
//! `compareHist`); a distance above 0.4 is a shot change.

use image::RgbImage;

pub const BINS: usize = 64;
pub const THRESHOLD: f64 = 0.4;

/// The three L2-normalised channel histograms of a frame, concatenated.
pub fn histogram(img: &RgbImage) -> Vec<f64> {
    let mut h = vec![0f64; 3 * BINS];
    for p in img.pixels() {
        for c in 0..3 {
            h[c * BINS + usize::from(p.0[c] >> 2)] += 1.0;
        }
    }
    for c in 0..3 {
        let part = &mut h[c * BINS..(c + 1) * BINS];
        // OpenCV's calcHist counts in float32 and normalize() divides in float32.
        let n = part.iter().map(|x| x * x).sum::<f64>().sqrt() as f32;
        if n > 0.0 {
            for x in part.iter_mut() {
                *x = f64::from(*x as f32 / n);
            }
        }
    }
    h
}

pub fn distance(a: &[f64], b: &[f64]) -> f64 {
    0.5 * a.iter().zip(b).map(|(x, y)| (x - y) * (x - y) / (x + y + 1e-10)).sum::<f64>()
}

/// For every frame of `frames` (decoded in order), whether it is a shot change against the
/// frame before it; the first frame never is.
pub fn shot_changes<E>(frames: impl Iterator<Item = Result<RgbImage, E>>) -> Result<Vec<bool>, E> {
    let mut prev: Option<Vec<f64>> = None;
    let mut out = Vec::new();
    for f in frames {
        let h = histogram(&f?);
        out.push(prev.as_ref().is_some_and(|p| distance(&h, p) > THRESHOLD));
        prev = Some(h);
    }
    Ok(out)
}

/// 1-based frame numbers, one per line (`#` comments and blank lines skipped), as a file for
/// `footing track --shot-changes FILE`.
pub fn parse_frame_list(text: &str) -> Result<Vec<u32>, String> {
    let mut out = Vec::new();
    for (i, line) in text.lines().enumerate() {
        let l = line.trim();
        if l.is_empty() || l.starts_with('#') {
            continue;
        }
        let f: u32 = l.parse().map_err(|_| format!("line {}: '{l}' is not a frame number", i + 1))?;
        if f == 0 {
            return Err(format!("line {}: frames start at 1", i + 1));
        }
        out.push(f);
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_cut_is_a_shot_change_and_a_small_change_is_not() {
        let grey = RgbImage::from_pixel(32, 32, image::Rgb([100, 100, 100]));
        let mut lit = grey.clone();
        for x in 0..4 {
            lit.put_pixel(x, 0, image::Rgb([104, 100, 100]));
        }
        let red = RgbImage::from_pixel(32, 32, image::Rgb([250, 10, 10]));
        let frames = [grey.clone(), lit, red.clone(), grey].map(Ok::<_, ()>);
        assert_eq!(shot_changes(frames.into_iter()).unwrap(), vec![false, false, true, true]);
        assert_eq!(distance(&histogram(&red), &histogram(&red)), 0.0);
        assert_eq!(parse_frame_list("# cuts\n3\n\n17\n"), Ok(vec![3, 17]));
        assert!(parse_frame_list("0").is_err());
    }
}

//! A folder of frame images (`000001.jpg`, …) sorted by the number in the name.

use std::path::{Path, PathBuf};

use super::{FrameSource, MediaError};

pub struct ImageFolder {
    dir: PathBuf,
    files: Vec<PathBuf>,
    size: (u32, u32),
    fps: f64,
}

/// The last run of digits in a file stem, for numeric ordering (`frame_10` after `frame_9`).
fn number_in(name: &str) -> Option<u64> {
    let digits: String = name.chars().rev().skip_while(|c| !c.is_ascii_digit()).take_while(char::is_ascii_digit).collect();
    digits.chars().rev().collect::<String>().parse().ok()
}

impl ImageFolder {
    pub fn open(dir: &Path, fps: f64) -> Result<Self, MediaError> {
        let err = |message: String| MediaError::Open { path: dir.to_path_buf(), message };
        let entries = std::fs::read_dir(dir).map_err(|e| err(e.to_string()))?;
        let mut files: Vec<(Option<u64>, String, PathBuf)> = entries
            .flatten()
            .map(|e| e.path())
            .filter(|p| p.extension().and_then(|e| e.to_str()).is_some_and(|e| matches!(e.to_ascii_lowercase().as_str(), "jpg" | "jpeg" | "png")))
            .map(|p| {
                let stem = p.file_stem().map(|s| s.to_string_lossy().into_owned()).unwrap_or_default();
                (number_in(&stem), stem, p)
            })
            .collect();
        if files.is_empty() {
            return Err(err("no jpg or png frames in this folder".into()));
        }
        files.sort_by(|a, b| (a.0, &a.1).cmp(&(b.0, &b.1)));
        let files: Vec<PathBuf> = files.into_iter().map(|f| f.2).collect();
        let size = image::image_dimensions(&files[0]).map_err(|e| err(format!("{}: {e}", files[0].display())))?;
        Ok(Self { dir: dir.to_path_buf(), files, size, fps })
    }

    pub fn path(&self, index: u32) -> Option<&Path> {
        self.files.get(index as usize).map(PathBuf::as_path)
    }
}

impl FrameSource for ImageFolder {
    fn len(&self) -> u32 {
        self.files.len() as u32
    }

    fn size(&self) -> (u32, u32) {
        self.size
    }

    fn fps(&self) -> f64 {
        self.fps
    }

    fn frame(&self, index: u32) -> Result<image::RgbImage, MediaError> {
        let ferr = |message: String| MediaError::Frame { path: self.dir.clone(), index, message };
        let path = self.files.get(index as usize).ok_or_else(|| ferr(format!("past the last frame ({})", self.files.len())))?;
        let img = image::open(path).map_err(|e| ferr(format!("{}: {e}", path.display())))?.into_rgb8();
        if img.dimensions() != self.size {
            return Err(ferr(format!("{} is {}x{}, the sequence is {}x{}", path.display(), img.width(), img.height(), self.size.0, self.size.1)));
        }
        Ok(img)
    }

    fn describe(&self) -> String {
        format!("{} ({} frames, {}x{})", self.dir.display(), self.files.len(), self.size.0, self.size.1)
    }
}

#[cfg(test)]
mod tests {
    use super::number_in;

    #[test]
    fn numbers_sort_numerically() {
        assert_eq!(number_in("000123"), Some(123));
        assert_eq!(number_in("frame_10"), Some(10));
        assert_eq!(number_in("cam2_0007"), Some(7));
        assert_eq!(number_in("x"), None);
    }
}

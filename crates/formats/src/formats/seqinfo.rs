//! `seqinfo.ini`, the MOT Challenge sequence description.

use std::path::Path;

use crate::model::{MediaRef, Sequence};

use super::FormatError;

#[derive(Clone, Debug, PartialEq)]
pub struct SeqInfo {
    pub name: String,
    pub im_dir: String,
    pub frame_rate: f64,
    pub length: u32,
    pub width: u32,
    pub height: u32,
    pub im_ext: String,
    /// Keys the file lacked, taken by default (frameRate 25; size and length 0 = unknown, for
    /// the importer to take from `img1/` or the rows).
    pub missing: Vec<&'static str>,
}

impl SeqInfo {
    pub fn of(seq: &Sequence) -> Self {
        let im_dir = match &seq.media {
            MediaRef::ImageFolder { path } => Path::new(path).file_name().map_or_else(|| "img1".to_string(), |n| n.to_string_lossy().into_owned()),
            _ => "img1".to_string(),
        };
        Self {
            name: seq.name.clone(),
            im_dir,
            frame_rate: seq.fps,
            length: seq.frame_count,
            width: seq.width,
            height: seq.height,
            im_ext: ".jpg".into(),
            missing: Vec::new(),
        }
    }

    /// A note for the keys taken by default, if any.
    pub fn defaults_note(&self, path: &Path) -> Option<String> {
        (!self.missing.is_empty()).then(|| {
            format!("{}: no {} (defaults: frameRate 25; size from the images or boxes; length from the rows)", path.display(), self.missing.join(", "))
        })
    }

    /// Exactly the seven standard keys (Datumaro's reader refuses any other).
    pub fn to_ini(&self) -> String {
        format!(
            "[Sequence]\nname={}\nimDir={}\nframeRate={}\nseqLength={}\nimWidth={}\nimHeight={}\nimExt={}\n",
            crate::names::one_line(&self.name),
            crate::names::one_line(&self.im_dir),
            self.frame_rate,
            self.length,
            self.width,
            self.height,
            crate::names::one_line(&self.im_ext)
        )
    }

    pub fn parse(text: &str, path: &Path) -> Result<SeqInfo, FormatError> {
        let mut get = std::collections::HashMap::new();
        for (i, line) in text.lines().enumerate() {
            let line_no = i + 1;
            let l = line.trim();
            if l.is_empty() || l.starts_with('[') || l.starts_with(';') || l.starts_with('#') {
                continue;
            }
            let (k, v) = l.split_once('=').ok_or_else(|| FormatError::at(path, line_no, None, format!("'{l}' is not key=value")))?;
            get.insert(k.trim().to_string(), (v.trim().to_string(), line_no));
        }
        let text_of =
            |k: &str| -> Result<(String, usize), FormatError> { get.get(k).cloned().ok_or_else(|| FormatError::file(path, format!("missing key '{k}'"))) };
        let mut missing = Vec::new();
        // Only `name` is needed; TrackEval itself reads just seqLength (and mmtracking's and
        // others' files hold no more than name and seqLength).
        let mut num = |k: &'static str, default: f64| -> Result<f64, FormatError> {
            let Some((v, line)) = get.get(k).cloned() else {
                missing.push(k);
                return Ok(default);
            };
            v.parse::<f64>()
                .ok()
                .filter(|x| x.is_finite() && *x >= 0.0 && *x <= f64::from(u32::MAX))
                .ok_or_else(|| FormatError::at(path, line, None, format!("{k}={v} is not a non-negative number")))
        };
        let frame_rate = num("frameRate", 25.0)?;
        let length = num("seqLength", 0.0)? as u32;
        if let Some(e) = crate::limits::frames_error(u64::from(length)) {
            let line = get.get("seqLength").map_or(0, |v| v.1);
            return Err(FormatError::at(path, line, None, format!("seqLength={length}: {e}")));
        }
        let width = num("imWidth", 0.0)? as u32;
        let height = num("imHeight", 0.0)? as u32;
        let frame_rate = if frame_rate > 0.0 { frame_rate } else { 25.0 };
        Ok(SeqInfo {
            name: text_of("name")?.0,
            im_dir: text_of("imDir").map(|v| v.0).unwrap_or_else(|_| "img1".into()),
            frame_rate,
            length,
            width,
            height,
            im_ext: text_of("imExt").map(|v| v.0).unwrap_or_else(|_| ".jpg".into()),
            missing,
        })
    }

    pub fn read(path: &Path) -> Result<SeqInfo, FormatError> {
        let bytes = crate::limits::read_file(path).map_err(|e| FormatError::io(path, e))?;
        let text = String::from_utf8_lossy(&bytes);
        Self::parse(&text, path)
    }
}

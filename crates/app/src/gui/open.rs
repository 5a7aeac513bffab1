//! The app's side of opening: `crate::open` does the reading (the CLI opens the same way); this
//! wraps the result in a document and knows where the bundled sample is.

use std::path::{Path, PathBuf};

use crate::formats::LabelMap;
pub use crate::open::OpenError;

use super::document::Document;

pub fn open(path: &Path) -> Result<Document, String> {
    open_with(path, &LabelMap::default()).map_err(|e| e.to_string())
}

/// Open with CVAT labels mapped as `labels` says.
pub fn open_with(path: &Path, labels: &LabelMap) -> Result<Document, OpenError> {
    crate::open::open(path, labels).map(Document::from_opened)
}

/// The bundled sample: `sample_data/` in the working folder, else beside the sources.
pub fn default_path() -> PathBuf {
    let here = PathBuf::from("sample_data");
    if here.is_dir() {
        return here;
    }
    // This crate sits in `crates/app` of the source tree; the sample is at its top.
    PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/../../sample_data"))
}

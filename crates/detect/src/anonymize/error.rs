//! Why an anonymised export stopped: a refusal before anything is written (no face tracks,
//! missing media, a non-empty folder…), a step that failed with what it was doing, or the error
//! of a layer below. Each says enough to act on; the export folder is never half written.

/// The error of the anonymised export and its leak check.
#[derive(Debug, thiserror::Error)]
pub enum AnonymizeError {
    /// Refused before writing (or cancelled): in words for the user.
    #[error("{0}")]
    Refused(String),
    /// What the export was doing when `cause` happened (writing a frame, reading one back…).
    #[error("{what}: {cause}")]
    Step { what: String, cause: String },
    #[error(transparent)]
    Detect(#[from] crate::detect::DetectError),
    #[error(transparent)]
    Media(#[from] crate::media::MediaError),
    #[error(transparent)]
    Encoder(#[from] crate::media::encode::EncodeError),
    #[error(transparent)]
    Project(#[from] crate::project::ProjectError),
    #[error(transparent)]
    Json(#[from] serde_json::Error),
    #[error(transparent)]
    Io(#[from] std::io::Error),
}

/// `result.step(|| "what it was doing")`: an error of any kind, said with what was under way.
pub(crate) trait Step<T> {
    fn step(self, what: impl FnOnce() -> String) -> Result<T, AnonymizeError>;
}

impl<T, E: std::fmt::Display> Step<T> for Result<T, E> {
    fn step(self, what: impl FnOnce() -> String) -> Result<T, AnonymizeError> {
        self.map_err(|e| AnonymizeError::Step { what: what(), cause: e.to_string() })
    }
}

/// `return Err(refused!(…))` for a refusal in words.
macro_rules! refused {
    ($($t:tt)*) => {
        $crate::anonymize::error::AnonymizeError::Refused(format!($($t)*))
    };
}
pub(crate) use refused;

//! The sidecar beside a CVAT export: what CVAT XML has no place for (person roles and names,
//! tags, sequence metadata, where each keyframe came from), so a round trip loses nothing.

use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};

use crate::model::{Consent, MediaRef, PersonId, Role, Sequence, SequenceMeta, Source, Tag, Target};

use super::FormatError;

const FORMAT: &str = "footing-cvat-extras";

#[derive(Serialize, Deserialize)]
struct PersonInfo {
    id: PersonId,
    role: Role,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    name: Option<String>,
    #[serde(default, skip_serializing_if = "Consent::is_none")]
    consent: Consent,
}

#[derive(Serialize, Deserialize)]
struct KeyframeSource {
    person: PersonId,
    target: Target,
    frame: u32,
    source: Source,
}

#[derive(Serialize, Deserialize)]
pub struct Extras {
    format: String,
    version: u32,
    name: String,
    fps: f64,
    media: MediaRef,
    meta: SequenceMeta,
    persons: Vec<PersonInfo>,
    tags: Vec<Tag>,
    /// Keyframes not made by hand; all others are manual.
    sources: Vec<KeyframeSource>,
}

impl Extras {
    pub fn path_for(xml: &Path) -> PathBuf {
        xml.with_extension("footing-extras.json")
    }

    pub fn of(seq: &Sequence) -> Self {
        let mut sources = Vec::new();
        for p in &seq.persons {
            for (target, t) in p.tracks() {
                for k in t.keyframes.iter().filter(|k| !k.source.is_manual()) {
                    sources.push(KeyframeSource { person: p.id, target, frame: k.frame, source: k.source.clone() });
                }
            }
        }
        Self {
            format: FORMAT.into(),
            version: 1,
            name: seq.name.clone(),
            fps: seq.fps,
            media: seq.media.clone(),
            meta: seq.meta.clone(),
            persons: seq.persons.iter().map(|p| PersonInfo { id: p.id, role: p.role, name: p.name.clone(), consent: p.consent }).collect(),
            tags: seq.tags.clone(),
            sources,
        }
    }

    pub fn to_json(&self) -> Vec<u8> {
        serde_json::to_vec_pretty(self).expect("extras serialize")
    }

    pub fn read(path: &Path) -> Result<Self, FormatError> {
        let bytes = crate::limits::read_file(path).map_err(|e| FormatError::io(path, e))?;
        Self::from_bytes(&bytes, path)
    }

    /// Parse sidecar JSON; `path` names it in errors.
    pub fn from_bytes(bytes: &[u8], path: &Path) -> Result<Self, FormatError> {
        let ex: Extras = serde_json::from_slice(bytes).map_err(|e| FormatError::at(path, e.line(), Some(e.column()), e.to_string()))?;
        if ex.format != FORMAT {
            return Err(FormatError::file(path, format!("not a Footing sidecar (format '{}')", ex.format)));
        }
        Ok(ex)
    }

    /// Put the sidecar's information onto a sequence read from the XML beside it.
    pub fn apply(self, seq: &mut Sequence, path: &Path) -> Result<(), FormatError> {
        seq.name = self.name;
        seq.fps = self.fps;
        seq.media = self.media;
        seq.meta = self.meta;
        for info in self.persons {
            let p = seq.person_entry(info.id);
            p.role = info.role;
            p.name = info.name;
            p.consent = info.consent;
        }
        for p in &mut seq.persons {
            for t in Target::ALL {
                if let Some(track) = p.track_slot(t).as_mut() {
                    for k in &mut track.keyframes {
                        k.source = Source::Manual;
                    }
                }
            }
        }
        for s in self.sources {
            let k = seq
                .person_mut(s.person)
                .and_then(|p| p.track_slot(s.target).as_mut())
                .and_then(|t| t.search(s.frame).ok().map(|i| &mut t.keyframes[i]))
                .ok_or_else(|| FormatError::file(path, format!("source for P{} {} frame {}: no such keyframe in the XML", s.person, s.target, s.frame)))?;
            k.source = s.source;
        }
        seq.tags = self.tags;
        Ok(())
    }
}

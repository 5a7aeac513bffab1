//! The annotation model: a dataset of sequences, each with persons (body and face tracks sharing
//! one id), failure-event tags and category metadata. Nothing here knows about files or GUIs.

mod geometry;
mod tags;
mod track;

pub use geometry::BBox;
pub use tags::{SHORT_LEGEND, Tag, TagCategory, TagTarget};
pub use track::{FrameBox, Keyframe, Source, Track};

use serde::{Deserialize, Serialize};

pub type PersonId = u32;

/// Which part of a person a track follows.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Target {
    Body,
    Face,
}

impl Target {
    pub const ALL: [Target; 2] = [Target::Body, Target::Face];

    pub fn name(self) -> &'static str {
        match self {
            Target::Body => "body",
            Target::Face => "face",
        }
    }

    pub fn parse(s: &str) -> Option<Target> {
        match s {
            "body" => Some(Target::Body),
            "face" => Some(Target::Face),
            _ => None,
        }
    }
}

impl std::fmt::Display for Target {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Role {
    MainActor,
    Bystander,
    #[default]
    Other,
}

impl Role {
    pub fn name(self) -> &'static str {
        match self {
            Role::MainActor => "main_actor",
            Role::Bystander => "bystander",
            Role::Other => "other",
        }
    }

    pub fn parse(s: &str) -> Option<Role> {
        [Role::MainActor, Role::Bystander, Role::Other].into_iter().find(|r| r.name() == s)
    }
}

/// What a person agreed to: the anonymised export (`crate::anonymize`) covers every face but
/// those of persons who agreed to publish theirs.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Consent {
    #[default]
    None,
    PublishFace,
}

impl Consent {
    pub fn name(self) -> &'static str {
        match self {
            Consent::None => "none",
            Consent::PublishFace => "publish_face",
        }
    }

    pub fn is_none(&self) -> bool {
        *self == Consent::None
    }
}

/// One identity. Body and face tracks carry the person's id, so identity edits move both.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Person {
    pub id: PersonId,
    #[serde(default)]
    pub role: Role,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub name: Option<String>,
    #[serde(default, skip_serializing_if = "Consent::is_none")]
    pub consent: Consent,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub body: Option<Track>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub face: Option<Track>,
}

impl Person {
    pub fn new(id: PersonId) -> Self {
        Self { id, ..Default::default() }
    }

    pub fn track(&self, target: Target) -> Option<&Track> {
        match target {
            Target::Body => self.body.as_ref(),
            Target::Face => self.face.as_ref(),
        }
    }

    pub fn track_slot(&mut self, target: Target) -> &mut Option<Track> {
        match target {
            Target::Body => &mut self.body,
            Target::Face => &mut self.face,
        }
    }

    /// The track of `target`, created empty if missing.
    pub fn track_mut(&mut self, target: Target) -> &mut Track {
        self.track_slot(target).get_or_insert_with(Track::default)
    }

    pub fn box_at(&self, target: Target, frame: u32) -> Option<FrameBox> {
        self.track(target)?.box_at(frame)
    }

    /// Tracks present, with their target.
    pub fn tracks(&self) -> impl Iterator<Item = (Target, &Track)> {
        Target::ALL.into_iter().filter_map(|t| self.track(t).map(|tr| (t, tr)))
    }

    /// Drop tracks that hold no keyframe, so an empty track never reaches a file.
    pub fn prune_empty(&mut self) {
        for t in Target::ALL {
            if self.track(t).is_some_and(Track::is_empty) {
                *self.track_slot(t) = None;
            }
        }
    }
}

/// What the frames of a sequence are stored in, relative to the project file.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum MediaRef {
    Video { path: String },
    ImageFolder { path: String },
    None,
}

impl MediaRef {
    /// The media's path, relative paths taken from `base` (the project's folder).
    pub fn resolve(&self, base: &std::path::Path) -> Option<std::path::PathBuf> {
        match self {
            MediaRef::Video { path } | MediaRef::ImageFolder { path } => Some(base.join(path)),
            MediaRef::None => None,
        }
    }
}

/// The sequence categories of the study's dataset (1 = one main actor, 2 = two).
pub const CATEGORY_PRESETS: [&str; 7] =
    ["1-Basic", "1-Face Occlusions", "1-Not Engaged", "1-Dynamic Background", "2-Basic", "2-Dynamic Background", "2-Crowded"];

#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct SequenceMeta {
    #[serde(default)]
    pub category: String,
    #[serde(default)]
    pub main_actors: u32,
    #[serde(default)]
    pub bystanders: u32,
    #[serde(default)]
    pub notes: String,
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Sequence {
    pub name: String,
    pub media: MediaRef,
    pub fps: f64,
    pub width: u32,
    pub height: u32,
    pub frame_count: u32,
    #[serde(default)]
    pub meta: SequenceMeta,
    /// Sorted by id, ids unique.
    #[serde(default)]
    pub persons: Vec<Person>,
    /// Sorted by id, ids unique.
    #[serde(default)]
    pub tags: Vec<Tag>,
    /// Raw detector output kept beside the annotations (pre-fill writes it), so trackers can be
    /// previewed on proposals as well as on the ground truth.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub proposals: Vec<Proposal>,
}

/// One raw detection: not an identity, just a box with a score (and appearance, if computed).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Proposal {
    pub target: Target,
    /// 0-based.
    pub frame: u32,
    #[serde(flatten)]
    pub bbox: BBox,
    pub score: f64,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub feature: Option<Vec<f32>>,
}

impl Sequence {
    pub fn new(name: impl Into<String>, width: u32, height: u32, frame_count: u32, fps: f64) -> Self {
        Self {
            name: name.into(),
            media: MediaRef::None,
            fps,
            width,
            height,
            frame_count,
            meta: SequenceMeta::default(),
            persons: Vec::new(),
            tags: Vec::new(),
            proposals: Vec::new(),
        }
    }

    pub fn image_rect(&self) -> BBox {
        BBox::new(0.0, 0.0, f64::from(self.width), f64::from(self.height))
    }

    fn person_index(&self, id: PersonId) -> Result<usize, usize> {
        self.persons.binary_search_by_key(&id, |p| p.id)
    }

    pub fn person(&self, id: PersonId) -> Option<&Person> {
        self.person_index(id).ok().map(|i| &self.persons[i])
    }

    pub fn person_mut(&mut self, id: PersonId) -> Option<&mut Person> {
        self.person_index(id).ok().map(|i| &mut self.persons[i])
    }

    /// Put `person` in place (replacing one with the same id); returns the one replaced.
    pub fn put_person(&mut self, person: Person) -> Option<Person> {
        match self.person_index(person.id) {
            Ok(i) => Some(std::mem::replace(&mut self.persons[i], person)),
            Err(i) => {
                self.persons.insert(i, person);
                None
            }
        }
    }

    pub fn take_person(&mut self, id: PersonId) -> Option<Person> {
        self.person_index(id).ok().map(|i| self.persons.remove(i))
    }

    /// The person with `id`, created if missing.
    pub fn person_entry(&mut self, id: PersonId) -> &mut Person {
        let i = match self.person_index(id) {
            Ok(i) => i,
            Err(i) => {
                self.persons.insert(i, Person::new(id));
                i
            }
        };
        &mut self.persons[i]
    }

    pub fn next_person_id(&self) -> PersonId {
        self.persons.last().map_or(1, |p| p.id + 1)
    }

    pub fn tag(&self, id: u32) -> Option<&Tag> {
        self.tags.binary_search_by_key(&id, |t| t.id).ok().map(|i| &self.tags[i])
    }

    pub fn next_tag_id(&self) -> u32 {
        self.tags.last().map_or(1, |t| t.id + 1)
    }

    /// Number of (person, target, frame) boxes present, interpolated ones included.
    pub fn box_count(&self) -> u64 {
        self.persons.iter().flat_map(|p| p.tracks()).map(|(_, t)| t.present_frames()).sum()
    }

    pub fn keyframe_count(&self) -> usize {
        self.persons.iter().flat_map(|p| p.tracks()).map(|(_, t)| t.keyframes.len()).sum()
    }
}

#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Dataset {
    #[serde(default)]
    pub name: String,
    pub sequences: Vec<Sequence>,
}

impl Dataset {
    pub fn sequence_index(&self, name: &str) -> Option<usize> {
        self.sequences.iter().position(|s| s.name == name)
    }
}

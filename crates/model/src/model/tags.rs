//! Failure-event tags: the study's taxonomy of why trackers lose people, plus user categories.

use serde::{Deserialize, Serialize};

use super::PersonId;

#[derive(Clone, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(from = "String", into = "String")]
pub enum TagCategory {
    /// A person hidden for more than 30 frames.
    ProlongedOcclusion,
    InOutScreen,
    NonlinearMotion,
    UTurn,
    IdTakeover,
    Fragmentation,
    Custom(String),
}

impl TagCategory {
    pub const PRESETS: [TagCategory; 6] = [
        TagCategory::ProlongedOcclusion,
        TagCategory::InOutScreen,
        TagCategory::NonlinearMotion,
        TagCategory::UTurn,
        TagCategory::IdTakeover,
        TagCategory::Fragmentation,
    ];

    pub fn name(&self) -> &str {
        match self {
            TagCategory::ProlongedOcclusion => "Prolonged Occlusion",
            TagCategory::InOutScreen => "In-Out-Screen",
            TagCategory::NonlinearMotion => "Nonlinear Motion",
            TagCategory::UTurn => "U-Turn",
            TagCategory::IdTakeover => "ID Takeover",
            TagCategory::Fragmentation => "Fragmentation",
            TagCategory::Custom(s) => s,
        }
    }
}

impl TagCategory {
    /// A column heading for tables of counts per category.
    pub fn short(&self) -> String {
        match self {
            TagCategory::ProlongedOcclusion => "Occl".into(),
            TagCategory::InOutScreen => "InOut".into(),
            TagCategory::NonlinearMotion => "NLM".into(),
            TagCategory::UTurn => "UTurn".into(),
            TagCategory::IdTakeover => "Takeov".into(),
            TagCategory::Fragmentation => "Frag".into(),
            TagCategory::Custom(s) => s.chars().take(8).collect(),
        }
    }
}

/// What the short headings of the study's categories stand for.
pub const SHORT_LEGEND: &str = "Occl = Prolonged Occlusion, InOut = In-Out-Screen, NLM = Nonlinear Motion, Takeov = ID Takeover, Frag = Fragmentation";

impl From<String> for TagCategory {
    fn from(s: String) -> Self {
        Self::PRESETS.into_iter().find(|p| p.name() == s).unwrap_or(TagCategory::Custom(s))
    }
}

impl From<TagCategory> for String {
    fn from(c: TagCategory) -> String {
        c.name().to_string()
    }
}

impl std::fmt::Display for TagCategory {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

/// Which tracks of the tagged persons an event concerns.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum TagTarget {
    Body,
    Face,
    #[default]
    Both,
}

impl TagTarget {
    pub fn name(self) -> &'static str {
        match self {
            TagTarget::Body => "body",
            TagTarget::Face => "face",
            TagTarget::Both => "both",
        }
    }

    pub fn parse(s: &str) -> Option<TagTarget> {
        [TagTarget::Body, TagTarget::Face, TagTarget::Both].into_iter().find(|t| t.name() == s)
    }
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Tag {
    pub id: u32,
    pub category: TagCategory,
    /// 0-based, inclusive.
    pub first_frame: u32,
    /// 0-based, inclusive.
    pub last_frame: u32,
    #[serde(default)]
    pub persons: Vec<PersonId>,
    #[serde(default)]
    pub target: TagTarget,
    #[serde(default, skip_serializing_if = "String::is_empty")]
    pub note: String,
}

//! What the labels of a foreign annotation file become: Footing's body or face, or nothing.
//!
//! CVAT tasks call people `person`, `pedestrian`, `head`, `Person`…; Footing never guesses. A
//! label named `body` or `face` maps to itself, every other label that has shapes must be mapped
//! by the user (`--label NAME=body|face|skip`), and the refusal lists each label with its shapes
//! per kind and the exact arguments that would import it.

use std::collections::BTreeMap;
use std::fmt;

use crate::model::Target;

/// What one label becomes.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum LabelChoice {
    Body,
    Face,
    Skip,
}

impl LabelChoice {
    pub const ALL: [LabelChoice; 3] = [LabelChoice::Body, LabelChoice::Face, LabelChoice::Skip];

    pub fn parse(s: &str) -> Option<LabelChoice> {
        match s {
            "body" => Some(LabelChoice::Body),
            "face" => Some(LabelChoice::Face),
            "skip" => Some(LabelChoice::Skip),
            _ => None,
        }
    }

    pub fn name(self) -> &'static str {
        match self {
            LabelChoice::Body => "body",
            LabelChoice::Face => "face",
            LabelChoice::Skip => "skip",
        }
    }

    pub fn target(self) -> Option<Target> {
        match self {
            LabelChoice::Body => Some(Target::Body),
            LabelChoice::Face => Some(Target::Face),
            LabelChoice::Skip => None,
        }
    }

    /// What a label's name suggests, for the refusal's example arguments and the app's dialog.
    /// Only a suggestion: nothing is imported on a guess.
    pub fn suggest(label: &str) -> LabelChoice {
        // Whole words only: ROAD_SURFACE is no face, Manhole no man.
        let words: Vec<String> = label.split(|c: char| !c.is_alphanumeric()).filter(|w| !w.is_empty()).map(str::to_lowercase).collect();
        let has = |list: &[&str]| words.iter().any(|w| list.contains(&w.as_str()));
        if has(&["face", "faces", "head", "heads"]) {
            LabelChoice::Face
        } else if has(&[
            "person",
            "persons",
            "pedestrian",
            "pedestrians",
            "people",
            "human",
            "humans",
            "body",
            "bodies",
            "man",
            "men",
            "woman",
            "women",
            "child",
            "children",
        ]) {
            LabelChoice::Body
        } else {
            LabelChoice::Skip
        }
    }
}

/// `NAME=body|face|skip` as given on the command line (the name as written in the file,
/// case-sensitive; it may itself hold `=`: the last one splits). The name may be empty:
/// `=skip` maps shapes whose label is empty (Datumaro writes `label=""` for unlabelled ones).
pub fn parse_label_arg(arg: &str) -> Result<(String, LabelChoice), String> {
    let (name, choice) = arg.rsplit_once('=').ok_or_else(|| format!("'{arg}' is not NAME=body|face|skip"))?;
    let choice = LabelChoice::parse(choice.trim()).ok_or_else(|| format!("'{arg}': '{choice}' is not body, face or skip"))?;
    Ok((name.to_string(), choice))
}

/// How a label name is shown to people: the empty name as `(no label)`, every other as written.
pub fn shown(label: &str) -> &str {
    if label.is_empty() { NO_LABEL } else { label }
}

/// What [`shown`] prints for the empty label name.
pub const NO_LABEL: &str = "(no label)";

/// Label name → choice, as the user gave it.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct LabelMap(pub BTreeMap<String, LabelChoice>);

impl LabelMap {
    pub fn from_args(args: &[String]) -> Result<LabelMap, String> {
        let mut map = BTreeMap::new();
        for a in args {
            let (name, choice) = parse_label_arg(a)?;
            if let Some(before) = map.insert(name.clone(), choice)
                && before != choice
            {
                return Err(format!("label '{name}' is mapped twice ({} and {})", before.name(), choice.name()));
            }
        }
        Ok(LabelMap(map))
    }

    /// The user's choice, else the label's own name when it is `body` or `face`.
    pub fn resolve(&self, label: &str) -> Option<LabelChoice> {
        self.0.get(label).copied().or_else(|| match Target::parse(label)? {
            Target::Body => Some(LabelChoice::Body),
            Target::Face => Some(LabelChoice::Face),
        })
    }
}

/// The kinds of annotation a CVAT file holds. Only boxes become Footing boxes.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum ShapeKind {
    Box,
    Polygon,
    Polyline,
    Points,
    Ellipse,
    Cuboid,
    Mask,
    Skeleton,
    Tag,
}

impl ShapeKind {
    pub fn from_element(name: &str) -> Option<ShapeKind> {
        Some(match name {
            "box" => ShapeKind::Box,
            "polygon" => ShapeKind::Polygon,
            "polyline" => ShapeKind::Polyline,
            "points" => ShapeKind::Points,
            "ellipse" => ShapeKind::Ellipse,
            "cuboid" => ShapeKind::Cuboid,
            "mask" => ShapeKind::Mask,
            "skeleton" => ShapeKind::Skeleton,
            "tag" => ShapeKind::Tag,
            _ => return None,
        })
    }

    pub fn name(self) -> &'static str {
        match self {
            ShapeKind::Box => "box",
            ShapeKind::Polygon => "polygon",
            ShapeKind::Polyline => "polyline",
            ShapeKind::Points => "points",
            ShapeKind::Ellipse => "ellipse",
            ShapeKind::Cuboid => "cuboid",
            ShapeKind::Mask => "mask",
            ShapeKind::Skeleton => "skeleton",
            ShapeKind::Tag => "tag",
        }
    }
}

/// How often each label appears, per kind of shape (video tracks count each shape of the track).
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct LabelCounts(pub BTreeMap<String, BTreeMap<ShapeKind, usize>>);

impl LabelCounts {
    pub fn add(&mut self, label: &str, kind: ShapeKind, n: usize) {
        if n > 0 {
            *self.0.entry(label.to_string()).or_default().entry(kind).or_default() += n;
        }
    }

    pub fn merge(&mut self, other: &LabelCounts) {
        for (label, kinds) in &other.0 {
            for (kind, n) in kinds {
                self.add(label, *kind, *n);
            }
        }
    }

    /// Labels that need a choice: any with a shape (tags are image-level labels, not shapes, and
    /// need none). `resolve` says which are already decided.
    pub fn unmapped(&self, map: &LabelMap) -> Vec<LabelUse> {
        self.0
            .iter()
            .filter(|(label, kinds)| map.resolve(label).is_none() && kinds.keys().any(|k| *k != ShapeKind::Tag))
            .map(|(label, kinds)| LabelUse { label: label.clone(), counts: kinds.iter().map(|(k, n)| (*k, *n)).collect() })
            .collect()
    }
}

/// One label the user must decide on, with what it holds.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct LabelUse {
    pub label: String,
    pub counts: Vec<(ShapeKind, usize)>,
}

impl LabelUse {
    pub fn counts_text(&self) -> String {
        self.counts.iter().map(|(k, n)| format!("{n} {}", k.name())).collect::<Vec<_>>().join(", ")
    }
}

/// The refusal of a file with labels nobody mapped: every label, its counts, and the arguments.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct UnmappedLabels(pub Vec<LabelUse>);

impl UnmappedLabels {
    /// `--label 'NAME=choice'` for each label, quoted for a POSIX shell when needed.
    pub fn suggested_args(&self) -> String {
        self.0
            .iter()
            .map(|u| {
                let arg = format!("{}={}", u.label, LabelChoice::suggest(&u.label).name());
                let plain = arg.chars().all(|c| c.is_ascii_alphanumeric() || "=_-.:/+@".contains(c));
                if plain { format!("--label {arg}") } else { format!("--label '{}'", arg.replace('\'', r"'\''")) }
            })
            .collect::<Vec<_>>()
            .join(" ")
    }
}

impl fmt::Display for UnmappedLabels {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        writeln!(f, "labels that are neither body nor face need a mapping (--label NAME=body|face|skip):")?;
        let width = self.0.iter().map(|u| shown(&u.label).chars().count()).max().unwrap_or(0);
        for u in &self.0 {
            writeln!(f, "  {:width$}  {}", shown(&u.label), u.counts_text())?;
        }
        write!(f, "to import, add for example: {}", self.suggested_args())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn arguments_parse_and_the_refusal_prints_arguments_that_parse_back() {
        assert_eq!(parse_label_arg("person=body"), Ok(("person".into(), LabelChoice::Body)));
        assert_eq!(parse_label_arg("a=b=skip"), Ok(("a=b".into(), LabelChoice::Skip)));
        assert!(parse_label_arg("person").is_err());
        assert_eq!(parse_label_arg("=skip"), Ok((String::new(), LabelChoice::Skip)), "the empty label is mappable");
        assert!(parse_label_arg("person=car").is_err());
        assert!(LabelMap::from_args(&["x=body".into(), "x=face".into()]).is_err());
        let mut counts = LabelCounts::default();
        counts.add("Person", ShapeKind::Box, 3);
        counts.add("z U k", ShapeKind::Polygon, 2);
        counts.add("Daytime", ShapeKind::Tag, 1);
        counts.add("face", ShapeKind::Box, 1);
        assert_eq!(LabelChoice::suggest("ROAD_SURFACE"), LabelChoice::Skip);
        assert_eq!(LabelChoice::suggest("PEDESTRIAN"), LabelChoice::Body);
        assert_eq!(LabelChoice::suggest("face-mask"), LabelChoice::Face);
        let unmapped = UnmappedLabels(counts.unmapped(&LabelMap::default()));
        assert_eq!(unmapped.0.len(), 2, "tags and 'face' need no mapping");
        assert_eq!(unmapped.suggested_args(), "--label Person=body --label 'z U k=skip'");
        let text = unmapped.to_string();
        assert!(text.contains("Person  3 box") && text.contains("z U k   2 polygon"), "{text}");
        let mapped = LabelMap::from_args(&["Person=body".into(), "z U k=skip".into()]).unwrap();
        assert!(counts.unmapped(&mapped).is_empty());
    }

    #[test]
    fn the_empty_label_is_shown_named_and_its_suggested_argument_parses_back() {
        let mut counts = LabelCounts::default();
        counts.add("", ShapeKind::Box, 4);
        let unmapped = UnmappedLabels(counts.unmapped(&LabelMap::default()));
        assert!(unmapped.to_string().contains("(no label)  4 box"), "{unmapped}");
        assert_eq!(unmapped.suggested_args(), "--label =skip");
        let arg = unmapped.suggested_args().strip_prefix("--label ").unwrap().to_string();
        let map = LabelMap::from_args(&[arg]).unwrap();
        assert!(counts.unmapped(&map).is_empty(), "the suggestion is a fix that works");
        assert_eq!(map.resolve(""), Some(LabelChoice::Skip));
    }
}

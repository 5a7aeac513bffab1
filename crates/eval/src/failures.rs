//! Why a tracker lost people: each identity switch of a tracker run is attributed to the failure
//! events tagged on the ground truth, as the study's failure-mode figure does (IDSW per category
//! and configuration: which switches extra memory removes, which only ReID does).

use crate::eval::IdSwitch;
use crate::model::{Sequence, Tag, TagCategory, TagTarget, Target};

/// A switch is reported at the frame the person is matched again, which is often the first frame
/// after a tagged span (the person reappears): that frame still belongs to the event.
const REAPPEARANCE_FRAMES: u32 = 1;

/// Does `tag` explain a switch of `person`'s `target` track at 0-based `frame`?
pub fn covers(tag: &Tag, target: Target, person: i64, frame: u32) -> bool {
    let target_ok = match tag.target {
        TagTarget::Both => true,
        TagTarget::Body => target == Target::Body,
        TagTarget::Face => target == Target::Face,
    };
    // A tag without persons concerns everyone in the sequence.
    let person_ok = tag.persons.is_empty() || tag.persons.iter().any(|&p| i64::from(p) == person);
    target_ok && person_ok && tag.first_frame <= frame && frame <= tag.last_frame.saturating_add(REAPPEARANCE_FRAMES)
}

/// The tags explaining one switch (its `frame` is 1-based, as TrackEval reports it).
pub fn tags_for<'s>(seq: &'s Sequence, target: Target, e: &IdSwitch) -> Vec<&'s Tag> {
    let frame = e.frame.saturating_sub(1);
    seq.tags.iter().filter(|t| covers(t, target, e.person, frame)).collect()
}

/// Switches per failure category, over one or more sequences.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct FailureCounts {
    /// Per category, the study's categories first (in its order), then user categories by name.
    /// A switch inside two tags of different categories counts under both.
    pub by_category: Vec<(TagCategory, usize)>,
    /// Switches no tag explains: events the annotation has not described yet.
    pub untagged: usize,
    /// All switches (each once).
    pub total: usize,
    /// Switches TrackEval's matching marks as a takeover (the new id belonged to another person).
    pub takeovers: usize,
}

impl FailureCounts {
    /// Add the switches of one sequence's run on `target`.
    pub fn add(&mut self, seq: &Sequence, target: Target, events: &[IdSwitch]) {
        for e in events {
            self.total += 1;
            self.takeovers += usize::from(e.takeover);
            let mut categories: Vec<TagCategory> = tags_for(seq, target, e).into_iter().map(|t| t.category.clone()).collect();
            categories.sort_by_key(order);
            categories.dedup();
            if categories.is_empty() {
                self.untagged += 1;
            }
            for c in categories {
                match self.by_category.iter_mut().find(|(k, _)| *k == c) {
                    Some((_, n)) => *n += 1,
                    None => self.by_category.push((c, 1)),
                }
            }
        }
        self.by_category.sort_by_key(|(c, _)| order(c));
    }

    pub fn of(&self, category: &TagCategory) -> usize {
        self.by_category.iter().find(|(c, _)| c == category).map_or(0, |(_, n)| *n)
    }

    pub fn to_json(&self) -> serde_json::Value {
        let by: serde_json::Map<String, serde_json::Value> = self.by_category.iter().map(|(c, n)| (c.name().to_string(), (*n).into())).collect();
        serde_json::json!({ "by_category": by, "untagged": self.untagged, "total": self.total, "takeovers": self.takeovers })
    }
}

/// The study's categories in its order, then user categories alphabetically.
fn order(c: &TagCategory) -> (usize, String) {
    match TagCategory::PRESETS.iter().position(|p| p == c) {
        Some(i) => (i, String::new()),
        None => (TagCategory::PRESETS.len(), c.name().to_string()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn tag(category: TagCategory, first: u32, last: u32, persons: &[u32], target: TagTarget) -> Tag {
        Tag { id: 0, category, first_frame: first, last_frame: last, persons: persons.to_vec(), target, note: String::new() }
    }

    fn switch(frame: u32, person: i64, takeover: bool) -> IdSwitch {
        IdSwitch { frame, person, from: 1, to: 2, takeover }
    }

    #[test]
    fn a_switch_counts_under_every_category_whose_tag_covers_it() {
        let mut seq = Sequence::new("s", 640, 480, 300, 25.0);
        seq.tags = vec![
            tag(TagCategory::ProlongedOcclusion, 10, 60, &[3], TagTarget::Both),
            tag(TagCategory::UTurn, 40, 70, &[3], TagTarget::Body),
            tag(TagCategory::ProlongedOcclusion, 55, 80, &[3], TagTarget::Both),
            tag(TagCategory::Custom("Lighting".into()), 0, 299, &[], TagTarget::Face),
        ];
        let events = [
            switch(62, 3, false), // frame 61: first frame after the first occlusion, inside U-turn and the 2nd occlusion
            switch(83, 3, true),  // frame 82: two frames after the last tag of person 3
            switch(50, 4, false), // another person
        ];
        let mut body = FailureCounts::default();
        body.add(&seq, Target::Body, &events);
        assert_eq!(body.by_category, vec![(TagCategory::ProlongedOcclusion, 1), (TagCategory::UTurn, 1)]);
        assert_eq!((body.untagged, body.total, body.takeovers), (2, 3, 1));

        let mut face = FailureCounts::default();
        face.add(&seq, Target::Face, &events);
        assert_eq!(face.of(&TagCategory::UTurn), 0, "a body tag does not explain a face switch");
        assert_eq!(face.of(&TagCategory::ProlongedOcclusion), 1);
        assert_eq!(face.of(&TagCategory::Custom("Lighting".into())), 3, "a tag without persons covers everyone");
        assert_eq!(face.untagged, 0);
        assert_eq!(face.to_json()["by_category"]["Lighting"], 3);
    }

    #[test]
    fn the_reappearance_frame_belongs_to_the_event_but_no_later_one() {
        let t = tag(TagCategory::InOutScreen, 100, 150, &[1], TagTarget::Both);
        assert!(!covers(&t, Target::Body, 1, 99));
        assert!(covers(&t, Target::Body, 1, 100));
        assert!(covers(&t, Target::Body, 1, 151));
        assert!(!covers(&t, Target::Body, 1, 152));
        assert!(!covers(&t, Target::Body, 2, 120));
    }
}

//! What must hold after every command. A command that breaks any of it is refused and rolled back.

use crate::model::{Person, Sequence, Tag};

/// Check one person of `seq`: keyframes strictly increasing (so one box per track per frame),
/// inside the sequence, with finite coordinates and a positive size; no empty tracks.
pub fn check_person(seq: &Sequence, p: &Person) -> Result<(), String> {
    for (target, track) in p.tracks() {
        if track.is_empty() {
            return Err(format!("P{} {target}: empty track", p.id));
        }
        for pair in track.keyframes.windows(2) {
            if pair[0].frame >= pair[1].frame {
                return Err(format!("P{} {target}: two boxes at frame {}", p.id, pair[1].frame));
            }
        }
        for k in &track.keyframes {
            if k.frame >= seq.frame_count {
                return Err(format!("P{} {target}: frame {} is past the sequence's last frame {}", p.id, k.frame, seq.frame_count.saturating_sub(1)));
            }
            if !k.bbox.is_valid() {
                return Err(format!("P{} {target} frame {}: box {:?} needs finite coordinates and a positive size", p.id, k.frame, k.bbox));
            }
        }
    }
    Ok(())
}

pub fn check_tag(seq: &Sequence, t: &Tag) -> Result<(), String> {
    if t.first_frame > t.last_frame {
        return Err(format!("tag {}: first frame {} after last frame {}", t.id, t.first_frame, t.last_frame));
    }
    if t.last_frame >= seq.frame_count {
        return Err(format!("tag {}: frame {} is past the sequence's end", t.id, t.last_frame));
    }
    if let Some(missing) = t.persons.iter().find(|id| seq.person(**id).is_none()) {
        return Err(format!("tag {}: no person P{missing}", t.id));
    }
    Ok(())
}

/// The whole sequence: unique sorted ids plus every person and tag.
pub fn check_sequence(seq: &Sequence) -> Result<(), String> {
    if let Some(e) = crate::limits::frames_error(u64::from(seq.frame_count)) {
        return Err(e);
    }
    for pair in seq.persons.windows(2) {
        if pair[0].id >= pair[1].id {
            return Err(format!("person id P{} is not unique", pair[1].id));
        }
    }
    for pair in seq.tags.windows(2) {
        if pair[0].id >= pair[1].id {
            return Err(format!("tag id {} is not unique", pair[1].id));
        }
    }
    seq.persons.iter().try_for_each(|p| check_person(seq, p))?;
    seq.tags.iter().try_for_each(|t| check_tag(seq, t))
}

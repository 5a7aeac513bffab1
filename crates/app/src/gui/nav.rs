//! Where the annotator is: sequence, frame, selection, timeline range, tool, playback, and which
//! persons are hidden. Panels read it; only commands change it.

use std::collections::HashSet;

use crate::model::{PersonId, Target};

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Tool {
    Select,
    Draw(Target),
}

#[derive(Clone, Debug)]
pub struct Nav {
    pub seq: usize,
    pub frame: u32,
    pub selection: Option<(PersonId, Target)>,
    /// Frame range chosen on the timeline (inclusive).
    pub range: Option<(u32, u32)>,
    pub tool: Tool,
    /// 1 forward, -1 backward, 0 paused.
    pub playing: i32,
    pub hidden: HashSet<PersonId>,
    pub show_outside_ghosts: bool,
    /// Show the frame as the anonymised export would write it (`crate::anonymize`).
    pub preview_anonymized: bool,
}

impl Default for Nav {
    fn default() -> Self {
        Self {
            seq: 0,
            frame: 0,
            selection: None,
            range: None,
            tool: Tool::Select,
            playing: 0,
            hidden: HashSet::new(),
            show_outside_ghosts: false,
            preview_anonymized: false,
        }
    }
}

impl Nav {
    /// The selected track at the current frame, for the edit actions.
    pub fn at(&self) -> Option<crate::edit::actions::At> {
        let (person, target) = self.selection?;
        Some(crate::edit::actions::At { seq: self.seq, person, target, frame: self.frame })
    }

    /// The timeline range, else the current frame.
    pub fn range_or_frame(&self) -> (u32, u32) {
        self.range.map_or((self.frame, self.frame), |(a, b)| (a.min(b), a.max(b)))
    }
}

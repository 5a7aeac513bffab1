//! Undo/redo over the command layer, with grouping so that a whole drag is one step.

use crate::model::Dataset;

use super::{Command, EditError, apply};

#[derive(Clone, Debug)]
struct Group {
    label: String,
    /// Inverses, in the order they were produced; undone last-first.
    inverses: Vec<Command>,
}

/// The edit history of one dataset. Every annotation change goes through [`History::apply`].
#[derive(Default, Debug)]
pub struct History {
    undo: Vec<Group>,
    redo: Vec<Group>,
    open: Option<Group>,
    /// Bumped on every change (apply, undo, redo), so autosave and views know something moved.
    revision: u64,
    /// Per sequence: the revision at which it last changed (views cache per sequence on it).
    changed_at: std::collections::HashMap<usize, u64>,
}

impl History {
    pub fn new() -> Self {
        Self::default()
    }

    pub fn revision(&self) -> u64 {
        self.revision
    }

    /// The revision at which sequence `seq` last changed (0: never since the history began).
    /// A view of one sequence is current while this is unchanged, whatever other sequences do.
    pub fn sequence_revision(&self, seq: usize) -> u64 {
        self.changed_at.get(&seq).copied().unwrap_or(0)
    }

    fn bump(&mut self, seq: usize) {
        self.revision += 1;
        self.changed_at.insert(seq, self.revision);
    }

    /// Apply one command; on refusal nothing changes and the reason comes back.
    pub fn apply(&mut self, ds: &mut Dataset, cmd: Command) -> Result<(), EditError> {
        let label = cmd.label().to_string();
        let seq = cmd.sequence();
        let inverse = apply(ds, cmd)?;
        self.bump(seq);
        self.redo.clear();
        match &mut self.open {
            Some(g) => g.inverses.push(inverse),
            None => self.undo.push(Group { label, inverses: vec![inverse] }),
        }
        Ok(())
    }

    /// Start a group: commands until [`History::end_group`] undo as one step.
    pub fn begin_group(&mut self, label: impl Into<String>) {
        self.end_group();
        self.open = Some(Group { label: label.into(), inverses: Vec::new() });
    }

    pub fn end_group(&mut self) {
        if let Some(g) = self.open.take().filter(|g| !g.inverses.is_empty()) {
            self.undo.push(g);
        }
    }

    pub fn can_undo(&self) -> bool {
        !self.undo.is_empty() || self.open.as_ref().is_some_and(|g| !g.inverses.is_empty())
    }

    pub fn can_redo(&self) -> bool {
        !self.redo.is_empty()
    }

    pub fn undo_label(&self) -> Option<&str> {
        self.undo.last().map(|g| g.label.as_str())
    }

    pub fn redo_label(&self) -> Option<&str> {
        self.redo.last().map(|g| g.label.as_str())
    }

    /// Undo the last step; returns its label.
    pub fn undo(&mut self, ds: &mut Dataset) -> Result<Option<String>, EditError> {
        self.end_group();
        let Some(group) = self.undo.pop() else { return Ok(None) };
        let redo = replay(ds, &group)?;
        self.redo.push(redo);
        self.bump_group(&group);
        Ok(Some(group.label))
    }

    /// Redo the last undone step; returns its label.
    pub fn redo(&mut self, ds: &mut Dataset) -> Result<Option<String>, EditError> {
        self.end_group();
        let Some(group) = self.redo.pop() else { return Ok(None) };
        let undo = replay(ds, &group)?;
        self.undo.push(undo);
        self.bump_group(&group);
        Ok(Some(group.label))
    }
}

impl History {
    fn bump_group(&mut self, group: &Group) {
        self.revision += 1;
        for c in &group.inverses {
            self.changed_at.insert(c.sequence(), self.revision);
        }
    }
}

/// Apply a group's inverses last-first and collect their own inverses (the way back).
fn replay(ds: &mut Dataset, group: &Group) -> Result<Group, EditError> {
    let mut back = Vec::with_capacity(group.inverses.len());
    for cmd in group.inverses.iter().rev() {
        back.push(apply(ds, cmd.clone())?);
    }
    Ok(Group { label: group.label.clone(), inverses: back })
}

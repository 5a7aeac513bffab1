//! What the panels show that costs O(sequence) to compute — QA findings, per-person counts,
//! timeline runs, the dataset table, suggested tags — computed once per edit of the sequence
//! (its revision in the edit history), never per UI frame.

use std::collections::HashMap;
use std::rc::Rc;

use crate::model::{Dataset, PersonId, Sequence, Tag, Target};
use crate::qa::Finding;

/// A value and the (sequence, sequence revision) it was computed for.
struct Cached<T> {
    key: (usize, u64),
    value: T,
}

fn refresh<T>(slot: &mut Option<Cached<T>>, key: (usize, u64), make: impl FnOnce() -> T) {
    if slot.as_ref().is_none_or(|c| c.key != key) {
        *slot = Some(Cached { key, value: make() });
    }
}

/// A face is offered as a body's when it sits in the body's head on this share of the frames
/// both are present, and on at least this many frames.
pub const JOIN_SHARE: f64 = 0.8;
pub const JOIN_FRAMES: u32 = 3;

/// Present frame runs per track.
type Runs = HashMap<(PersonId, Target), Vec<(u32, u32)>>;

/// The Persons panel's row for one person.
#[derive(Clone, Debug, PartialEq)]
pub struct PersonRow {
    pub body_frames: u64,
    pub face_frames: u64,
    /// Detector keyframes not yet accepted or corrected.
    pub unchecked: usize,
}

/// The Dataset panel's row for one sequence.
#[derive(Clone, Debug, PartialEq)]
pub struct DatasetRow {
    pub name: String,
    pub frames: u32,
    pub persons: usize,
    pub boxes: u64,
    pub findings: usize,
}

#[derive(Default)]
pub struct Derived {
    qa: Option<Cached<Rc<Vec<Finding>>>>,
    persons: Option<Cached<HashMap<PersonId, PersonRow>>>,
    runs: Option<Cached<Runs>>,
    /// One entry per sequence, each cached on its own revision.
    dataset: Vec<Option<Cached<DatasetRow>>>,
    suggestions_open: bool,
    suggestions: Option<Cached<Vec<Tag>>>,
    /// Face-only persons that are body-only persons' faces (`edit::actions::face_body_joins`).
    joins: Option<Cached<Vec<crate::edit::actions::Join>>>,
    /// Configurations of the experiment grid (they depend on the proposals of every sequence),
    /// with the dataset revision they were counted at.
    grid_cells: Option<(u64, usize)>,
}

impl Derived {
    /// Bring everything up to date for sequence `seq` of `ds`; `revision(i)` is sequence i's
    /// revision. Cheap when nothing changed (a key compare per cache).
    pub fn refresh(&mut self, ds: &Dataset, seq: usize, revision: impl Fn(usize) -> u64, dataset_revision: u64) {
        if self.grid_cells.is_none_or(|(r, _)| r != dataset_revision) {
            self.grid_cells = Some((dataset_revision, crate::grid::cells(ds).len()));
        }
        if let Some(s) = ds.sequences.get(seq) {
            let key = (seq, revision(seq));
            refresh(&mut self.qa, key, || Rc::new(crate::qa::check_sequence(s)));
            refresh(&mut self.persons, key, || person_rows(s));
            refresh(&mut self.joins, key, || crate::edit::actions::face_body_joins(s, JOIN_SHARE, JOIN_FRAMES));
            refresh(&mut self.runs, key, || s.persons.iter().flat_map(|p| p.tracks().map(|(t, tr)| ((p.id, t), tr.present_runs()))).collect());
            if self.suggestions_open {
                refresh(&mut self.suggestions, key, || crate::suggest::suggest(s));
            }
        }
        self.dataset.resize_with(ds.sequences.len(), || None);
        let qa_here = self.qa.as_ref().map(|c| c.value.len());
        for (i, s) in ds.sequences.iter().enumerate() {
            // The sequence on screen has its findings counted already.
            let findings = if i == seq { qa_here } else { None };
            refresh(&mut self.dataset[i], (i, revision(i)), || dataset_row(s, findings));
        }
    }

    pub fn show_suggestions(&mut self, on: bool) {
        self.suggestions_open = on;
        if !on {
            self.suggestions = None;
        }
    }

    pub fn qa(&self) -> &[Finding] {
        self.qa.as_ref().map_or(&[], |c| c.value.as_slice())
    }

    /// The face ↔ body joins offered on the sequence on screen.
    pub fn joins(&self) -> &[crate::edit::actions::Join] {
        self.joins.as_ref().map_or(&[], |c| &c.value)
    }

    pub fn person(&self, id: PersonId) -> Option<&PersonRow> {
        self.persons.as_ref()?.value.get(&id)
    }

    /// Persons with detector keyframes to check, and how many keyframes in all.
    pub fn unchecked(&self) -> (usize, usize) {
        self.persons.as_ref().map_or((0, 0), |c| c.value.values().filter(|r| r.unchecked > 0).fold((0, 0), |(p, b), r| (p + 1, b + r.unchecked)))
    }

    pub fn runs(&self, id: PersonId, t: Target) -> &[(u32, u32)] {
        self.runs.as_ref().and_then(|c| c.value.get(&(id, t))).map_or(&[], Vec::as_slice)
    }

    pub fn dataset_rows(&self) -> impl Iterator<Item = &DatasetRow> {
        self.dataset.iter().flatten().map(|c| &c.value)
    }

    /// The suggested tags while their list is open (for the sequence on screen).
    pub fn suggestions(&self, seq: usize) -> Option<&[Tag]> {
        self.suggestions.as_ref().filter(|c| c.key.0 == seq && self.suggestions_open).map(|c| c.value.as_slice())
    }

    /// How many configurations the experiment grid runs on this dataset.
    pub fn grid_cells(&self) -> usize {
        self.grid_cells.map_or(0, |c| c.1)
    }

    pub fn suggestions_open(&self) -> bool {
        self.suggestions_open
    }
}

fn person_rows(s: &Sequence) -> HashMap<PersonId, PersonRow> {
    s.persons
        .iter()
        .map(|p| {
            let count = |t: Target| p.track(t).map_or(0, |tr| tr.present_frames());
            (p.id, PersonRow { body_frames: count(Target::Body), face_frames: count(Target::Face), unchecked: crate::detect::prefill::unchecked(p) })
        })
        .collect()
}

fn dataset_row(s: &Sequence, findings: Option<usize>) -> DatasetRow {
    let findings = findings.unwrap_or_else(|| crate::qa::check_sequence(s).len());
    DatasetRow { name: s.name.clone(), frames: s.frame_count, persons: s.persons.len(), boxes: s.box_count(), findings }
}

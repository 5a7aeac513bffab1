//! "Compare with…": a second annotation (another annotator's project, a CVAT or MOT file) laid
//! over the document — its boxes drawn as ghosts — and `compare`'s identity disagreements as a
//! review queue. Accepting B's side of one is the identity edit that makes A agree (a swap, or a
//! split where B starts a new identity), one undo step; the comparison is then computed again.

use std::collections::BTreeSet;
use std::path::{Path, PathBuf};

use egui::{Align2, Color32, FontId, Shape, Stroke, vec2};

use crate::compare::{Comparison, Disagreement, compare};
use crate::edit::Command;
use crate::model::{Dataset, Sequence, Target};

use super::app::App;
use super::canvas::Transform;
use super::command::UiCommand;
use super::panels::PanelCtx;

/// The colour of B's ghost boxes: none of the persons' palette is this pale.
pub const GHOST: Color32 = Color32::from_rgb(235, 235, 160);

pub struct Loaded {
    pub path: PathBuf,
    pub b: Dataset,
    pub result: Comparison,
    /// Disagreements marked "keep A's", by sequence name, frame and A's persons (`Loaded::key`).
    pub kept: BTreeSet<(String, u32, Vec<i64>)>,
    /// The document's revision the comparison was made at.
    pub revision: u64,
}

/// One disagreement to review: its sequence (index in the document), target and event.
pub struct Item<'a> {
    pub seq: usize,
    pub target: Target,
    pub d: &'a Disagreement,
}

impl Loaded {
    /// B's sequence paired with the document's sequence `name` (as `compare` pairs them).
    pub fn b_sequence(&self, a: &Dataset, name: &str) -> Option<&Sequence> {
        if let ([_], [only]) = (a.sequences.as_slice(), self.b.sequences.as_slice()) {
            return Some(only);
        }
        self.b.sequences.iter().find(|s| s.name == name)
    }

    /// Every disagreement still to review, in sequence, target and frame order.
    pub fn items<'a>(&'a self, a: &Dataset) -> Vec<Item<'a>> {
        let mut out = Vec::new();
        for s in &self.result.sequences {
            let Some(seq) = a.sequences.iter().position(|x| x.name == s.name) else { continue };
            for t in &s.targets {
                for d in t.disagreements.iter().filter(|d| !self.kept.contains(&Self::key(&s.name, d))) {
                    out.push(Item { seq, target: t.target, d });
                }
            }
        }
        out
    }

    pub fn key(seq: &str, d: &Disagreement) -> (String, u32, Vec<i64>) {
        (seq.to_string(), d.frame, d.a_persons.clone())
    }
}

/// The identity edit that makes A agree with B at `d`, or why there is none: a swap of two
/// persons is `SwapFrom`; a switch to an identity B starts there is `Split` (a new person);
/// a takeover or a longer cycle needs the annotator (Persons panel: reassign, swap, merge).
pub fn accept_b(seq: usize, a: &Sequence, target: Target, d: &Disagreement) -> Result<Command, &'static str> {
    let ids: Vec<u32> = d.a_persons.iter().filter_map(|p| u32::try_from(*p).ok()).collect();
    let frame = d.frame.saturating_sub(1);
    match (d.kind, ids.as_slice()) {
        ("swap", [x, y]) => Ok(Command::SwapFrom { seq, a: *x, b: *y, frame, target: Some(target) }),
        ("switch", [x]) if !d.takeover.first().copied().unwrap_or(true) => {
            let new_id = a.persons.iter().map(|p| p.id).max().unwrap_or(0) + 1;
            // Split cuts body and face alike; B's new identity is of this target only.
            let other = if target == Target::Body { Target::Face } else { Target::Body };
            if a.person(*x).and_then(|p| p.track(other)).is_some_and(|t| t.span().is_some_and(|(_, last)| last >= frame)) {
                return Err("B starts a new identity for one target only: split the track in the Persons panel");
            }
            Ok(Command::Split { seq, person: *x, frame, new_id })
        }
        ("swap", _) => Err("more than two persons exchanged: use swap in the Persons panel"),
        _ => Err("B gives the box to another person: use reassign in the Persons panel"),
    }
}

/// B's boxes of the current frame, dashed, labelled with B's ids.
pub fn draw_ghosts(cx: &PanelCtx, painter: &egui::Painter, t: &Transform) {
    let (Some(loaded), Some(seq)) = (cx.results.compare.as_ref(), cx.seq()) else { return };
    let Some(b) = loaded.b_sequence(&cx.doc.dataset, &seq.name) else { return };
    for p in &b.persons {
        for target in Target::ALL {
            let Some(x) = p.box_at(target, cx.nav.frame) else { continue };
            let r = t.rect(&x.bbox);
            let pts = [r.left_top(), r.right_top(), r.right_bottom(), r.left_bottom(), r.left_top()];
            painter.extend(Shape::dashed_line(&pts, Stroke::new(1.5, GHOST), 2.0, 4.0));
            painter.text(r.right_bottom() + vec2(-2.0, -2.0), Align2::RIGHT_BOTTOM, format!("B{}", p.id), FontId::monospace(11.0), GHOST);
        }
    }
}

impl App {
    /// Open B and compare the document with it.
    pub(super) fn compare_with(&mut self, path: &Path) {
        let opened = match crate::open::open(path, &crate::formats::LabelMap::default()) {
            Ok(o) => o,
            Err(e) => {
                self.status = format!("compare: {}: {e}", path.display());
                return;
            }
        };
        match compare(&self.doc.dataset, &opened.dataset) {
            Ok(result) if !result.sequences.is_empty() => {
                let loaded = Loaded { path: path.to_path_buf(), b: opened.dataset, result, kept: BTreeSet::new(), revision: self.doc.history.revision() };
                let n = loaded.items(&self.doc.dataset).len();
                self.status = format!("compared with {}: {n} identity disagreements", path.display());
                self.results.compare = Some(loaded);
                self.panels.compare.open = true;
                // A command from outside a frame (a file dialog, a test): show the window now.
                self.request_repaint();
            }
            Ok(_) => self.status = format!("compare: no sequence of {} pairs with this project's", path.display()),
            Err(e) => self.status = format!("compare: {e}"),
        }
    }

    /// Compare again after the document changed (an accepted item, any edit).
    pub(super) fn recompare(&mut self) {
        let Some(loaded) = self.results.compare.as_mut() else { return };
        if let Ok(r) = compare(&self.doc.dataset, &loaded.b) {
            loaded.result = r;
            loaded.revision = self.doc.history.revision();
        }
    }

    pub(super) fn run_compare_command(&mut self, c: UiCommand) {
        match c {
            UiCommand::CompareWith(p) => self.compare_with(&p),
            UiCommand::Recompare => self.recompare(),
            UiCommand::CloseCompare => {
                self.results.compare = None;
                self.panels.compare.open = false;
            }
            UiCommand::KeepA(key) => {
                if let Some(l) = self.results.compare.as_mut() {
                    l.kept.insert(key);
                }
            }
            UiCommand::AcceptB { seq, target, frame, a_persons } => {
                let Some(l) = self.results.compare.as_ref() else { return };
                let Some(a) = self.doc.sequence(seq) else { return };
                let found =
                    l.items(&self.doc.dataset).into_iter().find(|i| i.seq == seq && i.target == target && i.d.frame == frame && i.d.a_persons == a_persons);
                let Some(item) = found else { return };
                match accept_b(seq, a, target, item.d) {
                    Ok(cmd) => {
                        self.edit(cmd);
                        self.recompare();
                    }
                    Err(why) => self.status = format!("compare: {why}"),
                }
            }
            _ => {}
        }
    }
}

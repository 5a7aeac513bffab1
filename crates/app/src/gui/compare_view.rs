//! "Compare with…": a second annotation (another annotator's project, a CVAT or MOT file) laid
//! over the document — its boxes drawn as ghosts — and `compare`'s identity disagreements as a
//! review queue. Accepting B's side of one is the identity edit that makes A agree (a swap, or a
//! split where B starts a new identity), one undo step; the comparison is then computed again.

use std::collections::BTreeSet;
use std::path::PathBuf;

use egui::{Align2, Color32, FontId, Shape, Stroke, vec2};

use crate::compare::{Comparison, Disagreement};
use crate::edit::Command;
use crate::model::{Dataset, Sequence, Target};

use super::canvas::Transform;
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

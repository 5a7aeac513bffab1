//! Handlers of "Compare with...": load the second annotation, compare again after edits, take
//! B's boxes for a disagreement (through the edit layer), keep A's.

use std::collections::BTreeSet;
use std::path::Path;

use crate::compare::compare;

use super::super::app::App;
use super::super::compare_view::{Loaded, accept_b};
use super::UiCommand;

impl App {
    /// Open B and compare the document with it.
    pub(in crate::gui) fn compare_with(&mut self, path: &Path) {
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
    pub(in crate::gui) fn recompare(&mut self) {
        let Some(loaded) = self.results.compare.as_mut() else { return };
        if let Ok(r) = compare(&self.doc.dataset, &loaded.b) {
            loaded.result = r;
            loaded.revision = self.doc.history.revision();
        }
    }

    pub(in crate::gui) fn run_compare_command(&mut self, c: UiCommand) {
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

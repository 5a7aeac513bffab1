//! Handlers of the project file: open (asking about labels first), save to the project's own
//! file (a refusal becomes the matching question), save a copy, take the lock over, save and
//! quit, recover an autosave.

use std::path::PathBuf;

use crate::edit::actions;
use crate::formats::LabelMap;

use super::super::app::App;
use super::super::document::SaveError;
use super::super::label_dialog::LabelDialog;
use super::super::project_dialogs::ProjectQuestion;
use super::UiCommand;

impl App {
    /// Open `p`; a CVAT file with labels nobody mapped asks first. An annotation file for the
    /// sequence on screen (same length, one sequence) lands in it as one undo step, its persons
    /// added beside the ones there; anything else opens as a new document.
    pub(in crate::gui) fn open_with(&mut self, p: PathBuf, labels: LabelMap) {
        use super::super::open::OpenError;
        let doc = match super::super::open::open_with(&p, &labels) {
            Ok(doc) => doc,
            Err(OpenError::Labels(u)) => {
                self.label_dialog = Some(LabelDialog::new(p, &u, &self.label_memory, labels));
                // Drawn on the next frame: ask for one (the command ran after this frame's windows).
                self.request_repaint();
                return;
            }
            Err(OpenError::Message(e)) => {
                self.status = e;
                return;
            }
        };
        let is_annotations = doc.path.is_none() && !crate::open::is_video(&p) && p.is_file();
        let here = self.doc.sequence(self.nav.seq).filter(|s| s.media != crate::model::MediaRef::None);
        if let (true, [incoming], Some(here)) = (is_annotations, doc.dataset.sequences.as_slice(), here)
            && let Some(cmd) = crate::edit::actions::import_persons(here, self.nav.seq, incoming)
        {
            let n = incoming.persons.len();
            self.push(UiCommand::Edit(cmd));
            self.status = format!("imported {n} persons from {} into this sequence (undo with Ctrl+Z)", p.display());
            return;
        }
        let recent = std::mem::take(&mut self.recent);
        let memory = std::mem::take(&mut self.label_memory);
        let (ctx, proxies) = (self.ctx.clone(), self.proxies);
        *self = App::new(doc);
        self.ctx = ctx;
        if proxies {
            self.enable_proxies();
        }
        self.label_memory = memory;
        let older: Vec<PathBuf> = recent.into_iter().filter(|r| !self.recent.contains(r)).collect();
        self.recent.extend(older);
        self.status = format!("opened {}", p.display());
    }

    /// Save to the project's own file, turning a refusal into the matching question.
    pub(in crate::gui) fn save_own(&mut self, overwrite: bool) {
        match self.doc.save_with(None, overwrite) {
            Ok(p) => self.status = format!("saved {}", p.display()),
            Err(SaveError::ChangedOnDisk(p)) => {
                self.status = format!("{} changed on disk: not saved", p.display());
                self.question = Some(ProjectQuestion::ChangedOnDisk(p));
            }
            Err(e @ SaveError::ReadOnly(_)) => {
                self.status = e.to_string();
                self.question = Some(ProjectQuestion::Held);
            }
            Err(e) => self.status = e.to_string(),
        }
        // A question set while commands drain is drawn on the next frame: ask for one.
        if self.question.is_some() {
            self.request_repaint();
        }
    }

    pub(in crate::gui) fn save_as(&mut self, p: PathBuf) {
        match self.doc.save(Some(p)) {
            Ok(p) => self.status = format!("saved {}", p.display()),
            Err(e) => self.status = e,
        }
    }

    /// Take the project's lock over from the other writer ("Take over").
    pub(in crate::gui) fn take_over(&mut self) {
        match self.doc.take_over() {
            Ok(()) => self.status = "took the project over: this window writes it now".into(),
            Err(e) => self.status = e,
        }
    }

    /// SIGTERM/SIGINT: what closing the window does, without the question — unsaved work goes
    /// to the autosave (offered at the next start), the lock is let go, the window closes.
    pub(in crate::gui) fn end_session(&mut self) {
        self.finish_autosave();
        self.status = match self.doc.autosave() {
            Some(Err(e)) => format!("ending: the autosave failed ({e}); unsaved edits are lost"),
            Some(Ok(p)) => format!("ending: unsaved edits are in {}", p.display()),
            None => "ending".into(),
        };
        self.doc.release_lock();
        self.close.done();
        if let Some(ctx) = &self.ctx {
            ctx.send_viewport_cmd(egui::ViewportCommand::Close);
        }
    }

    /// "Save and quit" of the unsaved-changes question: the window closes once saved.
    pub(in crate::gui) fn save_and_quit(&mut self) {
        match self.doc.save(None) {
            Ok(_) => {
                self.close.done();
                if let Some(ctx) = &self.ctx {
                    ctx.send_viewport_cmd(egui::ViewportCommand::Close);
                }
            }
            Err(e) => self.status = e,
        }
    }

    pub(in crate::gui) fn recover(&mut self, accept: bool) {
        let Some(auto) = self.recover_offer.take() else { return };
        if !accept {
            let _ = std::fs::remove_file(&auto);
            return;
        }
        match crate::project::load(&auto) {
            Ok(ds) => {
                let cmds = actions::restore_all(&self.doc.dataset, ds);
                self.doc.history.begin_group("Recover autosave");
                for c in cmds {
                    self.edit(c);
                }
                self.doc.history.end_group();
                self.status = format!("recovered {}", auto.display());
            }
            Err(e) => self.status = e.to_string(),
        }
    }
}

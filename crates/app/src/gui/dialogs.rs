//! The app's modal questions: unsaved changes on close, recovering an autosave, what a CVAT
//! file's labels become, and the project-file questions (`project_dialogs.rs`).

use super::app::App;
use super::command::UiCommand;
use super::label_dialog::Decision;

/// The close button asked while there are unsaved changes.
#[derive(Default)]
pub struct CloseGuard {
    asking: bool,
    /// "Discard" was chosen: the next close goes through.
    allowed: bool,
}

impl App {
    pub(super) fn dialogs(&mut self, ui: &egui::Ui) {
        self.recover_dialog(ui.ctx());
        self.label_dialog(ui);
        self.project_questions(ui);
        self.close_guard(ui);
    }

    fn recover_dialog(&mut self, ctx: &egui::Context) {
        let Some(auto) = self.recover_offer.clone() else { return };
        egui::Modal::new(egui::Id::unique("recover")).show(ctx, |ui| {
            ui.heading("Recover unsaved work?");
            ui.label(format!("{} is newer than the project: Footing may have stopped before saving.", auto.display()));
            ui.horizontal(|ui| {
                if ui.button("Recover").clicked() {
                    self.push(UiCommand::Recover(true));
                }
                if ui.button("Discard autosave").clicked() {
                    self.push(UiCommand::Recover(false));
                }
            });
        });
    }

    fn label_dialog(&mut self, ui: &egui::Ui) {
        let Some(d) = self.label_dialog.as_mut() else { return };
        match d.show(ui.ctx()) {
            Some(Decision::Import(map)) => {
                let path = d.path.clone();
                self.label_dialog = None;
                self.push(UiCommand::OpenWith(path, map));
                ui.ctx().request_repaint();
            }
            Some(Decision::Cancel) => self.label_dialog = None,
            None => {}
        }
    }

    fn close_guard(&mut self, ui: &egui::Ui) {
        if ui.input(|i| i.viewport().close_requested()) && self.doc.is_dirty() && !self.close.allowed {
            ui.send_viewport_cmd(egui::ViewportCommand::CancelClose);
            self.close.asking = true;
        }
        if !self.close.asking {
            return;
        }
        let ctx = ui.ctx().clone();
        let modal = egui::Modal::new(egui::Id::unique("unsaved_changes")).show(&ctx, |ui| {
            ui.heading("Unsaved changes");
            ui.label("Save them before closing?");
            ui.horizontal(|ui| {
                if ui.button("Save and quit").clicked() {
                    match self.doc.save(None) {
                        Ok(_) => {
                            self.close.asking = false;
                            ui.send_viewport_cmd(egui::ViewportCommand::Close);
                        }
                        Err(e) => self.status = e,
                    }
                }
                if ui.button("Discard").clicked() {
                    self.close.allowed = true;
                    self.close.asking = false;
                    ui.send_viewport_cmd(egui::ViewportCommand::Close);
                }
                if ui.button("Cancel").clicked() {
                    self.close.asking = false;
                }
            });
        });
        if modal.should_close() {
            self.close.asking = false;
        }
    }
}

//! The app's modal questions, drawn as views: unsaved changes on close, recovering an autosave,
//! what a CVAT file's labels become, and the project-file questions (`project_dialogs.rs`).
//! They read the document and push [`UiCommand`]s; what they keep is only their own UI state
//! (whether the close question is open, the label choices shown).

use std::path::Path;

use super::command::UiCommand;
use super::document::Document;
use super::label_dialog::{Decision, LabelDialog};
use super::project_dialogs::{self, ProjectQuestion};

/// The close button asked while there are unsaved changes.
#[derive(Default)]
pub struct CloseGuard {
    asking: bool,
    /// "Discard" was chosen: the next close goes through.
    allowed: bool,
}

impl CloseGuard {
    /// The question is answered: the window may close.
    pub fn done(&mut self) {
        self.asking = false;
        self.allowed = true;
    }
}

/// What the questions see.
pub struct DialogCtx<'a> {
    pub doc: &'a Document,
    pub recover_offer: Option<&'a Path>,
    pub question: Option<&'a ProjectQuestion>,
}

/// Draw whichever questions are open; their answers become commands in `out`.
pub fn show(ui: &egui::Ui, cx: &DialogCtx, close: &mut CloseGuard, label: Option<&mut LabelDialog>, out: &mut Vec<UiCommand>) {
    if let Some(auto) = cx.recover_offer {
        recover_dialog(ui.ctx(), auto, out);
    }
    if let Some(d) = label {
        label_dialog(ui, d, out);
    }
    if let Some(q) = cx.question {
        project_dialogs::show(ui.ctx(), cx.doc, q, out);
    }
    close_guard(ui, cx.doc, close, out);
}

fn recover_dialog(ctx: &egui::Context, auto: &Path, out: &mut Vec<UiCommand>) {
    egui::Modal::new(egui::Id::unique("recover")).show(ctx, |ui| {
        ui.heading("Recover unsaved work?");
        ui.label(format!("{} is newer than the project: Footing may have stopped before saving.", auto.display()));
        ui.horizontal(|ui| {
            if ui.button("Recover").clicked() {
                out.push(UiCommand::Recover(true));
            }
            if ui.button("Discard autosave").clicked() {
                out.push(UiCommand::Recover(false));
            }
        });
    });
}

fn label_dialog(ui: &egui::Ui, d: &mut LabelDialog, out: &mut Vec<UiCommand>) {
    match d.show(ui.ctx()) {
        Some(Decision::Import(map)) => {
            out.push(UiCommand::CloseLabelDialog);
            out.push(UiCommand::OpenWith(d.path.clone(), map));
            ui.ctx().request_repaint();
        }
        Some(Decision::Cancel) => out.push(UiCommand::CloseLabelDialog),
        None => {}
    }
}

fn close_guard(ui: &egui::Ui, doc: &Document, close: &mut CloseGuard, out: &mut Vec<UiCommand>) {
    if ui.input(|i| i.viewport().close_requested()) && doc.is_dirty() && !close.allowed {
        ui.send_viewport_cmd(egui::ViewportCommand::CancelClose);
        close.asking = true;
    }
    if !close.asking {
        return;
    }
    let ctx = ui.ctx().clone();
    let modal = egui::Modal::new(egui::Id::unique("unsaved_changes")).show(&ctx, |ui| {
        ui.heading("Unsaved changes");
        ui.label("Save them before closing?");
        ui.horizontal(|ui| {
            if ui.button("Save and quit").clicked() {
                out.push(UiCommand::SaveAndQuit);
            }
            if ui.button("Discard").clicked() {
                close.done();
                ui.send_viewport_cmd(egui::ViewportCommand::Close);
            }
            if ui.button("Cancel").clicked() {
                close.asking = false;
            }
        });
    });
    if modal.should_close() {
        close.asking = false;
    }
}

//! The menu bar: open (file, folder, typed path, recent), save, export, undo/redo, view options,
//! help, and the tool switch.

use std::path::PathBuf;

use crate::formats::ExportFormat;
use crate::gui::command::UiCommand;
use crate::gui::keymap::SAVE;
use crate::gui::nav::Tool;
use crate::model::Target;

use super::PanelCtx;

#[derive(Default)]
pub struct MenuBar {
    /// The "Open path" field.
    path_text: String,
}

fn pick_open() -> Option<PathBuf> {
    rfd::FileDialog::new().add_filter("Footing, CVAT, MOT", &["json", "xml", "txt"]).pick_file()
}

fn pick_project() -> Option<PathBuf> {
    rfd::FileDialog::new().set_file_name("project.footing.json").save_file()
}

impl MenuBar {
    pub fn show(&mut self, ui: &mut egui::Ui, cx: &mut PanelCtx) {
        egui::Panel::top("menu").show(ui, |ui| {
            egui::MenuBar::new().ui(ui, |ui| {
                ui.menu_button("File", |ui| self.file(ui, cx));
                ui.menu_button("Edit", |ui| {
                    let history = &cx.doc.history;
                    let undo = history.undo_label().map_or("Undo".to_string(), |l| format!("Undo {l}"));
                    if ui.add_enabled(history.can_undo(), egui::Button::new(undo)).clicked() {
                        cx.push(UiCommand::Undo);
                        ui.close();
                    }
                    let redo = history.redo_label().map_or("Redo".to_string(), |l| format!("Redo {l}"));
                    if ui.add_enabled(history.can_redo(), egui::Button::new(redo)).clicked() {
                        cx.push(UiCommand::Redo);
                        ui.close();
                    }
                });
                ui.menu_button("View", |ui| {
                    let mut ghosts = cx.nav.show_outside_ghosts;
                    if ui.checkbox(&mut ghosts, "Ghost boxes where outside").changed() {
                        cx.push(UiCommand::SetGhosts(ghosts));
                    }
                    let mut anonymized = cx.nav.preview_anonymized;
                    if ui
                        .checkbox(&mut anonymized, "Preview anonymised")
                        .on_hover_text("every face covered as `footing export --format video --anonymize` would (persons with 'face ok' stay visible)")
                        .changed()
                    {
                        cx.push(UiCommand::SetAnonymizedPreview(anonymized));
                    }
                    if ui.button("Fit frame").clicked() {
                        cx.push(UiCommand::FitFrame);
                        ui.close();
                    }
                });
                ui.menu_button("Help", |ui| {
                    if ui.button("Shortcuts (?)").clicked() {
                        cx.push(UiCommand::ToggleHelp);
                        ui.close();
                    }
                });
                ui.separator();
                for (label, tool) in [("Select", Tool::Select), ("Body (B)", Tool::Draw(Target::Body)), ("Face (F)", Tool::Draw(Target::Face))] {
                    if ui.selectable_label(cx.nav.tool == tool, label).clicked() {
                        cx.push(UiCommand::SetTool(tool));
                    }
                }
            });
        });
    }

    fn file(&mut self, ui: &mut egui::Ui, cx: &mut PanelCtx) {
        if ui.button("Open...").clicked() {
            if let Some(p) = pick_open() {
                cx.push(UiCommand::Open(p));
            }
            ui.close();
        }
        if ui.button("Open folder...").clicked() {
            if let Some(p) = rfd::FileDialog::new().pick_folder() {
                cx.push(UiCommand::Open(p));
            }
            ui.close();
        }
        ui.horizontal(|ui| {
            let l = ui.label("Path");
            ui.text_edit_singleline(&mut self.path_text).labelled_by(l.id);
            if ui.button("Open path").clicked() && !self.path_text.is_empty() {
                cx.push(UiCommand::Open(PathBuf::from(self.path_text.trim())));
                ui.close();
            }
        });
        if !cx.recent.is_empty() {
            ui.menu_button("Recent", |ui| {
                for r in cx.recent {
                    if ui.button(r.display().to_string()).clicked() {
                        cx.cmds.push(UiCommand::Open(r.clone()));
                        ui.close();
                    }
                }
            });
        }
        ui.separator();
        if ui.add(egui::Button::new("Save").shortcut_text(ui.ctx().format_shortcut(&SAVE))).clicked() {
            if cx.doc.path.is_some() {
                cx.push(UiCommand::Save);
            } else if let Some(p) = pick_project() {
                cx.push(UiCommand::SaveAs(p));
            }
            ui.close();
        }
        if ui.button("Save As...").clicked() {
            if let Some(p) = pick_project() {
                cx.push(UiCommand::SaveAs(p));
            }
            ui.close();
        }
        if ui
            .button("Compare with...")
            .on_hover_text("Another annotation of these sequences (a project, CVAT or MOT file): its boxes as ghosts, the identity disagreements to review")
            .clicked()
        {
            if let Some(p) = rfd::FileDialog::new().pick_file() {
                cx.push(UiCommand::CompareWith(p));
            }
            ui.close();
        }
        ui.menu_button("Export", |ui| {
            for (label, fmt) in [
                ("MOT Challenge GT...", ExportFormat::Mot),
                ("CVAT for video 1.1...", ExportFormat::CvatVideo),
                ("CVAT for images 1.1...", ExportFormat::CvatImages),
            ] {
                if ui.button(label).clicked() {
                    if let Some(p) = rfd::FileDialog::new().pick_folder() {
                        cx.push(UiCommand::Export(fmt, p));
                    }
                    ui.close();
                }
            }
            ui.separator();
            if ui.button("Anonymised video...").on_hover_text("every face covered but those with consent, then checked for leaks").clicked() {
                cx.push(UiCommand::ShowAnonymize(true));
                ui.close();
            }
        });
        ui.separator();
        if ui.button("Quit").clicked() {
            ui.send_viewport_cmd(egui::ViewportCommand::Close);
        }
    }
}

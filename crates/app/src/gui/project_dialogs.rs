//! The two questions about the project file itself: another Footing holds it (open read-only
//! or take over), and it changed on disk since it was loaded (reload, save a copy, overwrite).

use std::path::PathBuf;

use super::command::UiCommand;
use super::document::Document;

/// Which question is open.
#[derive(Clone, Debug, PartialEq)]
pub enum ProjectQuestion {
    /// Another writer holds the project; this window is read-only until it takes over.
    Held,
    /// The file on disk is not what this window loaded or saved.
    ChangedOnDisk(PathBuf),
}

/// `<stem>-mine.footing.json` beside `path`: where "Save a copy" writes.
pub fn copy_path(path: &std::path::Path) -> PathBuf {
    let name = path.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default();
    let stem = name.strip_suffix(crate::project::EXTENSION).unwrap_or(&name);
    path.with_file_name(format!("{stem}-mine{}", crate::project::EXTENSION))
}

/// The question `q` about the project file; the answer becomes commands in `out`.
pub fn show(ctx: &egui::Context, doc: &Document, q: &ProjectQuestion, out: &mut Vec<UiCommand>) {
    // The answer runs after the question is closed: "Overwrite" may ask again.
    let (mut close, mut answer) = (false, None);
    let modal = egui::Modal::new(egui::Id::unique("project_question")).show(ctx, |ui| match q {
        ProjectQuestion::Held => {
            ui.heading("Project in use");
            let who = doc.read_only.as_ref().map_or_else(|| "another Footing".to_string(), ToString::to_string);
            ui.label(format!("{who} is writing this project."));
            if let Some(h) = doc.read_only.as_ref().filter(|h| h.probably_gone()) {
                ui.label(format!(
                    "It has not refreshed its lock for {} s (a Footing refreshes it every {} s): it has probably stopped, or lost this drive. Take it over if nobody is working there.",
                    h.unrefreshed_secs(),
                    crate::project::lock::REFRESH_SECS
                ));
            }
            ui.label("Open it read-only (your edits can be saved under another name), or take it over: whatever the other window has not saved may then be lost when it saves.");
            ui.horizontal(|ui| {
                if ui.button("Open read-only").clicked() {
                    close = true;
                }
                if ui.button("Take over").clicked() {
                    answer = Some(UiCommand::TakeOver);
                    close = true;
                }
            });
        }
        ProjectQuestion::ChangedOnDisk(path) => {
            ui.heading("Changed on disk");
            ui.label(format!("{} was saved by someone else since this window loaded it.", path.display()));
            ui.horizontal(|ui| {
                if ui.button("Reload from disk").on_hover_text("Your unsaved edits here are dropped").clicked() {
                    answer = Some(UiCommand::Open(path.clone()));
                    close = true;
                }
                if ui.button("Save a copy").on_hover_text(copy_path(path).display().to_string()).clicked() {
                    answer = Some(UiCommand::SaveAs(copy_path(path)));
                    close = true;
                }
                if ui.button("Overwrite").on_hover_text("Their changes on disk are replaced by yours").clicked() {
                    answer = Some(UiCommand::Overwrite);
                    close = true;
                }
                if ui.button("Cancel").clicked() {
                    close = true;
                }
            });
        }
    });
    if close || modal.should_close() {
        out.push(UiCommand::CloseQuestion);
    }
    out.extend(answer);
}

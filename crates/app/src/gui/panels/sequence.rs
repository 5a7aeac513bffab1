//! The sequence's metadata: category, main actors and bystanders, notes.

use crate::edit::Command;
use crate::gui::command::UiCommand;
use crate::model::CATEGORY_PRESETS;

use super::PanelCtx;

#[derive(Default)]
pub struct SequencePanel;

impl SequencePanel {
    pub fn show(&mut self, ui: &mut egui::Ui, cx: &mut PanelCtx) {
        let seq = cx.nav.seq;
        let Some(s) = cx.doc.sequence(seq) else { return };
        let mut meta = s.meta.clone();
        ui.label(format!("{} - {}x{}, {} frames at {} fps", s.name, s.width, s.height, s.frame_count, s.fps));
        egui::ComboBox::from_label("category").selected_text(if meta.category.is_empty() { "-".to_string() } else { meta.category.clone() }).show_ui(
            ui,
            |ui| {
                for c in CATEGORY_PRESETS {
                    ui.selectable_value(&mut meta.category, c.to_string(), c);
                }
            },
        );
        ui.horizontal(|ui| {
            let l = ui.label("main actors");
            ui.add(egui::DragValue::new(&mut meta.main_actors).range(0..=20)).labelled_by(l.id);
            let l = ui.label("bystanders");
            ui.add(egui::DragValue::new(&mut meta.bystanders).range(0..=50)).labelled_by(l.id);
        });
        let l = ui.label("notes");
        ui.text_edit_multiline(&mut meta.notes).labelled_by(l.id);
        if meta != s.meta {
            cx.push(UiCommand::Edit(Command::SetSequenceMeta { seq, meta }));
        }
    }
}

//! The dataset: every sequence with its size and QA findings (cached per sequence edit); a click
//! switches to it.

use crate::gui::command::UiCommand;

use super::PanelCtx;

#[derive(Default)]
pub struct DatasetPanel;

impl DatasetPanel {
    pub fn show(&mut self, ui: &mut egui::Ui, cx: &mut PanelCtx) {
        let mut cmds = Vec::new();
        egui::Grid::new("dataset").num_columns(5).striped(true).show(ui, |ui| {
            for h in ["sequence", "frames", "persons", "boxes", "QA"] {
                ui.label(h);
            }
            ui.end_row();
            for (i, r) in cx.derived.dataset_rows().enumerate() {
                if ui.selectable_label(i == cx.nav.seq, &r.name).clicked() {
                    cmds.push(UiCommand::SwitchSequence(i));
                }
                ui.label(r.frames.to_string());
                ui.label(r.persons.to_string());
                ui.label(r.boxes.to_string());
                ui.label(r.findings.to_string());
                ui.end_row();
            }
        });
        cx.cmds.extend(cmds);
    }
}

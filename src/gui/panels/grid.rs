//! The experiment grid: every configuration of the study on the dataset with its switches by
//! failure event; clicking one loads it into the tracker preview and runs it on this sequence.

use egui::RichText;

use crate::gui::command::UiCommand;
use crate::model::TagCategory;

use super::PanelCtx;

#[derive(Default)]
pub struct GridPanel;

impl GridPanel {
    pub fn show(&mut self, ui: &mut egui::Ui, cx: &mut PanelCtx) {
        ui.horizontal(|ui| {
            let n = cx.derived.grid_cells();
            if ui.add_enabled(cx.jobs.grid.is_none(), egui::Button::new(format!("Run all {n} configurations"))).clicked() {
                cx.push(UiCommand::RunGrid);
            }
            if let Some(job) = &cx.jobs.grid {
                ui.spinner();
                let (done, total) = job.progress();
                ui.label(format!("{done}/{total}"));
            }
        });
        let Some(out) = &cx.results.grid else { return };
        if out.revision != cx.doc.history.revision() {
            ui.label("(edited since: run again)");
        }
        let short = TagCategory::PRESETS;
        let mut chosen = None;
        egui::Grid::new("grid_results").striped(true).show(ui, |ui| {
            for h in ["config", "HOTA", "IDF1", "IDSW"].into_iter().map(String::from).chain(short.iter().map(TagCategory::short)).chain(["untagged".into()]) {
                ui.label(RichText::new(h).strong());
            }
            ui.end_row();
            for g in &out.results {
                let s = g.combined.summary();
                if ui.link(g.cell.name()).on_hover_text("Load into the tracker preview and run on this sequence").clicked() {
                    chosen = Some(g.cell.clone());
                }
                ui.label(format!("{:.1}", 100.0 * s["HOTA"].as_f64().unwrap_or(0.0)));
                ui.label(format!("{:.1}", 100.0 * s["IDF1"].as_f64().unwrap_or(0.0)));
                ui.label(g.combined.clear.idsw.to_string());
                for c in &short {
                    ui.label(g.failures.of(c).to_string());
                }
                ui.label(g.failures.untagged.to_string());
                ui.end_row();
            }
        });
        ui.label(crate::model::SHORT_LEGEND);
        if let Some(cell) = chosen {
            cx.push(UiCommand::RunPreview(crate::gui::preview::Settings::from_cell(&cell)));
        }
    }
}

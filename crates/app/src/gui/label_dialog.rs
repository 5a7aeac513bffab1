//! The window that asks what the labels of a CVAT file become (body, face or skip) before it
//! is imported, as `footing import --label NAME=…` does on the command line. Choices are
//! remembered per label name for the next file.

use std::collections::BTreeMap;
use std::path::PathBuf;

use crate::formats::labels::{self, LabelChoice, LabelMap, UnmappedLabels};

pub struct LabelDialog {
    pub path: PathBuf,
    /// Each unmapped label with what it holds, and the choice shown for it.
    pub rows: Vec<(String, String, LabelChoice)>,
    /// Choices already made for labels of this file (a second refusal adds to them).
    pub given: LabelMap,
}

/// What the user decided.
pub enum Decision {
    Import(LabelMap),
    Cancel,
}

impl LabelDialog {
    /// Rows for `unmapped`, each preset to the user's last choice for that name, else the
    /// name's suggestion.
    pub fn new(path: PathBuf, unmapped: &UnmappedLabels, memory: &BTreeMap<String, LabelChoice>, given: LabelMap) -> Self {
        let rows = unmapped
            .0
            .iter()
            .map(|u| (u.label.clone(), u.counts_text(), memory.get(&u.label).copied().unwrap_or_else(|| LabelChoice::suggest(&u.label))))
            .collect();
        Self { path, rows, given }
    }

    /// The mapping the rows say, on top of the choices given before.
    pub fn mapping(&self) -> LabelMap {
        let mut m = self.given.clone();
        for (label, _, choice) in &self.rows {
            m.0.insert(label.clone(), *choice);
        }
        m
    }

    pub fn show(&mut self, ctx: &egui::Context) -> Option<Decision> {
        let mut decision = None;
        let modal = egui::Modal::new(egui::Id::unique("cvat_labels")).show(ctx, |ui| {
            ui.heading("Map the labels");
            ui.label(format!(
                "{} has labels that are neither body nor face:",
                self.path.file_name().map_or_else(String::new, |n| n.to_string_lossy().into_owned())
            ));
            egui::Grid::new("label_rows").striped(true).show(ui, |ui| {
                ui.strong("label");
                ui.strong("holds");
                ui.strong("becomes");
                ui.end_row();
                for (label, counts, choice) in &mut self.rows {
                    let shown = labels::shown(label);
                    ui.label(shown);
                    ui.label(counts.as_str());
                    ui.horizontal(|ui| {
                        for c in LabelChoice::ALL {
                            ui.selectable_value(choice, c, c.name()).on_hover_text(format!("{shown} → {}", c.name()));
                        }
                    });
                    ui.end_row();
                }
            });
            ui.label("Shapes other than boxes (polygons, masks, points…) are read past and counted.");
            ui.horizontal(|ui| {
                if ui.button("Import").clicked() {
                    decision = Some(Decision::Import(self.mapping()));
                }
                if ui.button("Cancel").clicked() {
                    decision = Some(Decision::Cancel);
                }
            });
        });
        if decision.is_none() && modal.should_close() {
            decision = Some(Decision::Cancel);
        }
        decision
    }
}

//! The experiment grid: every configuration of the study on the dataset with its switches by
//! failure event (a table and the report's failure chart); clicking one loads it into the
//! tracker preview and runs it on this sequence; the report is a button away.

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
        failure_chart(ui, &out.results);
        if ui.button("Write report...").on_hover_text("The tables and figures as footing report writes them: index.html, SVG/PNG, CSV/Markdown/LaTeX").clicked()
            && let Some(dir) = rfd::FileDialog::new().set_directory(&cx.doc.base_dir).pick_folder()
        {
            cx.push(UiCommand::WriteReport(dir));
        }
        if let Some(cell) = chosen {
            cx.push(UiCommand::RunPreview(crate::gui::preview::Settings::from_cell(&cell)));
        }
    }
}

/// The report's failure figure (`report::failure_figure`, the same numbers): one horizontal bar
/// per configuration, its ID switches stacked by the tagged category they fall in.
fn failure_chart(ui: &mut egui::Ui, results: &[crate::grid::GridResult]) {
    let fig = crate::report::failure_figure(results);
    let n = fig.bars.len();
    if n == 0 || fig.series.is_empty() {
        return;
    }
    // The first configuration at the top, as in the table.
    let y = |i: usize| (n - 1 - i) as f64;
    let names = fig.bars.clone();
    let mut charts: Vec<egui_plot::BarChart> = Vec::new();
    for s in &fig.series {
        let bars = s.values.iter().enumerate().map(|(i, v)| egui_plot::Bar::new(y(i), *v).name(&names[i]).width(0.7)).collect();
        let chart = egui_plot::BarChart::new(s.name.clone(), bars).color(egui::Color32::from_rgb(s.color.0, s.color.1, s.color.2)).horizontal();
        let below: Vec<&egui_plot::BarChart> = charts.iter().collect();
        let chart = chart.stack_on(&below);
        charts.push(chart);
    }
    egui_plot::Plot::new("grid_failures")
        .legend(egui_plot::Legend::default())
        .height(22.0 * n as f32 + 60.0)
        .allow_drag(false)
        .allow_zoom(false)
        .allow_scroll(false)
        .show_grid([true, false])
        .y_axis_formatter(move |mark, _| {
            let i = mark.value.round();
            if (mark.value - i).abs() < 1e-6 && i >= 0.0 && (i as usize) < n { names[n - 1 - i as usize].clone() } else { String::new() }
        })
        .show(ui, |p| {
            for c in charts {
                p.bar_chart(c);
            }
        });
}

//! The status bar: read-only marker, frame and time, zoom and cursor, saved state, running jobs,
//! the frame cache, and the last message.

use egui::{Color32, RichText};

use crate::gui::command::UiCommand;

use super::PanelCtx;

#[derive(Default)]
pub struct StatusBar;

impl StatusBar {
    pub fn show(&mut self, ui: &mut egui::Ui, cx: &mut PanelCtx, zoom: f32, cursor: Option<egui::Pos2>) {
        egui::Panel::bottom("status").show(ui, |ui| {
            ui.horizontal(|ui| {
                let n = cx.seq().map_or(0, |s| s.frame_count);
                let fps = cx.seq().map_or(25.0, |s| s.fps);
                if let Some(h) = &cx.doc.read_only {
                    let b = ui.button(RichText::new("read-only").color(Color32::from_rgb(230, 160, 40)));
                    if b.on_hover_text(format!("{h} holds this project; click to take over")).clicked() {
                        cx.push(UiCommand::AskHeld);
                    }
                    ui.separator();
                }
                ui.label(format!("frame {} / {}", cx.nav.frame + 1, n));
                ui.separator();
                let secs = f64::from(cx.nav.frame) / fps.max(1.0);
                ui.label(format!("{:02}:{:05.2}", (secs / 60.0) as u32, secs % 60.0));
                ui.separator();
                ui.label(format!("zoom {:.0}%", zoom * 100.0));
                if let Some(p) = cursor {
                    ui.separator();
                    ui.label(format!("x {:.1}  y {:.1}", p.x, p.y));
                }
                ui.separator();
                if cx.doc.is_dirty() {
                    ui.label(RichText::new("unsaved").color(Color32::from_rgb(255, 190, 60)));
                } else {
                    ui.label("saved");
                }
                if cx.jobs.preview.is_some() {
                    ui.separator();
                    ui.spinner();
                    ui.label("tracker preview");
                }
                if let Some(job) = &cx.jobs.prefill {
                    let (done, total) = job.progress();
                    ui.separator();
                    ui.spinner();
                    ui.label(format!("pre-fill {done}/{total}"));
                }
                if let Some(job) = &cx.frames.proxy_job {
                    let (done, total) = job.progress();
                    ui.separator();
                    ui.label(format!("building proxy {done}/{total}"))
                        .on_hover_text("Every frame re-encoded so that any one decodes alone: seeks become instant once it is ready");
                    if ui.small_button("cancel").on_hover_text("Stop building the proxy").clicked() {
                        cx.push(UiCommand::CancelProxy);
                    }
                } else if cx.frames.from_proxy {
                    ui.separator();
                    ui.label("proxy").on_hover_text("Frames shown from the intra-frame proxy; pre-fill and exports read the original");
                }
                if let Some((frames, bytes)) = cx.frames.cached() {
                    ui.separator();
                    ui.label(format!("cache {frames} frames, {} MiB", bytes >> 20));
                }
                ui.separator();
                ui.label(cx.status);
            });
        });
    }
}

//! The "Export anonymised" window: method, margin, frames of dilation, who is kept, the output
//! folder and the leak check; progress and cancel while it runs; then the report's leaks, each
//! a click from its frame.

use std::path::PathBuf;

use egui::RichText;

use crate::anonymize::Method;
use crate::anonymize::publish::LeakOptions;
use crate::gui::anonymize_job::{Settings, StageFlag};
use crate::gui::command::UiCommand;
use crate::model::Consent;

use super::PanelCtx;

#[derive(Default)]
pub struct AnonymizePanel {
    pub open: bool,
    pub settings: Settings,
    /// The output folder as typed.
    out_text: String,
    /// Propose a fresh output folder once the running export is done.
    propose: bool,
    /// The running export's stage (written by the job).
    pub stage: StageFlag,
}

impl AnonymizePanel {
    /// A folder beside the project, `<project>-anonymized`, numbered when that one is taken.
    fn default_out(cx: &PanelCtx) -> PathBuf {
        let stem =
            cx.doc.path.as_ref().and_then(|p| p.file_name()).and_then(|n| n.to_str()).map_or("footing", |n| n.split('.').next().unwrap_or(n)).to_string();
        let base = &cx.doc.base_dir;
        (1..)
            .map(|i| if i == 1 { base.join(format!("{stem}-anonymized")) } else { base.join(format!("{stem}-anonymized-{i}")) })
            .find(|p| !p.exists())
            .expect("an unused name")
    }

    pub fn show(&mut self, ctx: &egui::Context, cx: &mut PanelCtx) {
        let mut open = self.open;
        egui::Window::new("Export anonymised")
            .open(&mut open)
            .resizable(false)
            .default_width(380.0)
            .default_pos([420.0, 60.0])
            .show(ctx, |ui| self.contents(ui, cx));
        if open != self.open {
            cx.push(UiCommand::ShowAnonymize(open));
        }
    }

    fn contents(&mut self, ui: &mut egui::Ui, cx: &mut PanelCtx) {
        let running = cx.jobs.anonymize.is_some();
        // Proposed once the last export's folder exists, so the next one goes beside it.
        if (self.out_text.is_empty() || self.propose) && !running {
            self.out_text = Self::default_out(cx).display().to_string();
            self.propose = false;
        }
        let st = &mut self.settings;
        ui.add_enabled_ui(!running, |ui| {
            ui.horizontal(|ui| {
                ui.label("method");
                for (m, name, hint) in [
                    (Method::Pixelate, "pixelate", "blocks of the region's mean, at most 6 across a face: irreversible"),
                    (Method::Blur, "blur", "a strong blur, then 12 blocks across"),
                    (Method::Fill, "fill", "black"),
                ] {
                    ui.radio_value(&mut st.method, m, name).on_hover_text(hint);
                }
            });
            ui.horizontal(|ui| {
                let l = ui.label("margin");
                ui.add(egui::DragValue::new(&mut st.margin).range(0.0..=2.0).speed(0.01))
                    .labelled_by(l.id)
                    .on_hover_text("of the face box's size, added on each side");
                let l = ui.label("dilate");
                ui.add(egui::DragValue::new(&mut st.dilate).range(0..=30))
                    .labelled_by(l.id)
                    .on_hover_text("each face box also covers this many frames before and after");
                ui.label("frames");
            });
            if let Some(s) = cx.seq() {
                ui.label("keep (face left visible):");
                ui.horizontal_wrapped(|ui| {
                    for p in &s.persons {
                        let consented = p.consent == Consent::PublishFace;
                        let mut keep = consented || st.keep.contains(&p.id);
                        let r = ui.add_enabled(!consented, egui::Checkbox::new(&mut keep, format!("P{}", p.id)));
                        let r = r.on_disabled_hover_text("consent recorded ('face ok' in Persons): always kept");
                        if r.changed() {
                            if keep {
                                st.keep.insert(p.id);
                            } else {
                                st.keep.remove(&p.id);
                            }
                        }
                    }
                });
            }
            ui.horizontal(|ui| {
                let l = ui.label("to");
                ui.add(egui::TextEdit::singleline(&mut self.out_text).desired_width(250.0)).labelled_by(l.id);
                if ui.button("Browse...").clicked()
                    && let Some(p) = rfd::FileDialog::new().set_directory(&cx.doc.base_dir).pick_folder()
                {
                    self.out_text = p.display().to_string();
                }
            });
            let mut pass = st.detector_pass.is_some();
            let hint = "faces nobody annotated are covered too (detections on kept faces are left alone)";
            if ui.checkbox(&mut pass, "also cover the faces CenterFace finds (score 0.5 and up)").on_hover_text(hint).changed() {
                st.detector_pass = pass.then(|| "centerface:0.5".to_string());
            }
            let mut check = st.leak.is_some();
            ui.checkbox(&mut check, "leak check (RetinaFace, YuNet, CenterFace on the written frames)");
            match (check, &mut st.leak) {
                (true, None) => st.leak = Some(LeakOptions::default()),
                (false, Some(_)) => st.leak = None,
                _ => {}
            }
            if let Some(l) = &mut st.leak {
                ui.horizontal(|ui| {
                    let t = ui.label("score at least");
                    ui.add(egui::DragValue::new(&mut l.threshold).range(0.05..=1.0).speed(0.01)).labelled_by(t.id);
                    let t = ui.label("every");
                    ui.add(egui::DragValue::new(&mut l.every).range(1..=100)).labelled_by(t.id);
                    ui.label("frames");
                });
            }
        });
        st.out = PathBuf::from(self.out_text.trim());
        ui.horizontal(|ui| {
            if let Some(job) = &cx.jobs.anonymize {
                let (done, total) = job.progress();
                let what = if self.stage.load(std::sync::atomic::Ordering::Relaxed) == 1 { "checked" } else { "written" };
                ui.add(egui::ProgressBar::new(done as f32 / total.max(1) as f32).text(format!("{done}/{total} frames {what}")).desired_width(220.0));
                if ui.button("Cancel").on_hover_text("Stop; nothing is left behind while writing").clicked() {
                    cx.push(UiCommand::CancelAnonymize);
                }
            } else if ui
                .add_enabled(!self.out_text.trim().is_empty(), egui::Button::new("Export"))
                .on_hover_text("Write the anonymised media, its project, MOT and CVAT ground truth and anonymize-report.json")
                .clicked()
            {
                cx.push(UiCommand::RunAnonymize(st.clone()));
                // The next export goes to a fresh folder.
                self.propose = true;
            }
        });
        self.report(ui, cx);
    }

    /// The last export's outcome: its leaks, each a button to its frame.
    fn report(&self, ui: &mut egui::Ui, cx: &mut PanelCtx) {
        let Some(outcome) = &cx.results.anonymize else { return };
        let out = match outcome {
            Ok(out) => out,
            Err(e) => {
                ui.colored_label(ui.visuals().error_fg_color, e);
                return;
            }
        };
        ui.separator();
        ui.label(format!("written: {}", out.out.display()));
        let leaks: Vec<(usize, &crate::anonymize::leaks::Leak)> = out
            .report
            .sequences
            .iter()
            .filter_map(|s| Some((cx.doc.dataset.sequences.iter().position(|d| d.name == s.name)?, s.leak_check.as_ref()?)))
            .flat_map(|(i, c)| c.leaks.iter().map(move |l| (i, l)))
            .collect();
        for s in &out.report.sequences {
            if let Some(c) = &s.leak_check {
                let text = format!(
                    "{}: {} frames checked, {} leaks; kept faces found on {} of {} visible",
                    s.name,
                    c.frames_checked,
                    c.leaks.len(),
                    c.kept_faces_found,
                    c.kept_faces_visible
                );
                ui.label(RichText::new(text).small());
            }
        }
        if leaks.is_empty() {
            return;
        }
        ui.label(RichText::new(format!("{} leaks: faces the export left visible (click to see the frame)", leaks.len())).strong());
        super::rows(ui, "anonymize_leaks", leaks.len(), 8, |ui, k| {
            let (seq, l) = leaks[k];
            let label = format!("frame {}  {:.0},{:.0} {:.0}x{:.0}  {:.2} {}", l.frame, l.bbox[0], l.bbox[1], l.bbox[2], l.bbox[3], l.score, l.detector);
            if ui.button(label).clicked() {
                if seq != cx.nav.seq {
                    cx.push(UiCommand::SwitchSequence(seq));
                }
                cx.push(UiCommand::Seek(l.frame.saturating_sub(1)));
            }
        });
    }
}

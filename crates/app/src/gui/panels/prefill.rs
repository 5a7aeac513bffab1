//! Pre-fill: which detectors, which frames, run / cancel / resume, and then the proposals to
//! check (next, accept, delete).

use std::path::PathBuf;

use egui::RichText;

use crate::edit::Command;
use crate::gui::command::UiCommand;
use crate::gui::prefill_job::{Settings, checkpoint_for};
use crate::model::MediaRef;

use super::PanelCtx;

/// A file's modification time and length: changed when either moved.
type Stamp = (std::time::SystemTime, u64);

#[derive(Default)]
pub struct PrefillPanel {
    pub settings: Settings,
    /// The checkpoint an interrupted run left: its path and file stamp (modified, length), its
    /// frame count, and when that was last looked at.
    checkpoint: Option<(PathBuf, Option<Stamp>, usize, f64)>,
}

impl PrefillPanel {
    /// Frames an interrupted pre-fill of this sequence left to resume from: looked at once a
    /// second, and the checkpoint (megabytes of JSON) parsed again only when the file changed.
    fn resumable(&mut self, cx: &PanelCtx, now: f64) -> usize {
        if let Some((_, _, n, at)) = &self.checkpoint
            && now - at < 1.0
        {
            return *n;
        }
        let Some(media) = cx.seq().and_then(|s| cx.doc.media_path(s)) else { return 0 };
        let path = checkpoint_for(cx.doc.path.as_deref(), &media);
        let stamp = std::fs::metadata(&path).ok().and_then(|m| Some((m.modified().ok()?, m.len())));
        let n = match &self.checkpoint {
            Some((p, st, n, _)) if *p == path && *st == stamp => *n,
            _ => stamp.map_or(0, |_| crate::detect::resumable::checkpoint_frames(&path)),
        };
        self.checkpoint = Some((path, stamp, n, now));
        n
    }

    pub fn show(&mut self, ui: &mut egui::Ui, cx: &mut PanelCtx) {
        let running = cx.jobs.prefill.is_some();
        let has_media = cx.seq().is_some_and(|s| !matches!(s.media, MediaRef::None));
        let range = cx.nav.range;
        let resumable = if running { 0 } else { self.resumable(cx, ui.input(|i| i.time)) };
        let mut started = false;
        let st = &mut self.settings;
        ui.add_enabled_ui(!running, |ui| {
            ui.horizontal(|ui| {
                ui.checkbox(&mut st.body, "bodies (YOLOX-nano)");
                ui.checkbox(&mut st.face, "faces");
                egui::ComboBox::from_id_salt("prefill_face_model")
                    .selected_text(st.face_model.clone())
                    .show_ui(ui, |ui| {
                        for m in crate::detect::KNOWN_MODELS
                            .iter()
                            .filter(|m| matches!(m.kind, crate::detect::ModelKind::RetinaFace | crate::detect::ModelKind::YuNet))
                        {
                            ui.selectable_value(&mut st.face_model, m.name.to_string(), m.name).on_hover_text(m.about);
                        }
                    })
                    .response
                    .widget_info(|| egui::WidgetInfo::labeled(egui::Role::ComboBox, true, "face detector"));
            });
            ui.horizontal(|ui| {
                let l = ui.label("every");
                ui.add(egui::DragValue::new(&mut st.every).range(1..=100)).labelled_by(l.id);
                ui.label("frames");
                let label = match range {
                    Some((a, b)) => format!("only frames {}-{}", a.min(b) + 1, a.max(b) + 1),
                    None => "only the selected range".to_string(),
                };
                ui.add_enabled(range.is_some(), egui::Checkbox::new(&mut st.selection_only, label));
            });
            ui.checkbox(&mut st.face_embeddings, "face embeddings (SFace, for BoT-SORT ReID on faces)");
            if resumable > 0 {
                ui.checkbox(&mut st.restart, format!("start again (an interrupted run left {resumable} frames to resume from)"));
            }
        });
        ui.horizontal(|ui| {
            if let Some(job) = &cx.jobs.prefill {
                let (done, total) = job.progress();
                ui.add(egui::ProgressBar::new(done as f32 / total.max(1) as f32).text(format!("{done}/{total} frames")).desired_width(180.0));
                if ui.button("Cancel").on_hover_text("Stop after this frame; the detections so far are kept to resume from").clicked() {
                    cx.push(UiCommand::CancelPrefill);
                }
            } else {
                let label = if resumable > 0 && !st.restart { "Resume pre-fill" } else { "Run pre-fill" };
                let run = ui
                    .add_enabled(has_media && (st.body || st.face), egui::Button::new(label))
                    .on_hover_text("Detect bodies and faces, link them into persons (undo: one step)")
                    .on_disabled_hover_text("needs a video or frames, and bodies or faces");
                if run.clicked() {
                    cx.push(UiCommand::RunPrefill(st.clone()));
                    started = true;
                }
            }
        });
        if started {
            // Looked at again once the run has started (it writes a new checkpoint).
            self.checkpoint = None;
        }
        if let Some(r) = &cx.results.prefill_report {
            ui.label(RichText::new(r).small());
        }
        self.to_check(ui, cx);
        self.fill(ui, cx);
    }

    /// The proposal fill for the selected track: its gaps between keyframes, or the range's.
    fn fill(&self, ui: &mut egui::Ui, cx: &mut PanelCtx) {
        let Some((id, target)) = cx.nav.selection else { return };
        let has = cx.doc.sequence(cx.nav.seq).is_some_and(|s| s.proposals.iter().any(|p| p.target == target));
        if !has {
            return;
        }
        let range = cx.nav.range.map(|(a, b)| (a.min(b), a.max(b)));
        ui.horizontal(|ui| {
            let hint = "Fill the frames between keyframes from the proposals (a path through them that joins both keyframes), not a straight line";
            if ui.button(format!("Fill P{id} {target}")).on_hover_text(hint).clicked() {
                cx.push(UiCommand::FillFromProposals { person: id, target, range: None });
            }
            if range.is_some() && ui.button("Fill range").on_hover_text("Only the gaps that meet the selected frames").clicked() {
                cx.push(UiCommand::FillFromProposals { person: id, target, range });
            }
            if ui.button("Least confident").on_hover_text("Go to the filled frame to check first (G)").clicked() {
                cx.push(UiCommand::LeastConfident);
            }
        });
    }

    /// Proposals to check: persons holding detector keyframes.
    fn to_check(&self, ui: &mut egui::Ui, cx: &mut PanelCtx) {
        let (persons, boxes) = cx.derived.unchecked();
        if persons == 0 {
            return;
        }
        ui.separator();
        ui.horizontal(|ui| {
            ui.label(format!("to check: {boxes} detector boxes on {persons} persons"));
            if ui.button("Next").on_hover_text("Select the next person with detector boxes (U)").clicked() {
                cx.push(UiCommand::NextUnchecked);
            }
        });
        let Some((id, _)) = cx.nav.selection else { return };
        let n = cx.derived.person(id).map_or(0, |r| r.unchecked);
        if n == 0 {
            return;
        }
        let range = cx.nav.range;
        ui.horizontal(|ui| {
            ui.label(format!("P{id}: {n}"));
            if ui.button(format!("Accept P{id}")).on_hover_text("Keep all of this person's detector boxes as ground truth (A)").clicked() {
                cx.push(UiCommand::AcceptProposals { person: id, target: None, range: None });
            }
            if let Some((a, b)) = range
                && ui.button("Accept range").on_hover_text("Keep this person's detector boxes in the selected frames").clicked()
            {
                cx.push(UiCommand::AcceptProposals { person: id, target: None, range: Some((a.min(b), a.max(b))) });
            }
            if ui.button(format!("Delete P{id}")).on_hover_text("Reject this person (a false detection)").clicked() {
                let seq = cx.nav.seq;
                cx.push(UiCommand::Edit(Command::RemovePerson { seq, id }));
                cx.push(UiCommand::Select(None));
            }
        });
    }
}

//! Persons: visibility, name, role, frame counts and pre-fill boxes to check per person, and
//! the identity tools (split, reassign, swap, merge) for the selected one.

use egui::RichText;

use crate::edit::Command;
use crate::gui::command::UiCommand;
use crate::gui::palette;
use crate::model::{Consent, PersonId, Role, Target};

use super::PanelCtx;

#[derive(Default)]
pub struct PersonsPanel {
    /// The name field and the person it belongs to.
    name_text: (Option<PersonId>, String),
    /// The other person of reassign / swap / merge.
    other: Option<PersonId>,
}

impl PersonsPanel {
    pub fn show(&mut self, ui: &mut egui::Ui, cx: &mut PanelCtx) {
        let seq = cx.nav.seq;
        let Some(s) = cx.doc.sequence(seq) else { return };
        let mut cmds = Vec::new();
        egui::Grid::new("persons").num_columns(7).striped(true).show(ui, |ui| {
            for p in &s.persons {
                let color = palette::person(p.id);
                let mut visible = !cx.nav.hidden.contains(&p.id);
                if ui.checkbox(&mut visible, "").on_hover_text(format!("Show P{}", p.id)).changed() {
                    cmds.push(UiCommand::SetHidden(p.id, !visible));
                }
                let selected = cx.nav.selection.is_some_and(|(id, _)| id == p.id);
                let name = p.name.as_ref().map_or(format!("P{}", p.id), |n| format!("P{} {n}", p.id));
                if ui.selectable_label(selected, RichText::new(name).color(color)).clicked() {
                    let t = cx.nav.selection.map_or(Target::Body, |s| s.1);
                    let t = if p.track(t).is_some() { t } else { p.tracks().next().map_or(Target::Body, |x| x.0) };
                    cmds.push(UiCommand::Select(Some((p.id, t))));
                }
                let mut role = p.role;
                let pid = p.id;
                egui::ComboBox::from_id_salt(("role", p.id))
                    .selected_text(role.name())
                    .show_ui(ui, |ui| {
                        for r in [Role::MainActor, Role::Bystander, Role::Other] {
                            ui.selectable_value(&mut role, r, r.name());
                        }
                    })
                    .response
                    .widget_info(|| egui::WidgetInfo::labeled(egui::Role::ComboBox, true, format!("role of P{pid}")));
                if role != p.role {
                    cmds.push(UiCommand::Edit(Command::SetPersonInfo { seq, id: p.id, role, name: p.name.clone() }));
                }
                let mut publish = p.consent == Consent::PublishFace;
                if ui.checkbox(&mut publish, "face ok").on_hover_text("consent: publish this face (the anonymised export leaves it visible)").changed() {
                    let consent = if publish { Consent::PublishFace } else { Consent::None };
                    cmds.push(UiCommand::Edit(Command::SetConsent { seq, id: p.id, consent }));
                }
                let row = cx.derived.person(p.id);
                ui.label(format!("{} / {}", row.map_or(0, |r| r.body_frames), row.map_or(0, |r| r.face_frames))).on_hover_text("frames with a body / face box");
                let here = Target::ALL.iter().any(|t| p.box_at(*t, cx.nav.frame).is_some());
                ui.label(if here { "here" } else { "" }).on_hover_text("has a box on this frame");
                let unchecked = row.map_or(0, |r| r.unchecked);
                ui.label(RichText::new(if unchecked > 0 { format!("{unchecked} det") } else { String::new() }).weak())
                    .on_hover_text("detector keyframes from pre-fill not yet accepted or corrected");
                ui.end_row();
            }
        });
        self.joins(ui, cx, &mut cmds);
        ui.separator();
        match cx.nav.selection {
            None => {
                ui.label("Select a person (click a box or a name) for the identity tools.");
            }
            Some((id, target)) => self.identity_tools(ui, cx, id, target, &mut cmds),
        }
        cx.cmds.extend(cmds);
    }

    /// Face-only persons in a body-only person's head: one click joins them (one undo step).
    fn joins(&self, ui: &mut egui::Ui, cx: &PanelCtx, cmds: &mut Vec<UiCommand>) {
        let joins = cx.derived.joins();
        if joins.is_empty() {
            return;
        }
        let seq = cx.nav.seq;
        ui.separator();
        ui.label(format!("{} faces sit in a body's head (face with body):", joins.len()))
            .on_hover_text("a person with a face but no body whose face is in the head of a person with a body but no face, on most frames both are seen");
        for j in joins.iter().take(8) {
            let text = format!("Join P{}'s face to P{} ({:.0} % of {} frames)", j.face, j.body, 100.0 * j.share(), j.shared);
            if ui.button(RichText::new(text).color(palette::person(j.body))).clicked() {
                cmds.push(UiCommand::Edit(j.command(seq)));
            }
        }
        if joins.len() > 1 && ui.button(format!("Join all {}", joins.len())).on_hover_text("one undo step").clicked() {
            cmds.push(UiCommand::BeginGroup("Join faces and bodies"));
            cmds.extend(joins.iter().map(|j| UiCommand::Edit(j.command(seq))));
            cmds.push(UiCommand::EndGroup);
        }
    }

    fn identity_tools(&mut self, ui: &mut egui::Ui, cx: &PanelCtx, id: PersonId, target: Target, cmds: &mut Vec<UiCommand>) {
        let (seq, frame) = (cx.nav.seq, cx.nav.frame);
        let Some(s) = cx.seq() else { return };
        ui.label(format!("P{id} selected ({target}) - identity tools act from frame {}", frame + 1));
        if let Some(p) = s.person(id) {
            if self.name_text.0 != Some(id) {
                self.name_text = (Some(id), p.name.clone().unwrap_or_default());
            }
            ui.horizontal(|ui| {
                let l = ui.label("name");
                let r = ui.text_edit_singleline(&mut self.name_text.1).labelled_by(l.id);
                let name = Some(self.name_text.1.trim().to_string()).filter(|n| !n.is_empty());
                if r.lost_focus() && name != p.name {
                    cmds.push(UiCommand::Edit(Command::SetPersonInfo { seq, id, role: p.role, name }));
                }
            });
        }
        let others: Vec<PersonId> = s.persons.iter().map(|p| p.id).filter(|o| *o != id).collect();
        if self.other.is_none_or(|o| o == id || !others.contains(&o)) {
            self.other = others.first().copied();
        }
        ui.horizontal(|ui| {
            ui.label("other person");
            egui::ComboBox::from_id_salt("other_person")
                .selected_text(self.other.map_or("-".into(), |o| format!("P{o}")))
                .show_ui(ui, |ui| {
                    for o in &others {
                        ui.selectable_value(&mut self.other, Some(*o), format!("P{o}"));
                    }
                })
                .response
                .widget_info(|| egui::WidgetInfo::labeled(egui::Role::ComboBox, true, "other person"));
        });
        ui.horizontal_wrapped(|ui| {
            if ui.button("Split here").on_hover_text("From this frame on, body and face become a new person").clicked() {
                cmds.push(UiCommand::Edit(Command::Split { seq, person: id, frame, new_id: s.next_person_id() }));
            }
            if let Some(o) = self.other {
                if ui.button(format!("Reassign -> P{o}")).on_hover_text("From this frame on, these boxes belong to the other person").clicked() {
                    cmds.push(UiCommand::Edit(Command::ReassignFrom { seq, from: id, to: o, frame, target: None }));
                }
                if ui.button(format!("Swap with P{o}")).on_hover_text("From this frame on, the two exchange identities").clicked() {
                    cmds.push(UiCommand::Edit(Command::SwapFrom { seq, a: id, b: o, frame, target: None }));
                }
                if ui.button(format!("Merge P{o} into P{id}")).clicked() {
                    cmds.push(UiCommand::Edit(Command::Merge { seq, keep: id, absorb: o }));
                }
            }
        });
    }
}

//! Tags: apply a failure category to the selected person and timeline range, list and remove
//! the sequence's tags, and the suggested tags read off the boxes.

use crate::edit::Command;
use crate::gui::command::UiCommand;
use crate::gui::palette;
use crate::model::{Tag, TagCategory, TagTarget, Target};

use super::PanelCtx;

#[derive(Default)]
pub struct TagsPanel {
    /// Index into the presets; one past them is "Custom...".
    category: usize,
    custom: String,
}

impl TagsPanel {
    pub fn show(&mut self, ui: &mut egui::Ui, cx: &mut PanelCtx) {
        let seq = cx.nav.seq;
        let doc = cx.doc;
        let Some(s) = doc.sequence(seq) else { return };
        let mut cmds = Vec::new();
        let names: Vec<String> = TagCategory::PRESETS.iter().map(|c| c.name().to_string()).chain(["Custom...".to_string()]).collect();
        ui.horizontal(|ui| {
            egui::ComboBox::from_id_salt("tag_category")
                .selected_text(names[self.category].clone())
                .show_ui(ui, |ui| {
                    for (i, n) in names.iter().enumerate() {
                        ui.selectable_value(&mut self.category, i, n);
                    }
                })
                .response
                .widget_info(|| egui::WidgetInfo::labeled(egui::Role::ComboBox, true, "tag category"));
            if self.category == TagCategory::PRESETS.len() {
                let l = ui.label("name");
                ui.text_edit_singleline(&mut self.custom).labelled_by(l.id);
            }
        });
        let (first, last) = cx.nav.range_or_frame();
        let persons: Vec<u32> = cx.nav.selection.map(|s| vec![s.0]).unwrap_or_default();
        let label = format!("Tag frames {}-{}{}", first + 1, last + 1, persons.first().map_or(String::new(), |p| format!(" for P{p}")));
        if ui.button(label).on_hover_text("Drag on the timeline to choose a range").clicked() {
            let category = TagCategory::PRESETS.get(self.category).cloned().unwrap_or_else(|| TagCategory::Custom(self.custom.trim().to_string()));
            let target = match cx.nav.selection.map(|s| s.1) {
                Some(Target::Face) => TagTarget::Face,
                Some(Target::Body) => TagTarget::Body,
                None => TagTarget::Both,
            };
            let tag = Tag { id: s.next_tag_id(), category, first_frame: first, last_frame: last, persons, target, note: String::new() };
            cmds.push(UiCommand::Edit(Command::AddTag { seq, tag }));
        }
        super::rows(ui, "tags", s.tags.len(), 12, |ui, i| {
            let t = &s.tags[i];
            ui.horizontal(|ui| {
                let (r, _) = ui.allocate_exact_size(egui::vec2(10.0, 10.0), egui::Sense::hover());
                ui.painter().rect_filled(r, 2.0, palette::tag(&t.category));
                let who: Vec<String> = t.persons.iter().map(|p| format!("P{p}")).collect();
                if ui.link(format!("{} {}-{} {}", t.category, t.first_frame + 1, t.last_frame + 1, who.join(","))).on_hover_text(&t.note).clicked() {
                    cmds.push(UiCommand::SetRange(Some((t.first_frame, t.last_frame))));
                    cmds.push(UiCommand::Seek(t.first_frame));
                }
                if ui.small_button("remove").on_hover_text("Remove this tag").clicked() {
                    cmds.push(UiCommand::Edit(Command::RemoveTag { seq, id: t.id }));
                }
            });
        });
        suggested(ui, cx, s, &mut cmds);
        cx.cmds.extend(cmds);
    }
}

/// Failure events read off the boxes (`crate::suggest`), to add one by one or all at once.
fn suggested(ui: &mut egui::Ui, cx: &PanelCtx, s: &crate::model::Sequence, cmds: &mut Vec<UiCommand>) {
    let seq = cx.nav.seq;
    ui.separator();
    let list = cx.derived.suggestions(seq);
    ui.horizontal(|ui| {
        let open = cx.derived.suggestions_open();
        let hint = "Occlusions, leaving the view, U-turns, zig-zags, bodies crossing and dropped detections, read off the boxes";
        if ui.add(egui::Button::new("Suggest tags").selected(open)).on_hover_text(hint).clicked() {
            cmds.push(UiCommand::ShowSuggestions(!open));
        }
        if let Some(list) = list.filter(|l| !l.is_empty())
            && ui.button(format!("Add all {}", list.len())).clicked()
        {
            cmds.push(UiCommand::BeginGroup("Add suggested tags"));
            for (i, t) in list.iter().enumerate() {
                let tag = Tag { id: s.next_tag_id() + i as u32, ..t.clone() };
                cmds.push(UiCommand::Edit(Command::AddTag { seq, tag }));
            }
            cmds.push(UiCommand::EndGroup);
        }
    });
    let Some(list) = list else { return };
    if list.is_empty() {
        ui.label("nothing to suggest: the tags cover what the boxes show");
    }
    super::rows(ui, "suggestions", list.len(), 12, |ui, i| {
        let t = &list[i];
        ui.horizontal(|ui| {
            let who: Vec<String> = t.persons.iter().map(|p| format!("P{p}")).collect();
            let text = format!("{} {}-{} {} ({})", t.category, t.first_frame + 1, t.last_frame + 1, who.join(","), t.target.name());
            if ui.link(text).on_hover_text(&t.note).clicked() {
                cmds.push(UiCommand::SetRange(Some((t.first_frame, t.last_frame))));
                cmds.push(UiCommand::Seek(t.first_frame));
            }
            if ui.small_button("add").on_hover_text(&t.note).clicked() {
                cmds.push(UiCommand::Edit(Command::AddTag { seq, tag: Tag { id: s.next_tag_id(), ..t.clone() } }));
            }
        });
    });
}

//! Menu, status bar and the side panel (persons and identity tools, tags, sequence, tracker
//! preview, dataset). Panels only read state and push commands.

use std::path::PathBuf;

use egui::{Color32, RichText};

use crate::edit::Command;
use crate::formats::ExportFormat;
use crate::grid::DetectorSource;
use crate::model::{CATEGORY_PRESETS, Role, Tag, TagCategory, TagTarget, Target};
use crate::track::TrackerKind;

use super::app::{App, SAVE, Tool, UiCommand};
use super::palette;

fn pick_open() -> Option<PathBuf> {
    rfd::FileDialog::new()
        .add_filter("Footing, CVAT, MOT", &["json", "xml", "txt"])
        .pick_file()
}

pub fn menu_bar(app: &mut App, ui: &mut egui::Ui) {
    egui::Panel::top("menu").show(ui, |ui| {
        egui::MenuBar::new().ui(ui, |ui| {
            ui.menu_button("File", |ui| {
                if ui.button("Open...").clicked() {
                    if let Some(p) = pick_open() {
                        app.push(UiCommand::Open(p));
                    }
                    ui.close();
                }
                if ui.button("Open folder...").clicked() {
                    if let Some(p) = rfd::FileDialog::new().pick_folder() {
                        app.push(UiCommand::Open(p));
                    }
                    ui.close();
                }
                ui.horizontal(|ui| {
                    let l = ui.label("Path");
                    ui.text_edit_singleline(&mut app.path_text).labelled_by(l.id);
                    if ui.button("Open path").clicked() && !app.path_text.is_empty() {
                        app.push(UiCommand::Open(PathBuf::from(app.path_text.trim())));
                        ui.close();
                    }
                });
                if !app.recent.is_empty() {
                    ui.menu_button("Recent", |ui| {
                        for r in app.recent.clone() {
                            if ui.button(r.display().to_string()).clicked() {
                                app.push(UiCommand::Open(r));
                                ui.close();
                            }
                        }
                    });
                }
                ui.separator();
                if ui.add(egui::Button::new("Save").shortcut_text(ui.ctx().format_shortcut(&SAVE))).clicked() {
                    if app.doc.path.is_some() {
                        app.push(UiCommand::Save);
                    } else if let Some(p) = rfd::FileDialog::new().set_file_name("project.footing.json").save_file() {
                        app.push(UiCommand::SaveAs(p));
                    }
                    ui.close();
                }
                if ui.button("Save As...").clicked() {
                    if let Some(p) = rfd::FileDialog::new().set_file_name("project.footing.json").save_file() {
                        app.push(UiCommand::SaveAs(p));
                    }
                    ui.close();
                }
                ui.menu_button("Export", |ui| {
                    for (label, fmt) in [("MOT Challenge GT...", ExportFormat::Mot), ("CVAT for video 1.1...", ExportFormat::CvatVideo), ("CVAT for images 1.1...", ExportFormat::CvatImages)] {
                        if ui.button(label).clicked() {
                            if let Some(p) = rfd::FileDialog::new().pick_folder() {
                                app.push(UiCommand::Export(fmt, p));
                            }
                            ui.close();
                        }
                    }
                });
                ui.separator();
                if ui.button("Quit").clicked() {
                    ui.send_viewport_cmd(egui::ViewportCommand::Close);
                }
            });
            ui.menu_button("Edit", |ui| {
                let undo = app.doc.history.undo_label().map_or("Undo".to_string(), |l| format!("Undo {l}"));
                if ui.add_enabled(app.doc.history.can_undo(), egui::Button::new(undo)).clicked() {
                    app.push(UiCommand::Undo);
                    ui.close();
                }
                let redo = app.doc.history.redo_label().map_or("Redo".to_string(), |l| format!("Redo {l}"));
                if ui.add_enabled(app.doc.history.can_redo(), egui::Button::new(redo)).clicked() {
                    app.push(UiCommand::Redo);
                    ui.close();
                }
            });
            ui.menu_button("View", |ui| {
                ui.checkbox(&mut app.show_outside_ghosts, "Ghost boxes where outside");
                if ui.button("Fit frame").clicked() {
                    app.view.fit = true;
                    ui.close();
                }
            });
            ui.menu_button("Help", |ui| {
                if ui.button("Shortcuts (?)").clicked() {
                    app.show_help = true;
                    ui.close();
                }
            });
            ui.separator();
            for (label, tool) in [("Select", Tool::Select), ("Body (B)", Tool::Draw(Target::Body)), ("Face (F)", Tool::Draw(Target::Face))] {
                if ui.selectable_label(app.tool == tool, label).clicked() {
                    app.push(UiCommand::SetTool(tool));
                }
            }
        });
    });
}

pub fn status_bar(app: &mut App, ui: &mut egui::Ui) {
    egui::Panel::bottom("status").show(ui, |ui| {
        ui.horizontal(|ui| {
            let n = app.sequence_len();
            let fps = app.doc.sequence(app.seq).map_or(25.0, |s| s.fps);
            if let Some(h) = &app.doc.read_only {
                if ui.button(egui::RichText::new("read-only").color(egui::Color32::from_rgb(230, 160, 40))).on_hover_text(format!("{h} holds this project; click to take over")).clicked() {
                    app.question = Some(super::project_dialogs::ProjectQuestion::Held);
                }
                ui.separator();
            }
            ui.label(format!("frame {} / {}", app.frame + 1, n));
            ui.separator();
            let secs = f64::from(app.frame) / fps.max(1.0);
            ui.label(format!("{:02}:{:05.2}", (secs / 60.0) as u32, secs % 60.0));
            ui.separator();
            let zoom = super::canvas::transform(app, app.canvas_rect).scale;
            ui.label(format!("zoom {:.0}%", zoom * 100.0));
            if let Some(p) = app.cursor_image_pos {
                ui.separator();
                ui.label(format!("x {:.1}  y {:.1}", p.x, p.y));
            }
            ui.separator();
            if app.doc.is_dirty() {
                ui.label(RichText::new("unsaved").color(Color32::from_rgb(255, 190, 60)));
            } else {
                ui.label("saved");
            }
            if app.preview_job.is_some() {
                ui.separator();
                ui.spinner();
                ui.label("tracker preview");
            }
            if let Some(job) = &app.prefill_job {
                let (done, total) = job.progress();
                ui.separator();
                ui.spinner();
                ui.label(format!("pre-fill {done}/{total}"));
            }
            if let Some(m) = &app.media {
                let (frames, bytes) = m.cached();
                ui.separator();
                ui.label(format!("cache {frames} frames, {} MiB", bytes >> 20));
            }
            ui.separator();
            ui.label(&app.status);
        });
    });
}

pub fn side_panel(app: &mut App, ui: &mut egui::Ui) {
    egui::Panel::right("side").resizable(true).default_size(330.0).show(ui, |ui| {
        egui::ScrollArea::vertical().show(ui, |ui| {
            egui::CollapsingHeader::new("Persons").default_open(true).show(ui, |ui| persons(app, ui));
            egui::CollapsingHeader::new("Tags").default_open(true).show(ui, |ui| tags(app, ui));
            egui::CollapsingHeader::new("Pre-fill").default_open(true).show(ui, |ui| prefill(app, ui));
            egui::CollapsingHeader::new("Tracker preview").default_open(true).show(ui, |ui| preview(app, ui));
            egui::CollapsingHeader::new("Experiment grid").default_open(false).show(ui, |ui| experiment_grid(app, ui));
            egui::CollapsingHeader::new("Sequence").default_open(false).show(ui, |ui| sequence(app, ui));
            egui::CollapsingHeader::new("Dataset").default_open(false).show(ui, |ui| dataset(app, ui));
        });
    });
}

fn persons(app: &mut App, ui: &mut egui::Ui) {
    let seq = app.seq;
    let Some(s) = app.doc.sequence(seq).cloned() else { return };
    egui::Grid::new("persons").num_columns(6).striped(true).show(ui, |ui| {
        for p in &s.persons {
            let color = palette::person(p.id);
            let mut visible = !app.hidden.contains(&p.id);
            if ui.checkbox(&mut visible, "").on_hover_text(format!("Show P{}", p.id)).changed() {
                if visible {
                    app.hidden.remove(&p.id);
                } else {
                    app.hidden.insert(p.id);
                }
            }
            let selected = app.selection.is_some_and(|(id, _)| id == p.id);
            let name = p.name.clone().map_or(format!("P{}", p.id), |n| format!("P{} {n}", p.id));
            if ui.selectable_label(selected, RichText::new(name).color(color)).clicked() {
                let t = app.selection.map_or(Target::Body, |s| s.1);
                let t = if p.track(t).is_some() { t } else { p.tracks().next().map_or(Target::Body, |x| x.0) };
                app.push(UiCommand::Select(Some((p.id, t))));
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
                app.push(UiCommand::Edit(Command::SetPersonInfo { seq, id: p.id, role, name: p.name.clone() }));
            }
            let count = |t: Target| p.track(t).map_or(0, |tr| tr.present_frames());
            ui.label(format!("{} / {}", count(Target::Body), count(Target::Face))).on_hover_text("frames with a body / face box");
            let here = Target::ALL.iter().filter(|t| p.box_at(**t, app.frame).is_some()).count();
            ui.label(if here > 0 { "here" } else { "" }).on_hover_text("has a box on this frame");
            let unchecked = crate::detect::prefill::unchecked(p);
            ui.label(RichText::new(if unchecked > 0 { format!("{unchecked} det") } else { String::new() }).weak())
                .on_hover_text("detector keyframes from pre-fill not yet accepted or corrected");
            ui.end_row();
        }
    });
    ui.separator();
    let Some((id, target)) = app.selection else {
        ui.label("Select a person (click a box or a name) for the identity tools.");
        return;
    };
    ui.label(format!("P{id} selected ({target}) - identity tools act from frame {}", app.frame + 1));
    if let Some(p) = s.person(id) {
        if app.name_text.0 != Some(id) {
            app.name_text = (Some(id), p.name.clone().unwrap_or_default());
        }
        ui.horizontal(|ui| {
            let l = ui.label("name");
            let r = ui.text_edit_singleline(&mut app.name_text.1).labelled_by(l.id);
            let name = Some(app.name_text.1.trim().to_string()).filter(|n| !n.is_empty());
            if r.lost_focus() && name != p.name {
                app.push(UiCommand::Edit(Command::SetPersonInfo { seq, id, role: p.role, name }));
            }
        });
    }
    let others: Vec<u32> = s.persons.iter().map(|p| p.id).filter(|o| *o != id).collect();
    if app.other_person.is_none_or(|o| o == id || !others.contains(&o)) {
        app.other_person = others.first().copied();
    }
    ui.horizontal(|ui| {
        ui.label("other person");
        egui::ComboBox::from_id_salt("other_person")
            .selected_text(app.other_person.map_or("-".into(), |o| format!("P{o}")))
            .show_ui(ui, |ui| {
                for o in &others {
                    ui.selectable_value(&mut app.other_person, Some(*o), format!("P{o}"));
                }
            })
            .response
            .widget_info(|| egui::WidgetInfo::labeled(egui::Role::ComboBox, true, "other person"));
    });
    let frame = app.frame;
    ui.horizontal_wrapped(|ui| {
        if ui.button("Split here").on_hover_text("From this frame on, body and face become a new person").clicked() {
            app.push(UiCommand::Edit(Command::Split { seq, person: id, frame, new_id: s.next_person_id() }));
        }
        if let Some(o) = app.other_person {
            if ui.button(format!("Reassign -> P{o}")).on_hover_text("From this frame on, these boxes belong to the other person").clicked() {
                app.push(UiCommand::Edit(Command::ReassignFrom { seq, from: id, to: o, frame, target: None }));
            }
            if ui.button(format!("Swap with P{o}")).on_hover_text("From this frame on, the two exchange identities").clicked() {
                app.push(UiCommand::Edit(Command::SwapFrom { seq, a: id, b: o, frame, target: None }));
            }
            if ui.button(format!("Merge P{o} into P{id}")).clicked() {
                app.push(UiCommand::Edit(Command::Merge { seq, keep: id, absorb: o }));
            }
        }
    });
}

fn tags(app: &mut App, ui: &mut egui::Ui) {
    let seq = app.seq;
    let Some(s) = app.doc.sequence(seq).cloned() else { return };
    let names: Vec<String> = TagCategory::PRESETS.iter().map(|c| c.name().to_string()).chain(["Custom...".to_string()]).collect();
    ui.horizontal(|ui| {
        egui::ComboBox::from_id_salt("tag_category")
            .selected_text(names[app.tag_category].clone())
            .show_ui(ui, |ui| {
                for (i, n) in names.iter().enumerate() {
                    ui.selectable_value(&mut app.tag_category, i, n);
                }
            })
            .response
            .widget_info(|| egui::WidgetInfo::labeled(egui::Role::ComboBox, true, "tag category"));
        if app.tag_category == TagCategory::PRESETS.len() {
            let l = ui.label("name");
            ui.text_edit_singleline(&mut app.tag_custom).labelled_by(l.id);
        }
    });
    let (first, last) = app.range.unwrap_or((app.frame, app.frame));
    let persons: Vec<u32> = app.selection.map(|s| vec![s.0]).unwrap_or_default();
    let label = format!("Tag frames {}-{}{}", first + 1, last + 1, persons.first().map_or(String::new(), |p| format!(" for P{p}")));
    if ui.button(label).on_hover_text("Drag on the timeline to choose a range").clicked() {
        let category = TagCategory::PRESETS.get(app.tag_category).cloned().unwrap_or_else(|| TagCategory::Custom(app.tag_custom.trim().to_string()));
        let target = match app.selection.map(|s| s.1) {
            Some(Target::Face) => TagTarget::Face,
            Some(Target::Body) => TagTarget::Body,
            None => TagTarget::Both,
        };
        let tag = Tag { id: s.next_tag_id(), category, first_frame: first, last_frame: last, persons, target, note: String::new() };
        app.push(UiCommand::Edit(Command::AddTag { seq, tag }));
    }
    for t in &s.tags {
        ui.horizontal(|ui| {
            let (r, _) = ui.allocate_exact_size(egui::vec2(10.0, 10.0), egui::Sense::hover());
            ui.painter().rect_filled(r, 2.0, palette::tag(&t.category));
            let who: Vec<String> = t.persons.iter().map(|p| format!("P{p}")).collect();
            if ui.link(format!("{} {}-{} {}", t.category, t.first_frame + 1, t.last_frame + 1, who.join(","))).on_hover_text(&t.note).clicked() {
                app.push(UiCommand::Seek(t.first_frame));
                app.range = Some((t.first_frame, t.last_frame));
            }
            if ui.small_button("remove").on_hover_text("Remove this tag").clicked() {
                app.push(UiCommand::Edit(Command::RemoveTag { seq, id: t.id }));
            }
        });
    }
    suggested_tags(app, ui, &s);
}

/// Failure events read off the boxes (`crate::suggest`), to add one by one or all at once.
fn suggested_tags(app: &mut App, ui: &mut egui::Ui, s: &crate::model::Sequence) {
    let seq = app.seq;
    ui.separator();
    let key = (seq, app.doc.history.revision());
    ui.horizontal(|ui| {
        let open = app.suggestions.is_some();
        let hint = "Occlusions, leaving the view, U-turns, zig-zags, bodies crossing and dropped detections, read off the boxes";
        if ui.add(egui::Button::new("Suggest tags").selected(open)).on_hover_text(hint).clicked() {
            app.suggestions = if open { None } else { Some((key, crate::suggest::suggest(s))) };
        }
        if let Some((_, list)) = &app.suggestions {
            if !list.is_empty() && ui.button(format!("Add all {}", list.len())).clicked() {
                let mut cmds = vec![UiCommand::BeginGroup("Add suggested tags")];
                for (i, t) in list.iter().enumerate() {
                    let tag = Tag { id: s.next_tag_id() + i as u32, ..t.clone() };
                    cmds.push(UiCommand::Edit(Command::AddTag { seq, tag }));
                }
                cmds.push(UiCommand::EndGroup);
                app.commands.extend(cmds);
            }
        }
    });
    // Edits (adding one) change what is left to suggest.
    if app.suggestions.as_ref().is_some_and(|(k, _)| *k != key) {
        app.suggestions = Some((key, crate::suggest::suggest(s)));
    }
    let Some((_, list)) = &app.suggestions else { return };
    if list.is_empty() {
        ui.label("nothing to suggest: the tags cover what the boxes show");
    }
    let mut cmds = Vec::new();
    for t in list {
        ui.horizontal(|ui| {
            let who: Vec<String> = t.persons.iter().map(|p| format!("P{p}")).collect();
            let text = format!("{} {}-{} {} ({})", t.category, t.first_frame + 1, t.last_frame + 1, who.join(","), t.target.name());
            if ui.link(text).on_hover_text(&t.note).clicked() {
                cmds.push(UiCommand::Seek(t.first_frame));
                app.range = Some((t.first_frame, t.last_frame));
            }
            if ui.small_button("add").on_hover_text(&t.note).clicked() {
                cmds.push(UiCommand::Edit(Command::AddTag { seq, tag: Tag { id: s.next_tag_id(), ..t.clone() } }));
            }
        });
    }
    app.commands.extend(cmds);
}

fn prefill(app: &mut App, ui: &mut egui::Ui) {
    let running = app.prefill_job.is_some();
    let has_media = app.doc.sequence(app.seq).is_some_and(|s| !matches!(s.media, crate::model::MediaRef::None));
    let range = app.range;
    let st = &mut app.prefill_settings;
    ui.add_enabled_ui(!running, |ui| {
        ui.horizontal(|ui| {
            ui.checkbox(&mut st.body, "bodies (YOLOX-nano)");
            ui.checkbox(&mut st.face, "faces");
            egui::ComboBox::from_id_salt("prefill_face_model")
                .selected_text(st.face_model.clone())
                .show_ui(ui, |ui| {
                    for m in crate::detect::KNOWN_MODELS.iter().filter(|m| matches!(m.kind, crate::detect::ModelKind::RetinaFace | crate::detect::ModelKind::YuNet)) {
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
    });
    ui.horizontal(|ui| {
        if let Some(job) = &app.prefill_job {
            let (done, total) = job.progress();
            ui.add(egui::ProgressBar::new(done as f32 / total.max(1) as f32).text(format!("{done}/{total} frames")).desired_width(180.0));
            if ui.button("Cancel").clicked() {
                app.commands.push(UiCommand::CancelPrefill);
            }
        } else if ui
            .add_enabled(has_media && (st.body || st.face), egui::Button::new("Run pre-fill"))
            .on_hover_text("Detect bodies and faces, link them into persons (undo: one step)")
            .on_disabled_hover_text("needs a video or frames, and bodies or faces")
            .clicked()
        {
            app.commands.push(UiCommand::RunPrefill);
        }
    });
    if let Some(r) = &app.prefill_report {
        ui.label(RichText::new(r).small());
    }
    // Proposals to check: persons holding detector keyframes.
    let Some(s) = app.doc.sequence(app.seq) else { return };
    let (persons, boxes) = s.persons.iter().map(crate::detect::prefill::unchecked).filter(|n| *n > 0).fold((0, 0), |(p, b), n| (p + 1, b + n));
    if persons == 0 {
        return;
    }
    ui.separator();
    ui.horizontal(|ui| {
        ui.label(format!("to check: {boxes} detector boxes on {persons} persons"));
        if ui.button("Next").on_hover_text("Select the next person with detector boxes (U)").clicked() {
            app.commands.push(UiCommand::NextUnchecked);
        }
    });
    let Some((id, _)) = app.selection else { return };
    let Some(p) = s.person(id) else { return };
    let n = crate::detect::prefill::unchecked(p);
    if n == 0 {
        return;
    }
    ui.horizontal(|ui| {
        ui.label(format!("P{id}: {n}"));
        if ui.button(format!("Accept P{id}")).on_hover_text("Keep all of this person's detector boxes as ground truth (A)").clicked() {
            app.commands.push(UiCommand::AcceptProposals { person: id, target: None, range: None });
        }
        if let Some((a, b)) = range {
            if ui.button("Accept range").on_hover_text("Keep this person's detector boxes in the selected frames").clicked() {
                app.commands.push(UiCommand::AcceptProposals { person: id, target: None, range: Some((a.min(b), a.max(b))) });
            }
        }
        if ui.button(format!("Delete P{id}")).on_hover_text("Reject this person (a false detection)").clicked() {
            app.commands.push(UiCommand::Edit(Command::RemovePerson { seq: app.seq, id }));
            app.commands.push(UiCommand::Select(None));
        }
    });
}

fn preview(app: &mut App, ui: &mut egui::Ui) {
    let has_proposals = app.doc.sequence(app.seq).is_some_and(|s| !s.proposals.is_empty());
    let st = &mut app.preview_settings;
    egui::Grid::new("preview_settings").num_columns(2).show(ui, |ui| {
        ui.label("target");
        ui.horizontal(|ui| {
            ui.selectable_value(&mut st.target, Target::Body, "body");
            ui.selectable_value(&mut st.target, Target::Face, "face");
        });
        ui.end_row();
        ui.label("boxes");
        ui.horizontal(|ui| {
            ui.selectable_value(&mut st.source, DetectorSource::GroundTruth, "GT");
            ui.add_enabled_ui(has_proposals, |ui| ui.selectable_value(&mut st.source, DetectorSource::Proposals, "proposals"));
        });
        ui.end_row();
        ui.label("tracker");
        ui.horizontal(|ui| {
            ui.selectable_value(&mut st.kind, TrackerKind::ByteTrack, "ByteTrack");
            ui.selectable_value(&mut st.kind, TrackerKind::BotSort, "BoT-SORT");
            ui.selectable_value(&mut st.kind, TrackerKind::BotFaceSort, "BoT-FaceSORT")
                .on_hover_text("The study's face tracker: shared memory of face features, shot changes from the media");
        });
        ui.end_row();
        ui.label("buffer");
        ui.horizontal(|ui| {
            for b in crate::grid::BUFFERS {
                ui.selectable_value(&mut st.buffer, b, b.to_string());
            }
            let l = ui.label("custom");
            ui.add(egui::DragValue::new(&mut st.buffer).range(1..=100_000)).labelled_by(l.id);
        });
        ui.end_row();
        ui.label("ReID");
        ui.horizontal(|ui| {
            ui.add_enabled(st.kind == TrackerKind::BotSort, egui::Checkbox::new(&mut st.reid, "appearance"));
            ui.add_enabled(st.kind != TrackerKind::ByteTrack, egui::Checkbox::new(&mut st.gating, "spatial gating"));
        });
        ui.end_row();
    });
    if !has_proposals && st.source == DetectorSource::Proposals {
        st.source = DetectorSource::GroundTruth;
    }
    ui.horizontal(|ui| {
        if ui.add_enabled(app.preview_job.is_none(), egui::Button::new(format!("Run {}", app.preview_settings.cell().name()))).clicked() {
            app.push(UiCommand::RunPreview);
        }
        if app.preview_job.is_some() {
            ui.spinner();
        }
    });
    let Some(out) = &app.preview else { return };
    let s = out.result.summary();
    let stale = out.revision != app.doc.history.revision();
    ui.label(
        RichText::new(format!(
            "{}  HOTA {:.1}  IDF1 {:.1}  MOTA {:.1}  IDSW {}{}",
            out.name,
            100.0 * s["HOTA"].as_f64().unwrap_or(0.0),
            100.0 * s["IDF1"].as_f64().unwrap_or(0.0),
            100.0 * s["MOTA"].as_f64().unwrap_or(0.0),
            s["IDSW"],
            if stale { "  (edited since: run again)" } else { "" }
        ))
        .strong(),
    );
    let seq = app.seq;
    let next_tag = app.doc.sequence(seq).map_or(1, |s| s.next_tag_id());
    let sequence = app.doc.sequence(seq);
    if let Some(s) = sequence.filter(|_| !out.events().is_empty()) {
        // Which tagged failure events the switches fall in (the study's failure-mode count).
        let mut counts = crate::failures::FailureCounts::default();
        counts.add(s, out.target, out.events());
        let mut parts: Vec<String> = counts.by_category.iter().map(|(c, n)| format!("{c} {n}")).collect();
        parts.push(format!("untagged {}", counts.untagged));
        ui.label(format!("in tagged events: {}", parts.join(", ")));
    }
    let mut cmds = Vec::new();
    for (i, e) in out.events().iter().enumerate() {
        let inside: Vec<String> =
            sequence.map(|s| crate::failures::tags_for(s, out.target, e).iter().map(|t| t.category.to_string()).collect()).unwrap_or_default();
        ui.horizontal(|ui| {
            let mut text = format!("IDSW frame {}  P{}  T{} -> T{}{}", e.frame, e.person, e.from, e.to, if e.takeover { "  takeover" } else { "" });
            if !inside.is_empty() {
                text += &format!("  [{}]", inside.join(", "));
            }
            if ui.link(text).clicked() {
                cmds.push(UiCommand::Seek(e.frame - 1));
            }
            if ui.small_button("tag").on_hover_text("Tag this switch as a failure event").clicked() {
                let category = if e.takeover { TagCategory::IdTakeover } else { TagCategory::Fragmentation };
                let f = e.frame - 1;
                let target = if out.target == Target::Face { TagTarget::Face } else { TagTarget::Body };
                let tag = Tag {
                    id: next_tag + i as u32,
                    category,
                    first_frame: f,
                    last_frame: f,
                    persons: vec![e.person as u32],
                    target,
                    note: format!("{}: tracker id {} -> {}", out.name, e.from, e.to),
                };
                cmds.push(UiCommand::Edit(Command::AddTag { seq, tag }));
            }
        });
    }
    app.commands.extend(cmds);
}

/// Every configuration of the study's grid on the dataset, with its switches by failure event;
/// clicking one loads it into the tracker preview and runs it on this sequence.
fn experiment_grid(app: &mut App, ui: &mut egui::Ui) {
    ui.horizontal(|ui| {
        let n = crate::grid::cells(&app.doc.dataset).len();
        if ui.add_enabled(app.grid_job.is_none(), egui::Button::new(format!("Run all {n} configurations"))).clicked() {
            app.push(UiCommand::RunGrid);
        }
        if let Some(job) = &app.grid_job {
            ui.spinner();
            let (done, total) = job.progress();
            ui.label(format!("{done}/{total}"));
        }
    });
    let Some(out) = &app.grid else { return };
    if out.revision != app.doc.history.revision() {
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
        app.preview_settings = super::preview::Settings::from_cell(&cell);
        app.push(UiCommand::RunPreview);
    }
}

fn sequence(app: &mut App, ui: &mut egui::Ui) {
    let seq = app.seq;
    let Some(s) = app.doc.sequence(seq) else { return };
    let mut meta = s.meta.clone();
    ui.label(format!("{} - {}x{}, {} frames at {} fps", s.name, s.width, s.height, s.frame_count, s.fps));
    egui::ComboBox::from_label("category").selected_text(if meta.category.is_empty() { "-".to_string() } else { meta.category.clone() }).show_ui(ui, |ui| {
        for c in CATEGORY_PRESETS {
            ui.selectable_value(&mut meta.category, c.to_string(), c);
        }
    });
    ui.horizontal(|ui| {
        let l = ui.label("main actors");
        ui.add(egui::DragValue::new(&mut meta.main_actors).range(0..=20)).labelled_by(l.id);
        let l = ui.label("bystanders");
        ui.add(egui::DragValue::new(&mut meta.bystanders).range(0..=50)).labelled_by(l.id);
    });
    let l = ui.label("notes");
    ui.text_edit_multiline(&mut meta.notes).labelled_by(l.id);
    if meta != s.meta {
        app.push(UiCommand::Edit(Command::SetSequenceMeta { seq, meta }));
    }
}

fn dataset(app: &mut App, ui: &mut egui::Ui) {
    let rows: Vec<(usize, String, u32, usize, u64, usize)> = app
        .doc
        .dataset
        .sequences
        .iter()
        .enumerate()
        .map(|(i, s)| (i, s.name.clone(), s.frame_count, s.persons.len(), s.box_count(), crate::qa::check_sequence(s).len()))
        .collect();
    egui::Grid::new("dataset").num_columns(5).striped(true).show(ui, |ui| {
        ui.label("sequence");
        ui.label("frames");
        ui.label("persons");
        ui.label("boxes");
        ui.label("QA");
        ui.end_row();
        for (i, name, frames, persons, boxes, qa) in rows {
            if ui.selectable_label(i == app.seq, name).clicked() {
                app.push(UiCommand::SwitchSequence(i));
            }
            ui.label(frames.to_string());
            ui.label(persons.to_string());
            ui.label(boxes.to_string());
            ui.label(qa.to_string());
            ui.end_row();
        }
    });
}

pub const SHORTCUTS: [(&str, &str); 22] = [
    ("Space / L", "play / pause (forward)"),
    ("J", "play backward"),
    ("K", "pause while playing; otherwise make keyframe"),
    ("Left / Right", "previous / next frame"),
    ("Shift+Left / Right", "10 frames back / forward"),
    ("Home / End", "first / last frame"),
    ("B / F", "draw body / face box"),
    ("N", "draw a box of the selected target"),
    ("Esc", "select tool"),
    ("Del", "delete the selected box on this frame"),
    ("O", "toggle occluded"),
    ("X", "toggle outside (hide from this frame on)"),
    ("C", "copy the previous frame's box"),
    ("U", "next person with detector boxes to check (after pre-fill)"),
    ("A", "accept the selected person's detector boxes"),
    ("Ctrl+Z", "undo"),
    ("Ctrl+Shift+Z", "redo"),
    ("Ctrl+S", "save"),
    ("wheel / Ctrl+wheel", "pan / zoom the frame (around the cursor)"),
    ("middle drag / Space+drag", "pan"),
    ("timeline: click / drag", "seek / choose a frame range"),
    ("?", "this help"),
];

pub fn windows(app: &mut App, ui: &mut egui::Ui) {
    let ctx = ui.ctx().clone();
    let mut open = app.show_help;
    egui::Window::new("Shortcuts").open(&mut open).resizable(false).show(&ctx, |ui| {
        egui::Grid::new("keys").num_columns(2).striped(true).show(ui, |ui| {
            for (k, what) in SHORTCUTS {
                ui.label(RichText::new(k).monospace());
                ui.label(what);
                ui.end_row();
            }
        });
    });
    app.show_help = open;
    if let Some(auto) = app.recover_offer.clone() {
        egui::Modal::new(egui::Id::unique("recover")).show(&ctx, |ui| {
            ui.heading("Recover unsaved work?");
            ui.label(format!("{} is newer than the project: Footing may have stopped before saving.", auto.display()));
            ui.horizontal(|ui| {
                if ui.button("Recover").clicked() {
                    app.push(UiCommand::Recover(true));
                }
                if ui.button("Discard autosave").clicked() {
                    app.push(UiCommand::Recover(false));
                }
            });
        });
    }
}

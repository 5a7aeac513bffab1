//! The app's state and its command queue. Panels read the state and push `UiCommand`s; the
//! queue is drained once per frame, and every annotation change in it goes through the
//! document's edit layer (undo/redo, invariants, autosave).

use std::collections::HashSet;
use std::path::PathBuf;
use std::sync::Arc;

use egui::{Key, KeyboardShortcut, Modifiers};

use crate::edit::Command;
use crate::formats::{self, ExportFormat};
use crate::media::{self, Prefetcher};
use crate::model::{BBox, Keyframe, Person, PersonId, Target};

use super::document::Document;
use super::preview::{Job, Outcome, Settings};

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Tool {
    Select,
    Draw(Target),
}

/// Everything a panel may ask for. Drained once per frame by [`App::drain`].
#[derive(Clone, Debug)]
pub enum UiCommand {
    Edit(Command),
    BeginGroup(&'static str),
    EndGroup,
    Undo,
    Redo,
    Seek(u32),
    Step(i64),
    TogglePlay(i32),
    Select(Option<(PersonId, Target)>),
    SetTool(Tool),
    SwitchSequence(usize),
    Save,
    SaveAs(PathBuf),
    Open(PathBuf),
    /// Open (or import into the current sequence) with CVAT labels mapped as given.
    OpenWith(PathBuf, crate::formats::LabelMap),
    Export(ExportFormat, PathBuf),
    RunPreview,
    /// Run every configuration of the experiment grid on the dataset.
    RunGrid,
    RunPrefill,
    CancelPrefill,
    /// Make detector keyframes the annotator's own: one person (all targets when `None`), over a range or all frames.
    AcceptProposals { person: PersonId, target: Option<Target>, range: Option<(u32, u32)> },
    /// Select the next person with detector keyframes still to check and seek to one.
    NextUnchecked,
    /// Box keys on the selected track at the current frame.
    DeleteBox,
    ToggleOccluded,
    ToggleOutside,
    MakeKeyframe,
    CopyPrevious,
    Recover(bool),
}

pub struct View {
    pub zoom: f32,
    pub pan: egui::Vec2,
    /// Fit the frame to the canvas until the user zooms or pans.
    pub fit: bool,
}

pub struct App {
    pub doc: Document,
    pub seq: usize,
    pub frame: u32,
    pub selection: Option<(PersonId, Target)>,
    pub tool: Tool,
    pub view: View,
    pub playing: i32,
    play_clock: f64,
    pub media: Option<Prefetcher>,
    pub media_error: Option<String>,
    texture: Option<egui::TextureHandle>,
    texture_frame: Option<(usize, u32)>,
    /// Frame range chosen on the timeline (inclusive).
    pub range: Option<(u32, u32)>,
    /// Timeline's visible frame window (first, frames shown).
    pub timeline_view: (f64, f64),
    pub preview_settings: Settings,
    pub preview_job: Option<Job>,
    pub preview: Option<Outcome>,
    pub grid_job: Option<super::grid_job::Job>,
    pub grid: Option<super::grid_job::Outcome>,
    pub prefill_settings: super::prefill_job::Settings,
    pub prefill_job: Option<super::prefill_job::Job>,
    /// What the last pre-fill did (or why it failed).
    pub prefill_report: Option<String>,
    pub commands: Vec<UiCommand>,
    pub status: String,
    pub hidden: HashSet<PersonId>,
    pub show_outside_ghosts: bool,
    pub show_help: bool,
    close_dialog: bool,
    allow_close: bool,
    /// A question about the project file (held by another writer, changed on disk).
    pub question: Option<super::project_dialogs::ProjectQuestion>,
    pub recover_offer: Option<PathBuf>,
    /// Asking what a CVAT file's labels become.
    pub label_dialog: Option<super::label_dialog::LabelDialog>,
    /// The last choice per label name, offered again for the next file.
    pub label_memory: std::collections::BTreeMap<String, crate::formats::LabelChoice>,
    last_autosave: f64,
    /// Canvas and timeline rectangles of the last frame, for hit tests (and tests).
    pub canvas_rect: egui::Rect,
    pub timeline_rect: egui::Rect,
    pub cursor_image_pos: Option<egui::Pos2>,
    pub drag: Option<super::canvas::Drag>,
    pub tag_category: usize,
    pub tag_custom: String,
    /// Suggested failure tags while the list is open, and the (sequence, revision) they are for.
    pub suggestions: Option<((usize, u64), Vec<crate::model::Tag>)>,
    pub other_person: Option<PersonId>,
    pub path_text: String,
    /// The name field of the persons panel and the person it belongs to.
    pub name_text: (Option<PersonId>, String),
    pub recent: Vec<PathBuf>,
    /// The egui context, for background jobs to wake the UI.
    pub(super) ctx: Option<egui::Context>,
    title: String,
    /// QA findings of the current sequence and the (sequence, revision) they were computed for.
    qa_cache: Option<((usize, u64), std::rc::Rc<Vec<crate::qa::Finding>>)>,
}

pub const UNDO: KeyboardShortcut = KeyboardShortcut::new(Modifiers::COMMAND, Key::Z);
pub const REDO: KeyboardShortcut = KeyboardShortcut::new(Modifiers::COMMAND.plus(Modifiers::SHIFT), Key::Z);
pub const SAVE: KeyboardShortcut = KeyboardShortcut::new(Modifiers::COMMAND, Key::S);

/// Seconds between autosaves.
pub const AUTOSAVE_SECS: f64 = 30.0;

impl App {
    pub fn new(doc: Document) -> Self {
        let mut app = Self {
            doc,
            seq: 0,
            frame: 0,
            selection: None,
            tool: Tool::Select,
            view: View { zoom: 1.0, pan: egui::Vec2::ZERO, fit: true },
            playing: 0,
            play_clock: 0.0,
            media: None,
            media_error: None,
            texture: None,
            texture_frame: None,
            range: None,
            timeline_view: (0.0, 0.0),
            preview_settings: Settings::default(),
            preview_job: None,
            grid_job: None,
            grid: None,
            preview: None,
            prefill_settings: Default::default(),
            prefill_job: None,
            prefill_report: None,
            commands: Vec::new(),
            status: String::new(),
            hidden: HashSet::new(),
            show_outside_ghosts: false,
            show_help: false,
            close_dialog: false,
            allow_close: false,
            question: None,
            recover_offer: None,
            label_dialog: None,
            label_memory: Default::default(),
            last_autosave: 0.0,
            canvas_rect: egui::Rect::NOTHING,
            timeline_rect: egui::Rect::NOTHING,
            cursor_image_pos: None,
            drag: None,
            tag_category: 0,
            tag_custom: String::new(),
            suggestions: None,
            other_person: None,
            path_text: String::new(),
            name_text: (None, String::new()),
            recent: Vec::new(),
            ctx: None,
            title: String::new(),
            qa_cache: None,
        };
        app.after_open();
        app
    }

    /// Open a path the way `footing open PATH` does; errors land in the status line.
    pub fn open_path(path: &std::path::Path) -> Result<Self, String> {
        super::open::open(path).map(Self::new)
    }

    fn after_open(&mut self) {
        self.seq = 0;
        self.frame = 0;
        self.selection = None;
        self.preview = None;
        self.load_media();
        self.timeline_view = (0.0, f64::from(self.sequence_len().max(1)));
        self.recover_offer = self.doc.path.as_deref().and_then(crate::project::recoverable);
        if self.doc.read_only.is_some() {
            self.question = Some(super::project_dialogs::ProjectQuestion::Held);
        }
        if let Some(p) = &self.doc.path {
            self.recent.retain(|r| r != p);
            self.recent.insert(0, p.clone());
            self.recent.truncate(8);
        }
    }

    pub fn load_media(&mut self) {
        self.media = None;
        self.media_error = None;
        self.texture_frame = None;
        let Some(seq) = self.doc.sequence(self.seq) else { return };
        let Some(path) = self.doc.media_path(seq) else {
            self.media_error = Some("no media linked to this sequence".into());
            return;
        };
        match media::open(&path) {
            Ok(src) => {
                if src.len() != seq.frame_count {
                    self.status = format!("media has {} frames, the sequence {}", src.len(), seq.frame_count);
                }
                self.media = Some(Prefetcher::new(Arc::from(src), 512 << 20, 24));
            }
            Err(e) => self.media_error = Some(e.to_string()),
        }
    }

    pub fn sequence_len(&self) -> u32 {
        self.doc.sequence(self.seq).map_or(0, |s| s.frame_count)
    }

    pub fn push(&mut self, c: UiCommand) {
        self.commands.push(c);
    }

    fn edit(&mut self, cmd: Command) {
        if let Err(e) = self.doc.apply(cmd) {
            self.status = e.to_string();
        }
    }

    /// The selected track's box at the current frame.
    pub fn selected_box(&self) -> Option<(PersonId, Target, crate::model::FrameBox)> {
        let (id, t) = self.selection?;
        let b = self.doc.sequence(self.seq)?.person(id)?.box_at(t, self.frame)?;
        Some((id, t, b))
    }

    fn keyframe_here(&self, bbox: BBox, occluded: bool) -> Keyframe {
        Keyframe { frame: self.frame, bbox, occluded, outside: false, source: crate::model::Source::Manual }
    }

    /// Run every queued command, in order.
    pub fn drain(&mut self) {
        let queue = std::mem::take(&mut self.commands);
        for c in queue {
            self.run_command(c);
        }
    }

    fn run_command(&mut self, c: UiCommand) {
        let seq = self.seq;
        let n = self.sequence_len();
        match c {
            UiCommand::Edit(cmd) => self.edit(cmd),
            UiCommand::BeginGroup(label) => self.doc.history.begin_group(label),
            UiCommand::EndGroup => self.doc.history.end_group(),
            UiCommand::Undo => match self.doc.undo() {
                Ok(Some(l)) => self.status = format!("undid {l}"),
                Ok(None) => self.status = "nothing to undo".into(),
                Err(e) => self.status = e.to_string(),
            },
            UiCommand::Redo => match self.doc.redo() {
                Ok(Some(l)) => self.status = format!("redid {l}"),
                Ok(None) => self.status = "nothing to redo".into(),
                Err(e) => self.status = e.to_string(),
            },
            UiCommand::Seek(f) => self.frame = f.min(n.saturating_sub(1)),
            UiCommand::Step(d) => {
                self.playing = 0;
                self.frame = (i64::from(self.frame) + d).clamp(0, i64::from(n.saturating_sub(1))) as u32;
            }
            UiCommand::TogglePlay(dir) => self.playing = if self.playing == dir { 0 } else { dir },
            UiCommand::Select(s) => self.selection = s,
            UiCommand::SetTool(t) => self.tool = t,
            UiCommand::SwitchSequence(i) => {
                if i < self.doc.dataset.sequences.len() {
                    self.seq = i;
                    self.frame = 0;
                    self.selection = None;
                    self.preview = None;
                    self.load_media();
                    self.timeline_view = (0.0, f64::from(self.sequence_len().max(1)));
                }
            }
            UiCommand::Save => self.save_own(false),
            UiCommand::SaveAs(p) => match self.doc.save(Some(p)) {
                Ok(p) => self.status = format!("saved {}", p.display()),
                Err(e) => self.status = e,
            },
            UiCommand::Open(p) => self.open_with(p, crate::formats::LabelMap::default()),
            UiCommand::OpenWith(p, labels) => {
                for (l, c) in &labels.0 {
                    self.label_memory.insert(l.clone(), *c);
                }
                self.open_with(p, labels);
            }
            UiCommand::Export(fmt, p) => match formats::export(&self.doc.dataset, fmt, &p, "footing") {
                Ok(s) => self.status = format!("exported {} tracks, {} boxes -> {}", s.tracks, s.boxes, p.display()),
                Err(e) => self.status = e.to_string(),
            },
            UiCommand::RunPreview => {
                if let Some(s) = self.doc.sequence(seq) {
                    self.preview_job = Some(Job::start(s.clone(), self.doc.base_dir.clone(), &self.preview_settings, self.doc.history.revision(), self.ctx.clone()));
                    self.status = format!("running {}...", self.preview_settings.cell().name());
                }
            }
            UiCommand::RunGrid => {
                self.grid_job = Some(super::grid_job::Job::start(self.doc.dataset.clone(), self.doc.base_dir.clone(), self.doc.history.revision(), self.ctx.clone()));
                self.status = "running the experiment grid...".into();
            }
            UiCommand::RunPrefill => self.start_prefill(),
            UiCommand::CancelPrefill => {
                if let Some(j) = &self.prefill_job {
                    j.cancel();
                }
            }
            UiCommand::AcceptProposals { person, target, range } => {
                let (first, last) = range.unwrap_or((0, u32::MAX));
                match self.doc.sequence(seq).and_then(|s| crate::detect::prefill::accept(s, seq, person, target, first, last)) {
                    Some(cmd) => self.edit(cmd),
                    None => self.status = format!("P{person} has no detector boxes there"),
                }
            }
            UiCommand::NextUnchecked => self.next_unchecked(),
            UiCommand::DeleteBox => {
                if let Some((id, t, _)) = self.selected_box() {
                    self.edit(Command::DeleteTrackRange { seq, person: id, target: t, first: self.frame, last: self.frame });
                }
            }
            UiCommand::ToggleOccluded => {
                if let Some((id, t, b)) = self.selected_box() {
                    let kf = self.keyframe_here(b.bbox, !b.occluded);
                    self.edit(Command::SetKeyframe { seq, person: id, target: t, keyframe: kf });
                }
            }
            UiCommand::ToggleOutside => self.toggle_outside(),
            UiCommand::MakeKeyframe => {
                if let Some((id, t, b)) = self.selected_box() {
                    let kf = self.keyframe_here(b.bbox, b.occluded);
                    self.edit(Command::SetKeyframe { seq, person: id, target: t, keyframe: kf });
                }
            }
            UiCommand::CopyPrevious => {
                let Some((id, t)) = self.selection else { return };
                let prev = self.frame.checked_sub(1).and_then(|f| self.doc.sequence(seq)?.person(id)?.box_at(t, f));
                match prev {
                    Some(b) => {
                        let kf = self.keyframe_here(b.bbox, b.occluded);
                        self.edit(Command::SetKeyframe { seq, person: id, target: t, keyframe: kf });
                    }
                    None => self.status = "no box on the previous frame to copy".into(),
                }
            }
            UiCommand::Recover(accept) => {
                if let Some(auto) = self.recover_offer.take() {
                    if accept {
                        match crate::project::load(&auto) {
                            Ok(ds) => {
                                let cmds = restore_all(&self.doc.dataset, ds);
                                self.doc.history.begin_group("Recover autosave");
                                for c in cmds {
                                    self.edit(c);
                                }
                                self.doc.history.end_group();
                                self.status = format!("recovered {}", auto.display());
                            }
                            Err(e) => self.status = e.to_string(),
                        }
                    } else {
                        let _ = std::fs::remove_file(&auto);
                    }
                }
            }
        }
    }

    /// X: hide the selected target from this frame on (an `outside` keyframe), or undo that here.
    fn toggle_outside(&mut self) {
        let seq = self.seq;
        let Some((id, t)) = self.selection else { return };
        let Some(person) = self.doc.sequence(seq).and_then(|s| s.person(id)) else { return };
        let here = person.track(t).and_then(|tr| tr.keyframe(self.frame).cloned());
        match (person.box_at(t, self.frame), here) {
            (Some(b), _) => {
                let kf = Keyframe::outside(self.frame, b.bbox);
                self.edit(Command::SetKeyframe { seq, person: id, target: t, keyframe: kf });
            }
            (None, Some(k)) if k.outside => {
                self.edit(Command::RemoveKeyframe { seq, person: id, target: t, frame: self.frame });
            }
            (None, _) => {
                // Bring the target back here with the last box it had.
                let last = person.track(t).and_then(|tr| tr.keyframes.iter().rev().find(|k| k.frame < self.frame).map(|k| k.bbox));
                if let Some(bbox) = last {
                    let kf = self.keyframe_here(bbox, false);
                    self.edit(Command::SetKeyframe { seq, person: id, target: t, keyframe: kf });
                }
            }
        }
    }

    /// A new person for a freshly drawn box, or the selected one.
    pub fn draw_box(&mut self, target: Target, bbox: BBox) {
        let seq = self.seq;
        let Some(s) = self.doc.sequence(seq) else { return };
        let id = match self.selection {
            Some((id, _)) if s.person(id).is_some_and(|p| p.box_at(target, self.frame).is_none()) => id,
            _ => s.next_person_id(),
        };
        let exists = s.person(id).is_some();
        self.doc.history.begin_group("Draw box");
        if !exists {
            self.edit(Command::AddPerson { seq, person: Person::new(id) });
        }
        let kf = self.keyframe_here(bbox, false);
        self.edit(Command::SetKeyframe { seq, person: id, target, keyframe: kf });
        self.doc.history.end_group();
        self.selection = Some((id, target));
    }

    pub fn texture(&mut self, ctx: &egui::Context) -> Option<(egui::TextureId, [usize; 2])> {
        let key = (self.seq, self.frame);
        if let Some(m) = &self.media {
            m.request(self.frame, self.playing);
            if self.texture_frame != Some(key) {
                if let Some(f) = m.try_get(self.frame) {
                    let img = match f {
                        Ok(img) => img,
                        Err(e) => {
                            self.status = e.to_string();
                            let (w, h) = m.source().size();
                            Arc::new(media::placeholder(w, h))
                        }
                    };
                    let ci = egui::ColorImage::from_rgb([img.width() as usize, img.height() as usize], img.as_raw());
                    match &mut self.texture {
                        Some(t) => t.set(ci, egui::TextureOptions::LINEAR),
                        None => self.texture = Some(ctx.load_texture("frame", ci, egui::TextureOptions::LINEAR)),
                    }
                    self.texture_frame = Some(key);
                } else {
                    ctx.request_repaint_after(std::time::Duration::from_millis(5));
                }
            }
        }
        self.texture.as_ref().map(|t| (t.id(), t.size()))
    }

    /// QA findings of the current sequence, recomputed only after an edit (the timeline draws
    /// them every frame; checking 45,000 frames every frame would not be fluid).
    pub fn qa_findings(&mut self) -> std::rc::Rc<Vec<crate::qa::Finding>> {
        let key = (self.seq, self.doc.history.revision());
        if let Some((k, f)) = &self.qa_cache {
            if *k == key {
                return f.clone();
            }
        }
        let findings = std::rc::Rc::new(self.doc.sequence(self.seq).map(crate::qa::check_sequence).unwrap_or_default());
        self.qa_cache = Some((key, findings.clone()));
        findings
    }

    /// Whether the shown texture is the current frame (false while decoding: a spinner shows).
    pub fn texture_is_current(&self) -> bool {
        self.texture_frame == Some((self.seq, self.frame))
    }

    fn keys(&mut self, ui: &egui::Ui) {
        if ui.input_mut(|i| i.consume_shortcut(&REDO)) {
            self.push(UiCommand::Redo);
        }
        if ui.input_mut(|i| i.consume_shortcut(&UNDO)) {
            self.push(UiCommand::Undo);
        }
        if ui.input_mut(|i| i.consume_shortcut(&SAVE)) {
            self.push(UiCommand::Save);
        }
        if ui.ctx().egui_wants_keyboard_input() {
            return;
        }
        let (shift, pressed): (bool, Vec<Key>) = ui.input(|i| {
            (
                i.modifiers.shift,
                i.events
                    .iter()
                    .filter_map(|e| match e {
                        egui::Event::Key { key, pressed: true, modifiers, .. } if !modifiers.command => Some(*key),
                        _ => None,
                    })
                    .collect(),
            )
        });
        let typed_question = ui.input(|i| i.events.iter().any(|e| matches!(e, egui::Event::Text(t) if t == "?")));
        if typed_question {
            self.show_help = !self.show_help;
        }
        let n = self.sequence_len();
        for key in pressed {
            let step = if shift { 10 } else { 1 };
            let cmd = match key {
                Key::Space => UiCommand::TogglePlay(1),
                Key::ArrowRight => UiCommand::Step(step),
                Key::ArrowLeft => UiCommand::Step(-step),
                Key::Home => UiCommand::Seek(0),
                Key::End => UiCommand::Seek(n.saturating_sub(1)),
                Key::L => UiCommand::TogglePlay(1),
                Key::J => UiCommand::TogglePlay(-1),
                Key::K if self.playing != 0 => UiCommand::TogglePlay(self.playing),
                Key::K => UiCommand::MakeKeyframe,
                Key::B => UiCommand::SetTool(Tool::Draw(Target::Body)),
                Key::F => UiCommand::SetTool(Tool::Draw(Target::Face)),
                Key::N => UiCommand::SetTool(Tool::Draw(self.selection.map_or(Target::Body, |s| s.1))),
                Key::Escape => UiCommand::SetTool(Tool::Select),
                Key::Delete | Key::Backspace => UiCommand::DeleteBox,
                Key::O => UiCommand::ToggleOccluded,
                Key::X => UiCommand::ToggleOutside,
                Key::C => UiCommand::CopyPrevious,
                Key::U => UiCommand::NextUnchecked,
                Key::A => match self.selection {
                    Some((person, _)) => UiCommand::AcceptProposals { person, target: None, range: None },
                    None => continue,
                },
                _ => continue,
            };
            self.push(cmd);
        }
    }

    fn tick_playback(&mut self, ui: &egui::Ui) {
        let now = ui.input(|i| i.time);
        if self.playing == 0 {
            self.play_clock = now;
            return;
        }
        let fps = self.doc.sequence(self.seq).map_or(25.0, |s| s.fps.max(1.0));
        let n = self.sequence_len();
        // Advance only once the current frame is on screen: playback waits for the decoder
        // rather than the UI waiting for it.
        if now - self.play_clock >= 1.0 / fps && (self.texture_is_current() || self.media.is_none()) {
            self.play_clock = now;
            let next = i64::from(self.frame) + i64::from(self.playing);
            if next < 0 || next >= i64::from(n) {
                self.playing = 0;
            } else {
                self.frame = next as u32;
            }
        }
        ui.ctx().request_repaint_after(std::time::Duration::from_secs_f64(0.5 / fps));
    }

    fn autosave(&mut self, ui: &egui::Ui) {
        let (now, focused) = ui.input(|i| (i.time, i.focused));
        let lost_focus = !focused && self.doc.is_dirty();
        if now - self.last_autosave >= AUTOSAVE_SECS || lost_focus {
            self.last_autosave = now;
            self.doc.refresh_lock();
            if let Some(Err(e)) = self.doc.autosave() {
                self.status = format!("autosave failed: {e}");
            }
        }
    }

    fn close_guard(&mut self, ui: &egui::Ui) {
        if ui.input(|i| i.viewport().close_requested()) && self.doc.is_dirty() && !self.allow_close {
            ui.send_viewport_cmd(egui::ViewportCommand::CancelClose);
            self.close_dialog = true;
        }
        if !self.close_dialog {
            return;
        }
        let ctx = ui.ctx().clone();
        let modal = egui::Modal::new(egui::Id::unique("unsaved_changes")).show(&ctx, |ui| {
            ui.heading("Unsaved changes");
            ui.label("Save them before closing?");
            ui.horizontal(|ui| {
                if ui.button("Save and quit").clicked() {
                    match self.doc.save(None) {
                        Ok(_) => {
                            self.close_dialog = false;
                            ui.send_viewport_cmd(egui::ViewportCommand::Close);
                        }
                        Err(e) => self.status = e,
                    }
                }
                if ui.button("Discard").clicked() {
                    self.allow_close = true;
                    self.close_dialog = false;
                    ui.send_viewport_cmd(egui::ViewportCommand::Close);
                }
                if ui.button("Cancel").clicked() {
                    self.close_dialog = false;
                }
            });
        });
        if modal.should_close() {
            self.close_dialog = false;
        }
    }

    /// Open `p`; a CVAT file with labels nobody mapped asks first. An annotation file for the
    /// sequence on screen (same length, one sequence) lands in it as one undo step, its persons
    /// added beside the ones there; anything else opens as a new document.
    fn open_with(&mut self, p: PathBuf, labels: crate::formats::LabelMap) {
        use super::open::OpenError;
        let doc = match super::open::open_with(&p, &labels) {
            Ok(doc) => doc,
            Err(OpenError::Labels(u)) => {
                self.label_dialog = Some(super::label_dialog::LabelDialog::new(p, &u, &self.label_memory, labels));
                // Drawn on the next frame: ask for one (the command ran after this frame's windows).
                if let Some(ctx) = &self.ctx {
                    ctx.request_repaint();
                }
                return;
            }
            Err(OpenError::Message(e)) => {
                self.status = e;
                return;
            }
        };
        let is_annotations = doc.path.is_none() && !crate::formats::discover::is_video(&p) && p.is_file();
        let here = self.doc.sequence(self.seq).filter(|s| s.media != crate::model::MediaRef::None);
        if let (true, [incoming], Some(here)) = (is_annotations, doc.dataset.sequences.as_slice(), here) {
            if incoming.frame_count == here.frame_count && !incoming.persons.is_empty() {
                let mut next = here.next_person_id();
                let persons: Vec<(PersonId, Option<Person>)> = incoming
                    .persons
                    .iter()
                    .map(|p| {
                        let mut q = p.clone();
                        q.id = next;
                        next += 1;
                        (q.id, Some(q))
                    })
                    .collect();
                let n = persons.len();
                self.push(UiCommand::Edit(Command::Restore { seq: self.seq, persons, tags: None }));
                self.status = format!("imported {n} persons from {} into this sequence (undo with Ctrl+Z)", p.display());
                return;
            }
        }
        let recent = std::mem::take(&mut self.recent);
        let memory = std::mem::take(&mut self.label_memory);
        let ctx = self.ctx.clone();
        *self = App::new(doc);
        self.ctx = ctx;
        self.label_memory = memory;
        let older: Vec<PathBuf> = recent.into_iter().filter(|r| !self.recent.contains(r)).collect();
        self.recent.extend(older);
        self.status = format!("opened {}", p.display());
    }

    fn label_dialog(&mut self, ui: &egui::Ui) {
        let Some(d) = self.label_dialog.as_mut() else { return };
        match d.show(ui.ctx()) {
            Some(super::label_dialog::Decision::Import(map)) => {
                let path = d.path.clone();
                self.label_dialog = None;
                self.push(UiCommand::OpenWith(path, map));
                ui.ctx().request_repaint();
            }
            Some(super::label_dialog::Decision::Cancel) => self.label_dialog = None,
            None => {}
        }
    }

    fn dropped_files(&mut self, ui: &egui::Ui) {
        let dropped: Vec<PathBuf> = ui.input(|i| i.raw.dropped_files.iter().map(|f| f.path().to_path_buf()).collect());
        if let Some(p) = dropped.into_iter().next() {
            self.push(UiCommand::Open(p));
        }
    }

    fn start_prefill(&mut self) {
        if self.prefill_job.is_some() {
            return;
        }
        let Some(s) = self.doc.sequence(self.seq) else { return };
        let Some(media) = self.doc.media_path(s) else {
            self.prefill_report = Some("this sequence has no video or frames to detect in".into());
            return;
        };
        let (first, last) = match (self.prefill_settings.selection_only, self.range) {
            (true, Some((a, b))) => (a.min(b), a.max(b)),
            _ => (0, s.frame_count.saturating_sub(1)),
        };
        self.prefill_report = None;
        self.prefill_job = Some(super::prefill_job::Job::start(media, self.seq, first, last, &self.prefill_settings, self.ctx.clone()));
        self.status = "pre-fill running...".into();
    }

    /// Land finished detections through the edit layer, as one undo step.
    fn land_prefill(&mut self, fin: super::prefill_job::Finished) {
        let Some(seq) = self.doc.sequence(fin.landing.seq) else { return };
        let (cmds, sum) = crate::detect::prefill::land(seq, &fin.frames, &fin.landing);
        self.doc.history.begin_group("Pre-fill");
        for c in cmds {
            self.edit(c);
        }
        self.doc.history.end_group();
        let secs = fin.stats.wall.as_secs_f64().max(1e-9);
        let report = format!(
            "pre-fill: {} frames ({:.1} fps): {} new persons ({} body+face), {} detector keyframes, {} proposals{}",
            fin.stats.frames,
            fin.stats.frames as f64 / secs,
            sum.new_persons,
            sum.paired,
            sum.keyframes,
            sum.proposals,
            if sum.kept_manual > 0 { format!("; {} detections left out where your boxes are", sum.kept_manual) } else { String::new() }
        );
        self.status = report.clone();
        self.prefill_report = Some(report);
    }

    fn next_unchecked(&mut self) {
        let Some(s) = self.doc.sequence(self.seq) else { return };
        let is_det = |k: &Keyframe| !k.outside && matches!(k.source, crate::model::Source::Detector { .. });
        // Candidates in (person, target) order, starting after the current selection.
        let mut order: Vec<(PersonId, Target, u32)> = Vec::new();
        for p in &s.persons {
            for (t, tr) in p.tracks() {
                if let Some(k) = tr.keyframes.iter().find(|k| is_det(k)) {
                    order.push((p.id, t, k.frame));
                }
            }
        }
        if order.is_empty() {
            self.status = "no detector boxes left to check".into();
            return;
        }
        let at = self.selection.and_then(|sel| order.iter().position(|(p, t, _)| (*p, *t) == sel)).map_or(0, |i| (i + 1) % order.len());
        let (p, t, f) = order[at];
        self.selection = Some((p, t));
        self.frame = f;
        self.status = format!("P{p} {t}: detector boxes to check ({} tracks hold some)", order.len());
    }

    fn poll_jobs(&mut self) {
        if let Some(done) = self.prefill_job.as_ref().and_then(super::prefill_job::Job::poll) {
            self.prefill_job = None;
            match done {
                Ok(fin) => self.land_prefill(fin),
                Err(e) => {
                    self.status = format!("pre-fill: {}", e.lines().next().unwrap_or_default());
                    self.prefill_report = Some(e);
                }
            }
        }
        if let Some(out) = self.preview_job.as_ref().and_then(Job::poll) {
            let s = out.result.summary();
            self.status = format!(
                "{}: HOTA {:.1}  IDF1 {:.1}  MOTA {:.1}  IDSW {}",
                out.name,
                100.0 * s["HOTA"].as_f64().unwrap_or(0.0),
                100.0 * s["IDF1"].as_f64().unwrap_or(0.0),
                100.0 * s["MOTA"].as_f64().unwrap_or(0.0),
                s["IDSW"]
            );
            self.preview = Some(out);
            self.preview_job = None;
        }
        if let Some(out) = self.grid_job.as_ref().and_then(super::grid_job::Job::poll) {
            self.status = format!("experiment grid: {} configurations", out.results.len());
            self.grid = Some(out);
            self.grid_job = None;
        }
    }

    /// The whole UI for one frame.
    pub fn ui(&mut self, ui: &mut egui::Ui) {
        if self.ctx.is_none() {
            self.ctx = Some(ui.ctx().clone());
        }
        self.poll_jobs();
        self.keys(ui);
        self.dropped_files(ui);
        super::panels::menu_bar(self, ui);
        super::panels::status_bar(self, ui);
        super::timeline::show(self, ui);
        super::panels::side_panel(self, ui);
        egui::CentralPanel::default().show(ui, |ui| super::canvas::show(self, ui));
        super::panels::windows(self, ui);
        self.label_dialog(ui);
        self.project_questions(ui);
        self.close_guard(ui);
        self.drain();
        self.tick_playback(ui);
        self.autosave(ui);
        let title = format!(
            "Footing - {}{}",
            self.doc.path.as_ref().map_or("untitled".to_string(), |p| p.display().to_string()),
            if self.doc.is_dirty() { " *" } else { "" }
        );
        // Only on change: a viewport command wakes the window again.
        if self.title != title {
            ui.send_viewport_cmd(egui::ViewportCommand::Title(title.clone()));
            self.title = title;
        }
    }
}

/// Commands that turn `now` into `target` sequence by sequence (for recovery as one undo step).
fn restore_all(now: &crate::model::Dataset, target: crate::model::Dataset) -> Vec<Command> {
    let mut out = Vec::new();
    for (i, t) in target.sequences.into_iter().enumerate() {
        let Some(cur) = now.sequences.get(i) else { continue };
        let mut persons: Vec<(PersonId, Option<Person>)> = cur.persons.iter().filter(|p| t.person(p.id).is_none()).map(|p| (p.id, None)).collect();
        persons.extend(t.persons.iter().map(|p| (p.id, Some(p.clone()))));
        out.push(Command::Restore { seq: i, persons, tags: Some(t.tags.clone()) });
        out.push(Command::SetSequenceMeta { seq: i, meta: t.meta.clone() });
    }
    out
}

impl eframe::App for App {
    fn ui(&mut self, ui: &mut egui::Ui, _frame: &mut eframe::Frame) {
        App::ui(self, ui);
    }

    fn on_exit(&mut self) {
        // Leave nothing behind: the autosave holds any unsaved work for the next start.
        let _ = self.doc.autosave();
    }
}


//! The app: the document, where the annotator is, the panels, the jobs running and their
//! results. Each UI frame polls the jobs, reads the keys, brings the cached views up to date,
//! lets the panels draw and push commands, and drains those commands (`command.rs`) — the only
//! place state changes.

use std::collections::BTreeMap;
use std::path::PathBuf;

use crate::formats::LabelChoice;
use crate::jobs::Waker;

use super::command::UiCommand;
use super::derived::Derived;
use super::document::Document;
use super::frame_view::FrameView;
use super::label_dialog::LabelDialog;
use super::nav::Nav;
use super::panels::{PanelCtx, Panels};
use super::project_dialogs::ProjectQuestion;
use super::state::{Jobs, Results};

/// Seconds between autosaves.
pub const AUTOSAVE_SECS: f64 = 30.0;

pub struct App {
    pub doc: Document,
    pub nav: Nav,
    pub status: String,
    pub panels: Panels,
    pub frames: FrameView,
    pub jobs: Jobs,
    pub results: Results,
    pub(super) derived: Derived,
    /// A question about the project file (held by another writer, changed on disk).
    pub question: Option<ProjectQuestion>,
    pub recover_offer: Option<PathBuf>,
    /// Asking what a CVAT file's labels become.
    pub label_dialog: Option<LabelDialog>,
    /// Set by SIGTERM/SIGINT (gui/ending.rs): end as closing the window does.
    pub(super) end: super::ending::EndFlag,
    /// The end was asked for and is under way.
    pub(super) ending: bool,
    /// The last identity fix, for `.` (the same fix again).
    pub(super) last_fix: Option<crate::edit::actions::Fix>,
    /// The last choice per label name, offered again for the next file.
    pub label_memory: BTreeMap<String, LabelChoice>,
    pub recent: Vec<PathBuf>,
    pub(super) commands: Vec<UiCommand>,
    /// The egui context, for background jobs to wake the UI.
    pub(super) ctx: Option<egui::Context>,
    pub(super) close: super::dialogs::CloseGuard,
    title: String,
    last_autosave: f64,
    play_clock: f64,
    /// Build intra-frame proxies of videos in the background (the window does; tests opt in).
    pub(super) proxies: bool,
}

impl App {
    pub fn new(doc: Document) -> Self {
        let mut app = Self {
            doc,
            nav: Nav::default(),
            status: String::new(),
            panels: Panels::default(),
            frames: FrameView::default(),
            jobs: Jobs::default(),
            results: Results::default(),
            derived: Derived::default(),
            question: None,
            recover_offer: None,
            label_dialog: None,
            last_fix: None,
            end: Default::default(),
            ending: false,
            label_memory: BTreeMap::new(),
            recent: Vec::new(),
            commands: Vec::new(),
            ctx: None,
            close: Default::default(),
            title: String::new(),
            last_autosave: 0.0,
            play_clock: 0.0,
            proxies: false,
        };
        app.after_open();
        app
    }

    /// Open a path the way `footing open PATH` does; errors land in the status line.
    pub fn open_path(path: &std::path::Path) -> Result<Self, String> {
        super::open::open(path).map(Self::new)
    }

    fn after_open(&mut self) {
        self.load_media();
        self.recover_offer = self.doc.path.as_deref().and_then(crate::project::recoverable);
        if self.doc.read_only.is_some() {
            self.question = Some(ProjectQuestion::Held);
        }
        if let Some(note) = self.doc.lock_note() {
            self.status = note;
        }
        if let Some(p) = &self.doc.path {
            self.recent.retain(|r| r != p);
            self.recent.insert(0, p.clone());
            self.recent.truncate(8);
        }
    }

    pub fn load_media(&mut self) {
        let Some(seq) = self.doc.sequence(self.nav.seq) else {
            self.frames = FrameView::default();
            return;
        };
        let (frames, note) = FrameView::load(self.doc.media_path(seq), seq.frame_count, self.proxies, self.waker());
        self.frames = frames;
        if let Some(n) = note {
            self.status = n;
        }
    }

    pub fn sequence_len(&self) -> u32 {
        self.doc.sequence(self.nav.seq).map_or(0, |s| s.frame_count)
    }

    /// The flag that ends the app as closing the window does (the signal watcher sets it).
    pub fn end_flag(&self) -> super::ending::EndFlag {
        self.end.clone()
    }

    pub fn push(&mut self, c: UiCommand) {
        self.commands.push(c);
    }

    /// For background jobs: wake the UI when they have news.
    pub(super) fn waker(&self) -> Option<Waker> {
        let ctx = self.ctx.clone()?;
        Some(std::sync::Arc::new(move || ctx.request_repaint()))
    }

    pub(super) fn request_repaint(&self) {
        if let Some(ctx) = &self.ctx {
            ctx.request_repaint();
        }
    }

    /// Show videos through their intra-frame proxy, building it in the background when missing.
    pub fn enable_proxies(&mut self) {
        self.proxies = true;
        self.load_media();
    }

    /// Expand every side-panel section and open the shortcut help (the UI benchmark's worst case).
    pub fn open_all_panels(&mut self) {
        self.panels.all_open = true;
        self.panels.help.open = true;
    }

    /// Whether the shown texture is the current frame (false while decoding).
    pub fn texture_is_current(&self) -> bool {
        self.frames.is_current((self.nav.seq, self.nav.frame))
    }

    fn tick_playback(&mut self, ui: &egui::Ui) {
        let now = ui.input(|i| i.time);
        if self.nav.playing == 0 {
            self.play_clock = now;
            return;
        }
        let fps = self.doc.sequence(self.nav.seq).map_or(25.0, |s| s.fps.max(1.0));
        let n = self.sequence_len();
        // Advance only once the current frame is on screen: playback waits for the decoder
        // rather than the UI waiting for it.
        if now - self.play_clock >= 1.0 / fps && (self.texture_is_current() || self.frames.media.is_none()) {
            self.play_clock = now;
            let next = i64::from(self.nav.frame) + i64::from(self.nav.playing);
            if next < 0 || next >= i64::from(n) {
                self.nav.playing = 0;
            } else {
                self.nav.frame = next as u32;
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
            // The UI thread copies the dataset; serialising and writing (seconds on an hours-long
            // project) run on a thread of their own, one autosave at a time.
            if self.jobs.autosave.is_none()
                && let Some(snapshot) = self.doc.autosave_snapshot()
            {
                self.jobs.autosave = crate::jobs::Job::spawn("autosave", 1, self.waker(), move |_| snapshot.write()).ok();
            }
        }
        self.poll_autosave();
    }

    /// Wait for an autosave being written, and land it (before one written here and now: two
    /// writers must not race to the same file).
    pub(super) fn finish_autosave(&mut self) {
        if let Some(job) = self.jobs.autosave.take() {
            let written = job.wait().unwrap_or_else(|panic| super::document::Written::Failed(format!("the autosave stopped: {panic}")));
            let _ = self.doc.autosave_done(written);
        }
    }

    /// Land a finished autosave: the revision it holds, and a word in the status line when it
    /// went to the cache or failed.
    pub(super) fn poll_autosave(&mut self) {
        let Some(done) = self.jobs.autosave.as_ref().and_then(crate::jobs::Job::poll) else { return };
        self.jobs.autosave = None;
        let written = done.unwrap_or_else(|panic| super::document::Written::Failed(format!("the autosave stopped: {panic}")));
        match self.doc.autosave_done(written) {
            Err(e) => self.status = format!("autosave failed: {e}; your edits are only in memory: save them elsewhere (File, Save As)"),
            Ok(_) if self.doc.autosave_problem.is_some() => self.status = self.doc.autosave_problem.clone().unwrap_or_default(),
            Ok(_) => {}
        }
    }

    /// The whole UI for one frame.
    pub fn ui(&mut self, ui: &mut egui::Ui) {
        if self.ctx.is_none() {
            self.ctx = Some(ui.ctx().clone());
        }
        if super::ending::requested(&self.end) && !self.ending {
            self.ending = true;
            self.push(UiCommand::EndSession);
        }
        self.poll_jobs();
        if let Some(note) = self.frames.poll_proxy() {
            self.status = note;
        }
        let keys = super::keymap::commands(ui, &self.nav, self.sequence_len());
        self.commands.extend(keys);
        self.dropped_files(ui);
        let history = &self.doc.history;
        self.derived.refresh(&self.doc.dataset, self.nav.seq, |i| history.sequence_revision(i), history.revision());
        let seq = self.doc.sequence(self.nav.seq).filter(|_| self.nav.preview_anonymized);
        let cover = seq.map(|s| super::frame_view::Cover::preview(s, self.nav.frame, self.doc.history.revision()));
        if let Some(e) = self.frames.update(ui.ctx(), (self.nav.seq, self.nav.frame), self.nav.playing, cover.as_ref()) {
            self.status = e;
        }
        let mut cx = PanelCtx {
            doc: &self.doc,
            nav: &self.nav,
            derived: &self.derived,
            results: &self.results,
            jobs: &self.jobs,
            frames: &self.frames,
            status: &self.status,
            recent: &self.recent,
            cmds: &mut self.commands,
        };
        self.panels.show(ui, &mut cx);
        let dialogs = super::dialogs::DialogCtx { doc: &self.doc, recover_offer: self.recover_offer.as_deref(), question: self.question.as_ref() };
        super::dialogs::show(ui, &dialogs, &mut self.close, self.label_dialog.as_mut(), &mut self.commands);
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

    fn dropped_files(&mut self, ui: &egui::Ui) {
        let dropped: Vec<PathBuf> = ui.input(|i| i.raw.dropped_files.iter().map(|f| f.path().to_path_buf()).collect());
        if let Some(p) = dropped.into_iter().next() {
            self.push(UiCommand::Open(p));
        }
    }
}

impl eframe::App for App {
    fn ui(&mut self, ui: &mut egui::Ui, _frame: &mut eframe::Frame) {
        App::ui(self, ui);
    }

    fn on_exit(&mut self) {
        // Leave nothing behind: the autosave holds any unsaved work for the next start.
        self.finish_autosave();
        let _ = self.doc.autosave();
    }
}

//! The panels: each a struct that owns its own UI state (text being typed, a chosen option) and
//! draws through a [`PanelCtx`] — the document, where the annotator is, what is running and
//! what was computed, all read-only — and asks for changes by pushing [`UiCommand`]s. No panel
//! sees the `App` (the manner of rerun's `ViewerContext` and the egui demo's windows).

mod anonymize;
mod compare;
mod dataset;
mod grid;
mod help;
mod menu;
mod persons;
mod prefill;
mod preview;
mod sequence;
mod status;
mod tags;

use std::path::PathBuf;

use super::canvas::Canvas;
use super::command::UiCommand;
use super::derived::Derived;
use super::document::Document;
use super::frame_view::FrameView;
use super::nav::Nav;
use super::state::{Jobs, Results};
use super::timeline::Timeline;
use crate::model::Sequence;

pub use anonymize::AnonymizePanel;
pub use help::Help;
pub use prefill::PrefillPanel;
pub use preview::PreviewPanel;

/// What a panel may see and do.
pub struct PanelCtx<'a> {
    pub doc: &'a Document,
    pub nav: &'a Nav,
    pub derived: &'a Derived,
    pub results: &'a Results,
    pub jobs: &'a Jobs,
    pub frames: &'a FrameView,
    pub status: &'a str,
    pub recent: &'a [PathBuf],
    pub(super) cmds: &'a mut Vec<UiCommand>,
}

impl<'a> PanelCtx<'a> {
    pub fn push(&mut self, c: UiCommand) {
        self.cmds.push(c);
    }

    /// The sequence on screen.
    pub fn seq(&self) -> Option<&'a Sequence> {
        self.doc.sequence(self.nav.seq)
    }
}

/// A list of `n` one-line rows in a scroll area of its own (at most `max_rows` tall) that lays
/// out only the rows in view: a list of a thousand ID switches costs what ten do.
pub fn rows(ui: &mut egui::Ui, id: &str, n: usize, max_rows: usize, mut row: impl FnMut(&mut egui::Ui, usize)) {
    let h = ui.spacing().interact_size.y;
    let height = (h + ui.spacing().item_spacing.y) * n.min(max_rows) as f32;
    egui::ScrollArea::vertical().id_salt(id).max_height(height).auto_shrink([false, true]).show_rows(ui, h, n, |ui, range| {
        for i in range {
            row(ui, i);
        }
    });
}

/// Every panel of the window, in the order they are laid out.
#[derive(Default)]
pub struct Panels {
    pub menu: menu::MenuBar,
    pub status: status::StatusBar,
    pub timeline: Timeline,
    pub persons: persons::PersonsPanel,
    pub tags: tags::TagsPanel,
    pub prefill: PrefillPanel,
    pub preview: PreviewPanel,
    pub grid: grid::GridPanel,
    pub sequence: sequence::SequencePanel,
    pub dataset: dataset::DatasetPanel,
    pub canvas: Canvas,
    pub help: Help,
    pub anonymize: AnonymizePanel,
    pub compare: compare::ComparePanel,
    /// Every side-panel section starts expanded (the UI benchmark's worst case).
    pub all_open: bool,
}

impl Panels {
    pub fn show(&mut self, ui: &mut egui::Ui, cx: &mut PanelCtx) {
        self.menu.show(ui, cx);
        self.status.show(ui, cx, self.canvas.zoom(cx), self.canvas.cursor_image_pos);
        self.timeline.show(ui, cx);
        let all = self.all_open;
        egui::Panel::right("side").resizable(true).default_size(330.0).show(ui, |ui| {
            egui::ScrollArea::vertical().show(ui, |ui| {
                let section = |name: &str, open: bool| egui::CollapsingHeader::new(name).default_open(open || all);
                section("Persons", true).show(ui, |ui| self.persons.show(ui, cx));
                section("Tags", true).show(ui, |ui| self.tags.show(ui, cx));
                section("Pre-fill", true).show(ui, |ui| self.prefill.show(ui, cx));
                section("Tracker preview", true).show(ui, |ui| self.preview.show(ui, cx));
                section("Experiment grid", false).show(ui, |ui| self.grid.show(ui, cx));
                section("Sequence", false).show(ui, |ui| self.sequence.show(ui, cx));
                section("Dataset", false).show(ui, |ui| self.dataset.show(ui, cx));
            });
        });
        egui::CentralPanel::default().show(ui, |ui| self.canvas.show(ui, cx));
        self.help.show(ui.ctx());
        if self.anonymize.open {
            self.anonymize.show(ui.ctx(), cx);
        }
        if self.compare.open {
            self.compare.show(ui.ctx(), cx);
        }
    }
}

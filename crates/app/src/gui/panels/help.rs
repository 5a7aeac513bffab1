//! The `?` window: every key, from the one list in `keymap`.

use egui::RichText;

use crate::gui::keymap::BINDINGS;

#[derive(Default)]
pub struct Help {
    pub open: bool,
}

impl Help {
    pub fn toggle(&mut self) {
        self.open = !self.open;
    }

    pub fn show(&mut self, ctx: &egui::Context) {
        egui::Window::new("Shortcuts").open(&mut self.open).resizable(false).show(ctx, |ui| {
            egui::Grid::new("keys").num_columns(2).striped(true).show(ui, |ui| {
                for b in BINDINGS {
                    ui.label(RichText::new(b.keys).monospace());
                    ui.label(b.what);
                    ui.end_row();
                }
            });
        });
    }
}

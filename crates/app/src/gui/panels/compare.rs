//! The "Compare" window: B's identity disagreements with the document as a review queue —
//! previous / next, a click seeks to the frame, "Accept B's" takes B's boxes for the span (one
//! undo step), "Keep A's" takes the item off the queue.

use egui::RichText;

use crate::gui::command::UiCommand;
use crate::gui::compare_view::Loaded;

use super::PanelCtx;

#[derive(Default)]
pub struct ComparePanel {
    pub open: bool,
    /// The item under review.
    cursor: usize,
}

impl ComparePanel {
    pub fn show(&mut self, ctx: &egui::Context, cx: &mut PanelCtx) {
        let Some(loaded) = cx.results.compare.as_ref() else { return };
        let mut open = self.open;
        egui::Window::new("Compare").open(&mut open).default_width(420.0).default_pos([420.0, 80.0]).show(ctx, |ui| self.contents(ui, cx, loaded));
        if !open {
            cx.push(UiCommand::CloseCompare);
        }
    }

    fn contents(&mut self, ui: &mut egui::Ui, cx: &mut PanelCtx, loaded: &Loaded) {
        ui.label(format!("B: {} (dashed boxes)", loaded.path.display()));
        if loaded.revision != cx.doc.history.revision() && ui.button("Compare again").on_hover_text("The project changed since").clicked() {
            cx.push(UiCommand::Recompare);
        }
        for s in &loaded.result.sequences {
            for t in &s.targets {
                ui.label(
                    RichText::new(format!(
                        "{} {}: HOTA {:.1}  IDF1 {:.1}  MOTA {:.1}  IoU {:.3}  only A {}  only B {}",
                        s.name,
                        t.target,
                        100.0 * t.hota,
                        100.0 * t.idf1,
                        100.0 * t.mota,
                        t.iou.mean,
                        t.only_a.iter().map(|o| o.boxes).sum::<u64>(),
                        t.only_b.iter().map(|o| o.boxes).sum::<u64>()
                    ))
                    .small(),
                );
            }
        }
        let items = loaded.items(&cx.doc.dataset);
        ui.separator();
        if items.is_empty() {
            ui.label("No identity disagreement left to review.");
            return;
        }
        self.cursor = self.cursor.min(items.len() - 1);
        let go = |cx: &mut PanelCtx, i: usize| {
            let it = &items[i];
            if it.seq != cx.nav.seq {
                cx.push(UiCommand::SwitchSequence(it.seq));
            }
            cx.push(UiCommand::Seek(it.d.frame.saturating_sub(1)));
        };
        ui.horizontal(|ui| {
            if ui.button("< Previous").clicked() {
                self.cursor = (self.cursor + items.len() - 1) % items.len();
                go(cx, self.cursor);
            }
            ui.label(format!("{} of {} disagreements", self.cursor + 1, items.len()));
            if ui.button("Next >").clicked() {
                self.cursor = (self.cursor + 1) % items.len();
                go(cx, self.cursor);
            }
        });
        let it = &items[self.cursor];
        let name = cx.doc.dataset.sequences.get(it.seq).map_or("", |s| s.name.as_str()).to_string();
        ui.horizontal(|ui| {
            let hint = "Give these persons B's boxes from this frame to the end of the span (one undo step)";
            if ui.button("Accept B's").on_hover_text(hint).clicked() {
                cx.push(UiCommand::AcceptB { seq: it.seq, target: it.target, frame: it.d.frame, a_persons: it.d.a_persons.clone() });
            }
            if ui.button("Keep A's").on_hover_text("A is right here: take it off the queue").clicked() {
                cx.push(UiCommand::KeepA(Loaded::key(&name, it.d)));
            }
        });
        super::rows(ui, "compare_items", items.len(), 10, |ui, i| {
            let d = items[i].d;
            let who: Vec<String> = d.a_persons.iter().zip(&d.b_before).zip(&d.b_after).map(|((p, x), y)| format!("P{p}: B{x}->B{y}")).collect();
            let last = d.until.iter().max().copied().unwrap_or(d.frame);
            let text = format!("{} frame {}-{last} {} {}", items[i].target, d.frame, d.kind, who.join(", "));
            if ui.selectable_label(i == self.cursor, text).clicked() {
                self.cursor = i;
                go(cx, i);
            }
        });
    }
}

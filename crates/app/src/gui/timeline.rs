//! The timeline: one lane per person and target (present runs, keyframes, occlusion), a lane of
//! tags, tracker-preview ID switches and QA findings. Click seeks, drag selects a frame range,
//! the wheel zooms and shift+wheel scrolls. Only the visible frame window is drawn, so a
//! 45,000-frame sequence stays fluid.

use egui::{Align2, Color32, FontId, PointerButton, Rect, Sense, Stroke, StrokeKind, pos2, vec2};

use super::command::UiCommand;
use super::palette;
use super::panels::PanelCtx;
use crate::model::Tag;

const LANE: f32 = 16.0;
const LABEL_W: f32 = 78.0;
const HEADER: f32 = 18.0;

/// The timeline's own state: the visible frame window and where it was last drawn.
pub struct Timeline {
    /// Visible window: (first frame, frames shown); 0 frames = the whole sequence.
    pub view: (f64, f64),
    /// The rectangle of the last frame, for hit tests (and tests).
    pub rect: Rect,
}

impl Default for Timeline {
    fn default() -> Self {
        Self { view: (0.0, 0.0), rect: Rect::NOTHING }
    }
}

impl Timeline {
    /// Show the whole sequence again (a new sequence is on screen).
    pub fn reset(&mut self) {
        self.view = (0.0, 0.0);
    }

    pub fn show(&mut self, ui: &mut egui::Ui, cx: &mut PanelCtx) {
        let lanes = cx.seq().map_or(0, |s| s.persons.iter().map(|p| p.tracks().count()).sum::<usize>());
        let tag_row_count = tag_rows(&lane_tags(cx)).into_iter().max().map_or(1, |m| m + 1);
        let height = HEADER + LANE * (lanes as f32 + 1.0 + tag_row_count as f32 * 0.8) + 8.0;
        egui::Panel::bottom("timeline").resizable(true).default_size(height.min(320.0)).show(ui, |ui| {
            egui::ScrollArea::vertical().auto_shrink([false, false]).show(ui, |ui| self.draw(ui, cx, lanes, tag_row_count));
        });
    }

    fn draw(&mut self, ui: &mut egui::Ui, cx: &mut PanelCtx, lanes: usize, tag_row_count: usize) {
        draw(self, ui, cx, lanes, tag_row_count);
    }
}

fn draw(tl: &mut Timeline, ui: &mut egui::Ui, cx: &mut PanelCtx, lanes: usize, tag_row_count: usize) {
    let n = cx.seq().map_or(0, |s| s.frame_count).max(1);
    let width = ui.available_width();
    let height = HEADER + LANE * (lanes as f32 + 1.0 + tag_row_count as f32 * 0.8);
    let (response, painter) = ui.allocate_painter(vec2(width, height), Sense::click_and_drag());
    response.widget_info(|| egui::WidgetInfo::labeled(egui::Role::Canvas, true, "Timeline"));
    let rect = response.rect;
    tl.rect = rect;
    let track_rect = Rect::from_min_max(pos2(rect.left() + LABEL_W, rect.top()), rect.max);
    painter.rect_filled(rect, 0.0, Color32::from_gray(30));

    // Visible window: (first frame, frames shown).
    let (mut first, mut span) = tl.view;
    if span <= 0.0 {
        span = f64::from(n);
    }
    if let Some(hover) = response.hover_pos() {
        let (scroll, shift, zoom) = ui.input(|i| (i.smooth_scroll_delta, i.modifiers.shift, i.zoom_delta()));
        let at = first + span * f64::from((hover.x - track_rect.left()) / track_rect.width());
        let factor = if zoom != 1.0 {
            1.0 / f64::from(zoom)
        } else if scroll.y != 0.0 && !shift {
            (1.0 - f64::from(scroll.y) * 0.002).clamp(0.5, 2.0)
        } else {
            1.0
        };
        if factor != 1.0 {
            let new_span = (span * factor).clamp(20.0, f64::from(n));
            first = at - (at - first) * new_span / span;
            span = new_span;
        }
        let dx = if shift { scroll.y + scroll.x } else { scroll.x };
        if dx != 0.0 {
            first -= f64::from(dx) / f64::from(track_rect.width()) * span;
        }
    }
    if response.dragged_by(PointerButton::Middle) {
        first -= f64::from(response.drag_delta().x) / f64::from(track_rect.width()) * span;
    }
    first = first.clamp(0.0, (f64::from(n) - span).max(0.0));
    tl.view = (first, span);
    let x_of = |f: f64| track_rect.left() + ((f - first) / span) as f32 * track_rect.width();
    let frame_at = |x: f32| (first + f64::from((x - track_rect.left()) / track_rect.width()) * span).floor().clamp(0.0, f64::from(n - 1)) as u32;
    let (f0, f1) = (first.floor().max(0.0) as u32, ((first + span).ceil() as u32).min(n));

    // Ruler.
    let step = nice_step(span / f64::from(track_rect.width() / 70.0));
    let mut tick = (f64::from(f0) / step).ceil() * step;
    while tick < f64::from(f1) {
        let x = x_of(tick);
        painter.line_segment([pos2(x, rect.top()), pos2(x, rect.top() + 5.0)], Stroke::new(1.0, Color32::GRAY));
        painter.text(pos2(x + 2.0, rect.top()), Align2::LEFT_TOP, format!("{}", tick as u32), FontId::monospace(10.0), Color32::GRAY);
        tick += step;
    }

    let findings = cx.derived.qa();
    let Some(seq) = cx.seq() else { return };
    let mut y = rect.top() + HEADER;
    // Tags, packed into as many rows as overlaps need; open suggestions drawn as outlines.
    let tags = lane_tags(cx);
    let rows = tag_rows(&tags);
    let row_h = LANE * 0.8;
    painter.text(pos2(rect.left() + 4.0, y + row_h / 2.0), Align2::LEFT_CENTER, "tags", FontId::proportional(11.0), Color32::LIGHT_GRAY);
    for ((tag, suggested), row) in tags.iter().zip(&rows) {
        if tag.last_frame < f0 || tag.first_frame >= f1 {
            continue;
        }
        let top = y + *row as f32 * row_h;
        let r = Rect::from_min_max(pos2(x_of(f64::from(tag.first_frame)), top + 1.0), pos2(x_of(f64::from(tag.last_frame) + 1.0), top + row_h - 1.0));
        let colour = palette::tag(&tag.category);
        if *suggested {
            painter.rect_stroke(r, 2.0, Stroke::new(1.0, colour), StrokeKind::Inside);
        } else {
            painter.rect_filled(r, 2.0, colour.gamma_multiply(0.8));
        }
        if r.width() > 40.0 {
            let who: Vec<String> = tag.persons.iter().map(|p| format!("P{p}")).collect();
            let text = format!("{}{} {}", if *suggested { "? " } else { "" }, tag.category.name(), who.join(","));
            let ink = if *suggested { colour } else { Color32::BLACK };
            painter.with_clip_rect(r).text(r.left_center() + vec2(3.0, 0.0), Align2::LEFT_CENTER, text, FontId::proportional(10.0), ink);
        }
    }
    y += row_h * (rows.iter().max().map_or(1, |m| m + 1) as f32);
    // QA lane.
    painter.text(pos2(rect.left() + 4.0, y + LANE / 2.0), Align2::LEFT_CENTER, "QA", FontId::proportional(11.0), Color32::LIGHT_GRAY);
    for f in findings.iter().filter(|f| f.last_frame >= f0 && f.first_frame < f1) {
        let r = Rect::from_min_max(
            pos2(x_of(f64::from(f.first_frame)), y + 5.0),
            pos2(x_of(f64::from(f.last_frame) + 1.0).max(x_of(f64::from(f.first_frame)) + 2.0), y + LANE - 5.0),
        );
        painter.rect_filled(r, 0.0, Color32::from_rgb(255, 150, 0));
    }
    y += LANE;
    // One lane per person and target.
    for p in &seq.persons {
        for (target, track) in p.tracks() {
            let color = palette::person(p.id);
            let selected = cx.nav.selection == Some((p.id, target));
            if selected {
                painter.rect_filled(Rect::from_min_size(pos2(rect.left(), y), vec2(rect.width(), LANE)), 0.0, Color32::from_gray(50));
            }
            painter.text(pos2(rect.left() + 4.0, y + LANE / 2.0), Align2::LEFT_CENTER, format!("P{} {}", p.id, target), FontId::proportional(11.0), color);
            // Runs are cached per edit; only the visible ones are drawn.
            for &(a, b) in cx.derived.runs(p.id, target).iter().filter(|(a, b)| *b >= f0 && *a < f1) {
                let r = Rect::from_min_max(pos2(x_of(f64::from(a)), y + 4.0), pos2(x_of(f64::from(b) + 1.0), y + LANE - 4.0));
                painter.rect_filled(r, 1.0, color.gamma_multiply(0.45));
            }
            // Keyframe marks, one per 3-px cell (the cell's most telling mark: outside, then
            // occluded, then plain); neighbouring cells that look alike merge into one band, so a
            // track with a keyframe on every frame is a few shapes, not one per pixel.
            let start = track.search(f0).unwrap_or_else(|i| i);
            let visible = || track.keyframes[start..].iter().take_while(|k| k.frame < f1);
            let mut done: Vec<Mark> = Vec::new();
            let (mut band, mut cell): (Option<Mark>, Option<Mark>) = (None, None);
            // Filled frames are no marks of their own: the confidence strip shows them.
            for k in visible().filter(|k| !k.source.is_filled()) {
                let x = x_of(f64::from(k.frame) + 0.5);
                let colour = if k.outside {
                    Color32::from_gray(140)
                } else if k.occluded {
                    Color32::from_gray(200)
                } else {
                    color
                };
                // Detector keyframes still to check: a short, dim mark.
                let det = matches!(k.source, crate::model::Source::Detector { .. });
                let mark = Mark {
                    x0: x,
                    x1: x,
                    colour: if det { colour.gamma_multiply(0.7) } else { colour },
                    det,
                    rank: if k.outside { 2 } else { u8::from(k.occluded) },
                    cell: ((x - track_rect.left()) / 3.0).floor() as i64,
                };
                match cell.as_mut() {
                    Some(c) if c.cell == mark.cell => {
                        c.x1 = x;
                        if mark.rank > c.rank {
                            (c.colour, c.det, c.rank) = (mark.colour, mark.det, mark.rank);
                        }
                    }
                    _ => {
                        if let Some(c) = cell.replace(mark) {
                            band = merge(band, c, &mut done);
                        }
                    }
                }
            }
            if let Some(c) = cell {
                band = merge(band, c, &mut done);
            }
            done.extend(band);
            // One mesh of plain rectangles: thousands of marks without path tessellation.
            let mut mesh = egui::Mesh::default();
            for m in &done {
                let (top, w) = if m.det { (y + LANE / 2.0, 1.0) } else { (y + 2.0, 1.5) };
                mesh.add_colored_rect(Rect::from_min_max(pos2(m.x0 - w / 2.0, top), pos2(m.x1 + w / 2.0, y + LANE - 2.0)), m.colour);
            }
            painter.add(egui::Shape::mesh(mesh));
            // The fill's confidence, a strip along the lane's foot: the worst frame of each
            // 3-px cell, so the frame where the next keyframe pays most never hides.
            let cell_of = |f: u32| ((x_of(f64::from(f)) - track_rect.left()) / 3.0).floor() as i64;
            let mut strip = egui::Mesh::default();
            for c in confidence_strip(visible(), cell_of) {
                let r = Rect::from_min_max(
                    pos2(x_of(f64::from(c.first)), y + LANE - 4.0),
                    pos2(x_of(f64::from(c.last) + 1.0).max(x_of(f64::from(c.first)) + 1.0), y + LANE - 1.0),
                );
                strip.add_colored_rect(r, palette::confidence(c.confidence));
            }
            painter.add(egui::Shape::mesh(strip));
            // ID switches of the tracker preview on this person's lane.
            if let Some(out) = cx.results.preview.as_ref().filter(|o| o.target == target) {
                for e in out.events().iter().filter(|e| e.person == i64::from(p.id)) {
                    let f = e.frame - 1;
                    if (f0..f1).contains(&f) {
                        let x = x_of(f64::from(f) + 0.5);
                        let tri = vec![pos2(x, y + LANE - 1.0), pos2(x - 5.0, y + 1.0), pos2(x + 5.0, y + 1.0)];
                        let c = if e.takeover { Color32::from_rgb(255, 40, 40) } else { Color32::from_rgb(255, 200, 0) };
                        painter.add(egui::Shape::convex_polygon(tri, c, Stroke::new(1.0, Color32::BLACK)));
                    }
                }
            }
            y += LANE;
        }
    }

    // Selected range and playhead.
    if let Some((a, b)) = cx.nav.range {
        let r = Rect::from_min_max(pos2(x_of(f64::from(a)), rect.top()), pos2(x_of(f64::from(b) + 1.0), rect.bottom()));
        painter.rect_filled(r, 0.0, Color32::from_rgba_unmultiplied(120, 160, 255, 40));
        painter.rect_stroke(r, 0.0, Stroke::new(1.0, Color32::from_rgb(120, 160, 255)), StrokeKind::Inside);
    }
    let x = x_of(f64::from(cx.nav.frame) + 0.5);
    painter.line_segment([pos2(x, rect.top()), pos2(x, rect.bottom())], Stroke::new(1.5, Color32::WHITE));

    // Click seeks, drag selects a range.
    if response.clicked_by(PointerButton::Primary)
        && let Some(p) = response.interact_pointer_pos().filter(|p| p.x >= track_rect.left())
    {
        cx.push(UiCommand::SetRange(None));
        cx.push(UiCommand::Seek(frame_at(p.x)));
    }
    if response.dragged_by(PointerButton::Primary)
        && let (Some(start), Some(cur)) = (ui.input(|i| i.pointer.press_origin()), response.interact_pointer_pos())
    {
        let (a, b) = (frame_at(start.x), frame_at(cur.x));
        cx.push(UiCommand::SetRange(Some((a.min(b), a.max(b)))));
        cx.push(UiCommand::Seek(frame_at(cur.x)));
    }
}

/// A stretch of filled frames on the confidence strip.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StripCell {
    pub first: u32,
    pub last: u32,
    /// The lowest confidence of its frames.
    pub confidence: f64,
}

/// The confidence strip of a lane: consecutive filled frames that share a drawing cell
/// (`cell_of`) become one stretch holding their lowest confidence; neighbouring stretches of
/// one colour step (tenths) merge, so a filled 45,000-frame track is a few rectangles.
pub fn confidence_strip<'a>(keyframes: impl Iterator<Item = &'a crate::model::Keyframe>, cell_of: impl Fn(u32) -> i64) -> Vec<StripCell> {
    let step = |c: f64| (c * 10.0).floor();
    let mut out: Vec<StripCell> = Vec::new();
    let mut cell = i64::MIN;
    for k in keyframes {
        let crate::model::Source::Filled { confidence } = k.source else { continue };
        let this = cell_of(k.frame);
        match out.last_mut() {
            Some(last) if last.last + 1 == k.frame && (this == cell || step(last.confidence) == step(confidence)) => {
                last.last = k.frame;
                last.confidence = last.confidence.min(confidence);
            }
            _ => out.push(StripCell { first: k.frame, last: k.frame, confidence }),
        }
        cell = this;
    }
    out
}

/// A keyframe mark on a lane: one 3-px cell, or a band of cells that look alike.
struct Mark {
    x0: f32,
    x1: f32,
    colour: Color32,
    det: bool,
    rank: u8,
    cell: i64,
}

/// Grow `band` by the finished `cell` when it is the next cell and looks alike; else the band
/// is done and the cell starts a new one.
fn merge(band: Option<Mark>, cell: Mark, done: &mut Vec<Mark>) -> Option<Mark> {
    match band {
        Some(mut b) if b.cell + 1 == cell.cell && b.colour == cell.colour && b.det == cell.det => {
            (b.x1, b.cell) = (cell.x1, cell.cell);
            Some(b)
        }
        Some(b) => {
            done.push(b);
            Some(cell)
        }
        None => Some(cell),
    }
}

/// The tags of the timeline's lane: the sequence's, then the suggestions while their list is open
/// (`true`: suggested).
fn lane_tags<'a>(cx: &PanelCtx<'a>) -> Vec<(&'a Tag, bool)> {
    let Some(seq) = cx.doc.sequence(cx.nav.seq) else { return Vec::new() };
    let suggested = cx.derived.suggestions(cx.nav.seq).into_iter().flatten();
    seq.tags.iter().map(|t| (t, false)).chain(suggested.map(|t| (t, true))).collect()
}

/// A row for each tag such that tags in one row never overlap (greedy, by start frame).
fn tag_rows(tags: &[(&Tag, bool)]) -> Vec<usize> {
    let mut order: Vec<usize> = (0..tags.len()).collect();
    order.sort_by_key(|&i| tags[i].0.first_frame);
    let mut row_end: Vec<u32> = Vec::new();
    let mut rows = vec![0; tags.len()];
    for i in order {
        let t = tags[i].0;
        let row = row_end.iter().position(|&end| end < t.first_frame).unwrap_or_else(|| {
            row_end.push(0);
            row_end.len() - 1
        });
        row_end[row] = t.last_frame;
        rows[i] = row;
    }
    rows
}

/// 1, 2, 5, 10, 20, 50… frames between ruler ticks.
fn nice_step(raw: f64) -> f64 {
    let mut step = 1.0;
    loop {
        for m in [1.0, 2.0, 5.0] {
            if step * m >= raw {
                return step * m;
            }
        }
        step *= 10.0;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::{BBox, Keyframe, Source};

    fn filled(frame: u32, confidence: f64) -> Keyframe {
        Keyframe { source: Source::Filled { confidence }, ..Keyframe::new(frame, BBox::new(0.0, 0.0, 10.0, 10.0)) }
    }

    #[test]
    fn the_strip_keeps_the_worst_frame_of_a_cell_and_merges_alike_neighbours() {
        let mut kfs = vec![Keyframe::new(0, BBox::new(0.0, 0.0, 10.0, 10.0))];
        kfs.extend((1..10).map(|f| filled(f, if f == 5 { 0.1 } else { 0.93 })));
        kfs.push(Keyframe::new(10, BBox::new(0.0, 0.0, 10.0, 10.0)));
        kfs.extend((11..14).map(|f| filled(f, 0.95)));
        // Zoomed in (a cell per frame): the weak frame stands alone, alike neighbours merge, and
        // nothing merges across the anchor at 10.
        let cells = confidence_strip(kfs.iter(), i64::from);
        assert_eq!(
            cells,
            vec![
                StripCell { first: 1, last: 4, confidence: 0.93 },
                StripCell { first: 5, last: 5, confidence: 0.1 },
                StripCell { first: 6, last: 9, confidence: 0.93 },
                StripCell { first: 11, last: 13, confidence: 0.95 },
            ]
        );
        // Zoomed out (ten frames a cell): the cell shows its worst frame.
        let cells = confidence_strip(kfs.iter(), |f| i64::from(f / 10));
        assert_eq!(cells[0], StripCell { first: 1, last: 9, confidence: 0.1 });
        assert!(confidence_strip(kfs.iter().filter(|k| !k.source.is_filled()), i64::from).is_empty());
    }
}

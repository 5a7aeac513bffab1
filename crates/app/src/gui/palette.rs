//! Stable colours per person: the same id always gets the same colour.

use egui::Color32;

const PALETTE: [Color32; 10] = [
    Color32::from_rgb(230, 25, 75),
    Color32::from_rgb(60, 180, 75),
    Color32::from_rgb(255, 225, 25),
    Color32::from_rgb(0, 130, 200),
    Color32::from_rgb(245, 130, 48),
    Color32::from_rgb(145, 30, 180),
    Color32::from_rgb(70, 240, 240),
    Color32::from_rgb(240, 50, 230),
    Color32::from_rgb(210, 245, 60),
    Color32::from_rgb(250, 190, 212),
];

pub fn person(id: u32) -> Color32 {
    PALETTE[(id as usize).wrapping_sub(1) % PALETTE.len()]
}

pub fn tag(category: &crate::model::TagCategory) -> Color32 {
    use crate::model::TagCategory::*;
    match category {
        ProlongedOcclusion => Color32::from_rgb(120, 120, 255),
        InOutScreen => Color32::from_rgb(80, 200, 120),
        NonlinearMotion => Color32::from_rgb(230, 160, 40),
        UTurn => Color32::from_rgb(200, 90, 200),
        IdTakeover => Color32::from_rgb(235, 60, 60),
        Fragmentation => Color32::from_rgb(160, 160, 160),
        Custom(_) => Color32::from_rgb(100, 180, 220),
    }
}

/// A fill's per-frame confidence: red (0, nothing supports the frame) through amber to green.
pub fn confidence(c: f64) -> Color32 {
    let c = c.clamp(0.0, 1.0) as f32;
    let (r, g) = if c < 0.5 { (1.0, 0.25 + 1.1 * c) } else { (1.0 - 1.4 * (c - 0.5), 0.8) };
    Color32::from_rgb((r * 255.0) as u8, (g * 255.0) as u8, 60)
}

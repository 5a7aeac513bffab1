//! The report's figures, drawn by `plotters` once per backend: SVG for papers and the HTML page,
//! PNG (fonts from egui's bundled Ubuntu Light, so no system font is needed) for slides and
//! READMEs. Every figure is a bar chart with stacked series: horizontal with one bar per
//! configuration, or vertical with one bar per histogram bin.

use plotters::coord::Shift;
use plotters::prelude::*;

/// One series: its legend name, colour and one value per bar.
#[derive(Clone, Debug, PartialEq)]
pub struct Series {
    pub name: String,
    pub color: (u8, u8, u8),
    pub values: Vec<f64>,
}

#[derive(Clone, Debug, PartialEq)]
pub struct Bars {
    /// File stem (`failures` → `failures.svg`, `failures.png`).
    pub name: &'static str,
    pub title: String,
    pub bars: Vec<String>,
    pub series: Vec<Series>,
    pub value_label: String,
    /// One bar per row (long labels such as configuration names) rather than per column.
    pub horizontal: bool,
}

pub struct Figure {
    pub name: &'static str,
    pub title: String,
    pub svg: String,
    pub png: Vec<u8>,
}

/// Distinct colours for series (colour-blind-safe Okabe–Ito, then greys).
pub const PALETTE: [(u8, u8, u8); 8] =
    [(0, 114, 178), (230, 159, 0), (0, 158, 115), (204, 121, 167), (213, 94, 0), (86, 180, 233), (240, 228, 66), (120, 120, 120)];

fn font() {
    static ONCE: std::sync::Once = std::sync::Once::new();
    ONCE.call_once(|| {
        // The bytes are a valid TTF that egui itself loads; a failure would only drop text.
        let _ = plotters::style::register_font("sans-serif", FontStyle::Normal, epaint_default_fonts::UBUNTU_LIGHT);
    });
}

impl Bars {
    fn size(&self) -> (u32, u32) {
        if self.horizontal { (900, 110 + 24 * self.bars.len().max(1) as u32) } else { (900, 420) }
    }

    fn max_total(&self) -> f64 {
        (0..self.bars.len()).map(|i| self.series.iter().map(|s| s.values.get(i).copied().unwrap_or(0.0)).sum::<f64>()).fold(0.0, f64::max)
    }

    /// Each series' segments `(bar, from, to)`, stacked on the series before it (empty ones left out).
    fn stacks(&self) -> Vec<Vec<(usize, f64, f64)>> {
        let mut top = vec![0.0; self.bars.len()];
        self.series
            .iter()
            .map(|s| {
                (0..self.bars.len())
                    .filter_map(|i| {
                        let v = s.values.get(i).copied().unwrap_or(0.0);
                        (v > 0.0).then(|| {
                            top[i] += v;
                            (i, top[i] - v, top[i])
                        })
                    })
                    .collect()
            })
            .collect()
    }

    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<(), String> {
        let err = |e: DrawingAreaErrorKind<DB::ErrorType>| e.to_string();
        root.fill(&WHITE).map_err(err)?;
        // Headroom for the legend, which sits at the end of the value axis.
        let top = (self.max_total() * if self.horizontal { 1.45 } else { 1.25 }).max(1.0);
        let n = self.bars.len().max(1);
        // Horizontal charts list the first bar at the top (plotters' y axis runs upwards).
        let slot = |i: usize| if self.horizontal { n - 1 - i } else { i };
        let label = |v: &SegmentValue<usize>| match v {
            SegmentValue::CenterOf(i) if *i < n => self.bars.get(slot(*i)).cloned().unwrap_or_default(),
            _ => String::new(),
        };
        // Counts: whole numbers on the value axis.
        let count = |v: &f64| if top <= 20.0 && v.fract() != 0.0 { String::new() } else { format!("{v:.0}") };
        let mut b = ChartBuilder::on(root);
        b.caption(&self.title, ("sans-serif", 20)).margin(12);
        if self.horizontal {
            let longest = self.bars.iter().map(|s| s.chars().count()).max().unwrap_or(4) as u32;
            let mut c = b.x_label_area_size(40).y_label_area_size(20 + 8 * longest).build_cartesian_2d(0f64..top, (0..n).into_segmented()).map_err(err)?;
            c.configure_mesh()
                .disable_y_mesh()
                .y_label_formatter(&label)
                .y_labels(n)
                .x_label_formatter(&count)
                .light_line_style(WHITE)
                .x_desc(&self.value_label)
                .label_style(("sans-serif", 13))
                .draw()
                .map_err(err)?;
            for (s, segments) in self.series.iter().zip(self.stacks()) {
                let color = RGBColor(s.color.0, s.color.1, s.color.2);
                let rects = segments.into_iter().map(|(i, lo, hi)| {
                    let mut r = Rectangle::new([(lo, SegmentValue::Exact(slot(i))), (hi, SegmentValue::Exact(slot(i) + 1))], color.filled());
                    r.set_margin(3, 3, 0, 0);
                    r
                });
                c.draw_series(rects).map_err(err)?.label(&s.name).legend(move |(x, y)| Rectangle::new([(x, y - 6), (x + 12, y + 6)], color.filled()));
            }
            legend(&mut c).map_err(err)?;
        } else {
            let mut c = b.x_label_area_size(40).y_label_area_size(60).build_cartesian_2d((0..n).into_segmented(), 0f64..top).map_err(err)?;
            c.configure_mesh()
                .disable_x_mesh()
                .x_label_formatter(&label)
                .x_labels(n)
                .y_label_formatter(&count)
                .light_line_style(WHITE)
                .y_desc(&self.value_label)
                .label_style(("sans-serif", 13))
                .draw()
                .map_err(err)?;
            for (s, segments) in self.series.iter().zip(self.stacks()) {
                let color = RGBColor(s.color.0, s.color.1, s.color.2);
                let rects = segments.into_iter().map(|(i, lo, hi)| {
                    let mut r = Rectangle::new([(SegmentValue::Exact(i), lo), (SegmentValue::Exact(i + 1), hi)], color.filled());
                    r.set_margin(0, 0, 6, 6);
                    r
                });
                c.draw_series(rects).map_err(err)?.label(&s.name).legend(move |(x, y)| Rectangle::new([(x, y - 6), (x + 12, y + 6)], color.filled()));
            }
            legend(&mut c).map_err(err)?;
        }
        root.present().map_err(err)
    }

    /// The figure as SVG and PNG.
    pub fn render(&self) -> Result<Figure, String> {
        font();
        let (w, h) = self.size();
        let mut svg = String::new();
        {
            let root = SVGBackend::with_string(&mut svg, (w, h)).into_drawing_area();
            self.draw(&root)?;
        }
        let mut rgb = vec![0u8; (w * h * 3) as usize];
        {
            let root = BitMapBackend::with_buffer(&mut rgb, (w, h)).into_drawing_area();
            self.draw(&root)?;
        }
        let img = image::RgbImage::from_raw(w, h, rgb).ok_or("the bitmap has the wrong size")?;
        let mut png = Vec::new();
        img.write_to(&mut std::io::Cursor::new(&mut png), image::ImageFormat::Png).map_err(|e| e.to_string())?;
        Ok(Figure { name: self.name, title: self.title.clone(), svg, png })
    }
}

/// The legend box, at the end of the value axis (the headroom in `draw` leaves it room).
fn legend<'a, DB: DrawingBackend + 'a, CT: plotters::coord::CoordTranslate>(
    c: &mut ChartContext<'a, DB, CT>,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    c.configure_series_labels()
        .position(SeriesLabelPosition::UpperRight)
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .label_font(("sans-serif", 13))
        .draw()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_chart_renders_to_svg_and_a_png_that_is_not_blank() {
        let bars = Bars {
            name: "t",
            title: "IDSW by failure".into(),
            bars: vec!["B-GT-BT-30".into(), "B-GT-BS-30".into()],
            series: vec![
                Series { name: "Occl".into(), color: PALETTE[0], values: vec![3.0, 1.0] },
                Series { name: "untagged".into(), color: PALETTE[7], values: vec![2.0, 0.0] },
            ],
            value_label: "ID switches".into(),
            horizontal: true,
        };
        let f = bars.render().unwrap();
        assert!(f.svg.starts_with("<svg") && f.svg.contains("B-GT-BT-30") && f.svg.contains("Occl"));
        let img = image::load_from_memory(&f.png).unwrap().to_rgb8();
        let blue = img.pixels().filter(|p| p.0 == [0, 114, 178]).count();
        assert!(blue > 1000, "the bars are drawn ({blue} px)");
        let dark = img.pixels().filter(|p| p.0.iter().all(|c| *c < 80)).count();
        assert!(dark > 200, "text and axes are drawn ({dark} px)");
        let vertical = Bars { horizontal: false, ..bars }.render().unwrap();
        assert!(vertical.svg.contains("untagged"));
    }
}

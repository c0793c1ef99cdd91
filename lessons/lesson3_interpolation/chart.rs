//! A small line chart drawn with the overlay toolkit: axes with ticks and tick labels, axis
//! labels, lines or dots per series, marked x positions and a legend that avoids the data.

use glam::Vec2;

use crate::figure::{format_number, BACKGROUND};
use crate::overlay::{Overlay, Style};
use crate::text;

/// How a series is drawn.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Mark {
    /// A polyline through the points.
    Line,
    /// A dot at every `n`-th point.
    Dots(usize),
}

/// One curve of a chart.
#[derive(Clone, Debug)]
pub struct Series {
    /// Its name in the legend.
    pub label: String,
    /// The data points (x, y).
    pub points: Vec<Vec2>,
    /// Colour and width.
    pub style: Style,
    /// Line or dots.
    pub mark: Mark,
}

/// A line chart of several series over a shared x axis.
#[derive(Clone, Debug)]
pub struct Chart {
    /// Output size in pixels.
    pub size: (u32, u32),
    /// Label under the x axis.
    pub x_label: String,
    /// Label above the y axis.
    pub y_label: String,
    /// The curves, drawn in order (later on top).
    pub series: Vec<Series>,
    /// Vertical marker lines at these x values, with a label each.
    pub x_marks: Vec<(f32, String)>,
}

const TEXT: [u8; 4] = [235, 235, 235, 255];
const AXIS: Style = Style::solid([200, 200, 200, 255], 1.0);
const GRID: Style = Style::solid([255, 255, 255, 28], 1.0);
const MARKER: Style = Style { rgba: [190, 190, 190, 200], width: 1.5, dashed: true };

/// A "nice" tick step (1, 2 or 5 × 10^k) giving about `count` ticks over `span`.
fn tick_step(span: f32, count: f32) -> f32 {
    let raw = (span / count).max(f32::MIN_POSITIVE);
    let magnitude = 10f32.powf(raw.log10().floor());
    let r = raw / magnitude;
    let nice = if r < 1.5 {
        1.0
    } else if r < 3.5 {
        2.0
    } else if r < 7.5 {
        5.0
    } else {
        10.0
    };
    nice * magnitude
}

/// The data range of all series, widened a little and never empty.
fn range(values: impl Iterator<Item = f32>, pad: f32) -> (f32, f32) {
    let (mut lo, mut hi) = values
        .filter(|v| v.is_finite())
        .fold((f32::INFINITY, f32::NEG_INFINITY), |(a, b), v| (a.min(v), b.max(v)));
    if !lo.is_finite() {
        return (0.0, 1.0);
    }
    if hi - lo < 1e-6 * (1.0 + lo.abs()) {
        lo -= 0.5;
        hi += 0.5;
    }
    let d = (hi - lo) * pad;
    (lo - d, hi + d)
}

impl Chart {
    /// Draws the chart.
    pub fn draw(&self) -> image::RgbaImage {
        let (w, h) = (self.size.0.max(200) as f32, self.size.1.max(150) as f32);
        let mut o = Overlay::blank(w as u32, h as u32, BACKGROUND, 1.0);
        o.text_size = 13.0;
        let all = || self.series.iter().flat_map(|s| s.points.iter());
        let (x0, x1) = range(all().map(|p| p.x), 0.0);
        let (y0, y1) = range(all().map(|p| p.y), 0.06);
        let th = text::measure("0", o.text_size).1;
        let y_ticks = ticks(y0, y1, 5.0);
        let tick_w = y_ticks
            .iter()
            .map(|&v| text::measure(&tick_label(v, tick_step(y1 - y0, 5.0)), o.text_size).0)
            .fold(0.0, f32::max);
        // The plot area in canvas pixels (y down): left, top, right, bottom.
        let (left, top, right, bottom) = (tick_w + 16.0, th + 16.0, w - 14.0, h - 2.0 * th - 16.0);
        // Data → overlay screen coordinates (y up, origin at the canvas' bottom-left).
        let to_screen = |p: Vec2| {
            Vec2::new(
                left + (p.x - x0) / (x1 - x0) * (right - left),
                h - bottom + (p.y - y0) / (y1 - y0) * (bottom - top),
            )
        };
        let y_step = tick_step(y1 - y0, 5.0);
        for &v in &y_ticks {
            let a = to_screen(Vec2::new(x0, v));
            o.segment(a, Vec2::new(right, a.y), GRID);
            o.segment(a, a - Vec2::new(4.0, 0.0), AXIS);
            let label = tick_label(v, y_step);
            let lw = text::measure(&label, o.text_size).0;
            let (cx, cy) = o.to_canvas(a);
            o.text_box(cx - lw - 8.0, cy - th / 2.0, &label, TEXT);
        }
        let x_step = tick_step(x1 - x0, 6.0);
        for v in ticks(x0, x1, 6.0) {
            let a = to_screen(Vec2::new(v, y0));
            o.segment(a, a - Vec2::new(0.0, 4.0), AXIS);
            let label = tick_label(v, x_step);
            let lw = text::measure(&label, o.text_size).0;
            let (cx, cy) = o.to_canvas(a);
            o.text_box(cx - lw / 2.0, cy + 6.0, &label, TEXT);
        }
        let (bl, tr) = (Vec2::new(left, h - bottom), Vec2::new(right, h - top));
        o.segment(bl, Vec2::new(tr.x, bl.y), AXIS);
        o.segment(bl, Vec2::new(bl.x, tr.y), AXIS);
        let xw = text::measure(&self.x_label, o.text_size).0;
        o.text_box((left + right - xw) / 2.0, h - th - 6.0, &self.x_label, TEXT);
        o.text_box(4.0, 4.0, &self.y_label, TEXT);
        // Each mark's label goes in the first row where it clears the labels already there: row 0
        // above the plot, further rows just inside it, so two close marks never overlap.
        let mut row_ends: Vec<f32> = Vec::new();
        for (x, label) in &self.x_marks {
            let a = to_screen(Vec2::new(*x, y0));
            o.segment(a, Vec2::new(a.x, tr.y), MARKER);
            let (cx, _) = o.to_canvas(a);
            let lw = text::measure(label, o.text_size).0;
            let lx = (cx - lw / 2.0).clamp(left, (right - lw).max(left));
            let row = row_ends.iter().position(|&end| lx >= end + 6.0).unwrap_or(row_ends.len());
            if row == row_ends.len() {
                row_ends.push(0.0);
            }
            row_ends[row] = lx + lw;
            o.text_box(lx, top - th - 6.0 + row as f32 * (th + 8.0), label, TEXT);
        }
        for s in &self.series {
            let pts: Vec<Vec2> = s.points.iter().map(|&p| to_screen(p)).collect();
            match s.mark {
                Mark::Line => o.polyline(&pts, s.style),
                Mark::Dots(n) => {
                    for p in pts.iter().step_by(n.max(1)) {
                        o.point(*p, s.style.width, s.style);
                    }
                }
            }
        }
        self.legend(&mut o, (left, top, right, bottom), &to_screen);
        o.into_image()
    }

    /// The legend in the corner of the plot area that covers the fewest data points.
    fn legend(&self, o: &mut Overlay, plot: (f32, f32, f32, f32), to_screen: &dyn Fn(Vec2) -> Vec2) {
        let (left, top, right, bottom) = plot;
        let line_h = text::measure("Ag", o.text_size).1 + 6.0;
        let text_w = self.series.iter().map(|s| text::measure(&s.label, o.text_size).0).fold(0.0, f32::max);
        let (bw, bh) = (text_w + 40.0, line_h * self.series.len() as f32 + 6.0);
        let corners = [
            (left + 8.0, top + 8.0),
            (right - bw - 8.0, top + 8.0),
            (left + 8.0, bottom - bh - 8.0),
            (right - bw - 8.0, bottom - bh - 8.0),
        ];
        let covered = |&(cx, cy): &(f32, f32)| {
            let inside = |p: Vec2| {
                let (px, py) = o.to_canvas(p);
                px >= cx && px <= cx + bw && py >= cy && py <= cy + bh
            };
            self.series.iter().flat_map(|s| s.points.iter()).filter(|&&p| inside(to_screen(p))).count()
        };
        let &(cx, cy) = corners.iter().min_by_key(|c| covered(c)).expect("four corners");
        for (k, s) in self.series.iter().enumerate() {
            let y = cy + 3.0 + k as f32 * line_h;
            o.text_box(cx + 34.0, y, &s.label, TEXT);
            // The swatch sits on the text's middle line; canvas y is down, screen y up.
            let mid = o.size().1 as f32 - (y + line_h / 2.0 - 3.0);
            let (a, b) = (Vec2::new(cx + 4.0, mid), Vec2::new(cx + 28.0, mid));
            match s.mark {
                Mark::Line => o.segment(a, b, s.style),
                Mark::Dots(_) => {
                    for t in [0.15, 0.5, 0.85] {
                        o.point(a.lerp(b, t), s.style.width, s.style);
                    }
                }
            }
        }
    }
}

/// A tick value with as many decimals as its step needs ("0.2", "50", "0.005").
fn tick_label(v: f32, step: f32) -> String {
    if !(1e-4..1e5).contains(&step) {
        return format_number(v);
    }
    let decimals = (-step.log10().floor()).max(0.0) as usize;
    let v = if v.abs() < step * 1e-3 { 0.0 } else { v };
    format!("{v:.decimals$}")
}

/// Tick values: multiples of a nice step inside [lo, hi].
fn ticks(lo: f32, hi: f32, count: f32) -> Vec<f32> {
    let step = tick_step(hi - lo, count);
    let first = (lo / step).ceil() as i64;
    let last = (hi / step).floor() as i64;
    (first..=last).take(50).map(|k| k as f32 * step).collect()
}

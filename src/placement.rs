//! Where an overlay's labels go: every label box placed so far and every marker drawn (points,
//! rings, arrow heads, outlined pixel rectangles), and the search that puts a new label at the
//! first candidate place that overlaps no earlier label, covers none of the markers it names
//! and stays inside the image.
//!
//! A test sees the placements through [`recording`]: every overlay finished while it runs hands
//! its [`Sheet`] (its size, labels, markers and picture) to the recorder.

use std::cell::RefCell;
use std::panic::Location;

/// A rectangle in canvas pixels (y down): [x0, x1] × [y0, y1].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Area {
    /// Left edge.
    pub x0: f32,
    /// Top edge.
    pub y0: f32,
    /// Right edge.
    pub x1: f32,
    /// Bottom edge.
    pub y1: f32,
}

/// How far two areas may share an edge before they count as overlapping (anti-aliased
/// borders).
const TOUCH: f32 = 0.5;

impl Area {
    /// The area with top-left corner (x, y), `w` wide and `h` high.
    pub fn xywh(x: f32, y: f32, w: f32, h: f32) -> Area {
        Area { x0: x, y0: y, x1: x + w, y1: y + h }
    }

    /// The square of half-size `r` around (x, y).
    pub fn around(x: f32, y: f32, r: f32) -> Area {
        Area { x0: x - r, y0: y - r, x1: x + r, y1: y + r }
    }

    /// Width.
    pub fn width(&self) -> f32 {
        self.x1 - self.x0
    }

    /// Height.
    pub fn height(&self) -> f32 {
        self.y1 - self.y0
    }

    /// The area of the overlap of two areas (0 when they only touch).
    pub fn overlap(&self, o: &Area) -> f32 {
        let w = (self.x1.min(o.x1) - self.x0.max(o.x0) - TOUCH).max(0.0);
        let h = (self.y1.min(o.y1) - self.y0.max(o.y0) - TOUCH).max(0.0);
        w * h
    }

    /// Whether two areas overlap by more than a shared edge.
    pub fn overlaps(&self, o: &Area) -> bool {
        self.overlap(o) > 0.0
    }

    /// Whether (x, y) lies inside the area or within `slack` of it.
    pub fn contains(&self, x: f32, y: f32, slack: f32) -> bool {
        x >= self.x0 - slack && x <= self.x1 + slack && y >= self.y0 - slack && y <= self.y1 + slack
    }

    /// Whether the area lies inside a `w`×`h` canvas.
    pub fn inside(&self, w: f32, h: f32) -> bool {
        self.x0 >= -TOUCH && self.y0 >= -TOUCH && self.x1 <= w + TOUCH && self.y1 <= h + TOUCH
    }

    /// How much of the area lies outside a `w`×`h` canvas.
    fn outside(&self, w: f32, h: f32) -> f32 {
        let iw = (self.x1.min(w) - self.x0.max(0.0)).max(0.0);
        let ih = (self.y1.min(h) - self.y0.max(0.0)).max(0.0);
        let out = self.width() * self.height() - iw * ih;
        if self.inside(w, h) {
            0.0
        } else {
            out.max(0.0)
        }
    }

    /// The smallest area holding both.
    pub fn union(&self, o: &Area) -> Area {
        Area { x0: self.x0.min(o.x0), y0: self.y0.min(o.y0), x1: self.x1.max(o.x1), y1: self.y1.max(o.y1) }
    }

    /// The area moved by (dx, dy).
    pub fn shifted(&self, dx: f32, dy: f32) -> Area {
        Area { x0: self.x0 + dx, y0: self.y0 + dy, x1: self.x1 + dx, y1: self.y1 + dy }
    }

    /// The area moved (without resizing) to lie inside a `w`×`h` canvas where it fits.
    pub fn clamped(&self, w: f32, h: f32) -> Area {
        let dx = if self.x1 > w { w - self.x1 } else { 0.0 };
        let dy = if self.y1 > h { h - self.y1 } else { 0.0 };
        let moved = self.shifted(dx, dy);
        let dx = if moved.x0 < 0.0 { -moved.x0 } else { 0.0 };
        let dy = if moved.y0 < 0.0 { -moved.y0 } else { 0.0 };
        moved.shifted(dx, dy)
    }

    /// The point of the area nearest to (x, y).
    pub fn nearest(&self, x: f32, y: f32) -> (f32, f32) {
        (x.clamp(self.x0, self.x1), y.clamp(self.y0, self.y1))
    }
}

/// A label as placed: its text, its box (text and padding) and the markers it names.
#[derive(Clone, Debug, PartialEq)]
pub struct Placed {
    /// The text as drawn (shortened with "…" if it had to be).
    pub text: String,
    /// The box, in canvas pixels.
    pub area: Area,
    /// The markers it names: it must not cover them.
    pub names: Vec<Area>,
    /// The text size it was drawn at.
    pub size: f32,
    /// The line of code that asked for it.
    pub at: &'static Location<'static>,
}

/// What one finished overlay holds: its size, labels, markers and picture.
#[derive(Clone, Debug)]
pub struct Sheet {
    /// Canvas width and height.
    pub size: (u32, u32),
    /// The labels, in the order they were placed.
    pub labels: Vec<Placed>,
    /// Every marker drawn.
    pub markers: Vec<Area>,
    /// The line of code that made the overlay.
    pub made_at: &'static Location<'static>,
    /// The finished picture.
    pub image: image::RgbaImage,
}

impl Sheet {
    /// What is wrong with the placements, one line each: two labels that overlap, a label over
    /// a marker it names, a label that leaves the canvas.
    pub fn problems(&self) -> Vec<String> {
        let (w, h) = (self.size.0 as f32, self.size.1 as f32);
        let mut out = Vec::new();
        for (i, a) in self.labels.iter().enumerate() {
            if !a.area.inside(w, h) {
                out.push(format!("label {:?} at {:?} leaves the {w}×{h} canvas ({})", a.text, a.area, a.at));
            }
            for m in a.names.iter().filter(|m| a.area.overlaps(m)) {
                out.push(format!(
                    "label {:?} at {:?} covers the marker it names at {m:?} ({})",
                    a.text, a.area, a.at
                ));
            }
            for b in &self.labels[..i] {
                if a.area.overlaps(&b.area) {
                    out.push(format!(
                        "labels {:?} at {:?} ({}) and {:?} at {:?} ({}) overlap",
                        b.text, b.area, b.at, a.text, a.area, a.at
                    ));
                }
            }
        }
        out
    }
}

thread_local! {
    static RECORDER: RefCell<Option<Vec<Sheet>>> = const { RefCell::new(None) };
}

/// Runs `f` and returns what it returned with the sheets of every overlay finished meanwhile
/// on this thread, in order (a test's view of the placements; nothing is kept otherwise).
pub fn recording<R>(f: impl FnOnce() -> R) -> (R, Vec<Sheet>) {
    let outer = RECORDER.with(|r| r.borrow_mut().replace(Vec::new()));
    let result = f();
    let sheets = RECORDER.with(|r| std::mem::replace(&mut *r.borrow_mut(), outer)).unwrap_or_default();
    (result, sheets)
}

/// Whether a recorder is listening (so a finished overlay copies its picture only then).
pub(crate) fn is_recording() -> bool {
    RECORDER.with(|r| r.borrow().is_some())
}

/// Hands a finished sheet to the recorder, if one listens.
pub(crate) fn record(sheet: impl FnOnce() -> Sheet) {
    if is_recording() {
        let sheet = sheet();
        RECORDER.with(|r| {
            if let Some(list) = r.borrow_mut().as_mut() {
                list.push(sheet);
            }
        });
    }
}

/// The labels and markers of one overlay so far.
#[derive(Clone, Debug, Default)]
pub struct Layout {
    /// Labels placed, in order.
    pub labels: Vec<Placed>,
    /// Markers drawn, in order: what a label at them names.
    pub markers: Vec<Area>,
    /// The sides of outlined rectangles: a legend keeps off them, a label does not name them.
    pub outlines: Vec<Area>,
}

/// How bad a candidate place is: hard faults first (over an earlier label or a named marker,
/// or outside), then how many other markers it covers.
#[derive(Clone, Copy, Debug, PartialEq, PartialOrd)]
pub struct Cost {
    /// Area over earlier labels, named markers and outside the canvas.
    pub hard: f32,
    /// Other markers covered.
    pub soft: f32,
}

impl Layout {
    /// The markers that (x, y) lies on: what a label there names.
    pub fn markers_at(&self, x: f32, y: f32) -> Vec<Area> {
        self.markers.iter().filter(|m| m.contains(x, y, 1.5)).copied().collect()
    }

    /// The cost of a label box `area` naming `names` on a `w`×`h` canvas.
    pub fn cost(&self, area: &Area, names: &[Area], w: f32, h: f32) -> Cost {
        let labels: f32 = self.labels.iter().map(|l| area.overlap(&l.area)).sum();
        let named: f32 = names.iter().map(|m| area.overlap(m)).sum();
        let soft = self
            .markers
            .iter()
            .chain(&self.outlines)
            .filter(|m| !names.contains(m) && area.overlaps(m))
            .count();
        let soft = soft as f32;
        Cost { hard: labels + named + area.outside(w, h), soft }
    }

    /// The first candidate with no hard fault and (when `soft` counts) no other marker
    /// covered, else the first with no hard fault and the fewest markers covered, else
    /// (`fallback`) the least bad; `None` when none is free and `fallback` is false.
    pub fn choose(
        &self,
        candidates: &[Area],
        names: &[Area],
        (w, h): (f32, f32),
        soft: bool,
        fallback: bool,
    ) -> Option<usize> {
        let mut free: Option<(usize, f32)> = None;
        let mut least: Option<(usize, Cost)> = None;
        for (k, c) in candidates.iter().enumerate() {
            let cost = self.cost(c, names, w, h);
            if cost.hard == 0.0 {
                if cost.soft == 0.0 || !soft {
                    return Some(k);
                }
                if free.is_none_or(|f| cost.soft < f.1) {
                    free = Some((k, cost.soft));
                }
            }
            if least.is_none_or(|l| cost < l.1) {
                least = Some((k, cost));
            }
        }
        match (free, fallback) {
            (Some((k, _)), _) => Some(k),
            (None, true) => least.map(|(k, _)| k),
            (None, false) => None,
        }
    }
}

/// The eight compass places for a `bw`×`bh` box around `around` at distance `d`, in the order
/// tried: above right, below right, above left, below left, right, left, above, below.
pub fn compass(around: &Area, bw: f32, bh: f32, d: f32) -> [Area; 8] {
    let (cx, cy) = ((around.x0 + around.x1) / 2.0, (around.y0 + around.y1) / 2.0);
    let (left, right) = (around.x0 - d - bw, around.x1 + d);
    let (above, below) = (around.y0 - d - bh, around.y1 + d);
    [
        Area::xywh(right, above, bw, bh),
        Area::xywh(right, below, bw, bh),
        Area::xywh(left, above, bw, bh),
        Area::xywh(left, below, bw, bh),
        Area::xywh(right, cy - bh / 2.0, bw, bh),
        Area::xywh(left, cy - bh / 2.0, bw, bh),
        Area::xywh(cx - bw / 2.0, above, bw, bh),
        Area::xywh(cx - bw / 2.0, below, bw, bh),
    ]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn boxes_that_share_an_edge_do_not_overlap() {
        let a = Area::xywh(0.0, 0.0, 10.0, 10.0);
        assert!(!a.overlaps(&Area::xywh(10.0, 0.0, 5.0, 5.0)));
        assert!(a.overlaps(&Area::xywh(9.0, 9.0, 5.0, 5.0)));
        assert!((a.overlap(&Area::xywh(8.0, 8.0, 5.0, 5.0)) - 1.5 * 1.5).abs() < 1e-6);
    }

    #[test]
    fn a_box_sticking_out_is_moved_inside() {
        let a = Area::xywh(95.0, -3.0, 10.0, 10.0).clamped(100.0, 50.0);
        assert_eq!(a, Area::xywh(90.0, 0.0, 10.0, 10.0));
    }

    #[test]
    fn the_first_free_candidate_wins_and_a_taken_one_is_skipped() {
        let mut layout = Layout::default();
        let taken = Area::xywh(10.0, 10.0, 20.0, 10.0);
        layout.labels.push(Placed {
            text: "a".into(),
            area: taken,
            names: vec![],
            size: 14.0,
            at: Location::caller(),
        });
        let free = Area::xywh(40.0, 10.0, 20.0, 10.0);
        assert_eq!(layout.choose(&[taken, free], &[], (100.0, 100.0), true, true), Some(1));
        assert_eq!(layout.choose(&[taken], &[], (100.0, 100.0), true, false), None);
        assert_eq!(layout.choose(&[taken], &[], (100.0, 100.0), true, true), Some(0));
    }

    #[test]
    fn a_candidate_over_its_own_marker_is_refused() {
        let layout = Layout { markers: vec![Area::around(50.0, 50.0, 4.0)], ..Layout::default() };
        let names = layout.markers_at(50.0, 50.0);
        assert_eq!(names.len(), 1);
        let on = Area::xywh(45.0, 45.0, 20.0, 10.0);
        let off = Area::xywh(56.0, 30.0, 20.0, 10.0);
        assert_eq!(layout.choose(&[on, off], &names, (100.0, 100.0), true, true), Some(1));
    }
}

//! A small overlay toolkit over tiny-skia: points, segments, arrows, polygons, bounding boxes,
//! pixel grids, heat maps with a colour bar, side-by-side panels with captions, and labels.
//!
//! An [`Overlay`] draws on a *copy* of a frame, in the frame's screen coordinates (pixels, y
//! up), so a lesson writes `overlay.arrow(p, n, Style::NORMAL)` where `p` is where the
//! rasterizer put it. A region of the frame can be zoomed so each pixel is a large square.

use std::panic::Location;

use glam::Vec2;
use tiny_skia::{Color, FillRule, LineCap, Paint, PathBuilder, Pixmap, Rect, Stroke, StrokeDash, Transform};

use crate::framebuffer::Framebuffer;
use crate::placement::{self, compass, Area, Layout, Placed, Sheet};
use crate::raster::PixelRect;
use crate::text;

/// How a mark is drawn: its colour and line width (in output pixels).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Style {
    /// RGBA colour.
    pub rgba: [u8; 4],
    /// Line width in output pixels.
    pub width: f32,
    /// Dashed line.
    pub dashed: bool,
}

impl Style {
    /// Triangle edges.
    pub const EDGE: Style = Style::solid([255, 220, 60, 255], 2.0);
    /// A second triangle's edges.
    pub const EDGE_2: Style = Style::solid([80, 220, 255, 255], 2.0);
    /// Bounding boxes.
    pub const BBOX: Style = Style { rgba: [255, 120, 40, 255], width: 2.0, dashed: true };
    /// Pixel grid lines.
    pub const GRID: Style = Style::solid([255, 255, 255, 70], 1.0);
    /// Pixel centres.
    pub const CENTRE: Style = Style::solid([200, 200, 200, 255], 1.0);
    /// Normals (blue, as the z of a tangent frame).
    pub const NORMAL: Style = Style::solid([90, 140, 255, 255], 2.5);
    /// Light directions.
    pub const LIGHT: Style = Style::solid([255, 210, 60, 255], 2.5);
    /// View directions.
    pub const VIEW: Style = Style::solid([80, 230, 120, 255], 2.5);
    /// Half vectors.
    pub const HALF: Style = Style::solid([255, 90, 200, 255], 2.5);
    /// Red axis (x, tangent).
    pub const AXIS_X: Style = Style::solid([240, 70, 70, 255], 2.0);
    /// Green axis (y, bitangent).
    pub const AXIS_Y: Style = Style::solid([70, 220, 90, 255], 2.0);
    /// Blue axis (z, normal).
    pub const AXIS_Z: Style = Style::solid([80, 130, 255, 255], 2.0);
    /// Wireframes.
    pub const WIRE: Style = Style::solid([230, 230, 230, 160], 1.0);
    /// Highlights and marks that must stand out.
    pub const MARK: Style = Style::solid([255, 60, 60, 255], 2.0);

    /// A solid line style.
    pub const fn solid(rgba: [u8; 4], width: f32) -> Style {
        Style { rgba, width, dashed: false }
    }

    /// The same style with another width.
    pub const fn with_width(self, width: f32) -> Style {
        Style { width, ..self }
    }

    fn paint(&self) -> Paint<'static> {
        let mut paint = Paint::default();
        let [r, g, b, a] = self.rgba;
        paint.set_color_rgba8(r, g, b, a);
        paint.anti_alias = true;
        paint
    }

    fn stroke(&self) -> Stroke {
        let mut stroke = Stroke { width: self.width, line_cap: LineCap::Round, ..Default::default() };
        if self.dashed {
            stroke.dash = StrokeDash::new(vec![6.0, 4.0], 0.0);
        }
        stroke
    }
}

/// Where a label sits relative to its point.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Anchor {
    /// Up and to the right of the point (the default).
    AboveRight,
    /// Below and to the right.
    BelowRight,
    /// Up and to the left.
    AboveLeft,
    /// Centred on the point.
    Centre,
}

/// Drawing on a copy of a frame, in its screen coordinates.
pub struct Overlay {
    pixmap: Pixmap,
    /// The screen point at the canvas' bottom-left corner.
    origin: Vec2,
    /// The height of the shown region in screen pixels.
    region_height: f32,
    /// Output pixels per screen pixel.
    zoom: f32,
    /// Label text size in output pixels.
    pub text_size: f32,
    /// The labels placed and markers drawn so far.
    layout: Layout,
    /// The line of code that made the overlay (for a test's message).
    made_at: &'static Location<'static>,
    /// Lines with no free place on the canvas: written in a strip below it when it is finished.
    below: Vec<(String, [u8; 4], &'static Location<'static>)>,
}

/// Space between a label's text and the edge of its box.
const PAD: f32 = 3.0;
/// The smallest text size a label is shrunk to before it is shortened.
const MIN_TEXT: f32 = 9.0;
/// A leader line from a marker to a label placed away from it.
const LEADER: Style = Style::solid([255, 255, 255, 170], 1.0);

impl Overlay {
    /// An overlay on a whole image (rows top-down), `zoom` output pixels per image pixel.
    #[track_caller]
    pub fn from_image(img: &image::RgbImage, zoom: u32) -> Overlay {
        let rect = PixelRect { x0: 0, y0: 0, x1: img.width() - 1, y1: img.height() - 1 };
        Overlay::zoomed(img, rect, zoom)
    }

    /// An overlay on the whole colour buffer of `fb`.
    #[track_caller]
    pub fn from_framebuffer(fb: &Framebuffer, zoom: u32) -> Overlay {
        Overlay::from_image(&fb.to_image(), zoom)
    }

    /// An overlay on a region (screen pixels, y up) of an image, each pixel a `zoom`×`zoom`
    /// square.
    #[track_caller]
    pub fn zoomed(img: &image::RgbImage, region: PixelRect, zoom: u32) -> Overlay {
        let (w, h) = (region.x1 - region.x0 + 1, region.y1 - region.y0 + 1);
        let mut pixmap = Pixmap::new(w * zoom, h * zoom).expect("overlay size is non-zero");
        let height = img.height();
        let stride = (w * zoom) as usize;
        let data = pixmap.data_mut();
        for oy in 0..h * zoom {
            // Output row oy shows screen row y1 − oy/zoom, i.e. image row H − 1 − that.
            let row = height - 1 - (region.y1 - oy / zoom);
            for ox in 0..w * zoom {
                let p = img.get_pixel(region.x0 + ox / zoom, row).0;
                let i = (oy as usize * stride + ox as usize) * 4;
                data[i..i + 4].copy_from_slice(&[p[0], p[1], p[2], 255]);
            }
        }
        let origin = Vec2::new(region.x0 as f32, region.y0 as f32);
        Overlay {
            pixmap,
            origin,
            region_height: h as f32,
            zoom: zoom as f32,
            text_size: 14.0,
            layout: Layout::default(),
            made_at: Location::caller(),
            below: Vec::new(),
        }
    }

    /// A blank canvas of `width`×`height` output pixels showing screen [0, width/zoom] × [0, height/zoom].
    #[track_caller]
    pub fn blank(width: u32, height: u32, rgb: [u8; 3], zoom: f32) -> Overlay {
        let mut pixmap = Pixmap::new(width.max(1), height.max(1)).expect("size is non-zero");
        pixmap.fill(Color::from_rgba8(rgb[0], rgb[1], rgb[2], 255));
        Overlay {
            pixmap,
            origin: Vec2::ZERO,
            region_height: height as f32 / zoom,
            zoom,
            text_size: 14.0,
            layout: Layout::default(),
            made_at: Location::caller(),
            below: Vec::new(),
        }
    }

    /// Output size in pixels.
    pub fn size(&self) -> (u32, u32) {
        (self.pixmap.width(), self.pixmap.height())
    }

    /// Output pixels per screen pixel.
    pub fn zoom(&self) -> f32 {
        self.zoom
    }

    /// Maps a screen point (y up) to canvas pixels (y down).
    pub fn to_canvas(&self, p: Vec2) -> (f32, f32) {
        ((p.x - self.origin.x) * self.zoom, (self.origin.y + self.region_height - p.y) * self.zoom)
    }

    fn stroke_path(&mut self, pb: PathBuilder, style: Style) {
        if let Some(path) = pb.finish() {
            self.pixmap.stroke_path(&path, &style.paint(), &style.stroke(), Transform::identity(), None);
        }
    }

    /// A filled dot of `radius` output pixels at screen point `p`.
    pub fn point(&mut self, p: Vec2, radius: f32, style: Style) {
        let (x, y) = self.to_canvas(p);
        self.layout.markers.push(Area::around(x, y, radius));
        if let Some(path) = PathBuilder::from_circle(x, y, radius) {
            self.pixmap.fill_path(&path, &style.paint(), FillRule::Winding, Transform::identity(), None);
        }
    }

    /// A ring (unfilled circle) of `radius` output pixels at `p`.
    pub fn ring(&mut self, p: Vec2, radius: f32, style: Style) {
        let (x, y) = self.to_canvas(p);
        self.layout.markers.push(Area::around(x, y, radius + style.width / 2.0));
        if let Some(path) = PathBuilder::from_circle(x, y, radius) {
            self.pixmap.stroke_path(&path, &style.paint(), &style.stroke(), Transform::identity(), None);
        }
    }

    /// A line segment from `a` to `b`.
    pub fn segment(&mut self, a: Vec2, b: Vec2, style: Style) {
        let mut pb = PathBuilder::new();
        let (ax, ay) = self.to_canvas(a);
        let (bx, by) = self.to_canvas(b);
        pb.move_to(ax, ay);
        pb.line_to(bx, by);
        self.stroke_path(pb, style);
    }

    /// A polyline through `points`.
    pub fn polyline(&mut self, points: &[Vec2], style: Style) {
        let mut pb = PathBuilder::new();
        for (k, &p) in points.iter().enumerate() {
            let (x, y) = self.to_canvas(p);
            if k == 0 {
                pb.move_to(x, y)
            } else {
                pb.line_to(x, y)
            }
        }
        self.stroke_path(pb, style);
    }

    /// An arrow from `from` to `to` with a head of about 10 output pixels.
    pub fn arrow(&mut self, from: Vec2, to: Vec2, style: Style) {
        self.segment(from, to, style);
        let (ax, ay) = self.to_canvas(from);
        let (bx, by) = self.to_canvas(to);
        let d = Vec2::new(bx - ax, by - ay);
        if d.length() < 1e-3 {
            return;
        }
        let d = d.normalize();
        let side = Vec2::new(-d.y, d.x);
        let head = 4.0 * style.width + 4.0;
        let tip = Vec2::new(bx, by);
        let l = tip - d * head + side * head * 0.5;
        let r = tip - d * head - side * head * 0.5;
        let head_area = Area::around(tip.x, tip.y, 0.0).union(&Area::around(l.x, l.y, 0.0));
        self.layout.markers.push(head_area.union(&Area::around(r.x, r.y, 0.0)));
        let mut pb = PathBuilder::new();
        pb.move_to(tip.x, tip.y);
        pb.line_to(l.x, l.y);
        pb.line_to(r.x, r.y);
        pb.close();
        if let Some(path) = pb.finish() {
            self.pixmap.fill_path(&path, &style.paint(), FillRule::Winding, Transform::identity(), None);
        }
    }

    /// A closed polygon; `fill` fills it first with that RGBA colour.
    pub fn polygon(&mut self, points: &[Vec2], style: Style, fill: Option<[u8; 4]>) {
        let mut pb = PathBuilder::new();
        for (k, &p) in points.iter().enumerate() {
            let (x, y) = self.to_canvas(p);
            if k == 0 {
                pb.move_to(x, y)
            } else {
                pb.line_to(x, y)
            }
        }
        pb.close();
        let Some(path) = pb.finish() else { return };
        if let Some([r, g, b, a]) = fill {
            let mut paint = Paint::default();
            paint.set_color_rgba8(r, g, b, a);
            self.pixmap.fill_path(&path, &paint, FillRule::Winding, Transform::identity(), None);
        }
        self.pixmap.stroke_path(&path, &style.paint(), &style.stroke(), Transform::identity(), None);
    }

    /// The outline of a rectangle of whole pixels (e.g. a bounding box).
    pub fn pixel_rect(&mut self, r: PixelRect, style: Style) {
        let (x0, y0, x1, y1) = (r.x0 as f32, r.y0 as f32, r.x1 as f32 + 1.0, r.y1 as f32 + 1.0);
        let corners = [Vec2::new(x0, y0), Vec2::new(x1, y0), Vec2::new(x1, y1), Vec2::new(x0, y1)];
        // Each side is kept clear by legends; a label at it does not name the whole side.
        let half = style.width / 2.0 + 0.5;
        for k in 0..4 {
            let (ax, ay) = self.to_canvas(corners[k]);
            let (bx, by) = self.to_canvas(corners[(k + 1) % 4]);
            let side = Area::around(ax, ay, half).union(&Area::around(bx, by, half));
            self.layout.outlines.push(side);
        }
        self.polygon(&corners, style, None);
    }

    /// Fills the square of screen pixel (x, y) with an RGBA colour.
    pub fn fill_pixel(&mut self, x: u32, y: u32, rgba: [u8; 4]) {
        let (cx, cy) = self.to_canvas(Vec2::new(x as f32, y as f32 + 1.0));
        if let Some(rect) = Rect::from_xywh(cx, cy, self.zoom, self.zoom) {
            let mut paint = Paint::default();
            paint.set_color_rgba8(rgba[0], rgba[1], rgba[2], rgba[3]);
            self.pixmap.fill_rect(rect, &paint, Transform::identity(), None);
        }
    }

    /// Grid lines on every pixel boundary of the shown region (for zoomed views).
    pub fn pixel_grid(&mut self, style: Style) {
        let (w, h) = self.size();
        let mut pb = PathBuilder::new();
        let step = self.zoom;
        let mut x = 0.0;
        while x <= w as f32 {
            pb.move_to(x, 0.0);
            pb.line_to(x, h as f32);
            x += step;
        }
        let mut y = 0.0;
        while y <= h as f32 {
            pb.move_to(0.0, y);
            pb.line_to(w as f32, y);
            y += step;
        }
        self.stroke_path(pb, style);
    }

    /// A label near screen point `p`: text on a dark translucent box, offset by `anchor` so it
    /// does not sit on the point it names. It goes to the first place that overlaps no earlier
    /// label, covers none of the markers at `p` (and, unless centred, not `p` itself), stays
    /// inside the canvas and, where it can, covers no other marker: `anchor`'s place first, then
    /// the eight compass places around the markers at `p`, then the same further out with a
    /// leader line; then all of it with smaller text; else the least bad place.
    #[track_caller]
    pub fn label(&mut self, p: Vec2, text: &str, anchor: Anchor) {
        let at = Location::caller();
        let (x, y) = self.to_canvas(p);
        let mut names = self.layout.markers_at(x, y);
        if anchor != Anchor::Centre {
            names.push(Area::around(x, y, 2.0));
        }
        let around = names.iter().fold(Area::around(x, y, 0.0), |a, m| a.union(m));
        let canvas = self.canvas();
        let gap = 6.0;
        let mut tried = Vec::new();
        for size in self.sizes() {
            let text = self.fit(text, size);
            let (tw, th) = text::measure(&text, size);
            let (bw, bh) = (tw + 2.0 * PAD, th + 2.0 * PAD);
            let (lx, ly) = match anchor {
                Anchor::AboveRight => (x + gap, y - gap - th),
                Anchor::BelowRight => (x + gap, y + gap),
                Anchor::AboveLeft => (x - gap - tw, y - gap - th),
                Anchor::Centre => (x - tw / 2.0, y - th / 2.0),
            };
            // Text positions, clamped inside the canvas as a text box is.
            let mut spots = vec![self.clamp_text(lx, ly, tw, th)];
            // The requested side first, then the others in compass order.
            let first = match anchor {
                Anchor::AboveRight | Anchor::Centre => 0,
                Anchor::BelowRight => 1,
                Anchor::AboveLeft => 2,
            };
            for d in [gap - PAD, 16.0, 30.0, 50.0] {
                let places = compass(&around, bw, bh, d);
                let order = std::iter::once(first).chain((0..8).filter(|&i| i != first));
                for a in order.map(|i| places[i]) {
                    spots.push(self.clamp_text(a.x0 + PAD, a.y0 + PAD, tw, th));
                }
            }
            let areas: Vec<Area> =
                spots.iter().map(|&(sx, sy)| Area::xywh(sx - PAD, sy - PAD, bw, bh)).collect();
            if let Some(k) = self.layout.choose(&areas, &names, canvas, false, false) {
                return self.put_label(text, spots[k], size, names, around, k > 8, at);
            }
            tried.push((text, size, spots, areas));
        }
        // Nowhere free near the point: any free place on the canvas at the smallest size,
        // the nearest first, with a leader line.
        if let Some((text, size, _, _)) = tried.last().cloned() {
            let (tw, th) = text::measure(&text, size);
            let (bw, bh) = (tw + 2.0 * PAD, th + 2.0 * PAD);
            let (w, h) = canvas;
            let step = (w.min(h) / 40.0).max(3.0);
            let mut spots = Vec::new();
            let mut ty = PAD;
            while ty + th + PAD <= h {
                let mut tx = PAD;
                while tx + tw + PAD <= w {
                    spots.push((tx, ty));
                    tx += step;
                }
                ty += step;
            }
            let far = |&(sx, sy): &(f32, f32)| {
                let (nx, ny) = Area::xywh(sx - PAD, sy - PAD, bw, bh).nearest(x, y);
                (nx - x).powi(2) + (ny - y).powi(2)
            };
            spots.sort_by(|a, b| far(a).total_cmp(&far(b)));
            let areas: Vec<Area> =
                spots.iter().map(|&(sx, sy)| Area::xywh(sx - PAD, sy - PAD, bw, bh)).collect();
            if let Some(k) = self.layout.choose(&areas, &names, canvas, false, false) {
                return self.put_label(text, spots[k], size, names, around, true, at);
            }
        }
        // Nowhere free: the least bad place of all tried.
        let all: Vec<Area> = tried.iter().flat_map(|t| t.3.iter().copied()).collect();
        let mut k = self.layout.choose(&all, &names, canvas, false, true).unwrap_or(0);
        for (text, size, spots, _) in tried {
            if k < spots.len() {
                return self.put_label(text, spots[k], size, names, around, k > 8, at);
            }
            k -= spots.len();
        }
    }

    /// The canvas size as floats.
    fn canvas(&self) -> (f32, f32) {
        (self.pixmap.width() as f32, self.pixmap.height() as f32)
    }

    /// The text sizes a label tries: its own, then smaller down to [`MIN_TEXT`].
    fn sizes(&self) -> Vec<f32> {
        let mut sizes = vec![self.text_size];
        for f in [0.85, 0.72] {
            let s = (self.text_size * f).max(MIN_TEXT);
            if s < *sizes.last().unwrap_or(&0.0) {
                sizes.push(s);
            }
        }
        sizes
    }

    /// `text` shortened with "…" until its box fits the canvas' width at `size`.
    fn fit(&self, text: &str, size: f32) -> String {
        let room = self.canvas().0 - 2.0 * PAD;
        if text::measure(text, size).0 <= room {
            return text.to_string();
        }
        let mut chars: Vec<char> = text.chars().collect();
        while !chars.is_empty() {
            chars.pop();
            let t: String = chars.iter().collect::<String>() + "…";
            if text::measure(&t, size).0 <= room {
                return t;
            }
        }
        String::new()
    }

    /// The text position (x, y) moved inside the canvas with its padding, where it fits.
    fn clamp_text(&self, x: f32, y: f32, tw: f32, th: f32) -> (f32, f32) {
        let (w, h) = self.canvas();
        (x.clamp(PAD, (w - tw - PAD).max(PAD)), y.clamp(PAD, (h - th - PAD).max(PAD)))
    }

    /// Draws a label's box and text at text position `spot`, with a leader line from the
    /// markers it names when it is placed away from them, and remembers it.
    #[allow(clippy::too_many_arguments)]
    fn put_label(
        &mut self,
        text: String,
        spot: (f32, f32),
        size: f32,
        names: Vec<Area>,
        around: Area,
        leader: bool,
        at: &'static Location<'static>,
    ) {
        let (tw, th) = text::measure(&text, size);
        let area = Area::xywh(spot.0 - PAD, spot.1 - PAD, tw + 2.0 * PAD, th + 2.0 * PAD);
        if leader {
            let (cx, cy) = ((around.x0 + around.x1) / 2.0, (around.y0 + around.y1) / 2.0);
            let (lx, ly) = area.nearest(cx, cy);
            let (mx, my) = around.nearest(lx, ly);
            let mut pb = PathBuilder::new();
            pb.move_to(mx, my);
            pb.line_to(lx, ly);
            self.stroke_path(pb, LEADER);
        }
        self.draw_box(spot, &text, size, [255, 255, 255, 255]);
        self.layout.labels.push(Placed { text, area, names, size, at });
    }

    /// The dark box and the text at text position (x, y).
    fn draw_box(&mut self, (x, y): (f32, f32), text: &str, size: f32, rgba: [u8; 4]) {
        let (tw, th) = text::measure(text, size);
        if let Some(rect) = Rect::from_xywh(x - PAD, y - PAD, tw + 2.0 * PAD, th + 2.0 * PAD) {
            let mut paint = Paint::default();
            paint.set_color_rgba8(0, 0, 0, 170);
            self.pixmap.fill_rect(rect, &paint, Transform::identity(), None);
        }
        text::draw_text(&mut self.pixmap, x, y, text, size, rgba);
    }

    /// Text on a dark translucent box with its top-left corner at canvas pixel (x, y),
    /// moved inside the canvas if it would stick out. Where that box overlaps an earlier
    /// label it moves down or up by whole lines to the nearest free place, with smaller text if
    /// there is none; text wider than the canvas is shrunk, then shortened with "…". With no
    /// free place at all it goes in a strip added below the picture when it is finished.
    #[track_caller]
    pub fn text_box(&mut self, x: f32, y: f32, text: &str, rgba: [u8; 4]) {
        let at = Location::caller();
        let canvas = self.canvas();
        for size in self.sizes() {
            let text = self.fit(text, size);
            let (tw, th) = text::measure(&text, size);
            let (bw, bh) = (tw + 2.0 * PAD, th + 2.0 * PAD);
            let first = self.clamp_text(x, y, tw, th);
            let mut spots = vec![first];
            // Just clear of each earlier label it overlaps: below it, then above it.
            let asked = Area::xywh(first.0 - PAD, first.1 - PAD, bw, bh);
            let mut near: Vec<f32> = Vec::new();
            for l in self.layout.labels.iter().filter(|l| l.area.overlaps(&asked)) {
                near.push(l.area.y1 + PAD);
                near.push(l.area.y0 - bh + PAD);
            }
            near.sort_by(|a, b| (a - first.1).abs().total_cmp(&(b - first.1).abs()));
            spots.extend(near.into_iter().map(|ny| self.clamp_text(x, ny, tw, th)));
            for k in 1..=8 {
                let dy = k as f32 * (bh + 2.0);
                spots.push(self.clamp_text(x, y + dy, tw, th));
                spots.push(self.clamp_text(x, y - dy, tw, th));
            }
            let areas: Vec<Area> =
                spots.iter().map(|&(sx, sy)| Area::xywh(sx - PAD, sy - PAD, bw, bh)).collect();
            if let Some(k) = self.layout.choose(&areas, &[], canvas, false, false) {
                return self.put_box(text, spots[k], size, rgba, areas[k], at);
            }
        }
        // No free place on the canvas: the strip below it.
        self.below.push((text.to_string(), rgba, at));
    }

    fn put_box(
        &mut self,
        text: String,
        spot: (f32, f32),
        size: f32,
        rgba: [u8; 4],
        area: Area,
        at: &'static Location<'static>,
    ) {
        self.draw_box(spot, &text, size, rgba);
        self.layout.labels.push(Placed { text, area, names: Vec::new(), size, at });
    }

    /// Lines of text in a corner of the canvas (a legend): the top-left one, unless the
    /// block would overlap an earlier label or cover a marker there, then the first free one
    /// of top right, bottom left and bottom right; when none is free, a strip added below
    /// the picture.
    #[track_caller]
    pub fn legend(&mut self, lines: &[&str]) {
        let (w, h) = self.canvas();
        let size = self.text_size;
        let widths: Vec<f32> = lines.iter().map(|l| text::measure(l, size).0).collect();
        let step = |l: &str| text::measure(l, size).1 + 8.0;
        let block_w = widths.iter().fold(0.0f32, |a, &b| a.max(b)) + 2.0 * PAD;
        let block_h = lines.iter().map(|l| step(l)).sum::<f32>() - 2.0;
        let corners = [
            (6.0, 6.0),
            (w - 6.0 - block_w + PAD, 6.0),
            (6.0, h - 6.0 - block_h + PAD),
            (w - 6.0 - block_w + PAD, h - 6.0 - block_h + PAD),
        ];
        let areas: Vec<Area> =
            corners.iter().map(|&(x, y)| Area::xywh(x - PAD, y - PAD, block_w, block_h)).collect();
        let (x0, mut y) = match self.layout.choose(&areas, &[], (w, h), true, false) {
            Some(k) => corners[k],
            None => {
                // No corner holds the block: it goes below the picture, whole.
                let at = Location::caller();
                self.below.extend(lines.iter().map(|l| (l.to_string(), [255, 255, 255, 255], at)));
                return;
            }
        };
        for line in lines {
            self.text_box(x0, y, line, [255, 255, 255, 255]);
            y += step(line);
        }
    }

    /// The finished drawing.
    pub fn into_pixmap(mut self) -> Pixmap {
        self.write_below();
        self.record();
        self.pixmap
    }

    /// The finished drawing as an RGBA image.
    pub fn into_image(mut self) -> image::RgbaImage {
        self.write_below();
        self.record();
        pixmap_to_image(&self.pixmap)
    }

    /// Writes the lines that found no free place on the canvas in a strip below it, on the
    /// figure background, one per line (shrunk or shortened to the width if need be).
    fn write_below(&mut self) {
        if self.below.is_empty() {
            return;
        }
        let lines = std::mem::take(&mut self.below);
        let (w, h) = self.size();
        let size = self.text_size;
        let sized: Vec<(String, f32, [u8; 4], &'static Location<'static>)> = lines
            .iter()
            .map(|(t, rgba, at)| {
                let fits = |s: f32| text::measure(t, s).0 + 2.0 * PAD <= w as f32;
                let s =
                    [size, size * 0.85, size * 0.72].into_iter().map(|s| s.max(MIN_TEXT)).find(|&s| fits(s));
                let s = s.unwrap_or(MIN_TEXT.min(size));
                (self.fit(t, s), s, *rgba, *at)
            })
            .collect();
        let steps: Vec<f32> =
            sized.iter().map(|(t, s, _, _)| text::measure(t, *s).1 + 2.0 * PAD + 2.0).collect();
        let extra = (steps.iter().sum::<f32>() + 4.0).ceil() as u32;
        let mut taller = Pixmap::new(w, h + extra).expect("non-zero size");
        let [r, g, b] = crate::figure::BACKGROUND;
        taller.fill(Color::from_rgba8(r, g, b, 255));
        taller.draw_pixmap(
            0,
            0,
            self.pixmap.as_ref(),
            &tiny_skia::PixmapPaint::default(),
            Transform::identity(),
            None,
        );
        self.pixmap = taller;
        let mut y = h as f32 + 4.0;
        for ((text, size, rgba, at), step) in sized.into_iter().zip(steps) {
            let (tw, th) = text::measure(&text, size);
            let area = Area::xywh(0.0, y - PAD, tw + 2.0 * PAD, th + 2.0 * PAD);
            self.draw_box((PAD, y), &text, size, rgba);
            self.layout.labels.push(Placed { text, area, names: Vec::new(), size, at });
            y += step;
        }
    }

    /// The labels placed and the markers drawn so far.
    pub fn layout(&self) -> &Layout {
        &self.layout
    }

    /// Hands this overlay's sheet to [`placement::recording`], if a test listens.
    fn record(&self) {
        placement::record(|| Sheet {
            size: self.size(),
            labels: self.layout.labels.clone(),
            markers: self.layout.markers.clone(),
            made_at: self.made_at,
            image: pixmap_to_image(&self.pixmap),
        });
    }
}

/// Converts a pixmap (premultiplied) to a straight-alpha RGBA image.
pub fn pixmap_to_image(pixmap: &Pixmap) -> image::RgbaImage {
    let mut img = image::RgbaImage::new(pixmap.width(), pixmap.height());
    for (dst, src) in img.pixels_mut().zip(pixmap.pixels()) {
        let c = src.demultiply();
        *dst = image::Rgba([c.red(), c.green(), c.blue(), c.alpha()]);
    }
    img
}

/// Converts an RGBA image to a pixmap.
pub fn image_to_pixmap(img: &image::RgbaImage) -> Pixmap {
    let mut pixmap = Pixmap::new(img.width().max(1), img.height().max(1)).expect("non-zero size");
    for (dst, src) in pixmap.pixels_mut().iter_mut().zip(img.pixels()) {
        let [r, g, b, a] = src.0;
        *dst = tiny_skia::ColorU8::from_rgba(r, g, b, a).premultiply();
    }
    pixmap
}

//! A panel that draws 3-D spaces with one fixed oblique "observer" projection, and 2-D plots,
//! on an [`Overlay`] canvas: data coordinates in, labelled marks out.

use glam::{Vec2, Vec3};

use crate::figure::BACKGROUND;
use crate::overlay::{Anchor, Overlay, Style};

/// How far a unit of z moves a point on the page, down and to the left (a cabinet oblique
/// projection: x right, y up, z drawn at 45° with half its length).
pub const OBLIQUE: f32 = 0.353_553_4;

/// The fixed observer's projection of every 3-D panel: `(x − k·z, y − k·z)`, k = ½·cos 45°.
/// It is not the camera's projection; it only lets us look at a 3-D space from outside.
pub fn observe(p: Vec3) -> Vec2 {
    Vec2::new(p.x - OBLIQUE * p.z, p.y - OBLIQUE * p.z)
}

/// Camera frusta and the NDC cube.
pub const FRUSTUM: Style = Style::solid([255, 190, 70, 230], 1.5);
/// The NDC cube and the screen rectangle.
pub const FRAME: Style = Style::solid([235, 235, 235, 220], 1.5);
/// Image (row, column) axes, distinct from the screen's x and y.
pub const IMAGE_AXIS: Style = Style { rgba: [255, 160, 230, 255], width: 2.0, dashed: true };

/// A canvas with a uniform map from data coordinates (y up) onto it. Wireframes go first, as
/// thin lines drawn straight into the pixels ([`Plot::wire`], fast for thousands of edges);
/// the first overlay mark (axes, labels, frusta) turns the canvas into an [`Overlay`].
pub struct Plot {
    base: Option<image::RgbImage>,
    layer: Option<Overlay>,
    height: u32,
    min: Vec2,
    scale: Vec2,
    offset: Vec2,
}

impl Plot {
    /// A `width`×`height` canvas showing the data box `[lo, hi]` at one scale for x and y,
    /// centred, with `margin` pixels kept free on each side.
    pub fn new(width: u32, height: u32, lo: Vec2, hi: Vec2, margin: f32) -> Plot {
        Plot::with_margins(width, height, lo, hi, [margin; 4])
    }

    /// As [`Plot::new`] with margins `[left, right, bottom, top]`.
    pub fn with_margins(width: u32, height: u32, lo: Vec2, hi: Vec2, m: [f32; 4]) -> Plot {
        let base = Some(image::RgbImage::from_pixel(width.max(1), height.max(1), image::Rgb(BACKGROUND)));
        let span = (hi - lo).max(Vec2::splat(1e-6));
        let room = Vec2::new(width as f32 - m[0] - m[1], height as f32 - m[2] - m[3]).max(Vec2::ONE);
        let scale = Vec2::splat((room.x / span.x).min(room.y / span.y));
        let offset = Vec2::new(m[0], m[2]) + (room - span * scale) / 2.0;
        Plot { base, layer: None, height: height.max(1), min: lo, scale, offset }
    }

    /// As [`Plot::with_margins`], but x and y have their own scales so `[lo, hi]` fills the
    /// room (for graphs).
    pub fn stretched(width: u32, height: u32, lo: Vec2, hi: Vec2, m: [f32; 4]) -> Plot {
        let mut plot = Plot::with_margins(width, height, lo, hi, m);
        let span = (hi - lo).max(Vec2::splat(1e-6));
        let room = Vec2::new(width as f32 - m[0] - m[1], height as f32 - m[2] - m[3]).max(Vec2::ONE);
        plot.scale = room / span;
        plot.offset = Vec2::new(m[0], m[2]);
        plot
    }

    /// Canvas pixels per data unit along x.
    pub fn x_scale(&self) -> f32 {
        self.scale.x
    }

    /// Canvas pixels per data unit along y.
    pub fn y_scale(&self) -> f32 {
        self.scale.y
    }

    /// A data point on the canvas (screen coordinates of the overlay, y up).
    pub fn at(&self, p: Vec2) -> Vec2 {
        self.offset + (p - self.min) * self.scale
    }

    /// The overlay of the canvas; wires can no longer be added underneath after this.
    pub fn overlay(&mut self) -> &mut Overlay {
        if let Some(img) = self.base.take() {
            self.layer = Some(Overlay::from_image(&img, 1));
        }
        self.layer.as_mut().expect("the canvas is either a base image or an overlay")
    }

    /// A thin wireframe line between data points, drawn into the pixels under every overlay
    /// mark (or as an overlay segment once the overlay has started).
    pub fn wire(&mut self, a: Vec2, b: Vec2, style: Style) {
        let (a, b) = (self.at(a), self.at(b));
        let h = self.height as f32;
        match self.base.as_mut() {
            Some(img) => thin_line(img, Vec2::new(a.x, h - a.y), Vec2::new(b.x, h - b.y), style.rgba),
            None => self.overlay().segment(a, b, style),
        }
    }

    /// A 3-D wireframe line through the observer's projection.
    pub fn wire3(&mut self, a: Vec3, b: Vec3, style: Style) {
        self.wire(observe(a), observe(b), style);
    }

    /// A segment between data points.
    pub fn segment(&mut self, a: Vec2, b: Vec2, style: Style) {
        let (a, b) = (self.at(a), self.at(b));
        self.overlay().segment(a, b, style);
    }

    /// An arrow between data points.
    pub fn arrow(&mut self, a: Vec2, b: Vec2, style: Style) {
        let (a, b) = (self.at(a), self.at(b));
        self.overlay().arrow(a, b, style);
    }

    /// A polyline through data points.
    pub fn polyline(&mut self, points: &[Vec2], style: Style) {
        let pts: Vec<Vec2> = points.iter().map(|&p| self.at(p)).collect();
        self.overlay().polyline(&pts, style);
    }

    /// A closed polygon through data points, filled with `fill` when given.
    pub fn polygon(&mut self, points: &[Vec2], style: Style, fill: Option<[u8; 4]>) {
        let pts: Vec<Vec2> = points.iter().map(|&p| self.at(p)).collect();
        self.overlay().polygon(&pts, style, fill);
    }

    /// A dot at a data point.
    pub fn point(&mut self, p: Vec2, radius: f32, style: Style) {
        let p = self.at(p);
        self.overlay().point(p, radius, style);
    }

    /// A label at a data point.
    pub fn label(&mut self, p: Vec2, text: &str, anchor: Anchor) {
        let p = self.at(p);
        self.overlay().label(p, text, anchor);
    }

    /// Text in a colour near a data point, offset by (dx, dy) canvas pixels (dy down).
    pub fn colored(&mut self, p: Vec2, (dx, dy): (f32, f32), text: &str, rgba: [u8; 4]) {
        let q = self.at(p);
        let (x, y) = self.overlay().to_canvas(q);
        self.overlay().text_box(x + dx, y + dy, text, rgba);
    }

    /// Three axes of `length` from `origin` (x red, y green, z blue), labelled at their tips.
    pub fn axes3(&mut self, origin: Vec3, length: f32, names: [&str; 3]) {
        let styles = [Style::AXIS_X, Style::AXIS_Y, Style::AXIS_Z];
        for (k, dir) in [Vec3::X, Vec3::Y, Vec3::Z].into_iter().enumerate() {
            let tip = origin + dir * length;
            self.arrow(observe(origin), observe(tip), styles[k]);
            let offset = [(6.0, -8.0), (-4.0, -26.0), (-22.0, 2.0)][k];
            self.colored(observe(tip), offset, names[k], styles[k].rgba);
        }
    }

    /// The finished image.
    pub fn into_image(mut self) -> image::RgbaImage {
        self.overlay();
        self.layer.take().expect("overlay started above").into_image()
    }
}

/// A one-pixel anti-aliased line (Xiaolin Wu's) from `a` to `b` in canvas pixels (y down,
/// pixel centres at +0.5), blended over `img` with the colour's alpha. Much cheaper than a
/// stroked path when a wireframe has thousands of edges.
pub fn thin_line(img: &mut image::RgbImage, a: Vec2, b: Vec2, rgba: [u8; 4]) {
    if !(a.is_finite() && b.is_finite()) {
        return;
    }
    let (w, h) = (img.width() as i64, img.height() as i64);
    let (a, b) = (a - Vec2::splat(0.5), b - Vec2::splat(0.5));
    let steep = (b.y - a.y).abs() > (b.x - a.x).abs();
    // Walk along the major axis: (u, v) are (x, y), or (y, x) for steep lines.
    let (mut p, mut q) = if steep { (Vec2::new(a.y, a.x), Vec2::new(b.y, b.x)) } else { (a, b) };
    if p.x > q.x {
        std::mem::swap(&mut p, &mut q);
    }
    let gradient = if q.x - p.x > 1e-6 { (q.y - p.y) / (q.x - p.x) } else { 0.0 };
    let limit = if steep { h } else { w };
    let (u0, u1) = ((p.x.round() as i64).max(-1), (q.x.round() as i64).min(limit));
    let alpha = rgba[3] as f32 / 255.0;
    let mut blend = |u: i64, v: i64, c: f32| {
        let (x, y) = if steep { (v, u) } else { (u, v) };
        if x < 0 || y < 0 || x >= w || y >= h {
            return;
        }
        let k = c * alpha;
        let px = img.get_pixel_mut(x as u32, y as u32);
        for i in 0..3 {
            px.0[i] = (px.0[i] as f32 * (1.0 - k) + rgba[i] as f32 * k).round() as u8;
        }
    };
    for u in u0..=u1 {
        let v = p.y + gradient * (u as f32 - p.x);
        let (v0, frac) = (v.floor(), v - v.floor());
        blend(u, v0 as i64, 1.0 - frac);
        blend(u, v0 as i64 + 1, frac);
    }
}

/// The data box of observed 3-D points.
pub fn observed_bounds(points: impl Iterator<Item = Vec3>) -> (Vec2, Vec2) {
    points.map(observe).fold((Vec2::splat(f32::INFINITY), Vec2::splat(f32::NEG_INFINITY)), |(lo, hi), p| {
        (lo.min(p), hi.max(p))
    })
}

/// The style of a wireframe of `edges` edges: fainter when there are many, so that the shape
/// still reads.
pub fn wire_style(edges: usize) -> Style {
    let alpha = (40_000.0 / edges.max(1) as f32 * 12.0).clamp(60.0, 200.0) as u8;
    Style::solid([225, 225, 230, alpha], if edges > 2000 { 0.7 } else { 1.0 })
}

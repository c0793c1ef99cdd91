//! A small overlay toolkit over tiny-skia: points, segments, arrows, polygons, bounding boxes,
//! pixel grids, heat maps with a colour bar, side-by-side panels with captions, and labels.
//!
//! An [`Overlay`] draws on a *copy* of a frame, in the frame's screen coordinates (pixels, y
//! up), so a lesson writes `overlay.arrow(p, n, Style::NORMAL)` where `p` is where the
//! rasterizer put it. A region of the frame can be zoomed so each pixel is a large square.

use glam::Vec2;
use tiny_skia::{Color, FillRule, LineCap, Paint, PathBuilder, Pixmap, Rect, Stroke, StrokeDash, Transform};

use crate::framebuffer::Framebuffer;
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
}

impl Overlay {
    /// An overlay on a whole image (rows top-down), `zoom` output pixels per image pixel.
    pub fn from_image(img: &image::RgbImage, zoom: u32) -> Overlay {
        let rect = PixelRect { x0: 0, y0: 0, x1: img.width() - 1, y1: img.height() - 1 };
        Overlay::zoomed(img, rect, zoom)
    }

    /// An overlay on the whole colour buffer of `fb`.
    pub fn from_framebuffer(fb: &Framebuffer, zoom: u32) -> Overlay {
        Overlay::from_image(&fb.to_image(), zoom)
    }

    /// An overlay on a region (screen pixels, y up) of an image, each pixel a `zoom`×`zoom`
    /// square.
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
        Overlay { pixmap, origin, region_height: h as f32, zoom: zoom as f32, text_size: 14.0 }
    }

    /// A blank canvas of `width`×`height` output pixels showing screen [0, width/zoom] × [0, height/zoom].
    pub fn blank(width: u32, height: u32, rgb: [u8; 3], zoom: f32) -> Overlay {
        let mut pixmap = Pixmap::new(width.max(1), height.max(1)).expect("size is non-zero");
        pixmap.fill(Color::from_rgba8(rgb[0], rgb[1], rgb[2], 255));
        Overlay { pixmap, origin: Vec2::ZERO, region_height: height as f32 / zoom, zoom, text_size: 14.0 }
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
        if let Some(path) = PathBuilder::from_circle(x, y, radius) {
            self.pixmap.fill_path(&path, &style.paint(), FillRule::Winding, Transform::identity(), None);
        }
    }

    /// A ring (unfilled circle) of `radius` output pixels at `p`.
    pub fn ring(&mut self, p: Vec2, radius: f32, style: Style) {
        let (x, y) = self.to_canvas(p);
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
    /// does not sit on the point it names. Kept inside the canvas.
    pub fn label(&mut self, p: Vec2, text: &str, anchor: Anchor) {
        let (x, y) = self.to_canvas(p);
        let (tw, th) = text::measure(text, self.text_size);
        let gap = 6.0;
        let (lx, ly) = match anchor {
            Anchor::AboveRight => (x + gap, y - gap - th),
            Anchor::BelowRight => (x + gap, y + gap),
            Anchor::AboveLeft => (x - gap - tw, y - gap - th),
            Anchor::Centre => (x - tw / 2.0, y - th / 2.0),
        };
        self.text_box(lx, ly, text, [255, 255, 255, 255]);
    }

    /// Text on a dark translucent box with its top-left corner at canvas pixel (x, y),
    /// moved inside the canvas if it would stick out.
    pub fn text_box(&mut self, x: f32, y: f32, text: &str, rgba: [u8; 4]) {
        let (tw, th) = text::measure(text, self.text_size);
        let (w, h) = self.size();
        let pad = 3.0;
        let x = x.clamp(pad, (w as f32 - tw - pad).max(pad));
        let y = y.clamp(pad, (h as f32 - th - pad).max(pad));
        if let Some(rect) = Rect::from_xywh(x - pad, y - pad, tw + 2.0 * pad, th + 2.0 * pad) {
            let mut paint = Paint::default();
            paint.set_color_rgba8(0, 0, 0, 170);
            self.pixmap.fill_rect(rect, &paint, Transform::identity(), None);
        }
        text::draw_text(&mut self.pixmap, x, y, text, self.text_size, rgba);
    }

    /// Lines of text at the top-left corner of the canvas (a legend).
    pub fn legend(&mut self, lines: &[&str]) {
        let mut y = 6.0;
        for line in lines {
            self.text_box(6.0, y, line, [255, 255, 255, 255]);
            y += text::measure(line, self.text_size).1 + 8.0;
        }
    }

    /// The finished drawing.
    pub fn into_pixmap(self) -> Pixmap {
        self.pixmap
    }

    /// The finished drawing as an RGBA image.
    pub fn into_image(self) -> image::RgbaImage {
        pixmap_to_image(&self.pixmap)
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

//! Whole figures: heat maps with a colour bar, and side-by-side panels with captions.

use glam::Vec3;
use tiny_skia::{Color, Paint, Pixmap, PixmapPaint, Rect, Transform};

use crate::framebuffer::{buffer_to_image, to_rgb8};
use crate::overlay::{image_to_pixmap, pixmap_to_image};
use crate::text;

/// Background of figures and of pixels with no value.
pub const BACKGROUND: [u8; 3] = [24, 24, 28];

pub use crate::compare::colormap;

/// A heat map of `value(x, y)` over screen pixels (y up), `range` mapped onto the colour map;
/// `None` pixels get the background colour.
pub fn heatmap(
    width: u32,
    height: u32,
    range: (f32, f32),
    value: impl Fn(u32, u32) -> Option<f32>,
) -> image::RgbImage {
    let span = (range.1 - range.0).max(f32::MIN_POSITIVE);
    let background = Vec3::from(BACKGROUND.map(|c| c as f32 / 255.0));
    buffer_to_image(width, height, |x, y| match value(x, y) {
        Some(v) => colormap((v - range.0) / span),
        None => background,
    })
}

/// Adds a vertical colour bar to the right of `img`, with the range's ends and middle
/// written beside it and `label` above it.
pub fn with_colorbar(img: &image::RgbImage, range: (f32, f32), label: &str) -> image::RgbaImage {
    let size = 13.0;
    let tick = |v: f32| format_number(v);
    let ticks = [tick(range.1), tick((range.0 + range.1) / 2.0), tick(range.0)];
    let tick_w = ticks.iter().map(|t| text::measure(t, size).0).fold(0.0, f32::max);
    let label_w = text::measure(label, size).0;
    let bar_w = 18u32;
    let extra = (bar_w as f32 + 14.0 + tick_w.max(label_w - bar_w as f32 - 8.0)).ceil() as u32 + 10;
    let (w, h) = (img.width(), img.height());
    let top = 24u32;
    let mut canvas = Pixmap::new(w + extra, h.max(top + 60)).expect("non-zero size");
    canvas.fill(Color::from_rgba8(BACKGROUND[0], BACKGROUND[1], BACKGROUND[2], 255));
    let rgba = image::DynamicImage::ImageRgb8(img.clone()).to_rgba8();
    canvas.draw_pixmap(
        0,
        0,
        image_to_pixmap(&rgba).as_ref(),
        &PixmapPaint::default(),
        Transform::identity(),
        None,
    );
    let bar_x = w + 8;
    let bar_h = canvas.height() - top - 12;
    for j in 0..bar_h {
        let c = to_rgb8(colormap(1.0 - j as f32 / (bar_h - 1).max(1) as f32));
        let mut paint = Paint::default();
        paint.set_color_rgba8(c[0], c[1], c[2], 255);
        if let Some(r) = Rect::from_xywh(bar_x as f32, (top + j) as f32, bar_w as f32, 1.0) {
            canvas.fill_rect(r, &paint, Transform::identity(), None);
        }
    }
    let white = [235, 235, 235, 255];
    text::draw_text(&mut canvas, (w + 4) as f32, 4.0, label, size, white);
    let tx = (bar_x + bar_w + 5) as f32;
    let th = text::measure("0", size).1;
    text::draw_text(&mut canvas, tx, top as f32, &ticks[0], size, white);
    text::draw_text(&mut canvas, tx, top as f32 + bar_h as f32 / 2.0 - th / 2.0, &ticks[1], size, white);
    text::draw_text(&mut canvas, tx, (top + bar_h) as f32 - th, &ticks[2], size, white);
    pixmap_to_image(&canvas)
}

/// Formats a number for a label: 3 significant digits, scientific when tiny or huge.
pub fn format_number(v: f32) -> String {
    let a = v.abs();
    if v == 0.0 {
        "0".into()
    } else if !(1e-3..1e5).contains(&a) {
        format!("{v:.2e}")
    } else if a >= 100.0 {
        format!("{v:.0}")
    } else if a >= 10.0 {
        format!("{v:.1}")
    } else if a >= 1.0 {
        format!("{v:.2}")
    } else {
        format!("{v:.3}")
    }
}

/// One panel of a side-by-side figure.
pub struct Panel {
    /// The picture.
    pub image: image::RgbaImage,
    /// The caption written above it.
    pub caption: String,
}

impl Panel {
    /// A panel from an RGBA image.
    pub fn new(image: image::RgbaImage, caption: impl Into<String>) -> Panel {
        Panel { image, caption: caption.into() }
    }

    /// A panel from an RGB image.
    pub fn rgb(image: &image::RgbImage, caption: impl Into<String>) -> Panel {
        Panel::new(image::DynamicImage::ImageRgb8(image.clone()).to_rgba8(), caption)
    }
}

/// The space between two lines of a panel's caption, in pixels.
const CAPTION_LEADING: u32 = 4;

/// Lays panels out left to right in rows of `columns`, each with its caption above it.
pub fn panels(panels: &[Panel], columns: usize) -> image::RgbaImage {
    let size = 16.0;
    let gap = 10u32;
    let line_h = text::measure("Ag", size).1.ceil() as u32;
    let columns = columns.max(1);
    let cell_w = panels.iter().map(|p| p.image.width()).max().unwrap_or(1);
    // A caption wider than its panel wraps (Chinese between any two characters); a word wider
    // than the panel is shortened with an ellipsis.
    let captions: Vec<Vec<String>> = panels
        .iter()
        .map(|p| {
            text::wrap(&p.caption, size, cell_w as f32)
                .iter()
                .map(|l| fit_text(l, size, cell_w as f32))
                .collect()
        })
        .collect();
    let lines = captions.iter().map(Vec::len).max().unwrap_or(1).max(1) as u32;
    let caption_h = line_h * lines + CAPTION_LEADING * (lines - 1) + 10;
    let cell_h = panels.iter().map(|p| p.image.height()).max().unwrap_or(1) + caption_h;
    let rows = panels.len().div_ceil(columns).max(1);
    let cols = columns.min(panels.len()).max(1);
    let width = cols as u32 * cell_w + (cols as u32 + 1) * gap;
    let height = rows as u32 * cell_h + (rows as u32 + 1) * gap;
    let mut canvas = Pixmap::new(width, height).expect("non-zero size");
    canvas.fill(Color::from_rgba8(BACKGROUND[0], BACKGROUND[1], BACKGROUND[2], 255));
    for (k, panel) in panels.iter().enumerate() {
        let (c, r) = ((k % columns) as u32, (k / columns) as u32);
        let x = gap + c * (cell_w + gap);
        let y = gap + r * (cell_h + gap);
        for (n, line) in captions[k].iter().enumerate() {
            let top = y as f32 + 2.0 + (n as u32 * (line_h + CAPTION_LEADING)) as f32;
            text::draw_text(&mut canvas, x as f32, top, line, size, [240, 240, 240, 255]);
        }
        let pix = image_to_pixmap(&panel.image);
        canvas.draw_pixmap(
            x as i32,
            (y + caption_h) as i32,
            pix.as_ref(),
            &PixmapPaint::default(),
            Transform::identity(),
            None,
        );
    }
    pixmap_to_image(&canvas)
}

/// Shortens `s` with an ellipsis until it fits in `width` pixels.
fn fit_text(s: &str, size: f32, width: f32) -> String {
    if text::measure(s, size).0 <= width {
        return s.to_string();
    }
    let mut chars: Vec<char> = s.chars().collect();
    while !chars.is_empty() {
        chars.pop();
        let t: String = chars.iter().collect::<String>() + "…";
        if text::measure(&t, size).0 <= width {
            return t;
        }
    }
    String::new()
}

/// What a row of a [`with_key`] strip shows beside its text.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Swatch {
    /// A filled square of this colour (a fill of the picture).
    Fill([u8; 3]),
    /// A short line in this style (an outline, an edge, a curve).
    Line(crate::overlay::Style),
    /// A ring in this style (a marked point).
    Ring(crate::overlay::Style),
    /// A filled dot in this style.
    Dot(crate::overlay::Style),
}

/// `img` with a key below it: each row's swatch and text, laid out left to right and wrapped
/// at the image's width, on the figure background. A key under the picture never covers what
/// it explains.
pub fn with_key(img: &image::RgbaImage, rows: &[(Swatch, impl AsRef<str>)]) -> image::RgbaImage {
    use crate::overlay::{Overlay, Style};
    use glam::Vec2;
    let (size, sw, gap, line_h) = (13.0, 18.0, 18.0, 22.0);
    let width = img.width().max(1);
    // Place the items first, to know the strip's height.
    let mut spots = Vec::new();
    let (mut x, mut y) = (8.0f32, 6.0f32);
    for (_, text) in rows {
        let w = sw + 6.0 + text::measure(text.as_ref(), size).0;
        if x > 8.0 && x + w > width as f32 - 4.0 {
            x = 8.0;
            y += line_h;
        }
        spots.push((x, y));
        x += w + gap;
    }
    let strip_h = if rows.is_empty() { 0 } else { (y + line_h + 4.0).ceil() as u32 };
    let mut key = Overlay::blank(width, strip_h.max(1), BACKGROUND, 1.0);
    key.text_size = size;
    let h = strip_h as f32;
    for ((swatch, text), &(x, y)) in rows.iter().zip(&spots) {
        // The overlay's screen y is up: canvas row y is screen y = h − y.
        let (mid, left, right) = (h - y - 8.0, x, x + sw);
        match *swatch {
            Swatch::Fill(c) => {
                let sq = [
                    Vec2::new(left, mid - 7.0),
                    Vec2::new(right, mid - 7.0),
                    Vec2::new(right, mid + 7.0),
                    Vec2::new(left, mid + 7.0),
                ];
                key.polygon(&sq, Style::solid([200, 200, 200, 255], 1.0), Some([c[0], c[1], c[2], 255]));
            }
            Swatch::Line(style) => key.segment(Vec2::new(left, mid), Vec2::new(right, mid), style),
            Swatch::Ring(style) => key.ring(Vec2::new(left + sw / 2.0, mid), 6.0, style),
            Swatch::Dot(style) => key.point(Vec2::new(left + sw / 2.0, mid), 4.0, style),
        }
        key.text_box(right + 6.0, y + 1.0, text.as_ref(), [235, 235, 235, 255]);
    }
    stack(&[img.clone(), key.into_image()])
}

/// Images one above the other, left-aligned, on the figure background.
pub fn stack(images: &[image::RgbaImage]) -> image::RgbaImage {
    let width = images.iter().map(|i| i.width()).max().unwrap_or(1).max(1);
    let height = images.iter().map(|i| i.height()).sum::<u32>().max(1);
    let [r, g, b] = BACKGROUND;
    let mut out = image::RgbaImage::from_pixel(width, height, image::Rgba([r, g, b, 255]));
    let mut top = 0;
    for img in images {
        image::imageops::overlay(&mut out, img, 0, top as i64);
        top += img.height();
    }
    out
}

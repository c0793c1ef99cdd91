//! Text for labels. tiny-skia draws no text, so glyphs come from ab_glyph with DejaVu Sans
//! (embedded by the `dejavu` crate), which has the Greek letters the lessons use (α, β, γ).

use std::sync::OnceLock;

use ab_glyph::{Font, FontRef, PxScale, ScaleFont};
use tiny_skia::Pixmap;

fn font() -> &'static FontRef<'static> {
    static FONT: OnceLock<FontRef<'static>> = OnceLock::new();
    FONT.get_or_init(|| {
        FontRef::try_from_slice(dejavu::sans::regular()).expect("DejaVu Sans is a valid font")
    })
}

/// The width and height in pixels of `text` at `size` px (one line).
pub fn measure(text: &str, size: f32) -> (f32, f32) {
    let scaled = font().as_scaled(PxScale::from(size));
    let mut width = 0.0;
    let mut prev = None;
    for c in text.chars() {
        let id = scaled.glyph_id(c);
        if let Some(p) = prev {
            width += scaled.kern(p, id);
        }
        width += scaled.h_advance(id);
        prev = Some(id);
    }
    (width, scaled.ascent() - scaled.descent())
}

/// Draws one line of `text` with its top-left corner at (x, y) in pixmap pixels, in the
/// colour `rgba` (alpha 255 for opaque), blending glyph coverage over what is there.
pub fn draw_text(pixmap: &mut Pixmap, x: f32, y: f32, text: &str, size: f32, rgba: [u8; 4]) {
    let scaled = font().as_scaled(PxScale::from(size));
    let (w, h) = (pixmap.width() as i32, pixmap.height() as i32);
    let data = pixmap.data_mut();
    let mut caret = x;
    let baseline = y + scaled.ascent();
    let mut prev = None;
    for c in text.chars() {
        let id = scaled.glyph_id(c);
        if let Some(p) = prev {
            caret += scaled.kern(p, id);
        }
        let glyph = id.with_scale_and_position(size, ab_glyph::point(caret, baseline));
        caret += scaled.h_advance(id);
        prev = Some(id);
        let Some(outline) = font().outline_glyph(glyph) else { continue };
        let bounds = outline.px_bounds();
        outline.draw(|gx, gy, coverage| {
            let px = bounds.min.x as i32 + gx as i32;
            let py = bounds.min.y as i32 + gy as i32;
            if px < 0 || py < 0 || px >= w || py >= h {
                return;
            }
            let a = coverage.clamp(0.0, 1.0) * rgba[3] as f32 / 255.0;
            let i = (py * w + px) as usize * 4;
            // Premultiplied "source over" with an opaque source colour scaled by coverage.
            for k in 0..3 {
                let d = data[i + k] as f32;
                data[i + k] = (rgba[k] as f32 * a + d * (1.0 - a)).round() as u8;
            }
            data[i + 3] = (255.0 * a + data[i + 3] as f32 * (1.0 - a)).round() as u8;
        });
    }
}

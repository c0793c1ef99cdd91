//! Text for labels. tiny-skia draws no text, so glyphs come from ab_glyph with DejaVu Sans
//! (embedded by the `dejavu` crate), which has the Greek letters the lessons use (α, β, γ), and,
//! for a character DejaVu lacks (Chinese), from a subset of Noto Sans CJK SC
//! (`assets/fonts/NotoSansSC-tutor.otf`, made by `tools/make_cjk_font.py` from the catalogue's
//! strings; OFL, `assets/fonts/OFL.txt`). Measuring and drawing lay a line out the same way.

use std::sync::OnceLock;

use ab_glyph::{Font, FontRef, Glyph, PxScale, ScaleFont};
use tiny_skia::Pixmap;

/// The subset of Noto Sans CJK SC that holds the catalogue's Chinese characters.
const CJK_FONT: &[u8] = include_bytes!("../assets/fonts/NotoSansSC-tutor.otf");

struct Fonts {
    latin: FontRef<'static>,
    cjk: Option<FontRef<'static>>,
}

fn fonts() -> &'static Fonts {
    static FONTS: OnceLock<Fonts> = OnceLock::new();
    FONTS.get_or_init(|| Fonts {
        latin: FontRef::try_from_slice(dejavu::sans::regular()).expect("DejaVu Sans is a valid font"),
        // A damaged subset draws Chinese as DejaVu's empty boxes rather than stopping the tutor;
        // tests/i18n.rs fails on it.
        cjk: FontRef::try_from_slice(CJK_FONT).ok(),
    })
}

/// The pixel scale that gives `font` the em size DejaVu has at `size` px (ab_glyph's scale is
/// the font's ascent − descent, which differs between fonts).
fn scale_for(font: &FontRef<'static>, size: f32) -> PxScale {
    let latin = &fonts().latin;
    if std::ptr::eq(font, latin) {
        return PxScale::from(size);
    }
    let em = |f: &FontRef<'static>| f.height_unscaled() / f.units_per_em().unwrap_or(1000.0);
    PxScale::from(size * em(font) / em(latin))
}

/// The font that draws `c`: DejaVu when it has the glyph, else the CJK subset when it does.
fn font_for(c: char) -> &'static FontRef<'static> {
    let f = fonts();
    match &f.cjk {
        Some(cjk) if f.latin.glyph_id(c).0 == 0 && cjk.glyph_id(c).0 != 0 => cjk,
        _ => &f.latin,
    }
}

/// Whether the label fonts have a glyph for `c` (DejaVu or the CJK subset).
pub fn has_glyph(c: char) -> bool {
    let f = fonts();
    f.latin.glyph_id(c).0 != 0 || f.cjk.as_ref().is_some_and(|cjk| cjk.glyph_id(c).0 != 0)
}

/// One line laid out from (x, baseline): each glyph with its font, and the line's width.
fn layout(text: &str, size: f32, x: f32, baseline: f32) -> (Vec<(&'static FontRef<'static>, Glyph)>, f32) {
    let mut glyphs = Vec::new();
    let mut caret = x;
    let mut prev: Option<(&'static FontRef<'static>, ab_glyph::GlyphId)> = None;
    for c in text.chars() {
        let font = font_for(c);
        let scale = scale_for(font, size);
        let scaled = font.as_scaled(scale);
        let id = scaled.glyph_id(c);
        // Kerning pairs are within one font.
        if let Some((_, p)) = prev.filter(|(f, _)| std::ptr::eq(*f, font)) {
            caret += scaled.kern(p, id);
        }
        glyphs.push((font, id.with_scale_and_position(scale, ab_glyph::point(caret, baseline))));
        caret += scaled.h_advance(id);
        prev = Some((font, id));
    }
    (glyphs, caret - x)
}

/// The width and height in pixels of `text` at `size` px (one line).
pub fn measure(text: &str, size: f32) -> (f32, f32) {
    let scaled = fonts().latin.as_scaled(PxScale::from(size));
    let (_, width) = layout(text, size, 0.0, 0.0);
    (width, scaled.ascent() - scaled.descent())
}

/// Draws one line of `text` with its top-left corner at (x, y) in pixmap pixels, in the
/// colour `rgba` (alpha 255 for opaque), blending glyph coverage over what is there.
pub fn draw_text(pixmap: &mut Pixmap, x: f32, y: f32, text: &str, size: f32, rgba: [u8; 4]) {
    let baseline = y + fonts().latin.as_scaled(PxScale::from(size)).ascent();
    let (w, h) = (pixmap.width() as i32, pixmap.height() as i32);
    let data = pixmap.data_mut();
    for (font, glyph) in layout(text, size, x, baseline).0 {
        let Some(outline) = font.outline_glyph(glyph) else { continue };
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

/// Closing punctuation a line does not start with, and opening punctuation it does not end with
/// (the simplest of the Chinese line-breaking rules).
const NO_BREAK_BEFORE: &str = "，。、；：？！）》」』】·…—%";
const NO_BREAK_AFTER: &str = "（《「『【";

/// Splits `text` into lines no wider than `max` by `width`: at spaces, and between two
/// characters where either is wide (a CJK character may break anywhere, except before closing
/// and after opening punctuation). A word wider than `max` stays whole on its own line.
pub fn break_lines(text: &str, max: f32, width: impl Fn(&str) -> f32) -> Vec<String> {
    // Pieces between break opportunities, each with the spaces before it (kept inside a line,
    // dropped where the line breaks).
    let mut pieces: Vec<(String, String)> = Vec::new();
    let mut space = String::new();
    let mut prev: Option<char> = None;
    for c in text.chars() {
        if c.is_whitespace() {
            space.push(c);
            prev = None;
            continue;
        }
        let breaks = match prev {
            None => true,
            Some(p) => {
                (crate::i18n::is_wide(p) || crate::i18n::is_wide(c))
                    && !NO_BREAK_BEFORE.contains(c)
                    && !NO_BREAK_AFTER.contains(p)
            }
        };
        if breaks || pieces.is_empty() {
            pieces.push((std::mem::take(&mut space), String::new()));
        }
        pieces.last_mut().expect("pushed above").1.push(c);
        prev = Some(c);
    }
    let mut lines: Vec<String> = Vec::new();
    let mut line = String::new();
    for (spaces, piece) in pieces {
        let joined = format!("{line}{spaces}{piece}");
        if !line.is_empty() && width(&joined) > max {
            lines.push(std::mem::replace(&mut line, piece));
        } else if line.is_empty() {
            line = piece;
        } else {
            line = joined;
        }
    }
    if !line.is_empty() || lines.is_empty() {
        lines.push(line);
    }
    lines
}

/// [`break_lines`] by the label fonts' widths at `size` px: the lines of a label or caption
/// that fit in `max_width` pixels.
pub fn wrap(text: &str, size: f32, max_width: f32) -> Vec<String> {
    break_lines(text, max_width, |t| measure(t, size).0)
}

#[cfg(test)]
mod wrap_tests {
    use super::*;

    #[test]
    fn english_breaks_only_at_spaces() {
        let cols = |t: &str| t.chars().count() as f32;
        assert_eq!(break_lines("the quick brown fox", 10.0, cols), ["the quick", "brown fox"]);
        assert_eq!(break_lines("unbreakable", 4.0, cols), ["unbreakable"]);
        assert_eq!(break_lines("", 4.0, cols), [""]);
        // Spaces inside a line stay as written.
        assert_eq!(break_lines("Z = 1/w  (3.3)", 20.0, cols), ["Z = 1/w  (3.3)"]);
    }

    #[test]
    fn chinese_breaks_between_characters_but_not_before_a_comma() {
        let cols = |t: &str| crate::i18n::columns_of(t) as f32;
        // 8 columns: four characters a line; the comma stays with the character before it.
        assert_eq!(break_lines("朴素插值的误差很大", 8.0, cols), ["朴素插值", "的误差很", "大"]);
        assert_eq!(break_lines("误差，很大", 4.0, cols), ["误", "差，", "很大"]);
        // A Latin word inside Chinese text stays whole; the space before it is kept.
        assert_eq!(break_lines("沿第 x = 147 列", 6.0, cols), ["沿第 x", "= 147", "列"]);
    }

    #[test]
    fn wrapped_chinese_lines_fit_the_width_in_pixels() {
        let text = "每个被覆盖像素上的 |uv_naive − uv_correct|，以 uv 为单位（见色条）";
        let lines = wrap(text, 14.0, 150.0);
        assert!(lines.len() >= 3, "{lines:?}");
        for l in &lines {
            assert!(measure(l, 14.0).0 <= 150.0 || !l.contains(' '), "{l} is too wide");
        }
        assert_eq!(lines.concat().replace(' ', ""), text.replace(' ', ""));
    }
}

//! Figure 5: an animated GIF of the bounding-box scan. Pixel by pixel when the box is small
//! (the current pixel highlighted, its three edge-function signs written, covered pixels
//! accumulating), row by row when it is large.

use crate::t;
use glam::Vec2;
use image::codecs::gif::{GifEncoder, Repeat};
use image::{Delay, Frame, RgbaImage};
use tiny_skia::{Color, Pixmap, PixmapPaint, Transform};

use super::grid::{canvas, centre_dots, triangle, View, COVERED, IN_BOX};
use super::scene::{centre, oriented_edges, Scene};
use crate::figure::BACKGROUND;
use crate::lesson::{Figure, Number, Picture};
use crate::overlay::{Anchor, Style};
use crate::raster::{PixelRect, ScreenTriangle};
use crate::text;

/// A visited pixel that is not covered.
const VISITED: [u8; 3] = [84, 84, 94];
/// The current pixel: covered, or not.
const CURRENT: [[u8; 3]; 2] = [[60, 200, 100], [205, 60, 60]];
/// Above this many pixels in the box the scan is shown a row (or several) per frame.
const MAX_PIXEL_FRAMES: usize = 300;
/// Frames × pixels per frame at most (about 1.5 MB of GIF for these flat colours).
const MAX_GIF_PIXELS: u64 = 18_000_000;
/// At most this many frames in row mode.
const MAX_ROW_FRAMES: u32 = 60;

/// Where the scan is: pixels before `done` (in scan order) have been tested; `current` is the
/// one being tested, if the animation goes pixel by pixel; `rows` the rows just finished, if
/// it goes row by row.
struct State {
    done: usize,
    current: Option<(u32, u32)>,
    rows: Option<(u32, u32)>,
}

/// Scan order inside the box: bottom row first, left to right, as `for_each_covered` runs.
fn order(r: &PixelRect, x: u32, y: u32) -> usize {
    ((y - r.y0) * (r.x1 - r.x0 + 1) + (x - r.x0)) as usize
}

/// The signs of the oriented edge functions at the centre of (x, y), as "+", "−" or "0".
fn signs(tri: &ScreenTriangle, x: u32, y: u32) -> [&'static str; 3] {
    // (2.1) the three edge functions, inside positive for both windings.
    let e = oriented_edges(tri, centre(x, y));
    e.to_array().map(|v| {
        if v > 0.0 {
            "> 0"
        } else if v < 0.0 {
            "< 0"
        } else {
            "= 0"
        }
    })
}

fn frame(scene: &Scene, tri: &ScreenTriangle, bbox: &PixelRect, view: &View, state: &State) -> Pixmap {
    let visited = |x: u32, y: u32| {
        (bbox.x0..=bbox.x1).contains(&x) && (bbox.y0..=bbox.y1).contains(&y) && order(bbox, x, y) < state.done
    };
    // (2.3) the library's inside test decides each pixel.
    let covered = |x: u32, y: u32| visited(x, y) && tri.covers(centre(x, y));
    let mut ov = canvas(scene, view, |x, y| {
        if state.current == Some((x, y)) {
            Some(CURRENT[!tri.covers(centre(x, y)) as usize])
        } else if covered(x, y) {
            Some(COVERED)
        } else if visited(x, y) {
            Some(VISITED)
        } else if (bbox.x0..=bbox.x1).contains(&x) && (bbox.y0..=bbox.y1).contains(&y) {
            Some(IN_BOX)
        } else {
            None
        }
    });
    // (2.5) the clamped bounding box.
    ov.pixel_rect(*bbox, Style::BBOX);
    triangle(&mut ov, tri, Style::EDGE, ["a", "b", "c"], view.zoom >= 16);
    centre_dots(&mut ov, view, covered);
    if let Some((y0, y1)) = state.rows {
        ov.pixel_rect(
            PixelRect { x0: bbox.x0, y0, x1: bbox.x1, y1 },
            Style::solid([255, 255, 255, 255], 2.0),
        );
    }
    if let Some((x, y)) = state.current {
        let p = centre(x, y);
        ov.ring(p, view.zoom as f32 * 0.38, Style::solid([255, 255, 255, 255], 2.5));
        let s = signs(tri, x, y);
        let anchor = if x + 4 > view.region.x1 { Anchor::AboveLeft } else { Anchor::AboveRight };
        let corner =
            Vec2::new(if anchor == Anchor::AboveLeft { x as f32 } else { x as f32 + 1.0 }, y as f32 + 1.0);
        ov.label(corner, &t!("lesson2-scan-frame-1", v1 = s[0], v2 = s[1], v3 = s[2]), anchor);
    }
    ov.into_pixmap()
}

/// The frame with a status line above it, as an opaque RGBA image (drawn straight into one
/// pixmap: a GIF has a hundred frames, so each conversion saved counts).
fn with_status(frame: Pixmap, status: &str) -> RgbaImage {
    let size = 15.0;
    let bar = text::measure("Ag", size).1.ceil() as u32 + 12;
    let (w, h) = (frame.width(), frame.height() + bar);
    let mut canvas = Pixmap::new(w, h).expect("frames are not empty");
    canvas.fill(Color::from_rgba8(BACKGROUND[0], BACKGROUND[1], BACKGROUND[2], 255));
    canvas.draw_pixmap(0, bar as i32, frame.as_ref(), &PixmapPaint::default(), Transform::identity(), None);
    text::draw_text(&mut canvas, 8.0, 6.0, status, size, [240, 240, 240, 255]);
    // Every pixel is opaque, so the premultiplied bytes are the straight ones.
    RgbaImage::from_raw(w, h, canvas.take()).expect("the buffer is w × h × 4 bytes")
}

fn encode(frames: impl Iterator<Item = (RgbaImage, u32)>) -> anyhow::Result<Vec<u8>> {
    let mut bytes = Vec::new();
    {
        let mut encoder = GifEncoder::new_with_speed(&mut bytes, 30);
        encoder.set_repeat(Repeat::Infinite)?;
        let snap = Snap::new();
        for (mut img, ms) in frames {
            snap.apply(&mut img);
            encoder.encode_frame(Frame::from_parts(img, 0, 0, Delay::from_numer_denom_ms(ms, 1)))?;
        }
    }
    Ok(bytes)
}

/// The colours a scan frame is made of: each fill, the same under a grid line and under a
/// label's dark box, and the marks. Anti-aliased pixels snap to the nearest of them.
fn palette() -> Vec<[u8; 3]> {
    let blend = |c: [u8; 3], with: [u8; 3], t: f32| {
        [0, 1, 2].map(|k| (c[k] as f32 * (1.0 - t) + with[k] as f32 * t).round() as u8)
    };
    let mut colours = Vec::new();
    for fill in [BACKGROUND, IN_BOX, VISITED, COVERED, CURRENT[0], CURRENT[1]] {
        colours.extend([fill, blend(fill, [255; 3], 70.0 / 255.0), blend(fill, [0; 3], 170.0 / 255.0)]);
    }
    let marks = [Style::EDGE.rgba, Style::BBOX.rgba, Style::CENTRE.rgba, [255; 4]];
    colours.extend(marks.iter().map(|c| [c[0], c[1], c[2]]));
    colours
}

/// Snaps every colour of a frame to [`palette`] (through a table on 5 bits per channel), so
/// a frame has about twenty colours: the GIF encoder then keeps them as they are, with no
/// slow per-frame quantizer, and the file stays small.
struct Snap(Vec<[u8; 3]>);

impl Snap {
    fn new() -> Snap {
        let colours = palette();
        let table = (0..1u32 << 15)
            .map(|i| {
                let c = [(i >> 10) & 31, (i >> 5) & 31, i & 31].map(|v| (v * 8 + 4) as i32);
                let err = |p: &[u8; 3]| (0..3).map(|k| (p[k] as i32 - c[k]).pow(2)).sum::<i32>();
                *colours.iter().min_by_key(|p| err(p)).expect("the palette is not empty")
            })
            .collect();
        Snap(table)
    }

    fn apply(&self, img: &mut RgbaImage) {
        for p in img.pixels_mut() {
            let [r, g, b, _] = p.0.map(|c| (c >> 3) as usize);
            let [r, g, b] = self.0[(r << 10) | (g << 5) | b];
            p.0 = [r, g, b, 255];
        }
    }
}

/// Figure 5, the animated scan of the scene's first triangle on the image.
pub fn figure(scene: &Scene) -> anyhow::Result<Figure> {
    let (k, bbox) = scene.focus().expect("a scene has a triangle on the image");
    let tri = &scene.triangles[k];
    let (bw, bh) = (bbox.x1 - bbox.x0 + 1, bbox.y1 - bbox.y0 + 1);
    let total = bbox.area();
    let mut covered_total = 0usize;
    tri.for_each_covered(scene.width, scene.height, |_, _, _| covered_total += 1);
    // Pixel by pixel when the box (and one pixel around it) is small enough to read and the
    // frames fit the size budget; otherwise row by row over the whole box.
    let grown = PixelRect {
        x0: bbox.x0.saturating_sub(1),
        y0: bbox.y0.saturating_sub(1),
        x1: (bbox.x1 + 1).min(scene.width - 1),
        y1: (bbox.y1 + 1).min(scene.height - 1),
    };
    let (gw, gh) = (grown.x1 - grown.x0 + 1, grown.y1 - grown.y0 + 1);
    let fit = (440 / gw).min(330 / gh).clamp(2, 30);
    let budget = (MAX_GIF_PIXELS as f64 / ((total + 2) as f64 * (gw * gh) as f64)).sqrt() as u32;
    let by_pixel = total <= MAX_PIXEL_FRAMES && fit.min(budget) >= 12;
    let zoom = if by_pixel { fit.min(budget) } else { fit };
    let view = View { region: grown, zoom };
    let shrink = |img: RgbaImage| -> RgbaImage {
        if img.width() <= 720 && img.height() <= 560 {
            return img;
        }
        let s = (720.0 / img.width() as f32).min(560.0 / img.height() as f32);
        let (w, h) = ((img.width() as f32 * s).max(1.0) as u32, (img.height() as f32 * s).max(1.0) as u32);
        image::imageops::resize(&img, w, h, image::imageops::FilterType::Triangle)
    };
    let mut frames: Vec<(RgbaImage, u32)> = Vec::new();
    let first = State { done: 0, current: None, rows: None };
    frames.push((
        shrink(with_status(
            frame(scene, tri, &bbox, &view, &first),
            &t!("lesson2-scan-figure-1", bw = bw, bh = bh, total = total),
        )),
        1500,
    ));
    let rows_per_frame = if by_pixel { 1 } else { bh.div_ceil(MAX_ROW_FRAMES) };
    let mut covered_so_far = 0usize;
    if by_pixel {
        for y in bbox.y0..=bbox.y1 {
            for x in bbox.x0..=bbox.x1 {
                let inside = tri.covers(centre(x, y));
                covered_so_far += inside as usize;
                let s = signs(tri, x, y);
                let state = State { done: order(&bbox, x, y), current: Some((x, y)), rows: None };
                let text = t!(
                    "lesson2-scan-figure-2",
                    x = x,
                    y = y,
                    v3 = s[0],
                    v4 = s[1],
                    v5 = s[2],
                    v6 = if inside { t!("lesson2-label-scan-in") } else { t!("lesson2-label-scan-out") },
                    covered_so_far = covered_so_far,
                    total = total
                );
                frames.push((with_status(frame(scene, tri, &bbox, &view, &state), &text), 220));
            }
        }
    } else {
        let mut y = bbox.y0;
        while y <= bbox.y1 {
            let last = (y + rows_per_frame - 1).min(bbox.y1);
            for yy in y..=last {
                for x in bbox.x0..=bbox.x1 {
                    covered_so_far += tri.covers(centre(x, yy)) as usize;
                }
            }
            let state = State { done: order(&bbox, bbox.x1, last) + 1, current: None, rows: Some((y, last)) };
            let rows = if last == y {
                t!("lesson2-scan-figure-3", y = y)
            } else {
                t!("lesson2-scan-figure-4", y = y, last = last)
            };
            let text = t!(
                "lesson2-scan-figure-5",
                rows = rows,
                y0 = bbox.y0,
                y1 = bbox.y1,
                covered_so_far = covered_so_far,
                total = total
            );
            frames.push((shrink(with_status(frame(scene, tri, &bbox, &view, &state), &text)), 200));
            y = last + 1;
        }
    }
    let end = State { done: total, current: None, rows: None };
    let share = covered_total as f64 / total as f64 * 100.0;
    frames.push((
        shrink(with_status(
            frame(scene, tri, &bbox, &view, &end),
            &t!(
                "lesson2-scan-figure-6",
                covered_total = covered_total,
                total = total,
                share = format!("{:.0}", share)
            ),
        )),
        3000,
    ));
    let n_frames = frames.len();
    let bytes = encode(frames.into_iter())?;
    let mode = if by_pixel {
        t!("lesson2-scan-figure-7")
    } else {
        if rows_per_frame == 1 {
            t!("lesson2-scan-figure-8-one")
        } else {
            t!("lesson2-scan-figure-8", rows_per_frame = rows_per_frame)
        }
    };
    Ok(Figure {
        file: "lesson2_scan.gif".into(),
        title: t!("lesson2-scan-figure-9"),
        caption: t!(
            "lesson2-scan-figure-10",
            mode = mode,
            v2 =
                if by_pixel { t!("lesson2-figure-scan-by-pixel") } else { t!("lesson2-figure-scan-by-rows") }
        ),
        tags: vec!["2.1", "2.3", "2.5"],
        numbers: vec![
            Number::new(t!("lesson2-number-scan-frames"), n_frames),
            Number::new(t!("lesson2-scan-figure-11"), total),
            Number::new(t!("lesson2-scan-figure-12"), covered_total),
            Number::new(
                t!("lesson2-scan-figure-13"),
                t!("lesson2-scan-figure-14", v1 = format!("{:.0}", bytes.len() as f64 / 1000.0)),
            ),
        ],
        picture: Picture::Gif(bytes),
    })
}

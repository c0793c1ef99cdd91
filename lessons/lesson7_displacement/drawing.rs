//! Drawing helpers of the lesson's figures: coverage outlines and classes, wireframe close-ups,
//! a legend strip, and the midpoint-rule diagram.

use crate::t;
use glam::{Vec2, Vec3, Vec4Swizzles};
use image::RgbImage;

use crate::figure::{with_key, Swatch};
use crate::framebuffer::{buffer_to_image, to_rgb8, Framebuffer};
use crate::games101::{self, Frame};
use crate::lesson::{Figure, Number, Picture};
use crate::mesh::Mesh;
use crate::overlay::{Anchor, Overlay, Style};
use crate::raster::PixelRect;
use crate::subdivide::{edge_sharing, subdivide};
use crate::viewport::screen_from_ndc;

/// Pixels only the displaced mesh covers.
pub const GAINED: Vec3 = Vec3::new(0.25, 0.85, 0.35);
/// Pixels only the original covers.
pub const LOST: Vec3 = Vec3::new(0.95, 0.25, 0.8);
/// The original coverage's outline.
pub const ORIGINAL_OUTLINE: Vec3 = Vec3::new(0.3, 0.86, 1.0);
/// The displaced coverage's outline.
pub const DISPLACED_OUTLINE: Vec3 = Vec3::new(1.0, 0.86, 0.24);

/// A square of `side` pixels around the rightmost covered pixel of the middle row, where the
/// outline is; the outline sits `outside` of the way across.
pub fn limb_rect(fb: &Framebuffer, side: u32, outside: f32) -> PixelRect {
    let side = side.min(fb.width).min(fb.height).max(1);
    let y = fb.height / 2;
    let x = (0..fb.width).rev().find(|&x| fb.covered(x, y)).unwrap_or(fb.width / 2);
    let start = |c: i64, size: u32| c.clamp(0, (size - side) as i64) as u32;
    let x0 = start(x as i64 - (side as f32 * outside) as i64, fb.width);
    let y0 = start(y as i64 - side as i64 / 2, fb.height);
    PixelRect { x0, y0, x1: x0 + side - 1, y1: y0 + side - 1 }
}

/// Whether pixel (x, y) of `fb` is covered while its 4-neighbour in direction (dx, dy) is not.
fn edge_towards(fb: &Framebuffer, x: u32, y: u32, dx: i64, dy: i64) -> bool {
    let (nx, ny) = (x as i64 + dx, y as i64 + dy);
    let inside = nx >= 0 && ny >= 0 && nx < fb.width as i64 && ny < fb.height as i64;
    fb.covered(x, y) && !(inside && fb.covered(nx as u32, ny as u32))
}

fn on_outline(fb: &Framebuffer, x: u32, y: u32) -> bool {
    [(1, 0), (-1, 0), (0, 1), (0, -1)].iter().any(|&(dx, dy)| edge_towards(fb, x, y, dx, dy))
}

/// Draws the boundary of `fb`'s coverage inside `rect` along pixel sides.
pub fn draw_outline(o: &mut Overlay, fb: &Framebuffer, rect: PixelRect, style: Style) {
    for y in rect.y0..=rect.y1 {
        for x in rect.x0..=rect.x1 {
            let (fx, fy) = (x as f32, y as f32);
            let sides = [
                ((1, 0), Vec2::new(fx + 1.0, fy), Vec2::new(fx + 1.0, fy + 1.0)),
                ((-1, 0), Vec2::new(fx, fy), Vec2::new(fx, fy + 1.0)),
                ((0, 1), Vec2::new(fx, fy + 1.0), Vec2::new(fx + 1.0, fy + 1.0)),
                ((0, -1), Vec2::new(fx, fy), Vec2::new(fx + 1.0, fy)),
            ];
            for ((dx, dy), a, b) in sides {
                if edge_towards(fb, x, y, dx, dy) {
                    o.segment(a, b, style);
                }
            }
        }
    }
}

/// Coverage classes: both (the displaced render, dimmed), gained, lost; with outlines when
/// `outlines` (for the whole-image panel, where lines would be too thin).
pub fn silhouette_image(original: &Framebuffer, displaced: &Framebuffer, outlines: bool) -> RgbImage {
    buffer_to_image(original.width, original.height, |x, y| {
        if outlines && on_outline(displaced, x, y) {
            return DISPLACED_OUTLINE;
        }
        if outlines && on_outline(original, x, y) {
            return ORIGINAL_OUTLINE;
        }
        match (original.covered(x, y), displaced.covered(x, y)) {
            (true, true) => displaced.get(x, y) * 0.6,
            (false, true) => GAINED,
            (true, false) => LOST,
            (false, false) => Vec3::splat(0.09),
        }
    })
}

/// A solid style of colour `c`.
pub fn style_of(c: Vec3, width: f32) -> Style {
    let [r, g, b] = to_rgb8(c);
    Style::solid([r, g, b, 255], width)
}

/// The screen positions (x, y) of a mesh's vertices in the lesson's frame.
pub fn screen_points(mesh: &Mesh, frame: &Frame) -> Vec<Vec2> {
    let clip_from_model = games101::matrices(frame).clip_from_model();
    mesh.positions
        .iter()
        .map(|p| {
            let q = clip_from_model * p.extend(1.0);
            screen_from_ndc(q.xyz() / q.w, frame.width, frame.height).truncate()
        })
        .collect()
}

/// The triangles that won at least one pixel of `rect`.
pub fn visible_triangles(fb: &Framebuffer, rect: PixelRect) -> Vec<usize> {
    let mut ids: Vec<usize> = (rect.y0..=rect.y1)
        .flat_map(|y| (rect.x0..=rect.x1).map(move |x| (x, y)))
        .filter_map(|(x, y)| usize::try_from(fb.id[fb.index(x, y)]).ok())
        .collect();
    ids.sort_unstable();
    ids.dedup();
    ids
}

/// A zoomed crop of `fb` with the edges of its visible triangles (thin), and optionally the
/// edges of a coarser mesh's visible triangles (yellow, with vertices) and an outline (cyan).
pub fn wire_panel(
    fb: &Framebuffer,
    mesh: &Mesh,
    frame: &Frame,
    rect: PixelRect,
    zoom: u32,
    extras: WireExtras,
) -> Overlay {
    let mut o = Overlay::zoomed(&fb.to_image(), rect, zoom);
    let pts = screen_points(mesh, frame);
    let thin = Style::solid([235, 235, 235, 170], 1.0);
    for t in visible_triangles(fb, rect) {
        o.polygon(&mesh.triangle(t).map(|i| pts[i]), thin, None);
    }
    if let Some((coarse, coarse_fb)) = extras.coarse {
        let pts = screen_points(coarse, frame);
        let ids = visible_triangles(coarse_fb, rect);
        for &t in &ids {
            o.polygon(&coarse.triangle(t).map(|i| pts[i]), Style::EDGE, None);
        }
        for &t in &ids {
            for i in coarse.triangle(t) {
                o.point(pts[i], 4.0, Style::EDGE);
            }
        }
    }
    if let Some(original) = extras.outline {
        draw_outline(&mut o, original, rect, style_of(ORIGINAL_OUTLINE, 3.0));
    }
    o
}

/// What a wire panel draws besides its own mesh.
#[derive(Clone, Copy, Default)]
pub struct WireExtras<'a> {
    /// A coarser mesh and its render, drawn in yellow.
    pub coarse: Option<(&'a Mesh, &'a Framebuffer)>,
    /// A coverage whose outline is drawn in cyan.
    pub outline: Option<&'a Framebuffer>,
}

/// `img` with lines of text on a strip below it, so the legend covers nothing.
pub fn with_lines_below(img: image::RgbaImage, lines: &[String]) -> image::RgbaImage {
    let strip_h = 12 + 24 * lines.len() as u32;
    let mut strip = Overlay::blank(img.width(), strip_h, [24, 24, 28], 1.0);
    strip.legend(&lines.iter().map(String::as_str).collect::<Vec<_>>());
    let mut out =
        image::RgbaImage::from_pixel(img.width(), img.height() + strip_h, image::Rgba([24, 24, 28, 255]));
    image::imageops::overlay(&mut out, &img, 0, 0);
    image::imageops::overlay(&mut out, &strip.into_image(), 0, img.height() as i64);
    out
}

/// Figure 6: two triangles sharing an edge, split by (7.4), with the counts of the real split.
pub fn midpoint_figure() -> Figure {
    let corners = [
        Vec3::new(0.0, 0.0, 0.0),
        Vec3::new(2.2, 0.2, 0.0),
        Vec3::new(0.7, 1.7, 0.0),
        Vec3::new(2.7, 1.9, 0.0),
    ];
    let mesh = Mesh {
        positions: corners.to_vec(),
        normals: vec![Vec3::Z; 4],
        triangles: vec![[0, 1, 2], [1, 3, 2]],
        ..Mesh::default()
    };
    let sub = subdivide(&mesh);
    let at = |p: Vec3| Vec2::new(50.0 + 150.0 * p.x, 45.0 + 150.0 * p.y);
    let mut o = Overlay::blank(560, 440, [24, 24, 28], 1.0);
    o.text_size = 15.0;
    let fills = [[235, 120, 80, 110], [235, 190, 70, 110], [200, 90, 140, 110], [250, 240, 200, 70]];
    let fills_b = [[80, 160, 235, 110], [80, 220, 190, 110], [130, 110, 235, 110], [200, 235, 250, 70]];
    for (k, t) in sub.triangles.iter().enumerate() {
        let p = t.map(|i| at(sub.positions[i as usize]));
        let fill = if k < 4 { fills[k] } else { fills_b[k - 4] };
        o.polygon(&p, Style::WIRE.with_width(1.5), Some(fill));
        o.label((p[0] + p[1] + p[2]) / 3.0, &format!("{}", k % 4 + 1), Anchor::Centre);
    }
    for t in &mesh.triangles {
        o.polygon(&t.map(|i| at(corners[i as usize])), Style::EDGE.with_width(2.5), None);
    }
    let names = ["a", "b", "c", "d"];
    for (i, p) in corners.iter().enumerate() {
        o.point(at(*p), 5.0, Style::EDGE);
        let anchor = if i == 0 || i == 2 { Anchor::AboveLeft } else { Anchor::AboveRight };
        o.label(at(*p), names[i], anchor);
    }
    let mid_names = ["m_ab", "m_bc", "m_ca", "m_bd", "m_dc"];
    for (k, p) in sub.positions[4..].iter().enumerate() {
        o.point(at(*p), 4.5, Style::MARK);
        let anchor = [
            Anchor::BelowRight,
            Anchor::BelowRight,
            Anchor::AboveLeft,
            Anchor::BelowRight,
            Anchor::AboveLeft,
        ][k];
        o.label(at(*p), mid_names[k], anchor);
    }
    o.ring(at(sub.positions[5]), 11.0, Style::MARK);
    let shared = edge_sharing(&sub, None);
    let lines = [
        t!("lesson7-drawing-midpoint-figure-1"),
        format!(
            "V' = V + E = {} + {} = {},  T' = 4T = 4·{} = {}",
            mesh.positions.len(),
            5,
            sub.positions.len(),
            mesh.triangles.len(),
            sub.triangles.len()
        ),
        t!(
            "lesson7-drawing-midpoint-figure-2",
            v1 = mesh.triangles.len(),
            edges = shared.edges,
            shared_by_two = shared.shared_by_two,
            open = shared.open
        ),
    ];
    o.legend(&lines.iter().map(String::as_str).collect::<Vec<_>>());
    let key: [(Swatch, &str); 6] = [
        (Swatch::Line(Style::EDGE.with_width(2.5)), &t!("lesson7-drawing-midpoint-figure-3")),
        (Swatch::Dot(Style::MARK), &t!("lesson7-drawing-midpoint-figure-4")),
        (Swatch::Ring(Style::MARK), &t!("lesson7-drawing-midpoint-figure-5")),
        (Swatch::Fill([150, 100, 80]), &t!("lesson7-drawing-midpoint-figure-6")),
        (Swatch::Fill([70, 110, 150]), &t!("lesson7-drawing-midpoint-figure-7")),
        (Swatch::Line(Style::WIRE), &t!("lesson7-drawing-midpoint-figure-8")),
    ];
    let picture = with_key(&o.into_image(), &key);
    Figure {
        file: "lesson7_midpoint_rule.png".into(),
        title: t!("lesson7-drawing-midpoint-figure-9"),
        caption: t!("lesson7-drawing-midpoint-figure-10"),
        tags: vec!["7.4"],
        numbers: vec![
            Number::new(
                t!("lesson7-drawing-midpoint-figure-11"),
                format!("{} → {}", mesh.positions.len(), sub.positions.len()),
            ),
            Number::new(
                t!("lesson7-drawing-midpoint-figure-12"),
                format!("{} → {}", mesh.triangles.len(), sub.triangles.len()),
            ),
            Number::new(t!("lesson7-drawing-midpoint-figure-13"), 5),
            Number::new(t!("lesson7-drawing-midpoint-figure-14"), shared.edges),
        ],
        picture: Picture::Png(picture),
    }
}

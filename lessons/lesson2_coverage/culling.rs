//! Back-face culling (2.10): the winding of a triangle on screen is the sign of its doubled
//! area E_ab(c), the denominator of (2.2). A closed mesh whose triangles are listed
//! counter-clockwise seen from outside shows its back faces clockwise, and the rasterizer's
//! `Cull::Back` drops them before the scan. Culling halves the work; it does not replace the
//! depth test.

use crate::t;
use glam::{Vec2, Vec3};

use super::zbuffer::Painter;
use crate::figure::{panels, with_key, Panel, Swatch, BACKGROUND};
use crate::framebuffer::Framebuffer;
use crate::games101;
use crate::lesson::{Figure, Number};
use crate::mesh::Mesh;
use crate::overlay::{Anchor, Overlay, Style};
use crate::pipeline::{triangles, vertex_stage};
use crate::raster::{draw, prepare, ClipVertex, Cull, DrawStats, RasterSettings};
use crate::stages::{Reference, Stages};

/// Front faces (counter-clockwise on screen) and back faces (clockwise).
pub const FRONT: [u8; 3] = [70, 200, 110];
/// The colour of back faces.
pub const BACK: [u8; 3] = [230, 70, 70];

/// The clip-space triangles of the model with the course's camera, and for each whether it is
/// wound counter-clockwise on screen (front-facing), from the rasterizer's own `prepare`.
pub fn model_triangles(mesh: &Mesh, size: (u32, u32)) -> (Vec<[ClipVertex; 3]>, Vec<bool>) {
    let m = games101::matrices(&games101::Frame::fitted(mesh, size));
    let vertices = vertex_stage(mesh, &m);
    let tris: Vec<[ClipVertex; 3]> = triangles(mesh, &vertices).collect();
    let front = tris
        .iter()
        .map(|t| match prepare(t, size.0, size.1, Cull::None) {
            // (2.10) the winding: the sign of E_ab(c), the doubled signed area.
            Ok((pieces, _)) => pieces[0].screen.area2 > 0.0,
            Err(_) => false,
        })
        .collect();
    (tris, front)
}

/// The model drawn with `stages` and `cull`, each pixel the colour of its winner's winding,
/// shaded by its view-space normal so that the shape reads.
pub fn draw_windings<S: Stages>(
    stages: &S,
    tris: &[[ClipVertex; 3]],
    front: &[bool],
    size: (u32, u32),
    cull: Cull,
) -> (Framebuffer, DrawStats) {
    let mut fb = Framebuffer::new(size.0, size.1);
    fb.clear_color(Vec3::from(BACKGROUND.map(|c| c as f32 / 255.0)));
    let settings = RasterSettings { cull, ..Default::default() };
    let stats = draw(stages, &mut fb, tris.iter().copied(), &settings, |frag| {
        let c = if front[frag.triangle] { FRONT } else { BACK };
        let shade = 0.35 + 0.65 * frag.varyings.normal.normalize_or_zero().z.abs();
        Vec3::from(c.map(|v| v as f32 / 255.0)) * shade
    });
    (fb, stats)
}

/// A panel of two triangles, one counter-clockwise and one clockwise, with arrows a → b → c.
fn winding_diagram(size: (u32, u32)) -> image::RgbaImage {
    let (w, h) = (size.0 as f32, size.1 as f32);
    let mut ov = Overlay::blank(size.0, size.1, BACKGROUND, 1.0);
    ov.text_size = 13.0;
    let s = w.min(h * 1.6) / 4.2;
    let mid = h * 0.45;
    let ccw = [
        Vec2::new(w * 0.1, mid - s * 0.6),
        Vec2::new(w * 0.1 + s * 1.4, mid - s * 0.6),
        Vec2::new(w * 0.1 + s * 0.5, mid + s * 0.8),
    ];
    let cw = ccw.map(|p| Vec2::new(w - p.x, p.y));
    for (tri, fill, text) in [
        (ccw, FRONT, t!("lesson2-culling-winding-diagram-1")),
        (cw, BACK, t!("lesson2-culling-winding-diagram-2")),
    ] {
        ov.polygon(&tri, Style::solid([255, 255, 255, 200], 1.0), Some([fill[0], fill[1], fill[2], 110]));
        for k in 0..3 {
            let (a, b) = (tri[k], tri[(k + 1) % 3]);
            ov.arrow(a + (b - a) * 0.15, a + (b - a) * 0.8, Style::solid([255, 255, 255, 255], 2.0));
        }
        let centroid = (tri[0] + tri[1] + tri[2]) / 3.0;
        for (k, name) in ["a", "b", "c"].iter().enumerate() {
            let out = (tri[k] - centroid).normalize_or_zero();
            ov.label(tri[k] + out * 12.0, name, Anchor::Centre);
        }
        let (x, _) = ov.to_canvas(Vec2::new(tri[0].x.min(tri[1].x), 0.0));
        let (_, y) = ov.to_canvas(Vec2::new(0.0, mid - s * 0.6));
        let tw = crate::text::measure(&text, 13.0).0;
        let x = if tri == cw { (w - tw - 8.0).max(0.0) } else { x.max(4.0) };
        // The two captions on separate lines, so they never run into each other.
        let dy = if tri == cw { 46.0 } else { 26.0 };
        ov.text_box(x, y + dy, &text, [240, 240, 240, 255]);
    }
    ov.into_image()
}

/// Figure: windings on screen, the back faces culled, and the depth test still needed.
pub fn figure(mesh: &Mesh, name: &str, size: (u32, u32)) -> Figure {
    let (tris, front) = model_triangles(mesh, size);
    let (all, all_stats) = draw_windings(&Painter, &tris, &front, size, Cull::None);
    let (culled, culled_stats) = draw_windings(&Painter, &tris, &front, size, Cull::Back);
    let (right, right_stats) = draw_windings(&Reference, &tris, &front, size, Cull::Back);
    let (plain, plain_stats) = draw_windings(&Reference, &tris, &front, size, Cull::None);
    let n_front = front.iter().filter(|&&f| f).count();
    let same = right.id.iter().zip(&plain.id).filter(|(a, b)| a != b).count();
    let wrong_without_depth = culled.id.iter().zip(&right.id).filter(|(a, b)| a != b).count();
    let picture = with_key(
        &panels(
            &[
                Panel::rgb(&all.to_image(), t!("lesson2-culling-figure-1")),
                Panel::rgb(
                    &culled.to_image(),
                    t!("lesson2-culling-figure-2", wrong_without_depth = wrong_without_depth),
                ),
                Panel::rgb(&right.to_image(), t!("lesson2-culling-figure-3")),
                Panel::new(winding_diagram(size), t!("lesson2-culling-figure-4")),
            ],
            2,
        ),
        &[
            (Swatch::Fill(FRONT), t!("lesson2-culling-figure-5")),
            (Swatch::Fill(BACK), t!("lesson2-culling-figure-6")),
            (Swatch::Line(Style::solid([255, 255, 255, 255], 2.0)), "a → b → c".to_string()),
        ],
    );
    Figure::png(
        "lesson2_culling.png",
        t!("lesson2-culling-figure-7"),
        t!(
            "lesson2-culling-figure-8",
            name = name,
            v2 = tris.len(),
            culled = culled_stats.culled,
            wrong_without_depth = wrong_without_depth,
            same = same,
            fragments = right_stats.fragments,
            fragments2 = plain_stats.fragments
        ),
        &["2.10", "2.7"],
        vec![
            Number::new(t!("lesson2-culling-figure-9"), tris.len()),
            Number::new(t!("lesson2-culling-figure-10"), n_front),
            Number::new(t!("lesson2-culling-figure-11"), culled_stats.culled),
            Number::new(
                t!("lesson2-culling-figure-12"),
                format!("{} / {}", right_stats.fragments, all_stats.fragments),
            ),
            Number::new(t!("lesson2-culling-figure-13"), same),
        ],
        picture,
    )
}

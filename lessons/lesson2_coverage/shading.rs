//! Figure 2: the triangle shaded by its barycentric coordinates, (α, β, γ) as (red, green,
//! blue), drawn by the library's `draw` at a normal size, with the vertices labelled and a
//! point rebuilt from its coordinates (2.4).

use crate::stages::Reference;
use crate::t;
use glam::Vec2;

use super::grid::{corners, short};
use super::scene::Scene;
use crate::figure::{panels, Panel};
use crate::framebuffer::Framebuffer;
use crate::lesson::{Figure, Number, Picture};
use crate::overlay::{Anchor, Overlay, Style};
use crate::raster::{draw, ClipVertex, DrawStats, RasterSettings};

/// Draws `triangles` with the colour of each fragment set to its screen-space (α, β, γ).
pub fn barycentric_frame(width: u32, height: u32, triangles: &[[ClipVertex; 3]]) -> (Framebuffer, DrawStats) {
    let mut fb = Framebuffer::new(width, height);
    // (2.2) the fragment's barycentrics, straight from the rasterizer, as a colour.
    let stats = draw(&Reference, &mut fb, triangles.iter().copied(), &RasterSettings::default(), |frag| {
        frag.bary_screen
    });
    (fb, stats)
}

/// The largest |α + β + γ − 1| and |α·a + β·b + γ·c − p| (pixels) over every covered centre.
pub fn identity_errors(scene: &Scene) -> (f32, f32, usize) {
    let (mut sum_err, mut rebuild_err, mut n) = (0f32, 0f32, 0usize);
    for tri in &scene.triangles {
        let [a, b, c] = corners(tri);
        tri.for_each_covered(scene.width, scene.height, |x, y, bary| {
            let (alpha, beta, gamma) = (bary.x, bary.y, bary.z);
            let p = Vec2::new(x as f32 + 0.5, y as f32 + 0.5);
            sum_err = sum_err.max((alpha + beta + gamma - 1.0).abs());
            // (2.4) the point rebuilt from its barycentrics.
            let rebuilt = alpha * a + beta * b + gamma * c;
            rebuild_err = rebuild_err.max(rebuilt.distance(p));
            n += 1;
        });
    }
    (sum_err, rebuild_err, n)
}

/// Figure 2 and its numbers.
pub fn figure(size: (u32, u32), triangles: &[[ClipVertex; 3]], learner: bool) -> (Figure, Vec<Number>) {
    let (width, height) = size;
    let (fb, stats) = barycentric_frame(width, height, triangles);
    let scene = Scene::from_clip(&t!("lesson2-shading-figure-1"), width, height, triangles);
    let zoom = (480 / width.max(height)).clamp(1, 8);
    let mut ov = Overlay::from_framebuffer(&fb, zoom);
    for tri in scene.triangles.iter().take(500) {
        ov.polygon(&corners(tri), Style::WIRE, None);
    }
    let (sum_err, rebuild_err, n) = identity_errors(&scene);
    let mut numbers = vec![
        Number::new(t!("lesson2-shading-figure-2"), stats.fragments),
        Number::new(t!("lesson2-shading-figure-3"), format!("{sum_err:.1e}")),
        Number::new(
            t!("lesson2-shading-figure-4"),
            t!("lesson2-shading-figure-5", rebuild_err = format!("{:.1e}", rebuild_err), n = n),
        ),
    ];
    if let Some((k, _)) = scene.focus() {
        let tri = &scene.triangles[k];
        let [a, b, c] = corners(tri);
        ov.polygon(&[a, b, c], Style::WIRE.with_width(1.5), None);
        let centroid = (a + b + c) / 3.0;
        for (v, text) in [
            (a, t!("lesson2-shading-figure-6")),
            (b, t!("lesson2-shading-figure-7")),
            (c, t!("lesson2-shading-figure-8")),
        ] {
            let out = (v - centroid).normalize_or_zero();
            ov.point(v, 4.0, Style::MARK.with_width(1.0));
            let anchor = if out.x >= 0.0 {
                if out.y >= 0.0 {
                    Anchor::AboveRight
                } else {
                    Anchor::BelowRight
                }
            } else {
                Anchor::AboveLeft
            };
            ov.label(v, &text, anchor);
        }
        // (2.4) a point made from chosen weights, and the library's barycentrics of it.
        let (alpha, beta, gamma) = (0.2, 0.5, 0.3);
        let p = alpha * a + beta * b + gamma * c;
        let back = tri.barycentric(p);
        ov.ring(p, 5.0, Style::solid([255, 255, 255, 255], 2.0));
        ov.label(
            p,
            &format!("p = .2a + .5b + .3c → α{} β{} γ{}", short(back.x), short(back.y), short(back.z)),
            Anchor::BelowRight,
        );
        ov.ring(centroid, 5.0, Style::solid([30, 30, 30, 255], 2.0));
        let third = tri.barycentric(centroid);
        ov.label(
            centroid,
            &t!("lesson2-shading-figure-9", v1 = short(third.x), v2 = short(third.y), v3 = short(third.z)),
            Anchor::AboveLeft,
        );
        numbers.push(Number::new(
            t!("lesson2-shading-figure-10"),
            format!("({:.6}, {:.6}, {:.6})", third.x, third.y, third.z),
        ));
        numbers.push(Number::new(
            t!("lesson2-shading-figure-11"),
            format!("({:.6}, {:.6}, {:.6})", back.x, back.y, back.z),
        ));
    }
    let which = if learner { t!("lesson2-shading-figure-12") } else { t!("lesson2-shading-figure-13") };
    let caption = t!(
        "lesson2-shading-figure-14",
        which = which,
        width = width,
        height = height,
        v4 = if zoom > 1 { t!("lesson2-figure-barycentric-shown", zoom = zoom) } else { String::new() }
    );
    let picture = panels(&[Panel::new(ov.into_image(), t!("lesson2-shading-figure-15"))], 1);
    let fig = Figure {
        file: "lesson2_barycentric.png".into(),
        title: t!("lesson2-shading-figure-16"),
        caption,
        tags: vec!["2.2", "2.4"],
        numbers: numbers.clone(),
        picture: Picture::Png(picture),
    };
    (fig, numbers)
}

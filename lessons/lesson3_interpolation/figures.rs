//! The lesson's pictures. Each takes the renders and measurements and returns a finished
//! figure: picture, title, caption, formula tags and key numbers.

use glam::{Vec2, Vec3};
use image::{DynamicImage, RgbImage, RgbaImage};

use super::measure::{Line, PlaneErrors};
use super::model::{ModelRender, ModelSample};
use super::scene::{with_sky, PlaneRender, PlaneScene};
use crate::figure::{format_number, heatmap, panels, with_colorbar, Panel};
use crate::lesson::{Figure, Number};
use crate::overlay::{Anchor, Overlay, Style};

/// Everything the plane figures need.
pub struct PlaneRun<'a> {
    /// The grazing quad.
    pub scene: &'a PlaneScene,
    /// Rendered with (3.1).
    pub naive: &'a PlaneRender,
    /// Rendered with (3.2).
    pub correct: &'a PlaneRender,
    /// The errors of the correct render (its samples hold both modes).
    pub errors: &'a PlaneErrors,
    /// plane.obj (16 × 16 quads) rendered naively, and its errors.
    pub tessellated: (&'a PlaneRender, &'a PlaneErrors),
    /// The texture's size, for errors in texels.
    pub texels: (u32, u32),
    /// The row that figure 3 follows.
    pub row: Line,
    /// The column that figures 3 and 7 follow.
    pub column: Line,
}

fn rgb(img: &RgbaImage) -> RgbImage {
    DynamicImage::ImageRgba8(img.clone()).to_rgb8()
}

/// Draws the triangles' edges (dashed, thin) over an overlay.
fn draw_edges(o: &mut Overlay, scene: &PlaneScene, style: Style) {
    for t in scene.screen_triangles() {
        o.polygon(&t, style, None);
    }
}

const EDGE_DASHED: Style = Style { rgba: [255, 220, 60, 230], width: 1.5, dashed: true };

/// Figure 1: the checkerboard both ways, and naively on a finely tessellated plane.
pub fn checkers(run: &PlaneRun) -> Figure {
    let scene = run.scene;
    let tri = scene.clip_triangles();
    let corners = scene.screen_triangles();
    let panel = |render: &PlaneRender, with_w: bool| {
        let img = with_sky(render);
        // A small image is shown enlarged, so the corners' labels have room beside their dots.
        let mut o = Overlay::from_image(&img, (200 / img.width().max(1)).clamp(1, 4));
        o.text_size = 13.0;
        if with_w {
            draw_edges(&mut o, scene, EDGE_DASHED);
            // Label each corner with its w: the corners' w differ, so the weights must too.
            let mut seen: Vec<Vec2> = Vec::new();
            for (t, screen) in tri.iter().zip(&corners) {
                for (v, p) in t.iter().zip(screen) {
                    if seen.iter().any(|q| q.distance(*p) < 1.0) {
                        continue;
                    }
                    seen.push(*p);
                    let anchor =
                        if p.y < scene.height as f32 * 0.3 { Anchor::BelowRight } else { Anchor::AboveRight };
                    o.point(*p, 3.0, Style::EDGE);
                    o.label(*p, &format!("w = {}", format_number(v.p_clip.w)), anchor);
                }
            }
        }
        o.into_image()
    };
    let (tess, tess_errors) = run.tessellated;
    let picture = panels(
        &[
            Panel::new(panel(run.naive, true), "naive (3.1): α·uv0 + β·uv1 + γ·uv2"),
            Panel::new(panel(run.correct, true), "perspective-correct (3.2)"),
            Panel::new(panel(tess, false), "naive, plane.obj (512 triangles)"),
        ],
        3,
    );
    let e = run.errors;
    Figure::png(
        "lesson3_checkers.png",
        "The checkerboard at a grazing angle, naive and perspective-correct",
        format!(
            "The same two triangles (dashed: their edges; dots: the corners with their clip w = −z_view, \
             the depth in front of the camera) textured with uv interpolated by (3.1) and by (3.2). \
             Naively each triangle is mapped affinely: the checker lines stay straight inside a \
             triangle and kink where they cross the diagonal, and the squares do not shrink with \
             distance. Divided by w, the lines run straight across both triangles. Right: naive \
             interpolation on plane.obj's 512 small triangles: the kinks are still there, only \
             smaller (the PlayStation's workaround). Worst naive error: {} uv with 2 triangles, {} uv \
             with 512.",
            format_number(e.naive_max as f32),
            format_number(tess_errors.naive_max as f32)
        ),
        &["3.1", "3.2"],
        vec![
            Number::new(
                "naive max error (2 triangles)",
                format!(
                    "{} uv = {} texels",
                    format_number(e.naive_max as f32),
                    format_number(e.naive_max_texels as f32)
                ),
            ),
            Number::new(
                "naive max error (512 triangles)",
                format!(
                    "{} uv = {} texels",
                    format_number(tess_errors.naive_max as f32),
                    format_number(tess_errors.naive_max_texels as f32)
                ),
            ),
            Number::new("corrected max error", format!("{} uv", format_number(e.correct_max as f32))),
        ],
        picture,
    )
}

/// Figure 2: |naive − correct| in uv over the plane.
pub fn error_map(run: &PlaneRun) -> Figure {
    let (scene, r, e) = (run.scene, run.correct, run.errors);
    let range = (0.0, (e.naive_vs_correct_max as f32).max(1e-6));
    let ws = scene.clip_vertices().iter().map(|v| v.p_clip.w).collect::<Vec<_>>();
    let (w_min, w_max) =
        (ws.iter().copied().fold(f32::INFINITY, f32::min), ws.iter().copied().fold(0.0, f32::max));
    let heat = heatmap(r.fb.width, r.fb.height, range, |x, y| {
        r.at(x, y).map(|s| (s.uv_naive - s.uv_correct).length())
    });
    let mut o = Overlay::from_image(&heat, 1);
    o.text_size = 13.0;
    draw_edges(&mut o, scene, Style::WIRE.with_width(1.5));
    let worst = Vec2::new(e.naive_worst.0 as f32 + 0.5, e.naive_worst.1 as f32 + 0.5);
    o.ring(worst, 6.0, Style::EDGE_2);
    o.legend(&[&format!(
        "ring: the worst pixel, {} uv = {} texels",
        format_number(e.naive_max as f32),
        format_number(e.naive_max_texels as f32)
    )]);
    let picture = with_colorbar(&rgb(&o.into_image()), range, "|Δuv| (uv)");
    Figure::png(
        "lesson3_error_map.png",
        "How wrong the naive uv is",
        format!(
            "|uv_naive − uv_correct| at every covered pixel, in uv units (the colour bar; 1 uv = {} \
             texels of the {}×{} texture). The error is zero at the four corners, where both \
             modes give the vertex values, and largest along the diagonal: that edge joins the \
             nearest and the farthest corner (w = {} and {}, figure 1), and the naive weights \
             run along it evenly in screen space. White: the triangles' edges; ring: the worst \
             pixel. Mean {} uv = {} texels over {} covered pixels.",
            run.texels.0,
            run.texels.0,
            run.texels.1,
            format_number(w_min),
            format_number(w_max),
            format_number(e.naive_mean as f32),
            format_number(e.naive_mean_texels as f32),
            e.covered
        ),
        &["3.1", "3.2"],
        vec![
            Number::new(
                "max |naive − correct|",
                format!("{} uv", format_number(e.naive_vs_correct_max as f32)),
            ),
            Number::new(
                "mean naive error",
                format!(
                    "{} uv = {} texels",
                    format_number(e.naive_mean as f32),
                    format_number(e.naive_mean_texels as f32)
                ),
            ),
        ],
        picture,
    )
}

/// A value range over covered pixels, never empty.
fn value_range(values: impl Iterator<Item = f32>) -> (f32, f32) {
    let (lo, hi) = values.fold((f32::INFINITY, f32::NEG_INFINITY), |(a, b), v| (a.min(v), b.max(v)));
    if !lo.is_finite() {
        (0.0, 1.0)
    } else if hi <= lo {
        (lo, lo + 1e-6)
    } else {
        (lo, hi)
    }
}

/// Figure 4: the view depth Z (3.3), the error of interpolating w naively, and z_ndc (3.4).
pub fn depth(run: &PlaneRun) -> Figure {
    let (r, e) = (run.correct, run.errors);
    let (w, h) = (r.fb.width, r.fb.height);
    let z_range = value_range(r.covered().map(|(_, _, s)| s.view_depth));
    let z = heatmap(w, h, z_range, |x, y| r.at(x, y).map(|s| s.view_depth));
    let rel = |s: &super::scene::Sample| 100.0 * (s.naive_depth - s.view_depth).abs() / s.view_depth;
    let rel_range = value_range(r.covered().map(|(_, _, s)| rel(s)).chain([0.0]));
    let naive = heatmap(w, h, rel_range, |x, y| r.at(x, y).map(rel));
    let ndc_range = value_range(r.covered().map(|(_, _, s)| s.z_ndc));
    let ndc = heatmap(w, h, ndc_range, |x, y| r.at(x, y).map(|s| s.z_ndc));
    // Z against the ray–plane depth, relative, in units of 1e-7 (float rounding).
    let z_error = |x: u32, y: u32| {
        let (s, exact) = (r.at(x, y)?, run.scene.exact(x, y)?);
        Some((1e7 * (s.view_depth as f64 - exact.view_depth).abs() / exact.view_depth) as f32)
    };
    let err_range = (0.0, (1e7 * e.depth_max_rel as f32).max(1e-3));
    let err = heatmap(w, h, err_range, z_error);
    let picture = panels(
        &[
            Panel::new(with_colorbar(&z, z_range, "Z (view units)"), "Z = 1/(α/w0 + β/w1 + γ/w2)  (3.3)"),
            Panel::new(
                with_colorbar(&err, err_range, "relative × 1e-7"),
                "|Z − Z_exact| / Z_exact (ray–plane)",
            ),
            Panel::new(with_colorbar(&naive, rel_range, "error (%)"), "α·w0 + β·w1 + γ·w2 as depth: error"),
            Panel::new(with_colorbar(&ndc, ndc_range, "z_ndc"), "z_ndc with screen weights (3.4)"),
        ],
        2,
    );
    Figure::png(
        "lesson3_depth.png",
        "Depth: view depth Z, naive w, and NDC z",
        format!(
            "Top left: the view depth Z (3.3) at each pixel, from {} to {} view units. Top right: \
             its relative difference from the ray–plane distance along −z, at most {} — float \
             rounding. Bottom left: interpolating w itself with the screen weights is wrong, by up \
             to {}%: w is not affine on screen, its reciprocal is. Bottom right: NDC z, interpolated \
             with the plain screen weights (3.4), is exact (to {}): it was divided by w already and \
             is affine on screen. It crowds toward +1 with distance, which is why depth-buffer \
             precision falls off far away.",
            format_number(z_range.0),
            format_number(z_range.1),
            format_number(e.depth_max_rel as f32),
            format_number(100.0 * e.naive_depth_max_rel as f32),
            format_number(e.z_ndc_max as f32)
        ),
        &["3.3", "3.4"],
        vec![
            Number::new(
                "Z range",
                format!("{} … {} view units", format_number(z_range.0), format_number(z_range.1)),
            ),
            Number::new("max relative error of Z", format_number(e.depth_max_rel as f32)),
            Number::new(
                "max relative error of naive w",
                format!("{}%", format_number(100.0 * e.naive_depth_max_rel as f32)),
            ),
            Number::new("max |z_ndc − exact|", format_number(e.z_ndc_max as f32)),
        ],
        picture,
    )
}

/// The four panels of a shading figure: naive, corrected, their difference, and how far the
/// naive shading point is off its pixel. Returns the picture and (max Δ colour, mean Δ colour,
/// max |Δp_view|, max naive offset, max corrected offset).
fn shading_panels(render: &ModelRender, edges: &[[Vec2; 3]]) -> (RgbaImage, [f32; 5]) {
    let (w, h) = (render.fb.width, render.fb.height);
    let background = Vec3::from(crate::figure::BACKGROUND.map(|c| c as f32 / 255.0));
    // The shading with the triangles' edges (dashed) drawn over it, when there are few.
    let shade = |f: &dyn Fn(&ModelSample) -> Vec3| {
        let img = crate::framebuffer::buffer_to_image(w, h, |x, y| render.at(x, y).map_or(background, f));
        let mut o = Overlay::from_image(&img, 1);
        for t in edges {
            o.polygon(t, EDGE_DASHED.with_width(1.0), None);
        }
        o.into_image()
    };
    // Compared as written: clamped to [0, 1], in 1/255.
    let diff = |s: &ModelSample| {
        255.0
            * (s.naive.clamp(Vec3::ZERO, Vec3::ONE) - s.correct.clamp(Vec3::ZERO, Vec3::ONE))
                .abs()
                .max_element()
    };
    let diff_range = value_range(render.covered().map(diff).chain([0.0]));
    let diff_map = heatmap(w, h, diff_range, |x, y| render.at(x, y).map(diff));
    let off_range = value_range(render.covered().map(|s| s.naive_offset_px).chain([0.0]));
    let off_map = heatmap(w, h, off_range, |x, y| render.at(x, y).map(|s| s.naive_offset_px));
    let n = render.covered().count().max(1) as f32;
    let mean_diff = render.covered().map(diff).sum::<f32>() / n;
    let max_p = render.covered().map(|s| s.p_difference).fold(0.0, f32::max);
    let max_correct_off = render.covered().map(|s| s.correct_offset_px).fold(0.0, f32::max);
    let picture = panels(
        &[
            Panel::new(shade(&|s| s.naive), "naive p_view and normal (3.1)"),
            Panel::new(shade(&|s| s.correct), "perspective-correct (3.2)"),
            Panel::new(
                with_colorbar(&diff_map, diff_range, "|Δ colour| (1/255)"),
                "difference of the two shadings",
            ),
            Panel::new(
                with_colorbar(&off_map, off_range, "offset (px)"),
                "naive p_view: distance off its pixel",
            ),
        ],
        2,
    );
    (picture, [diff_range.1, mean_diff, max_p, off_range.1, max_correct_off])
}

fn shading_numbers(v: [f32; 5]) -> Vec<Number> {
    vec![
        Number::new("max |Δ colour|", format!("{} / 255", format_number(v[0]))),
        Number::new("mean |Δ colour|", format!("{} / 255", format_number(v[1]))),
        Number::new("max |Δp_view|", format!("{} view units", format_number(v[2]))),
        Number::new("naive p_view off its pixel (max)", format!("{} px", format_number(v[3]))),
        Number::new("corrected p_view off its pixel (max)", format!("{} px", format_number(v[4]))),
    ]
}

/// Figure 5: a model shaded with naive and corrected view positions and normals.
pub fn model(render: &ModelRender, model_name: &str) -> Figure {
    let (picture, v) = shading_panels(render, &[]);
    Figure::png(
        "lesson3_model.png",
        "The forum's question on a model: interpolate the shading position how?",
        format!(
            "The shader gets the view-space position (GAMES101's interpolated_shadingcoords) — must \
             it be interpolated perspective-correctly too? Top: {model_name} shaded with Blinn-Phong \
             at the naive and at the corrected p_view and normal. Bottom left: their difference, at \
             most {} and on average {} of 255 — invisible, because its {} triangles are small, so \
             the w of their corners hardly differ. Bottom right: the naive p_view projects back up \
             to {} px away from the pixel it shades (the corrected one {} px): it is not on the \
             pixel's ray, so it is not the surface point seen there. Figure 7 asks the same of two \
             big triangles.",
            format_number(v[0]),
            format_number(v[1]),
            render.stats.triangles,
            format_number(v[3]),
            format_number(v[4])
        ),
        &["3.1", "3.2"],
        shading_numbers(v),
        picture,
    )
}

/// Figure 6: the two-triangle quad lit by a lamp just above it, shaded both ways.
pub fn quad_shading(render: &ModelRender, scene: &PlaneScene) -> Figure {
    let (picture, v) = shading_panels(render, &scene.screen_triangles());
    Figure::png(
        "lesson3_quad_shading.png",
        "The same question on two big triangles: the highlight moves",
        format!(
            "The quad of figure 1 (dashed: its two triangles), untextured, lit by a point light just \
             above it and shaded with Blinn-Phong at the naive and at the corrected p_view and \
             normal. With corners at very different w, the naive shading point lies far from the \
             surface point seen through the pixel (up to {} px away on screen, bottom right), so the \
             pool of light is drawn in the wrong place and stretched: up to {} of 255 apart. The \
             answer to the forum's question: yes, interpolate p_view (like every attribute) with \
             (3.2); the error is small on dense meshes and large on big triangles.",
            format_number(v[3]),
            format_number(v[0])
        ),
        &["3.1", "3.2"],
        shading_numbers(v),
        picture,
    )
}

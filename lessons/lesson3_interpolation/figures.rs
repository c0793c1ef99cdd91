//! The lesson's pictures. Each takes the renders and measurements and returns a finished
//! figure: picture, title, caption, formula tags and key numbers.

use crate::t;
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
            Panel::new(panel(run.naive, true), t!("lesson3-label-naive-uv")),
            Panel::new(panel(run.correct, true), t!("lesson3-label-corrected")),
            Panel::new(panel(tess, false), t!("lesson3-label-naive-plane-obj")),
        ],
        3,
    );
    let e = run.errors;
    Figure::png(
        "lesson3_checkers.png",
        t!("lesson3-figure-checkers-title"),
        t!(
            "lesson3-figure-checkers-caption",
            two = format_number(e.naive_max as f32),
            many = format_number(tess_errors.naive_max as f32)
        ),
        &["3.1", "3.2"],
        vec![
            Number::new(
                t!("lesson3-number-naive-max-2"),
                t!(
                    "lesson3-uv-texels",
                    uv = format_number(e.naive_max as f32),
                    texels = format_number(e.naive_max_texels as f32)
                ),
            ),
            Number::new(
                t!("lesson3-number-naive-max-512"),
                t!(
                    "lesson3-uv-texels",
                    uv = format_number(tess_errors.naive_max as f32),
                    texels = format_number(tess_errors.naive_max_texels as f32)
                ),
            ),
            Number::new(
                t!("lesson3-number-corrected-max"),
                t!("lesson3-uv", uv = format_number(e.correct_max as f32)),
            ),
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
    o.legend(&[&t!(
        "lesson3-label-worst-ring",
        uv = format_number(e.naive_max as f32),
        texels = format_number(e.naive_max_texels as f32)
    )]);
    let picture = with_colorbar(&rgb(&o.into_image()), range, &t!("lesson3-label-delta-uv"));
    Figure::png(
        "lesson3_error_map.png",
        t!("lesson3-figure-error_map-title"),
        t!(
            "lesson3-figure-error_map-caption",
            texels = run.texels.0,
            width = run.texels.0,
            height = run.texels.1,
            wmin = format_number(w_min),
            wmax = format_number(w_max),
            mean = format_number(e.naive_mean as f32),
            meantexels = format_number(e.naive_mean_texels as f32),
            covered = e.covered
        ),
        &["3.1", "3.2"],
        vec![
            Number::new(
                t!("lesson3-number-max-naive-correct"),
                t!("lesson3-uv", uv = format_number(e.naive_vs_correct_max as f32)),
            ),
            Number::new(
                t!("lesson3-number-mean-naive"),
                t!(
                    "lesson3-uv-texels",
                    uv = format_number(e.naive_mean as f32),
                    texels = format_number(e.naive_mean_texels as f32)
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
            Panel::new(
                with_colorbar(&z, z_range, &t!("lesson3-label-z-view-units")),
                t!("lesson3-label-z-formula"),
            ),
            Panel::new(
                with_colorbar(&err, err_range, &t!("lesson3-label-relative-1e7")),
                t!("lesson3-label-z-error"),
            ),
            Panel::new(
                with_colorbar(&naive, rel_range, &t!("lesson3-label-error-percent")),
                t!("lesson3-label-naive-w-depth"),
            ),
            Panel::new(with_colorbar(&ndc, ndc_range, "z_ndc"), t!("lesson3-label-z-ndc")),
        ],
        2,
    );
    Figure::png(
        "lesson3_depth.png",
        t!("lesson3-figure-depth-title"),
        t!(
            "lesson3-figure-depth-caption",
            zmin = format_number(z_range.0),
            zmax = format_number(z_range.1),
            zerror = format_number(e.depth_max_rel as f32),
            naive = format_number(100.0 * e.naive_depth_max_rel as f32),
            ndc = format_number(e.z_ndc_max as f32)
        ),
        &["3.3", "3.4"],
        vec![
            Number::new(
                t!("lesson3-number-z-range"),
                t!("lesson3-z-range-value", min = format_number(z_range.0), max = format_number(z_range.1)),
            ),
            Number::new(t!("lesson3-number-z-error"), format_number(e.depth_max_rel as f32)),
            Number::new(
                t!("lesson3-number-naive-w-error"),
                format!("{}%", format_number(100.0 * e.naive_depth_max_rel as f32)),
            ),
            Number::new(t!("lesson3-number-z-ndc-error"), format_number(e.z_ndc_max as f32)),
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
            Panel::new(shade(&|s| s.naive), t!("lesson3-label-naive-p-view")),
            Panel::new(shade(&|s| s.correct), t!("lesson3-label-corrected")),
            Panel::new(
                with_colorbar(&diff_map, diff_range, &t!("lesson3-label-delta-colour")),
                t!("lesson3-label-shading-difference"),
            ),
            Panel::new(
                with_colorbar(&off_map, off_range, &t!("lesson3-label-offset-px")),
                t!("lesson3-label-naive-offset"),
            ),
        ],
        2,
    );
    (picture, [diff_range.1, mean_diff, max_p, off_range.1, max_correct_off])
}

fn shading_numbers(v: [f32; 5]) -> Vec<Number> {
    vec![
        Number::new(t!("lesson3-number-max-delta-colour"), t!("lesson3-of-255", value = format_number(v[0]))),
        Number::new(
            t!("lesson3-number-mean-delta-colour"),
            t!("lesson3-of-255", value = format_number(v[1])),
        ),
        Number::new(
            t!("lesson3-number-max-delta-p-view"),
            t!("lesson3-view-units", value = format_number(v[2])),
        ),
        Number::new(t!("lesson3-number-naive-off"), t!("lesson3-px", value = format_number(v[3]))),
        Number::new(t!("lesson3-number-corrected-off"), t!("lesson3-px", value = format_number(v[4]))),
    ]
}

/// Figure 5: a model shaded with naive and corrected view positions and normals.
pub fn model(render: &ModelRender, model_name: &str) -> Figure {
    let (picture, v) = shading_panels(render, &[]);
    Figure::png(
        "lesson3_model.png",
        t!("lesson3-figure-model-title"),
        t!(
            "lesson3-figure-model-caption",
            model = model_name,
            max = format_number(v[0]),
            mean = format_number(v[1]),
            triangles = render.stats.triangles,
            naive = format_number(v[3]),
            corrected = format_number(v[4])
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
        t!("lesson3-figure-quad_shading-title"),
        t!("lesson3-figure-quad_shading-caption", offset = format_number(v[3]), max = format_number(v[0])),
        &["3.1", "3.2"],
        shading_numbers(v),
        picture,
    )
}

//! What the depth buffer holds: NDC z, (2.8), a hyperbola in the view depth d = −z_view; the
//! buffer of a model drawn with the course's camera, as an image; how finely one f32 step of z
//! resolves depth far away (2.9), and the z-fighting that follows when two surfaces are closer
//! than that.

use glam::{Mat4, Vec2, Vec3, Vec4};

use super::zbuffer::{depth_image, CLEARED};
use crate::figure::{colormap, heatmap, panels, with_colorbar, with_key, Panel, Swatch};
use crate::framebuffer::{to_rgb8, Framebuffer};
use crate::games101::{self, COURSE};
use crate::lesson::{Figure, Number};
use crate::lessons::lesson3_interpolation::chart::{Chart, Mark, Series};
use crate::mesh::Mesh;
use crate::overlay::Style;
use crate::pipeline::{triangles, vertex_stage};
use crate::raster::{draw, ClipVertex, RasterSettings};
use crate::stages::Reference;
use crate::transform::{perspective, Frustum};

/// (2.8) NDC z of a point at view depth `d` = −z_view = w in front of a camera with `near`,
/// `far`: the third row of (1.5) over w.
pub fn ndc_z(near: f32, far: f32, d: f32) -> f32 {
    let (n, f) = (near as f64, far as f64);
    // (2.8) z_ndc = (f + n)/(f − n) − 2fn/((f − n)·d)
    ((f + n) / (f - n) - 2.0 * f * n / ((f - n) * d as f64)) as f32
}

/// (2.8) solved for d: the view depth whose NDC z is `z`, d = 2fn / ((f + n) − z·(f − n)).
pub fn view_depth(near: f32, far: f32, z: f32) -> f32 {
    let (n, f, z) = (near as f64, far as f64, z as f64);
    (2.0 * f * n / ((f + n) - z * (f - n))) as f32
}

/// NDC z of view depth `d` through the pipeline's own projection (1.5) and divide (1.7).
pub fn ndc_z_of_the_pipeline(near: f32, far: f32, d: f32) -> f32 {
    let p: Mat4 = perspective(&Frustum::from_fov(COURSE.fov_y, 1.0, near, far));
    let c = p * Vec4::new(0.0, 0.0, -d, 1.0);
    c.z / c.w
}

/// The gap between `z` and the next f32 above it: the finest step a float depth buffer has there.
pub fn f32_step(z: f32) -> f32 {
    let next = f32::from_bits(if z >= 0.0 { z.to_bits() + 1 } else { z.to_bits() - 1 });
    (next - z).abs()
}

/// (2.9) The smallest depth difference one step `dz` of NDC z resolves at view depth `d`:
/// dz over the slope of (2.8), dz/dd = 2fn/((f − n)·d²).
pub fn depth_resolution(near: f32, far: f32, d: f32, dz: f32) -> f32 {
    let (n, f) = (near as f64, far as f64);
    // (2.9) Δd ≈ Δz · (f − n)·d² / (2fn)
    (dz as f64 * (f - n) * (d as f64).powi(2) / (2.0 * f * n)) as f32
}

/// The model drawn with the course's camera (near 0.1, far 50), keeping only depth.
pub fn model_depth(mesh: &Mesh, size: (u32, u32)) -> Framebuffer {
    let frame = games101::Frame::fitted(mesh, size);
    let m = games101::matrices(&frame);
    let vertices = vertex_stage(mesh, &m);
    let mut fb = Framebuffer::new(size.0, size.1);
    draw(&Reference, &mut fb, triangles(mesh, &vertices), &RasterSettings::default(), |_| Vec3::ONE);
    fb
}

fn finite_range(values: impl Iterator<Item = f32>) -> Option<(f32, f32)> {
    let (lo, hi) = values
        .filter(|v| v.is_finite())
        .fold((f32::INFINITY, f32::NEG_INFINITY), |(lo, hi), v| (lo.min(v), hi.max(v)));
    (lo <= hi).then_some((lo, hi))
}

/// Figure: the depth buffer of a model as an image, three ways.
pub fn buffer_figure(mesh: &Mesh, name: &str, size: (u32, u32)) -> Figure {
    let fb = model_depth(mesh, size);
    let (n, f) = (COURSE.near, COURSE.far);
    let covered = fb.depth.iter().filter(|z| z.is_finite()).count();
    let (z_lo, z_hi) = finite_range(fb.depth.iter().copied()).unwrap_or((0.0, 1.0));
    let (d_lo, d_hi) = (view_depth(n, f, z_lo), view_depth(n, f, z_hi));
    let at = |x: u32, y: u32| Some(fb.depth[fb.index(x, y)]).filter(|z| z.is_finite());
    let own = heatmap(fb.width, fb.height, (z_lo, z_hi), at);
    let linear = heatmap(fb.width, fb.height, (d_lo, d_hi), |x, y| at(x, y).map(|z| view_depth(n, f, z)));
    let slate = |img: image::RgbImage| {
        // Pixels with no fragment: the cleared +∞, in the same slate as the full-range panel.
        let mut img = img;
        for (x, row, p) in img.enumerate_pixels_mut() {
            if at(x, fb.height - 1 - row).is_none() {
                p.0 = CLEARED;
            }
        }
        img
    };
    let spread = (z_hi - z_lo) / 2.0 * 100.0;
    let picture = with_key(
        &panels(
            &[
                Panel::new(
                    with_colorbar(&depth_image(&fb), (-1.0, 1.0), "z_ndc"),
                    "z_ndc over all of [−1, 1]",
                ),
                Panel::new(with_colorbar(&slate(own), (z_lo, z_hi), "z_ndc"), "z_ndc over its own range"),
                Panel::new(with_colorbar(&slate(linear), (d_lo, d_hi), "d = −z_view"), "d from z_ndc, (2.8)"),
            ],
            3,
        ),
        &[
            (Swatch::Fill(CLEARED), "+∞: cleared (2.6), no fragment"),
            (Swatch::Fill(to_rgb8(colormap(0.0))), "smallest value of the bar: nearest"),
            (Swatch::Fill(to_rgb8(colormap(1.0))), "largest: farthest"),
        ],
    );
    Figure::png(
        "lesson2_depth_buffer.png",
        "The depth buffer as an image",
        format!(
            "{name} drawn with the course's camera (eye 10 units away, near {n}, far {f}), keeping at each pixel \
             the NDC z of the nearest fragment. Left: the buffer with the colour map over the whole range \
             [−1, 1]: the model is one flat colour, because all its depths lie in [{z_lo:.4}, {z_hi:.4}], \
             {spread:.2}% of the range, crowded toward +1 by the hyperbola (2.8). Middle: the same values over \
             their own range show the shape. Right: each z turned back into the view depth \
             d = 2fn/((f + n) − z·(f − n)), {d_lo:.2} to {d_hi:.2} units: the buffer holds enough to recover \
             it. Slate: +∞, the clear value, where no triangle drew."
        ),
        &["2.6", "2.8"],
        vec![
            Number::new("depth buffer: pixels with a fragment", format!("{covered} of {}", fb.depth.len())),
            Number::new("depth buffer: z_ndc range", format!("[{z_lo:.5}, {z_hi:.5}] ({spread:.2}% of [−1, 1])")),
            Number::new("depth buffer: view depth range", format!("[{d_lo:.3}, {d_hi:.3}]")),
        ],
        picture,
    )
}

/// Two parallel walls to the camera's right, both from depth 2 to 50: the wall at x = 1.2
/// and a poster `GAP` nearer the camera, drawn after it. The poster should hide the wall.
pub const WALL_X: f32 = 1.2;
/// The poster's distance in front of the wall, in view units.
pub const GAP: f32 = 2.0e-5;
/// The walls' depth span.
const DEPTHS: (f32, f32) = (2.0, 50.0);

fn wall(x: f32, flip: bool, clip_from_view: &Mat4) -> [[ClipVertex; 3]; 2] {
    let (d0, d1) = DEPTHS;
    let c = |y: f32, d: f32| ClipVertex {
        p_clip: *clip_from_view * Vec4::new(x, y, -d, 1.0),
        ..Default::default()
    };
    let (a, b, cc, e) = (c(-1.0, d0), c(-1.0, d1), c(1.0, d1), c(1.0, d0));
    // The two walls are split along different diagonals, so their rounding differs too.
    if flip {
        [[a, b, cc], [a, cc, e]]
    } else {
        [[a, b, e], [b, cc, e]]
    }
}

/// The walls drawn with the course's field of view and `near`, far 50: the wall blue, the
/// poster red. Returns the frame, and per pixel of the poster its view depth and whether the
/// wall wrongly shows there.
pub fn z_fighting(near: f32, size: (u32, u32)) -> (Framebuffer, Vec<(f32, bool)>) {
    let aspect = size.0 as f32 / size.1 as f32;
    let p = perspective(&Frustum::from_fov(COURSE.fov_y, aspect, near, COURSE.far));
    let back = wall(WALL_X, false, &p);
    let front = wall(WALL_X - GAP, true, &p);
    let mut fb = Framebuffer::new(size.0, size.1);
    fb.clear_color(Vec3::splat(0.09));
    let colour = |k: usize| if k < 2 { Vec3::new(0.25, 0.45, 0.95) } else { Vec3::new(0.9, 0.3, 0.25) };
    // Wall first, poster second: the poster replaces the wall only where its z is smaller (2.7).
    draw(&Reference, &mut fb, back.into_iter().chain(front), &RasterSettings::default(), |frag| {
        colour(frag.triangle)
    });
    let mut alone = Framebuffer::new(size.0, size.1);
    draw(&Reference, &mut alone, front, &RasterSettings::default(), |_| Vec3::ONE);
    let mut pixels = Vec::new();
    for i in 0..fb.depth.len() {
        if alone.id[i] >= 0 {
            let d = view_depth(near, COURSE.far, alone.depth[i]);
            pixels.push((d, fb.id[i] < 2));
        }
    }
    (fb, pixels)
}

/// The depth bands the z-fighting is counted in.
pub const BANDS: [(f32, f32); 4] = [(2.0, 5.0), (5.0, 10.0), (10.0, 20.0), (20.0, 50.0)];

/// Per band, (poster pixels, pixels where the wall shows through).
pub fn fighting_by_band(pixels: &[(f32, bool)]) -> Vec<(usize, usize)> {
    BANDS
        .iter()
        .map(|&(lo, hi)| {
            let inside = pixels.iter().filter(|(d, _)| *d >= lo && *d < hi);
            inside.fold((0, 0), |(n, w), (_, wrong)| (n + 1, w + *wrong as usize))
        })
        .collect()
}

fn band_text(counts: &[(usize, usize)]) -> String {
    BANDS
        .iter()
        .zip(counts)
        .map(|(&(lo, hi), &(n, w))| format!("d {lo}–{hi}: {w} of {n}"))
        .collect::<Vec<_>>()
        .join(", ")
}

/// Figure: NDC z against view depth for the course's near and far, the depth step of one f32
/// there, and z-fighting between two walls a hair apart.
pub fn precision_figure() -> Figure {
    let (n, f) = (COURSE.near, COURSE.far);
    let ds: Vec<f32> = (0..=400).map(|i| n + (f - n) * (i as f32 / 400.0).powi(2)).collect();
    let z_chart = Chart {
        size: (440, 300),
        x_label: "view depth d = −z_view".into(),
        y_label: "z_ndc".into(),
        series: vec![Series {
            label: format!("z_ndc, near {n}, far {f} (2.8)"),
            points: ds.iter().map(|&d| Vec2::new(d, ndc_z_of_the_pipeline(n, f, d))).collect(),
            style: Style::solid([90, 200, 255, 255], 2.5),
            mark: Mark::Line,
        }],
        x_marks: [0.9f32, 0.99]
            .iter()
            .map(|&z| (view_depth(n, f, z), format!("z = {z} at d = {:.2}", view_depth(n, f, z))))
            .collect(),
    };
    // The inset: the first few units of depth, where the curve does all its climbing and is
    // a near-vertical line at the full chart's scale.
    let zoom_to = 2.0 * view_depth(n, f, 0.9);
    let near_ds: Vec<f32> = (0..=200).map(|i| n + (zoom_to - n) * i as f32 / 200.0).collect();
    let zoom_chart = Chart {
        size: (440, 300),
        x_label: "view depth d = −z_view".into(),
        y_label: "z_ndc".into(),
        series: vec![Series {
            label: format!("z_ndc for d from {n} to {zoom_to:.1} (2.8)"),
            points: near_ds.iter().map(|&d| Vec2::new(d, ndc_z_of_the_pipeline(n, f, d))).collect(),
            style: Style::solid([90, 200, 255, 255], 2.5),
            mark: Mark::Line,
        }],
        x_marks: vec![
            (view_depth(n, f, 0.0), format!("z = 0 at d = {:.2}", view_depth(n, f, 0.0))),
            (view_depth(n, f, 0.9), format!("z = 0.9 at d = {:.2}", view_depth(n, f, 0.9))),
        ],
    };
    let step = |near: f32, d: f32| depth_resolution(near, f, d, f32_step(ndc_z(near, f, d)));
    let res_chart = Chart {
        size: (440, 300),
        x_label: "view depth d = −z_view".into(),
        y_label: "Δd: depth one f32 step of z_ndc spans".into(),
        series: vec![
            Series {
                label: format!("near {n} (the course's)"),
                points: ds.iter().map(|&d| Vec2::new(d, step(n, d))).collect(),
                style: Style::solid([255, 140, 50, 255], 2.5),
                mark: Mark::Line,
            },
            Series {
                label: "near 1".into(),
                points: ds.iter().filter(|&&d| d >= 1.0).map(|&d| Vec2::new(d, step(1.0, d))).collect(),
                style: Style::solid([120, 230, 140, 255], 2.5),
                mark: Mark::Line,
            },
        ],
        x_marks: vec![],
    };
    let size = (440, 300);
    let (course, course_px) = z_fighting(n, size);
    let (pushed, pushed_px) = z_fighting(1.0, size);
    let (bands_course, bands_pushed) = (fighting_by_band(&course_px), fighting_by_band(&pushed_px));
    let wrong = |px: &[(f32, bool)]| px.iter().filter(|p| p.1).count();
    let picture = with_key(
        &panels(
            &[
                Panel::new(z_chart.draw(), "(2.8) z_ndc against view depth"),
                Panel::new(zoom_chart.draw(), format!("zoomed: d from {n} to {zoom_to:.1}")),
                Panel::new(res_chart.draw(), "(2.9) what one f32 step of z resolves"),
                Panel::rgb(
                    &course.to_image(),
                    format!("near {n}: the wall shows through ({} px)", wrong(&course_px)),
                ),
                Panel::rgb(&pushed.to_image(), format!("near 1: {} px", wrong(&pushed_px))),
            ],
            3,
        ),
        &[
            (Swatch::Fill([230, 77, 64]), "the poster, drawn second, should hide the wall"),
            (Swatch::Fill([64, 115, 242]), "the wall, behind it by 2e-5: seen = z-fighting"),
        ],
    );
    let (d0, d9, d99) = (view_depth(n, f, 0.0), view_depth(n, f, 0.9), view_depth(n, f, 0.99));
    Figure::png(
        "lesson2_z_precision.png",
        "z_ndc is not linear in depth: precision far away, and z-fighting",
        format!(
            "Top left: NDC z of a point at view depth d, through the pipeline's projection with the course's \
             near {n} and far {f}. It is (2.8), a hyperbola: half of [−1, 1] is used up by d = {d0:.3}, z = 0.9 \
             is reached at d = {d9:.2} and 0.99 at d = {d99:.1}; everything beyond shares the last 1%. Top middle: \
             the same curve for d up to {zoom_to:.1}, where it does all its climbing. Top right: \
             the depth difference that one step of an f32 z spans, (2.9): it grows as d², to {:.1e} at d = {f} \
             with near {n}; moving the near plane out to 1 makes it about ten times finer. Bottom: a red poster \
             {GAP:e} in front of a blue wall, both from depth 2 to 50 on the right, drawn wall first. Where the \
             two depths differ by less than the rounding of z, the test (2.7) picks at random and the wall shows \
             through (z-fighting): wall pixels per poster pixels, with near {n}: {}; with near 1: {}.",
            step(n, f),
            band_text(&bands_course),
            band_text(&bands_pushed)
        ),
        &["2.8", "2.9"],
        vec![
            Number::new(format!("z_ndc = 0 at d (near {n}, far {f})"), format!("{d0:.4} = 2fn/(f + n)")),
            Number::new("z_ndc = 0.9 at d", format!("{d9:.3}")),
            Number::new("z_ndc = 0.99 at d", format!("{d99:.2}")),
            Number::new(format!("Δd of one f32 step at d = {f}, near {n}"), format!("{:.2e}", step(n, f))),
            Number::new(format!("Δd of one f32 step at d = {f}, near 1"), format!("{:.2e}", step(1.0, f))),
            Number::new(format!("z-fighting, near {n} (wall px of poster px)"), band_text(&bands_course)),
            Number::new("z-fighting, near 1", band_text(&bands_pushed)),
        ],
        picture,
    )
}

//! What the depth buffer holds: NDC z, (2.8), a hyperbola in the view depth d = −z_view; the
//! buffer of a model drawn with the course's camera, as an image; how finely one f32 step of z
//! resolves depth far away (2.9), and the z-fighting that follows when two surfaces are closer
//! than that.

use crate::t;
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
                    t!("lesson2-depth-buffer-figure-1"),
                ),
                Panel::new(
                    with_colorbar(&slate(own), (z_lo, z_hi), "z_ndc"),
                    t!("lesson2-depth-buffer-figure-2"),
                ),
                Panel::new(
                    with_colorbar(&slate(linear), (d_lo, d_hi), "d = −z_view"),
                    t!("lesson2-depth-buffer-figure-4"),
                ),
            ],
            3,
        ),
        &[
            (Swatch::Fill(CLEARED), t!("lesson2-depth-buffer-figure-5")),
            (Swatch::Fill(to_rgb8(colormap(0.0))), t!("lesson2-depth-buffer-figure-6")),
            (Swatch::Fill(to_rgb8(colormap(1.0))), t!("lesson2-depth-buffer-figure-7")),
        ],
    );
    Figure::png(
        "lesson2_depth_buffer.png",
        t!("lesson2-depth-buffer-figure-8"),
        t!(
            "lesson2-depth-buffer-figure-9",
            name = name,
            n = n,
            f = f,
            z_lo = format!("{:.4}", z_lo),
            z_hi = format!("{:.4}", z_hi),
            spread = format!("{:.2}", spread),
            d_lo = format!("{:.2}", d_lo),
            d_hi = format!("{:.2}", d_hi)
        ),
        &["2.6", "2.8"],
        vec![
            Number::new(
                t!("lesson2-depth-buffer-figure-10"),
                t!("lesson2-depth-buffer-figure-11", covered = covered, v2 = fb.depth.len()),
            ),
            Number::new(
                t!("lesson2-depth-buffer-figure-12"),
                t!(
                    "lesson2-depth-buffer-figure-13",
                    z_lo = format!("{:.5}", z_lo),
                    z_hi = format!("{:.5}", z_hi),
                    spread = format!("{:.2}", spread)
                ),
            ),
            Number::new(
                t!("lesson2-depth-buffer-figure-14"),
                t!(
                    "lesson2-depth-buffer-figure-15",
                    d_lo = format!("{:.3}", d_lo),
                    d_hi = format!("{:.3}", d_hi)
                ),
            ),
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
        .map(|(&(lo, hi), &(n, w))| t!("lesson2-depth-band-text-1", lo = lo, hi = hi, w = w, n = n))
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
        x_label: t!("lesson2-depth-precision-figure-1"),
        y_label: "z_ndc".into(),
        series: vec![Series {
            label: t!("lesson2-depth-precision-figure-2", n = n, f = f),
            points: ds.iter().map(|&d| Vec2::new(d, ndc_z_of_the_pipeline(n, f, d))).collect(),
            style: Style::solid([90, 200, 255, 255], 2.5),
            mark: Mark::Line,
        }],
        x_marks: [0.9f32, 0.99]
            .iter()
            .map(|&z| {
                (
                    view_depth(n, f, z),
                    t!("lesson2-depth-precision-figure-3", z = z, v2 = format!("{:.2}", view_depth(n, f, z))),
                )
            })
            .collect(),
    };
    // The inset: the first few units of depth, where the curve does all its climbing and is
    // a near-vertical line at the full chart's scale.
    let zoom_to = 2.0 * view_depth(n, f, 0.9);
    let near_ds: Vec<f32> = (0..=200).map(|i| n + (zoom_to - n) * i as f32 / 200.0).collect();
    let zoom_chart = Chart {
        size: (440, 300),
        x_label: t!("lesson2-depth-precision-figure-4"),
        y_label: "z_ndc".into(),
        series: vec![Series {
            label: t!("lesson2-depth-precision-figure-5", n = n, zoom_to = format!("{:.1}", zoom_to)),
            points: near_ds.iter().map(|&d| Vec2::new(d, ndc_z_of_the_pipeline(n, f, d))).collect(),
            style: Style::solid([90, 200, 255, 255], 2.5),
            mark: Mark::Line,
        }],
        x_marks: vec![
            (
                view_depth(n, f, 0.0),
                t!("lesson2-depth-precision-figure-6", v1 = format!("{:.2}", view_depth(n, f, 0.0))),
            ),
            (
                view_depth(n, f, 0.9),
                t!("lesson2-depth-precision-figure-7", v1 = format!("{:.2}", view_depth(n, f, 0.9))),
            ),
        ],
    };
    let step = |near: f32, d: f32| depth_resolution(near, f, d, f32_step(ndc_z(near, f, d)));
    let res_chart = Chart {
        size: (440, 300),
        x_label: t!("lesson2-depth-precision-figure-8"),
        y_label: t!("lesson2-depth-precision-figure-9"),
        series: vec![
            Series {
                label: t!("lesson2-depth-precision-figure-10", n = n),
                points: ds.iter().map(|&d| Vec2::new(d, step(n, d))).collect(),
                style: Style::solid([255, 140, 50, 255], 2.5),
                mark: Mark::Line,
            },
            Series {
                label: t!("lesson2-depth-precision-figure-11"),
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
                Panel::new(z_chart.draw(), t!("lesson2-depth-precision-figure-12")),
                Panel::new(
                    zoom_chart.draw(),
                    t!("lesson2-depth-precision-figure-13", n = n, zoom_to = format!("{:.1}", zoom_to)),
                ),
                Panel::new(res_chart.draw(), t!("lesson2-depth-precision-figure-14")),
                Panel::rgb(
                    &course.to_image(),
                    t!("lesson2-depth-precision-figure-15", n = n, v2 = wrong(&course_px)),
                ),
                Panel::rgb(
                    &pushed.to_image(),
                    t!("lesson2-depth-precision-figure-16", v1 = wrong(&pushed_px)),
                ),
            ],
            3,
        ),
        &[
            (Swatch::Fill([230, 77, 64]), t!("lesson2-depth-precision-figure-17")),
            (Swatch::Fill([64, 115, 242]), t!("lesson2-depth-precision-figure-18")),
        ],
    );
    let (d0, d9, d99) = (view_depth(n, f, 0.0), view_depth(n, f, 0.9), view_depth(n, f, 0.99));
    Figure::png(
        "lesson2_z_precision.png",
        t!("lesson2-depth-precision-figure-19"),
        t!(
            "lesson2-depth-precision-figure-20",
            n = n,
            f = f,
            d0 = format!("{:.3}", d0),
            d9 = format!("{:.2}", d9),
            d99 = format!("{:.1}", d99),
            zoom_to = format!("{:.1}", zoom_to),
            v7 = format!("{:.1e}", step(n, f)),
            GAP = format!("{:e}", GAP),
            v12 = band_text(&bands_course),
            v13 = band_text(&bands_pushed)
        ),
        &["2.8", "2.9"],
        vec![
            Number::new(
                t!("lesson2-depth-precision-figure-21", n = n, f = f),
                t!("lesson2-depth-precision-figure-22", d0 = format!("{:.4}", d0)),
            ),
            Number::new(t!("lesson2-depth-precision-figure-23"), format!("{d9:.3}")),
            Number::new(t!("lesson2-depth-precision-figure-24"), format!("{d99:.2}")),
            Number::new(t!("lesson2-depth-precision-figure-25", f = f, n = n), format!("{:.2e}", step(n, f))),
            Number::new(t!("lesson2-depth-precision-figure-26", f = f), format!("{:.2e}", step(1.0, f))),
            Number::new(t!("lesson2-depth-precision-figure-27", n = n), band_text(&bands_course)),
            Number::new(t!("lesson2-depth-precision-figure-28"), band_text(&bands_pushed)),
        ],
        picture,
    )
}

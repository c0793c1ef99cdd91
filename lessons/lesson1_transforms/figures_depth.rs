//! Figures 4 and 5: the squish persp→ortho seen from the side, and where depth goes — near
//! → −1, far → +1, and how unevenly the distances in between are spread.

use crate::t;
use glam::{Vec2, Vec3, Vec4};

use super::plot::{Plot, FRAME, FRUSTUM};
use super::scene::{unique_edges, Scene};
use crate::figure::{colormap, panels, Panel};
use crate::framebuffer::to_rgb8;
use crate::lesson::{Figure, Number, Picture};
use crate::overlay::{Anchor, Style};
use crate::transform::{orthographic, persp_to_ortho, Frustum};

/// Number of depth slices drawn in the side views.
const SLICES: usize = 5;
/// The rays through the eye, as fractions of the frustum's half-height.
const RAYS: [f32; 5] = [-1.0, -0.5, 0.0, 0.5, 1.0];

/// Where a view-space point goes at each step: the box after the squish (÷w) and the cube.
fn squish_steps(f: &Frustum, p_view: Vec3) -> (Vec3, Vec3) {
    // (1.4) The squish, then the divide: the frustum becomes the box [l, r]×[b, t]×[−far, −near].
    let p = persp_to_ortho(f.near, f.far) * p_view.extend(1.0);
    let p_box = p.truncate() / p.w;
    // (1.3) The box onto the cube.
    let p_ndc = orthographic(f).transform_point3(p_box);
    (p_box, p_ndc)
}

/// The three coordinates of a side view: (depth to the right, y up).
#[derive(Clone, Copy, PartialEq, Eq)]
enum Side {
    View,
    Box,
    Ndc,
}

fn side(p_view: Vec3, f: &Frustum, which: Side) -> Vec2 {
    let (b, n) = squish_steps(f, p_view);
    match which {
        Side::View => Vec2::new(-p_view.z, p_view.y),
        Side::Box => Vec2::new(-b.z, b.y),
        Side::Ndc => Vec2::new(n.z, n.y),
    }
}

fn slice_depth(f: &Frustum, k: usize) -> f32 {
    f.near + (f.far - f.near) * k as f32 / (SLICES - 1) as f32
}

fn rgba(c: Vec3) -> [u8; 4] {
    let [r, g, b] = to_rgb8(c);
    [r, g, b, 255]
}

fn side_panel(scene: &Scene, which: Side, views: &[Vec3], edges: &[[u32; 2]]) -> image::RgbaImage {
    let f = scene.frustum();
    let tf = f.t * f.far / f.near;
    let (lo, hi) = match which {
        Side::View | Side::Box => (Vec2::new(0.0, -tf), Vec2::new(f.far, tf)),
        Side::Ndc => (Vec2::new(-1.0, -1.0), Vec2::new(1.0, 1.0)),
    };
    let margins = [24.0, 24.0, 58.0, 100.0];
    // The box is thin (the near plane's height); it is stretched vertically to be readable.
    let mut plot = match which {
        Side::Box => {
            Plot::stretched(380, 340, Vec2::new(0.0, -f.t * 1.2), Vec2::new(f.far, f.t * 1.2), margins)
        }
        _ => Plot::with_margins(380, 340, lo, hi, margins),
    };
    // The mesh, seen from the side, faintly.
    let pts: Vec<Vec2> = views.iter().map(|&p| side(p, &f, which)).collect();
    let wire = Style::solid([200, 200, 210, 40], 0.6);
    for &[a, b] in edges {
        plot.wire(pts[a as usize], pts[b as usize], wire);
    }
    // The rays through the eye: straight lines that the squish makes parallel.
    for &r in &RAYS {
        let a = Vec3::new(0.0, r * f.t, -f.near);
        let b = a * (f.far / f.near);
        let style = if r.abs() == 1.0 { FRUSTUM } else { Style::solid([255, 190, 70, 120], 1.0) };
        if which == Side::View {
            plot.segment(Vec2::ZERO, side(b, &f, which), style.with_width(1.0));
        }
        plot.segment(side(a, &f, which), side(b, &f, which), style);
    }
    // Depth slices, coloured by their distance so they can be followed across the panels.
    for k in 0..SLICES {
        let d = slice_depth(&f, k);
        let h = f.t * d / f.near;
        let c = rgba(colormap(0.4 + 0.6 * k as f32 / (SLICES - 1) as f32));
        let (a, b) = (side(Vec3::new(0.0, -h, -d), &f, which), side(Vec3::new(0.0, h, -d), &f, which));
        plot.segment(a, b, Style::solid(c, 2.0));
        let text = match which {
            Side::View => signed(d, 2),
            Side::Box | Side::Ndc => signed(a.x, 2),
        };
        // Even slices labelled below, odd ones above, so neighbours do not collide.
        if k % 2 == 0 {
            plot.colored(a, (-14.0, 6.0), &text, c);
        } else {
            plot.colored(b, (-14.0, -26.0), &text, c);
        }
    }
    // The box's axes name how much y is stretched.
    let stretch = format!("{:.1}", plot.y_scale() / plot.x_scale());
    let (title, axes) = match which {
        Side::View => (t!("lesson1-depth-side-panel-1"), t!("lesson1-depth-side-panel-2")),
        Side::Box => (t!("lesson1-depth-side-panel-3"), t!("lesson1-depth-side-panel-4", stretch = stretch)),
        Side::Ndc => (t!("lesson1-depth-side-panel-5"), t!("lesson1-depth-side-panel-6")),
    };
    if which == Side::View {
        plot.point(Vec2::ZERO, 4.0, Style::MARK);
        plot.label(Vec2::ZERO, &t!("lesson1-label-eye"), Anchor::AboveRight);
    }
    if which == Side::Ndc {
        let sq = [Vec2::new(-1.0, -1.0), Vec2::new(1.0, -1.0), Vec2::new(1.0, 1.0), Vec2::new(-1.0, 1.0)];
        plot.polygon(&sq, FRAME.with_width(1.0), None);
    }
    let key = match which {
        Side::View => t!("lesson1-depth-side-panel-7"),
        Side::Box => t!("lesson1-depth-side-panel-8"),
        Side::Ndc => t!("lesson1-depth-side-panel-9"),
    };
    plot.overlay().legend(&[&title, &axes, &key]);
    plot.into_image()
}

/// Figure 4: the frustum, the box and the cube, seen from the side (x = 0 plane).
pub fn squish_figure(scene: &Scene) -> Figure {
    let f = scene.frustum();
    let views: Vec<Vec3> = scene.follow_all(&scene.matrices).iter().map(|s| s.p_view).collect();
    let edges = unique_edges(&scene.mesh);
    let mid = (f.near + f.far) / 2.0;
    let (b, n) = squish_steps(&f, Vec3::new(0.0, 0.0, -mid));
    let picture = panels(
        &[
            Panel::new(side_panel(scene, Side::View, &views, &edges), t!("lesson1-depth-squish-figure-1")),
            Panel::new(side_panel(scene, Side::Box, &views, &edges), t!("lesson1-depth-squish-figure-2")),
            Panel::new(side_panel(scene, Side::Ndc, &views, &edges), t!("lesson1-depth-squish-figure-3")),
        ],
        3,
    );
    Figure {
        file: "lesson1_squish.png".into(),
        title: t!("lesson1-depth-squish-figure-4"),
        caption: t!("lesson1-depth-squish-figure-5", n = f.near, fa = f.far),
        tags: vec!["1.3", "1.4", "1.5", "1.7"],
        numbers: vec![
            Number::new(t!("lesson1-depth-squish-figure-6"), format!("{mid:.3}")),
            Number::new(
                t!("lesson1-depth-squish-figure-7"),
                t!("lesson1-depth-squish-figure-8", v1 = format!("{:.3}", -b.z), far = f.far),
            ),
            Number::new(
                t!("lesson1-depth-squish-figure-9"),
                t!("lesson1-depth-squish-figure-10", z = format!("{:.3}", n.z)),
            ),
        ],
        picture: Picture::Png(picture),
    }
}

/// NDC z of a point at distance `d` in front of a perspective camera with `near`, `far`.
pub fn ndc_depth(near: f32, far: f32, d: f32) -> f32 {
    let p = crate::transform::perspective(&Frustum { l: -1.0, r: 1.0, b: -1.0, t: 1.0, near, far })
        * Vec4::new(0.0, 0.0, -d, 1.0);
    // (1.7)
    p.z / p.w
}

fn depth_panel(near: f32, far: f32, model: (f32, f32), title: &str) -> image::RgbaImage {
    let lo = Vec2::new(0.0, -1.0);
    let hi = Vec2::new(far, 1.0);
    let mut plot = Plot::stretched(520, 360, lo, hi, [56.0, 24.0, 46.0, 92.0]);
    // Axes and the grid lines z = −1, 0, +1.
    for (y, t) in [(-1.0f32, "−1"), (0.0, "0"), (1.0, "+1")] {
        plot.segment(Vec2::new(0.0, y), Vec2::new(far, y), Style::GRID);
        plot.colored(Vec2::new(0.0, y), (-36.0, -9.0), t, [220, 220, 220, 255]);
    }
    plot.arrow(Vec2::new(0.0, -1.0), Vec2::new(far, -1.0), Style::AXIS_Z.with_width(1.5));
    plot.colored(Vec2::new(far, -1.0), (-150.0, 8.0), &t!("lesson1-depth-depth-panel-1"), Style::AXIS_Z.rgba);
    plot.colored(Vec2::new(0.0, -1.0), (-4.0, 8.0), "0", [220, 220, 220, 255]);
    // The model's depth range, as a band.
    let band = [
        Vec2::new(model.0, -1.0),
        Vec2::new(model.1, -1.0),
        Vec2::new(model.1, 1.0),
        Vec2::new(model.0, 1.0),
    ];
    plot.polygon(&band, Style::solid([255, 220, 60, 90], 1.0), Some([255, 220, 60, 40]));
    let (z0, z1) = (ndc_depth(near, far, model.0), ndc_depth(near, far, model.1));
    // The band's labels: its distances, then its NDC z and the share of [−1, 1] it takes,
    // from the printed z (exact in two decimals of a percent).
    let lines = [
        t!("lesson1-depth-depth-panel-2", v1 = format!("{:.2}", model.0), v2 = format!("{:.2}", model.1)),
        format!("→ z ∈ [{}, {}]", signed(z0, 3), signed(z1, 3)),
        t!("lesson1-depth-depth-panel-3", v1 = share_text(z0, z1)),
    ];
    for (k, line) in lines.iter().enumerate() {
        plot.colored(Vec2::new(model.1, -0.35), (6.0, -9.0 + 20.0 * k as f32), line, Style::EDGE.rgba);
    }
    // Orthographic: z is linear in d. Perspective: z = (f+n)/(f−n) − 2fn/((f−n)·d).
    plot.segment(
        Vec2::new(near, -1.0),
        Vec2::new(far, 1.0),
        Style { rgba: [180, 180, 180, 255], width: 1.5, dashed: true },
    );
    let curve: Vec<Vec2> = (0..=200)
        .map(|i| {
            let d = near * (far / near).powf(i as f32 / 200.0);
            Vec2::new(d, ndc_depth(near, far, d))
        })
        .collect();
    plot.polyline(&curve, Style::solid([90, 200, 255, 255], 2.5));
    plot.point(Vec2::new(near, -1.0), 4.0, Style::MARK);
    plot.point(Vec2::new(far, 1.0), 4.0, Style::MARK);
    plot.label(Vec2::new(near, -1.0), &t!("lesson1-depth-depth-panel-4", near = near), Anchor::AboveRight);
    plot.label(Vec2::new(far, 1.0), &t!("lesson1-depth-depth-panel-5", far = far), Anchor::BelowRight);
    plot.overlay().legend(&[title, &t!("lesson1-depth-depth-panel-6"), &t!("lesson1-depth-depth-panel-7")]);
    plot.into_image()
}

/// Figure 5: NDC z against distance for the lesson's camera and for the course's.
pub fn depth_figure(scene: &Scene) -> Figure {
    let views: Vec<Vec3> = scene.follow_all(&scene.matrices).iter().map(|s| s.p_view).collect();
    let d_min = views.iter().map(|p| -p.z).fold(f32::INFINITY, f32::min);
    let d_max = views.iter().map(|p| -p.z).fold(f32::NEG_INFINITY, f32::max);
    let (n, f) = (scene.camera.near, scene.camera.far);
    let (cn, cf) = (0.1, 50.0);
    let picture = panels(
        &[
            Panel::new(
                depth_panel(n, f, (d_min, d_max), &t!("lesson1-depth-depth-figure-1", n = n, f = f)),
                t!("lesson1-depth-depth-figure-2"),
            ),
            Panel::new(
                depth_panel(cn, cf, (d_min, d_max), &t!("lesson1-depth-depth-figure-3")),
                t!("lesson1-depth-depth-figure-4"),
            ),
        ],
        2,
    );
    let share = |near: f32, far: f32| share_text(ndc_depth(near, far, d_min), ndc_depth(near, far, d_max));
    Figure {
        file: "lesson1_depth.png".into(),
        title: t!("lesson1-depth-depth-figure-5"),
        caption: t!(
            "lesson1-depth-depth-figure-6",
            d_min = format!("{:.2}", d_min),
            d_max = format!("{:.2}", d_max),
            v3 = share(n, f),
            v4 = share(cn, cf)
        ),
        tags: vec!["1.3", "1.5", "1.7"],
        numbers: vec![
            Number::new(t!("lesson1-depth-depth-figure-7"), format!("[{d_min:.3}, {d_max:.3}]")),
            Number::new(
                t!("lesson1-depth-depth-figure-9", n = n, f = f),
                format!("[{:.4}, {:.4}]", ndc_depth(n, f, d_min), ndc_depth(n, f, d_max)),
            ),
            Number::new(
                t!("lesson1-depth-depth-figure-10"),
                format!("[{:.4}, {:.4}]", ndc_depth(cn, cf, d_min), ndc_depth(cn, cf, d_max)),
            ),
        ],
        picture: Picture::Png(picture),
    }
}

/// `v` with `digits` decimals and a true minus sign (U+2212), not an ASCII hyphen.
pub fn signed(v: f32, digits: usize) -> String {
    format!("{v:.digits$}").replace('-', "−")
}

/// The share of [−1, 1] that [z0, z1] takes, in percent, from z0 and z1 printed with three
/// decimals: (z1 − z0)/2 of the printed values, exact in two decimals.
pub fn share_text(z0: f32, z1: f32) -> String {
    let milli = |z: f32| (z as f64 * 1000.0).round() as i64;
    format!("{:.2}", (milli(z1) - milli(z0)) as f64 / 20.0)
}

//! The pictures that compare the two tangent frames: axis triads at sample points, the
//! angle between them with the places where the course's frame breaks down, and a zoom on
//! the band where it collapses.

use crate::t;
use glam::{Vec2, Vec3};

use crate::figure::{format_number, heatmap, panels, with_colorbar, Panel};
use crate::lesson::{Figure, Number};
use crate::overlay::{Anchor, Overlay, Style};
use crate::raster::PixelRect;
use crate::texture::Texture;

use super::figures::{background, dimmed, rgb};
use super::scene::{
    angle_degrees, course_t_tilt_degrees, normal_image, shade, NormalShown, Sample, Samples, TangentFrame,
};

/// The view-space length that covers `px` pixels on screen at depth `p_view.z`.
fn view_length(samples: &Samples, p_view: Vec3, px: f32) -> f32 {
    // clip_from_view's (1,1) entry is cot(fov/2): one view unit at depth d spans (H/2)·cot/d px.
    let cot = samples.clip_from_view.y_axis.y;
    px * (-p_view.z).max(1e-3) / (0.5 * samples.height as f32 * cot)
}

fn triad(o: &mut Overlay, samples: &Samples, s: &Sample, frame: TangentFrame, len_px: f32, width: f32) {
    let tbn = s.tbn(frame);
    let Some(p0) = samples.project(s.p_view) else { return };
    let l = view_length(samples, s.p_view, len_px);
    let axes = [(tbn.z_axis, Style::AXIS_Z), (tbn.y_axis, Style::AXIS_Y), (tbn.x_axis, Style::AXIS_X)];
    for (axis, style) in axes {
        if let Some(p1) = samples.project(s.p_view + axis * l) {
            o.arrow(p0, p1, style.with_width(width));
        }
    }
}

/// (c) The two frames as axis triads at sample points: t red, b green, n blue.
pub fn frames_figure(samples: &Samples, texture: Option<&Texture>, probe: Option<(u32, u32)>) -> Figure {
    let (w, h) = (samples.width, samples.height);
    let plain = samples.image(background(), |s| shade(s, s.n, texture));
    let spacing = (w.min(h) / 9).max(16);
    let len = spacing as f32 * 0.62;
    let panel = |frame: TangentFrame| {
        let mut o = Overlay::from_image(&dimmed(&plain, 0.45), 1);
        let mut y = spacing / 2;
        while y < h {
            let mut x = spacing / 2;
            while x < w {
                let near_probe =
                    probe.is_some_and(|(px, py)| px.abs_diff(x).max(py.abs_diff(y)) < spacing / 2);
                if let (Some(s), false) = (samples.at(x, y), near_probe) {
                    triad(&mut o, samples, s, frame, len, 1.6);
                }
                x += spacing;
            }
            y += spacing;
        }
        if let Some(s) = probe.and_then(|(x, y)| samples.at(x, y)) {
            o.ring(
                samples.project(s.p_view).unwrap_or_default(),
                5.0,
                Style::solid([255, 255, 255, 255], 1.5),
            );
            triad(&mut o, samples, s, frame, len * 1.6, 2.6);
        }
        o.text_size = 13.0;
        o.legend(&[&t!("lesson6-frames-frames-figure-1"), &t!("lesson6-frames-frames-figure-2")]);
        o.into_image()
    };
    let list = [
        Panel::new(panel(TangentFrame::Course), t!("lesson6-frames-frames-figure-3")),
        Panel::new(panel(TangentFrame::UvDerivatives), t!("lesson6-frames-frames-figure-4")),
    ];
    let caption = t!("lesson6-frames-frames-figure-5", spacing = spacing, len = format!("{:.0}", len));
    let numbers = vec![
        Number::new(
            t!("lesson6-frames-frames-figure-6"),
            t!("lesson6-frames-frames-figure-7", spacing = spacing),
        ),
        Number::new(
            t!("lesson6-frames-frames-figure-8"),
            t!("lesson6-frames-frames-figure-9", len = format!("{:.0}", len)),
        ),
    ];
    Figure::png(
        "lesson6_frames.png",
        t!("lesson6-frames-frames-figure-10"),
        caption,
        &["6.4", "6.5", "6.6", "6.7"],
        numbers,
        panels(&list, 2),
    )
}

/// Statistics of the comparison of the two frames.
#[derive(Clone, Copy, Debug, Default)]
pub struct FrameStats {
    /// Mean angle between the two t, degrees.
    pub mean_t_angle: f32,
    /// Largest angle between the two t, degrees.
    pub max_t_angle: f32,
    /// Mean |tilt| of the course's t out of the tangent plane, degrees.
    pub mean_tilt: f32,
    /// Largest |tilt|, degrees.
    pub max_tilt: f32,
    /// Mean angle between the two bumped normals, degrees.
    pub mean_n_angle: f32,
    /// Largest angle between the two bumped normals, degrees.
    pub max_n_angle: f32,
    /// Pixels where the course's frame collapses (|tilt| > 80°, |b| < 0.35).
    pub collapsed: usize,
    /// Pixels within ~6° of x = z = 0 (√(x²+z²) < 0.1).
    pub near_pole: usize,
    /// The smallest √(x²+z²) of any visible normal, and where.
    pub min_s: (f32, (u32, u32)),
}

/// Measures how the course's frame differs from the uv frame over the visible pixels.
pub fn frame_stats(samples: &Samples, map: &Texture) -> FrameStats {
    let mut st = FrameStats { min_s: (f32::INFINITY, (0, 0)), ..Default::default() };
    let mut count = 0usize;
    for (x, y, s) in samples.iter() {
        let (c, u) = (s.tbn(TangentFrame::Course), s.tbn(TangentFrame::UvDerivatives));
        let a = angle_degrees(c.x_axis, u.x_axis);
        let tilt = course_t_tilt_degrees(s.n).abs();
        let na = angle_degrees(
            s.bumped_normal(map, TangentFrame::Course),
            s.bumped_normal(map, TangentFrame::UvDerivatives),
        );
        st.mean_t_angle += a;
        st.max_t_angle = st.max_t_angle.max(a);
        st.mean_tilt += tilt;
        st.max_tilt = st.max_tilt.max(tilt);
        st.mean_n_angle += na;
        st.max_n_angle = st.max_n_angle.max(na);
        st.collapsed += (tilt > 80.0) as usize;
        let sxz = (s.n.x * s.n.x + s.n.z * s.n.z).sqrt();
        st.near_pole += (sxz < 0.1) as usize;
        if sxz < st.min_s.0 {
            st.min_s = (sxz, (x, y));
        }
        count += 1;
    }
    let k = count.max(1) as f32;
    st.mean_t_angle /= k;
    st.mean_tilt /= k;
    st.mean_n_angle /= k;
    st
}

/// (d) Where the frames differ: the angle between the two t, the course's t out of the
/// tangent plane, and the angle between the two bumped normals; x = z = 0 marked.
pub fn angle_figure(samples: &Samples, map: &Texture, st: &FrameStats) -> Figure {
    let (w, h) = (samples.width, samples.height);
    let cyan = [60, 240, 255, 200];
    let mark_pole = |o: &mut Overlay, with_label: bool| {
        for (x, y, s) in samples.iter() {
            if (s.n.x * s.n.x + s.n.z * s.n.z).sqrt() < 0.1 {
                o.fill_pixel(x, y, cyan);
            }
        }
        let (sxz, (x, y)) = st.min_s;
        if sxz.is_finite() {
            let p = Vec2::new(x as f32 + 0.5, y as f32 + 0.5);
            o.ring(p, 9.0, Style::solid([60, 240, 255, 255], 2.0));
            if with_label {
                let anchor = if y as f32 > h as f32 / 2.0 { Anchor::AboveRight } else { Anchor::BelowRight };
                let text = if sxz < 0.1 {
                    t!("lesson6-frames-angle-figure-1", v1 = format_number(sxz))
                } else {
                    t!("lesson6-frames-angle-figure-2", v1 = format_number(sxz))
                };
                o.label(p, &text, anchor);
            }
        }
    };
    let finish =
        |o: Overlay, range: (f32, f32), label: &str| with_colorbar(&rgb(&o.into_image()), range, label);
    let t_angle = heatmap(w, h, (0.0, 180.0), |x, y| {
        samples.at(x, y).map(|s| {
            angle_degrees(s.tbn(TangentFrame::Course).x_axis, s.tbn(TangentFrame::UvDerivatives).x_axis)
        })
    });
    let mut o1 = Overlay::from_image(&t_angle, 1);
    o1.text_size = 13.0;
    mark_pole(&mut o1, true);
    let tilt = heatmap(w, h, (0.0, 90.0), |x, y| samples.at(x, y).map(|s| course_t_tilt_degrees(s.n).abs()));
    let mut o2 = Overlay::from_image(&tilt, 1);
    o2.text_size = 13.0;
    // The collapse bands, t = +n (upper) and t = −n (lower): label each at its middle pixel.
    for (sign, text) in [(1.0f32, "t ≈ +n, b ≈ 0"), (-1.0, "t ≈ −n, b ≈ 0")] {
        let band: Vec<Vec2> = samples
            .iter()
            .filter(|(_, _, s)| course_t_tilt_degrees(s.n) * sign > 80.0)
            .map(|(x, y, _)| Vec2::new(x as f32 + 0.5, y as f32 + 0.5))
            .collect();
        if let Some(&p) = band.get(band.len() / 2) {
            o2.point(p, 3.0, Style::solid([60, 240, 255, 255], 1.0));
            o2.label(p, text, if sign > 0.0 { Anchor::AboveRight } else { Anchor::BelowRight });
        }
    }
    mark_pole(&mut o2, false);
    let n_max = st.max_n_angle.max(1.0);
    let n_angle = heatmap(w, h, (0.0, n_max), |x, y| {
        samples.at(x, y).map(|s| {
            angle_degrees(
                s.bumped_normal(map, TangentFrame::Course),
                s.bumped_normal(map, TangentFrame::UvDerivatives),
            )
        })
    });
    let o3 = Overlay::from_image(&n_angle, 1);
    let list = [
        Panel::new(
            finish(o1, (0.0, 180.0), &t!("lesson6-label-degrees")),
            t!("lesson6-frames-angle-figure-3"),
        ),
        Panel::new(
            finish(o2, (0.0, 90.0), &t!("lesson6-label-degrees")),
            t!("lesson6-frames-angle-figure-4"),
        ),
        Panel::new(
            finish(o3, (0.0, n_max), &t!("lesson6-label-degrees")),
            t!("lesson6-frames-angle-figure-5"),
        ),
    ];
    let caption = String::from(t!("lesson6-frames-angle-figure-6"));
    let numbers = vec![
        Number::new(
            t!("lesson6-frames-angle-figure-7"),
            format!("{:.1}° / {:.1}°", st.mean_t_angle, st.max_t_angle),
        ),
        Number::new(
            t!("lesson6-frames-angle-figure-8"),
            format!("{:.1}° / {:.1}°", st.mean_tilt, st.max_tilt),
        ),
        Number::new(t!("lesson6-frames-angle-figure-9"), st.collapsed),
        Number::new(
            t!("lesson6-frames-angle-figure-10"),
            format!("{:.1}° / {:.1}°", st.mean_n_angle, st.max_n_angle),
        ),
        Number::new(t!("lesson6-frames-angle-figure-11"), st.near_pole),
        Number::new(
            t!("lesson6-frames-angle-figure-12"),
            t!(
                "lesson6-frames-angle-figure-13",
                v1 = format_number(st.min_s.0),
                v2 = format!("{:?}", st.min_s.1)
            ),
        ),
    ];
    let img = panels(&list, 3);
    Figure::png(
        "lesson6_frame_angle.png",
        t!("lesson6-frames-angle-figure-14"),
        caption,
        &["6.4", "6.5", "6.7"],
        numbers,
        img,
    )
}

/// A zoom on the upper band where the course's t = +n: its normals beside the uv frame's.
pub fn collapse_zoom_figure(samples: &Samples, map: &Texture) -> Option<Figure> {
    let band: Vec<(u32, u32)> = samples
        .iter()
        .filter(|(_, _, s)| course_t_tilt_degrees(s.n) > 80.0)
        .map(|(x, y, _)| (x, y))
        .collect();
    if band.is_empty() {
        return None;
    }
    let mean =
        band.iter().fold(Vec2::ZERO, |a, &(x, y)| a + Vec2::new(x as f32, y as f32)) / band.len() as f32;
    let &(cx, cy) = band.iter().min_by(|a, b| {
        let d = |p: &(u32, u32)| (Vec2::new(p.0 as f32, p.1 as f32) - mean).length_squared();
        d(a).total_cmp(&d(b))
    })?;
    let (w, h) = (samples.width, samples.height);
    let (rw, rh) = ((w / 4).clamp(8, 120).min(w), (h / 6).clamp(6, 80).min(h));
    let x0 = cx.saturating_sub(rw / 2).min(w - rw);
    let y0 = cy.saturating_sub(rh / 2).min(h - rh);
    let region = PixelRect { x0, y0, x1: x0 + rw - 1, y1: y0 + rh - 1 };
    let zoom = (400 / rw).clamp(1, 8);
    let edge = |x: u32, y: u32| {
        let inside = |x: u32, y: u32| samples.at(x, y).is_some_and(|s| course_t_tilt_degrees(s.n) > 80.0);
        inside(x, y)
            && [(1i32, 0i32), (-1, 0), (0, 1), (0, -1)].iter().any(|&(dx, dy)| {
                let (nx, ny) = (x as i32 + dx, y as i32 + dy);
                nx < 0 || ny < 0 || nx >= w as i32 || ny >= h as i32 || !inside(nx as u32, ny as u32)
            })
    };
    let panel = |shown: NormalShown| {
        let img = normal_image(samples, map, shown, background());
        let mut o = Overlay::zoomed(&img, region, zoom);
        for y in region.y0..=region.y1 {
            for x in region.x0..=region.x1 {
                if edge(x, y) {
                    o.fill_pixel(x, y, [255, 255, 255, 150]);
                }
            }
        }
        o.into_image()
    };
    let list = [
        Panel::new(
            panel(NormalShown::Bumped(TangentFrame::Course)),
            t!("lesson6-frames-collapse-zoom-figure-1"),
        ),
        Panel::new(
            panel(NormalShown::Bumped(TangentFrame::UvDerivatives)),
            t!("lesson6-frames-collapse-zoom-figure-2"),
        ),
    ];
    let caption = t!(
        "lesson6-frames-collapse-zoom-figure-3",
        x0 = region.x0,
        x1 = region.x1,
        y0 = region.y0,
        y1 = region.y1,
        zoom = zoom
    );
    let numbers = vec![Number::new(t!("lesson6-frames-collapse-zoom-figure-4"), band.len())];
    Some(Figure::png(
        "lesson6_collapse_zoom.png",
        t!("lesson6-frames-collapse-zoom-figure-5"),
        caption,
        &["6.3", "6.5"],
        numbers,
        panels(&list, 2),
    ))
}

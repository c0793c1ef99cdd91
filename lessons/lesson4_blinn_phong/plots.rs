//! The figures off the model: the specular lobe max(0, cos θ)^p plotted against θ, and the
//! 1/r² falloff measured on a lit plane.

use crate::stages::Reference;
use crate::t;
use glam::{Vec2, Vec3};

use super::figures::{half_angle, Values, EXPONENTS};
use super::scene::{GBuffer, Projector};
use crate::figure::{panels, Panel, BACKGROUND};
use crate::lesson::{Figure, Number, Picture};
use crate::mesh::Mesh;
use crate::overlay::{Anchor, Overlay, Style};
use crate::pipeline::{vertex_stage, Camera, Matrices};
use crate::shading::{blinn_phong_terms, shading_vectors, Light, Material};
use crate::text;
use crate::varyings::Interpolation;

/// A tick label: at most two decimals, trailing zeros dropped.
fn tick(v: f32) -> String {
    let s = format!("{v:.2}");
    s.trim_end_matches('0').trim_end_matches('.').to_string()
}

/// A plot on a blank canvas: data (x, y) mapped into a frame with ticks and axis labels.
struct Plot {
    ov: Overlay,
    x: (f32, f32),
    y: (f32, f32),
    /// The frame in screen pixels (y up): left, bottom, right, top.
    frame: (f32, f32, f32, f32),
}

impl Plot {
    fn new(
        size: (u32, u32),
        x: (f32, f32),
        y: (f32, f32),
        x_ticks: &[f32],
        y_ticks: &[f32],
        labels: (&str, &str),
    ) -> Plot {
        let (w, h) = (size.0 as f32, size.1 as f32);
        let mut ov = Overlay::blank(size.0, size.1, BACKGROUND, 1.0);
        ov.text_size = 13.0;
        let frame = (58.0, 46.0, w - 18.0, h - 34.0);
        let mut plot = Plot { ov, x, y, frame };
        let axis = Style::solid([200, 200, 200, 255], 1.5);
        let grid = Style::solid([255, 255, 255, 40], 1.0);
        let (l, b, r, t) = frame;
        for &tx in x_ticks {
            let p = plot.at(tx, y.0);
            plot.ov.segment(Vec2::new(p.x, b), Vec2::new(p.x, t), grid);
            let label = tick(tx);
            let (tw, _) = text::measure(&label, 13.0);
            let (cx, cy) = plot.ov.to_canvas(Vec2::new(p.x, b));
            plot.ov.text_box(cx - tw / 2.0, cy + 6.0, &label, [220, 220, 220, 255]);
        }
        for &ty in y_ticks {
            let p = plot.at(x.0, ty);
            plot.ov.segment(Vec2::new(l, p.y), Vec2::new(r, p.y), grid);
            let label = tick(ty);
            let (tw, th) = text::measure(&label, 13.0);
            let (cx, cy) = plot.ov.to_canvas(Vec2::new(l, p.y));
            plot.ov.text_box(cx - tw - 8.0, cy - th / 2.0, &label, [220, 220, 220, 255]);
        }
        plot.ov.polyline(&[Vec2::new(l, t), Vec2::new(l, b), Vec2::new(r, b)], axis);
        let (tw, _) = text::measure(labels.0, 13.0);
        let (cx, cy) = plot.ov.to_canvas(Vec2::new((l + r) / 2.0, b));
        plot.ov.text_box(cx - tw / 2.0, cy + 24.0, labels.0, [240, 240, 240, 255]);
        let (cx, cy) = plot.ov.to_canvas(Vec2::new(l, t));
        plot.ov.text_box(cx - 40.0, cy - 26.0, labels.1, [240, 240, 240, 255]);
        plot
    }

    /// The screen point of data point (x, y).
    fn at(&self, x: f32, y: f32) -> Vec2 {
        let (l, b, r, t) = self.frame;
        Vec2::new(
            l + (x - self.x.0) / (self.x.1 - self.x.0) * (r - l),
            b + (y - self.y.0) / (self.y.1 - self.y.0) * (t - b),
        )
    }

    fn curve(&mut self, f: impl Fn(f32) -> f32, style: Style) {
        let pts: Vec<Vec2> = (0..=400)
            .map(|k| self.x.0 + (self.x.1 - self.x.0) * k as f32 / 400.0)
            .map(|x| self.at(x, f(x).clamp(self.y.0, self.y.1)))
            .collect();
        self.ov.polyline(&pts, style);
    }

    /// A legend of coloured lines at the frame's top-right corner.
    fn legend(&mut self, entries: &[(&str, Style)]) {
        let (_, _, r, t) = self.frame;
        let (cx, cy) = self.ov.to_canvas(Vec2::new(r, t));
        let width = entries.iter().map(|(s, _)| text::measure(s, 13.0).0).fold(0.0, f32::max);
        for (k, (label, style)) in entries.iter().enumerate() {
            self.ov.text_box(cx - width - 10.0, cy + 8.0 + k as f32 * 21.0, label, style.rgba);
        }
    }
}

/// Figure (d): max(0, cos θ)^p against θ, the angle between n and h, for p = 1, 10, 50, 150,
/// with θ½ marked on each curve.
pub fn lobe_figure(size: (u32, u32)) -> Figure {
    let w = (size.0 * 2).max(640);
    let h = (w as f32 * 0.55) as u32;
    let x_ticks: Vec<f32> = (0..=6).map(|k| k as f32 * 15.0).collect();
    let mut plot = Plot::new(
        (w, h),
        (0.0, 90.0),
        (0.0, 1.0),
        &x_ticks,
        &[0.0, 0.25, 0.5, 0.75, 1.0],
        (&t!("lesson4-plots-lobe-figure-1"), &t!("lesson4-plots-lobe-figure-2")),
    );
    let styles = [Style::NORMAL, Style::VIEW, Style::LIGHT, Style::HALF];
    let exponents = [1.0, EXPONENTS[0], EXPONENTS[1], EXPONENTS[2]];
    let mut legend = Vec::new();
    let half = Style { rgba: [255, 255, 255, 120], width: 1.0, dashed: true };
    plot.curve(|_| 0.5, half);
    let mut numbers = Vec::new();
    for (p, style) in exponents.iter().zip(styles) {
        plot.curve(|theta| theta.to_radians().cos().max(0.0).powf(*p), style);
        let t_half = half_angle(*p);
        let at = plot.at(t_half, 0.5);
        plot.ov.segment(at, plot.at(t_half, 0.0), Style { width: 1.0, dashed: true, ..style });
        plot.ov.point(at, 4.5, style);
        legend.push((t!("lesson4-plots-lobe-figure-3", p = p, t_half = format!("{:.1}", t_half)), style));
        numbers.push(Number::new(t!("lesson4-plots-lobe-figure-4", p = p), format!("{t_half:.2}°")));
    }
    let entries: Vec<(&str, Style)> = legend.iter().map(|(s, st)| (s.as_str(), *st)).collect();
    plot.legend(&entries);
    Figure {
        file: "lesson4_lobe.png".into(),
        title: t!("lesson4-plots-lobe-figure-5"),
        caption: t!("lesson4-plots-lobe-figure-6"),
        tags: vec!["4.3", "4.4"],
        numbers,
        picture: Picture::Png(plot.ov.into_image()),
    }
}

/// Figure (e): a plane lit by one light 1 unit above it, its diffuse term, and along one row of
/// pixels the falloff the render used, Ld/(kd·n·l), against r: it lies on I/r², not I/r.
pub fn falloff_figure(plane: &Mesh, size: (u32, u32)) -> Figure {
    let camera = Camera::looking_at_origin(Vec3::new(0.0, 5.5, 7.5));
    let aspect = size.0 as f32 / size.1 as f32;
    let m = Matrices::new(crate::transform::scale(Vec3::splat(3.0)), &camera, aspect);
    // Here the light is placed in world space and moved into view space, like the geometry.
    let light_world = Vec3::new(0.0, 1.0, 0.0);
    let light = Light { position: m.view_from_world.transform_point3(light_world), intensity: Vec3::ONE };
    let material = Material { ka: Vec3::ZERO, kd: Vec3::ONE, ks: Vec3::ZERO, p: 1.0 };
    let eye = Vec3::ZERO;
    let diffuse =
        |p: Vec3, n: Vec3| blinn_phong_terms(&Reference, p, n, eye, &light, Vec3::ZERO, &material).diffuse;
    let g =
        GBuffer::rasterize(plane, &vertex_stage(plane, &m), size, Interpolation::PerspectiveCorrect, |s| {
            diffuse(s.p, s.n)
        });
    let proj =
        Projector { clip_from_view: m.clip_from_view, width: size.0, height: size.1, offset: Vec2::ZERO };
    let foot = proj.screen(m.view_from_world.transform_point3(Vec3::ZERO));
    let row = (foot.y.floor().max(0.0) as u32).min(size.1.saturating_sub(1));
    // (r, falloff the render used, Ld) along the row through the light's foot.
    let samples: Vec<(f32, f32, f32)> = (foot.x.max(0.0) as u32..size.0)
        .filter_map(|x| g.at(x, row))
        .map(|s| {
            let sv = shading_vectors(s.p, light.position, eye);
            let ld = diffuse(s.p, s.n).x;
            (sv.r2.sqrt(), ld / (material.kd.x * s.n.dot(sv.l).max(1e-6)), ld)
        })
        .collect();

    let mut image = Overlay::from_image(&Values::of(&g, |s| diffuse(s.p, s.n)).image(1.0), 1);
    if let (Some(first), Some(last)) =
        ((0..size.0).find(|&x| g.at(x, row).is_some()), (0..size.0).rev().find(|&x| g.at(x, row).is_some()))
    {
        let y = row as f32 + 0.5;
        image.segment(Vec2::new(first as f32, y), Vec2::new(last as f32 + 1.0, y), Style::BBOX);
    }
    let light_screen = proj.screen(light.position);
    image.segment(foot, light_screen, Style { rgba: [255, 210, 60, 200], width: 1.5, dashed: true });
    image.point(light_screen, 5.0, Style::LIGHT);
    image.label(light_screen, &t!("lesson4-plots-falloff-figure-1"), Anchor::AboveRight);
    image.ring(foot, 5.0, Style::MARK);
    image.legend(&[&t!("lesson4-plots-falloff-figure-2"), &t!("lesson4-plots-falloff-figure-3")]);

    let r_max = (samples.iter().map(|s| s.0).fold(1.0, f32::max) * 2.0).ceil().max(3.0) / 2.0;
    let x_ticks: Vec<f32> = (2..=((r_max * 2.0).round() as i32)).map(|k| k as f32 * 0.5).collect();
    let plot_size = (size.0.max(420), size.1.max(320));
    let mut plot = Plot::new(
        plot_size,
        (1.0, r_max),
        (0.0, 1.05),
        &x_ticks,
        &[0.0, 0.25, 0.5, 0.75, 1.0],
        (&t!("lesson4-plots-falloff-figure-4"), &t!("lesson4-plots-falloff-figure-5")),
    );
    let one_over_r = Style { rgba: [160, 160, 160, 255], width: 2.0, dashed: true };
    let cube = Style { rgba: [255, 90, 200, 200], width: 1.5, dashed: true };
    // About one dot every 8 plot pixels, under the curves so the curves stay visible.
    let spacing = 8.0 * (r_max - 1.0) / (plot_size.0 as f32 - 76.0);
    let mut last = f32::NEG_INFINITY;
    for &(r, falloff, ld) in &samples {
        if r - last < spacing {
            continue;
        }
        last = r;
        plot.ov.point(plot.at(r, falloff), 3.0, Style::solid([255, 255, 255, 255], 1.0));
        plot.ov.point(plot.at(r, ld), 3.0, Style::HALF);
    }
    plot.curve(|r| 1.0 / r, one_over_r);
    plot.curve(|r| 1.0 / (r * r), Style::LIGHT.with_width(1.5));
    plot.curve(|r| 1.0 / (r * r * r), cube);
    let at2 = plot.at(2.0, 0.25);
    plot.ov.ring(at2, 6.0, Style::MARK);
    plot.ov.label(at2, "r = 2: I/r² = ¼ (I/r: ½)", Anchor::AboveRight);
    plot.legend(&[
        (t!("lesson4-plots-falloff-figure-6").as_str(), Style::LIGHT),
        (t!("lesson4-plots-falloff-figure-7").as_str(), one_over_r),
        (t!("lesson4-plots-falloff-figure-8").as_str(), Style::solid([255, 255, 255, 255], 1.0)),
        (t!("lesson4-plots-falloff-figure-9").as_str(), Style::HALF),
    ]);

    let worst = samples.iter().map(|&(r, f, _)| (f * r * r - 1.0).abs()).fold(0.0, f32::max);
    let near2 = samples.iter().min_by(|a, b| (a.0 - 2.0).abs().total_cmp(&(b.0 - 2.0).abs()));
    let list = [
        Panel::new(image.into_image(), t!("lesson4-plots-falloff-figure-10")),
        Panel::new(plot.ov.into_image(), t!("lesson4-plots-falloff-figure-11")),
    ];
    let mut numbers = vec![
        Number::new(t!("lesson4-plots-falloff-figure-12"), samples.len()),
        Number::new(t!("lesson4-plots-falloff-figure-13"), format!("{worst:.2e}")),
    ];
    if let Some(&(r, f, ld)) = near2 {
        numbers.push(Number::new(
            t!("lesson4-plots-falloff-figure-14"),
            t!(
                "lesson4-plots-falloff-figure-15",
                r = format!("{:.3}", r),
                f = format!("{:.4}", f),
                ld = format!("{:.4}", ld)
            ),
        ));
    }
    Figure {
        file: "lesson4_falloff.png".into(),
        title: t!("lesson4-plots-falloff-figure-16"),
        caption: t!("lesson4-plots-falloff-figure-17", worst = format!("{:.1e}", worst)),
        tags: vec!["4.2"],
        numbers,
        picture: Picture::Png(panels(&list, 2)),
    }
}

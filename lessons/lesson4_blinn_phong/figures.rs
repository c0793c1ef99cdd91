//! The figures on the model: the three terms and their sum, the vectors at the probe, and the
//! highlight for several exponents.

use crate::t;
use glam::{Vec2, Vec3};

use super::scene::{GBuffer, Probe, ProbeKind, Projector, Scene, Surface};
use crate::figure::{panels, Panel, BACKGROUND};
use crate::lesson::{Figure, Number, Picture};
use crate::overlay::{Anchor, Overlay, Style};
use crate::raster::{PixelMap, PixelRect};
use crate::shading::{shading_vectors, Material, Terms};
use crate::text;

use crate::lessons::shown::{Scale, Shown};

/// The background of pixels the model does not cover.
fn background() -> Vec3 {
    Vec3::from(BACKGROUND.map(|c| c as f32 / 255.0))
}

/// One value per drawn pixel: a term evaluated once, then shown, measured and compared.
pub struct Values(PixelMap<Vec3>);

impl Values {
    /// `f(surface)` at every drawn pixel of `g`.
    pub fn of(g: &GBuffer, f: impl Fn(Surface) -> Vec3) -> Values {
        Values(g.surface.map(|s| f(*s)))
    }

    /// `f(terms)` from terms already evaluated per pixel.
    pub fn of_terms(terms: &PixelMap<Terms>, f: impl Fn(&Terms) -> Vec3) -> Values {
        Values(terms.map(f))
    }

    /// The image of the values multiplied by `k`, the background where nothing was drawn.
    pub fn image(&self, k: f32) -> image::RgbImage {
        self.0.to_image(background(), |v| *v * k)
    }

    /// Min and max of the red channel, and the max over all channels.
    pub fn range(&self) -> Range {
        let mut r = Range { min: f32::INFINITY, max: f32::NEG_INFINITY, peak: 0.0 };
        for v in self.0.values() {
            r.min = r.min.min(v.x);
            r.max = r.max.max(v.x);
            r.peak = r.peak.max(v.max_element());
        }
        r
    }

    /// How many pixels differ from `other` once both are written as 8-bit colours.
    pub fn changed_from(&self, other: &Values) -> usize {
        let q = crate::framebuffer::to_rgb8;
        let (w, h) = (self.0.width(), self.0.height());
        (0..h)
            .flat_map(|y| (0..w).map(move |x| (x, y)))
            .filter(|&(x, y)| self.0.at(x, y).copied().map(q) != other.0.at(x, y).copied().map(q))
            .count()
    }
}

/// The terms of the scene's lights, summed, at every drawn pixel, with `m`.
pub fn terms_per_pixel(scene: &Scene, g: &GBuffer, m: &Material) -> PixelMap<Terms> {
    g.surface.map(|s| scene.terms_with(*s, m))
}

/// The spread of one term over the model.
#[derive(Clone, Copy, Debug)]
pub struct Range {
    /// Smallest red value.
    pub min: f32,
    /// Largest red value.
    pub max: f32,
    /// Largest value of any channel (what the display scale divides by).
    pub peak: f32,
}

impl Range {
    /// "0.100 … 0.100".
    pub fn text(&self) -> String {
        let show = |v: f32| {
            if v.is_infinite() {
                // An f32 overflow, not a value: say so rather than print ∞.
                if v > 0.0 { t!("lesson4-figures-text-1") } else { t!("lesson4-figures-text-2") }.to_string()
            } else {
                Shown::sig(v).text
            }
        };
        format!("{} … {}", show(self.min), show(self.max))
    }
}

/// `(0.31, −0.52, 0.79)`.
pub fn vec_text(v: Vec3) -> String {
    format!("({:.3}, {:.3}, {:.3})", v.x, v.y, v.z).replace('-', "−")
}

/// Figure (a): La, Ld, Ls and their sum over the model, each scaled so its largest channel
/// shows as full brightness (the sum as it is written: ×1, clamped).
pub fn terms_figure(scene: &Scene, g: &GBuffer) -> (Figure, [Range; 4]) {
    let terms = terms_per_pixel(scene, g, &scene.course.material);
    let values = [
        Values::of_terms(&terms, |t| t.ambient),
        Values::of_terms(&terms, |t| t.diffuse),
        Values::of_terms(&terms, |t| t.specular),
        Values::of_terms(&terms, |t| t.sum()),
    ];
    let [ambient, diffuse, specular, sum] = [0, 1, 2, 3].map(|k| values[k].range());
    let clamped = terms.values().filter(|t| t.sum().max_element() > 1.0).count();
    // Each term ×k = 1/(its printed peak); the sum as written.
    let panel = |tag: &str, name: &str, values: &Values, r: &Range, scale: Option<Scale>| {
        let (k, k_text) = match &scale {
            Some(s) => (s.factor(), s.text()),
            None => (1.0, "×1".to_string()),
        };
        let caption =
            t!("lesson4-figures-terms-figure-1", tag = tag, name = name, k_text = k_text, v4 = r.text());
        Panel::rgb(&values.image(k), caption)
    };
    let list = [
        panel("(4.1)", "La", &values[0], &ambient, Some(Scale::of(ambient.peak))),
        panel("(4.2)", "Ld", &values[1], &diffuse, Some(Scale::of(diffuse.peak))),
        panel("(4.3)", "Ls", &values[2], &specular, Some(Scale::of(specular.peak))),
        panel(&t!("lesson4-label-sum"), "La+Ld+Ls", &values[3], &sum, None),
    ];
    let caption = t!("lesson4-figures-terms-figure-2", clamped = clamped);
    let numbers = vec![
        Number::new(t!("lesson4-figures-terms-figure-3"), ambient.text()),
        Number::new(t!("lesson4-figures-terms-figure-4"), diffuse.text()),
        Number::new(t!("lesson4-figures-terms-figure-5"), specular.text()),
        Number::new(t!("lesson4-figures-terms-figure-6"), sum.text()),
        Number::new(t!("lesson4-figures-terms-figure-7"), clamped),
        Number::new(t!("lesson4-figures-terms-figure-8"), g.pixels().count()),
    ];
    let figure = Figure {
        file: "lesson4_terms.png".into(),
        title: t!("lesson4-figures-terms-figure-9"),
        caption,
        tags: vec!["4.1", "4.2", "4.3"],
        numbers,
        picture: Picture::Png(panels(&list, 2)),
    };
    (figure, [ambient, diffuse, specular, sum])
}

/// Labels already placed on a canvas (canvas pixels: x, y, width, height), to keep new ones
/// from covering them.
#[derive(Default)]
struct Placed(Vec<[f32; 4]>);

impl Placed {
    fn free(&self, r: [f32; 4]) -> bool {
        self.0.iter().all(|q| self.free_of(q, r))
    }

    fn free_of(&self, q: &[f32; 4], r: [f32; 4]) -> bool {
        r[0] + r[2] + 3.0 <= q[0]
            || q[0] + q[2] + 3.0 <= r[0]
            || r[1] + r[3] + 3.0 <= q[1]
            || q[1] + q[3] + 3.0 <= r[1]
    }
}

/// A label placed just beyond an arrow's tip, in the direction the arrow points, in the
/// arrow's colour; moved up or down until it covers no earlier label.
fn tip_label(ov: &mut Overlay, placed: &mut Placed, from: Vec2, to: Vec2, label: &str, style: Style) {
    let (fx, fy) = ov.to_canvas(from);
    let (tx, ty) = ov.to_canvas(to);
    let d = Vec2::new(tx - fx, ty - fy);
    let dir = if d.length() > 4.0 { d.normalize() } else { Vec2::new(0.7, 0.7) };
    let perp = Vec2::new(-dir.y, dir.x);
    let (tw, th) = text::measure(label, ov.text_size);
    let reach = 8.0 + 0.5 * (dir.x.abs() * tw + dir.y.abs() * th);
    let (cw, ch) = ov.size();
    let fit = |c: Vec2| {
        let (x, y) = (c.x - tw / 2.0, c.y - th / 2.0);
        (x.clamp(3.0, (cw as f32 - tw - 3.0).max(3.0)), y.clamp(3.0, (ch as f32 - th - 3.0).max(3.0)))
    };
    // Just beyond the tip; then further along the arrow, and to either side of it, until the
    // label covers no arrow and no earlier label.
    let tip = Vec2::new(tx, ty);
    let candidates = (0..5).flat_map(|m| {
        [0.0, 1.0, -1.0, 2.0, -2.0, 3.0, -3.0]
            .into_iter()
            .map(move |j| tip + dir * (reach + m as f32 * 14.0) + perp * (j * (th + 6.0)))
    });
    let (x, y) =
        candidates.map(fit).find(|&(x, y)| placed.free([x, y, tw, th])).unwrap_or(fit(tip + dir * reach));
    placed.0.push([x, y, tw, th]);
    ov.text_box(x, y, label, style.rgba);
}

/// The four vectors at the probe with their styles and labels.
type Arrows = Vec<(Vec3, Style, String)>;

/// Draws the arrows from `p` (view space) as `proj` puts them on screen, then their labels,
/// then the probe's ring.
fn draw_arrows(ov: &mut Overlay, proj: &Projector, p: Vec3, arrows: &Arrows, order: &[usize], length: f32) {
    let from = proj.screen(p);
    let mut placed = Placed::default();
    let (cx, cy) = ov.to_canvas(from);
    placed.0.push([cx - 8.0, cy - 8.0, 16.0, 16.0]);
    for &k in order {
        let (d, style, _) = &arrows[k];
        let to = proj.screen(p + *d * length);
        ov.arrow(from, to, *style);
        // The arrow, as small boxes every few pixels, so that no label covers it.
        let (a, b) = (Vec2::from(ov.to_canvas(from)), Vec2::from(ov.to_canvas(to)));
        let steps = (a.distance(b) / 5.0).ceil().max(1.0) as usize;
        for i in 0..=steps {
            let q = a.lerp(b, i as f32 / steps as f32);
            placed.0.push([q.x - 2.0, q.y - 2.0, 4.0, 4.0]);
        }
    }
    for (d, style, label) in arrows {
        tip_label(ov, &mut placed, from, proj.screen(p + *d * length), label, *style);
    }
    ov.ring(from, 7.0, Style::MARK);
    ov.point(from, 2.0, Style::MARK);
}

/// The numbers panel of the probe figure, line by line with each line's colour. Every product
/// is computed from its factors as printed (see [`Shown`]), so the printed digits multiply out.
pub fn probe_lines(scene: &Scene, probe: &Probe) -> Vec<(String, [u8; 4])> {
    let s = probe.surface;
    let light = scene.course.lights[0];
    let m = scene.course.material;
    let sv = shading_vectors(s.p, light.position, scene.course.eye);
    let white = [235, 235, 235, 255];
    let r2 = Shown::fixed(sv.r2, 1);
    let intensity = Shown::sig(light.intensity.x);
    let falloff = Shown::fixed(intensity.value / r2.value, 4);
    let n_dot_l = Shown::fixed(s.n.dot(sv.l), 4);
    let n_dot_h = Shown::fixed(s.n.dot(sv.h), 5);
    let power = Shown::fixed(n_dot_h.value.max(0.0).powf(m.p), 4);
    let (ka, ia) = (Shown::sig(m.ka.x), Shown::sig(scene.course.ambient.x));
    let (kd, ks) = (Shown::fixed(m.kd.x, 3), Shown::fixed(m.ks.x, 4));
    let la = Shown::fixed(ka.value * ia.value, 3);
    let ld = Shown::fixed(kd.value * falloff.value * n_dot_l.value.max(0.0), 3);
    let ls = Shown::fixed(ks.value * falloff.value * power.value, 3);
    let sum1 = Shown::fixed(la.value + ld.value + ls.value, 3);
    let other: f32 = (1..scene.course.lights.len()).map(|k| scene.light_terms(s, k).sum().x).sum();
    let sum2 = Shown::fixed(other, 3);
    let total = Shown::fixed(sum1.value + sum2.value, 3);
    let p = Shown::sig(m.p);
    vec![
        (t!("lesson4-figures-probe-lines-1", x = probe.x, y = probe.y, intensity = intensity), white),
        (t!("lesson4-figures-probe-lines-2", v1 = vec_text(s.p)), white),
        (format!("n = {}", vec_text(s.n)), Style::NORMAL.rgba),
        (format!("l = {}", vec_text(sv.l)), Style::LIGHT.rgba),
        (format!("v = {}", vec_text(sv.v)), Style::VIEW.rgba),
        (format!("h = {}", vec_text(sv.h)), Style::HALF.rgba),
        (t!("lesson4-figures-probe-lines-3", r2 = r2, intensity = intensity, falloff = falloff), white),
        (t!("lesson4-figures-probe-lines-4", n_dot_l = n_dot_l, n_dot_h = n_dot_h), white),
        (t!("lesson4-figures-probe-lines-5", n_dot_h = n_dot_h, p = p, power = power), white),
        (t!("lesson4-figures-probe-lines-6", ka = ka, ia = ia, la = la), white),
        (
            t!(
                "lesson4-figures-probe-lines-7",
                kd = kd,
                falloff = falloff,
                v3 = Shown::fixed(n_dot_l.value.max(0.0), 4),
                ld = ld
            ),
            white,
        ),
        (t!("lesson4-figures-probe-lines-8", ks = ks, falloff = falloff, power = power, ls = ls), white),
        (t!("lesson4-figures-probe-lines-9", la = la, ld = ld, ls = ls, sum1 = sum1), white),
        (t!("lesson4-figures-probe-lines-10", sum1 = sum1, sum2 = sum2, total = total), white),
        (t!("lesson4-figures-probe-lines-11"), [170, 170, 170, 255]),
    ]
}

/// Figure (b): n, l, v and h at the probe, on the camera's view (whole and zoomed) and on a
/// side view, with the numbers of each term.
pub fn probe_figure(scene: &Scene, g: &GBuffer, probe: &Probe) -> Figure {
    let s = probe.surface;
    let light = scene.course.lights[0];
    let sv = shading_vectors(s.p, light.position, scene.course.eye);
    let t = scene.light_terms(s, 0);
    let (n_dot_l, n_dot_h) = (s.n.dot(sv.l), s.n.dot(sv.h));
    let arrows: Arrows = vec![
        (s.n, Style::NORMAL, "n".into()),
        (sv.l, Style::LIGHT, t!("lesson4-figures-probe-figure-1", n_dot_l = format!("{:.3}", n_dot_l))),
        (sv.v, Style::VIEW, "v".into()),
        (sv.h, Style::HALF, t!("lesson4-figures-probe-figure-2", n_dot_h = format!("{:.4}", n_dot_h))),
    ];
    // Drawn in this order, so n ends up on top of h where they nearly coincide.
    let draw_order = [3, 1, 2, 0];
    // The camera view is zoomed ×2 around the probe, and the arrows are 0.8 of the model's
    // radius long or shorter, so that the longest reaches 40% of the panel; when that would
    // leave them under 0.3 of the radius, the zoom is ×1.
    let frame = g.framebuffer.to_image();
    let camera = scene.camera();
    let from = camera.screen(s.p);
    let px_per_unit = |d: Vec3| camera.screen(s.p + d * 0.01).distance(from) / 0.01;
    let per_unit = arrows.iter().map(|(d, _, _)| px_per_unit(*d)).fold(1e-3, f32::max);
    let (w, h) = scene.size;
    let side_px = w.min(h);
    let (_, radius) = scene.bounds_view();
    let fit = |zoom: u32| (0.8 * radius).min(0.4 * side_px as f32 / (zoom as f32 * per_unit));
    let zoom = if fit(2) >= 0.3 * radius { 2 } else { 1 };
    let length = fit(zoom);
    let half = (side_px / (2 * zoom)).max(2);
    // Padded with the frame's black so the probe can sit in the middle of the zoom.
    let mut padded = image::RgbImage::new(w + 2 * half, h + 2 * half);
    image::imageops::replace(&mut padded, &frame, half as i64, half as i64);
    // In the padded image the probe is at (x + half, y + half): the region starts at (x, y).
    let region =
        PixelRect { x0: probe.x, y0: probe.y, x1: probe.x + 2 * half - 1, y1: probe.y + 2 * half - 1 };
    let shown = PixelRect {
        x0: probe.x.saturating_sub(half),
        y0: probe.y.saturating_sub(half),
        x1: (probe.x + half - 1).min(w - 1),
        y1: (probe.y + half - 1).min(h - 1),
    };
    let mut whole = Overlay::from_image(&frame, 1);
    whole.pixel_rect(shown, Style::BBOX);
    whole.ring(probe.centre(), 7.0, Style::MARK);
    whole.legend(&[&t!("lesson4-figures-probe-figure-3"), &t!("lesson4-figures-probe-figure-4")]);
    whole.label(
        probe.centre(),
        &t!("lesson4-figures-probe-figure-5", x = probe.x, y = probe.y),
        Anchor::BelowRight,
    );

    let mut zoomed = Overlay::zoomed(&padded, region, zoom);
    let camera = camera.shifted(Vec2::splat(half as f32));
    draw_arrows(&mut zoomed, &camera, s.p, &arrows, &draw_order, length);

    let side = scene.side_projector(s.p + Vec3::new(0.0, 0.25, 0.35) * length);
    let side_g = scene.render_side(&side);
    let dimmed = Values::of(&side_g, |q| scene.shade(q)).image(0.6);
    let mut side_ov = Overlay::from_image(&dimmed, 1);
    draw_arrows(&mut side_ov, &side, s.p, &arrows, &draw_order, length);
    side_ov.legend(&[&t!("lesson4-figures-probe-figure-6"), &t!("lesson4-figures-probe-figure-7")]);

    let mut numbers = Overlay::blank(w.max(420), h.max(420), BACKGROUND, 1.0);
    numbers.text_size = (w.max(420) as f32 / 30.0).clamp(11.0, 15.0);
    let lines = probe_lines(scene, probe);
    let step = ((h.max(420) as f32 - 12.0) / lines.len() as f32).min(numbers.text_size * 1.9);
    for (k, (line, rgba)) in lines.iter().enumerate() {
        numbers.text_box(8.0, 8.0 + k as f32 * step, line, *rgba);
    }

    let list = [
        Panel::new(whole.into_image(), t!("lesson4-figures-probe-figure-8")),
        Panel::new(zoomed.into_image(), t!("lesson4-figures-probe-figure-9", zoom = zoom)),
        Panel::new(side_ov.into_image(), t!("lesson4-figures-probe-figure-10")),
        Panel::new(numbers.into_image(), t!("lesson4-figures-probe-figure-11")),
    ];
    let angle_to_camera = sv.v.angle_between(-s.p.normalize()).to_degrees();
    let where_ = match probe.kind {
        ProbeKind::Flank => t!("lesson4-figures-probe-figure-12"),
        ProbeKind::Peak => {
            t!("lesson4-figures-probe-figure-13")
        }
    };
    // The caption's n·h as printed, raised to p: the printed factor is its power.
    let nh_shown = Shown::fixed(n_dot_h, 5);
    let factor = nh_shown.value.max(0.0).powf(scene.course.material.p);
    let bright = if factor > 0.05 {
        t!("lesson4-figures-probe-figure-14")
    } else {
        t!("lesson4-figures-probe-figure-15")
    };
    let caption = t!(
        "lesson4-figures-probe-figure-16",
        x = probe.x,
        y = probe.y,
        where_ = where_,
        length = format!("{:.2}", length),
        zoom = zoom,
        angle_to_camera = format!("{:.1}", angle_to_camera),
        nh_shown = nh_shown,
        v8 = format!("{:.1}", n_dot_h.clamp(-1.0, 1.0).acos().to_degrees()),
        p = scene.course.material.p,
        factor = format!("{:.3}", factor),
        bright = bright
    );
    Figure {
        file: "lesson4_probe.png".into(),
        title: t!("lesson4-figures-probe-figure-17"),
        caption,
        tags: vec!["4.1", "4.2", "4.3", "4.4"],
        numbers: vec![
            Number::new(t!("lesson4-figures-probe-figure-18"), format!("({}, {})", probe.x, probe.y)),
            Number::new("n·l", format!("{n_dot_l:.4}")),
            Number::new("n·h", format!("{n_dot_h:.5}")),
            Number::new("r²", format!("{:.2}", sv.r2)),
            Number::new(
                t!("lesson4-figures-probe-figure-19"),
                format!("{:.4}, {:.4}, {:.4}", t.ambient.x, t.diffuse.x, t.specular.x),
            ),
            Number::new(t!("lesson4-figures-probe-figure-20"), format!("{angle_to_camera:.2}°")),
        ],
        picture: Picture::Png(panels(&list, 2)),
    }
}

/// At the pixel where the specular term of `m` (both lights) is largest, each light's share.
fn lobe_overlap(scene: &Scene, g: &GBuffer, m: &Material) -> (f32, f32) {
    let c = &scene.course;
    let spec = |s: &Surface, k: usize| {
        crate::shading::blinn_phong_terms(
            &crate::stages::Reference,
            s.p,
            s.n,
            c.eye,
            &c.lights[k],
            c.ambient,
            m,
        )
        .specular
        .x
    };
    g.pixels().map(|(_, _, s)| (spec(&s, 0), spec(&s, 1))).fold((0.0, 0.0), |best, v| {
        if v.0 + v.1 > best.0 + best.1 {
            v
        } else {
            best
        }
    })
}

/// The exponents of figure (c).
pub const EXPONENTS: [f32; 3] = [10.0, 50.0, 150.0];

/// θ½, the angle between n and h at which `(n·h)^p` falls to one half: `acos(0.5^(1/p))`.
pub fn half_angle(p: f32) -> f32 {
    0.5f32.powf(1.0 / p).acos().to_degrees()
}

/// Figure (c): the sum and the specular term for p = 10, 50 and 150.
pub fn exponents_figure(scene: &Scene, g: &GBuffer) -> Figure {
    let materials: Vec<Material> =
        EXPONENTS.iter().map(|&p| Material { p, ..scene.course.material }).collect();
    let per_exponent: Vec<(Values, Values)> = materials
        .iter()
        .map(|m| {
            let terms = terms_per_pixel(scene, g, m);
            (Values::of_terms(&terms, |t| t.sum()), Values::of_terms(&terms, |t| t.specular))
        })
        .collect();
    let peak = per_exponent.iter().map(|(_, spec)| spec.range().peak).fold(0.0, f32::max);
    // One scale for the row: 1 over the largest printed peak of the three.
    let scale = Scale::of(peak);
    let k = scale.factor();
    let light = scene.course.lights[0];
    let mut sums = Vec::new();
    let mut speculars = Vec::new();
    let mut numbers = Vec::new();
    let mut areas = Vec::new();
    for (m, (sum, spec)) in materials.iter().zip(&per_exponent) {
        let area = g
            .pixels()
            .filter(|(_, _, s)| {
                let sv = shading_vectors(s.p, light.position, scene.course.eye);
                s.n.dot(sv.h).max(0.0).powf(m.p) >= 0.5
            })
            .count();
        areas.push(area);
        let r = spec.range();
        sums.push(Panel::rgb(&sum.image(1.0), t!("lesson4-figures-exponents-figure-1", p = m.p)));
        let shown_as = if Shown::sig(r.peak).text == scale.peak.text {
            scale.text()
        } else {
            t!("lesson4-figures-exponents-figure-2", k = scale.k)
        };
        speculars.push(Panel::rgb(
            &spec.image(k),
            t!("lesson4-figures-exponents-figure-3", p = m.p, v2 = Shown::sig(r.max), shown_as = shown_as),
        ));
        numbers.push(Number::new(
            t!("lesson4-figures-exponents-figure-4", p = m.p),
            t!("lesson4-figures-exponents-figure-5", v1 = format!("{:.2}", half_angle(m.p)), area = area),
        ));
    }
    // Where the broadest lobe (p = 10) peaks, how much of it each light gives: its two lobes
    // overlap, so its max is a little above one light's ks·I/r².
    let (l1, l2) = lobe_overlap(scene, g, &materials[0]);
    let predicted = (half_angle(EXPONENTS[0]) / half_angle(EXPONENTS[2])).powi(2);
    let measured = areas[0] as f32 / areas[2].max(1) as f32;
    numbers.push(Number::new(
        t!("lesson4-figures-exponents-figure-6"),
        t!(
            "lesson4-figures-exponents-figure-7",
            measured = format!("{:.1}", measured),
            predicted = format!("{:.1}", predicted)
        ),
    ));
    sums.extend(speculars);
    let caption = t!(
        "lesson4-figures-exponents-figure-8",
        v1 = scale.text(),
        v2 = Shown::fixed(l1, 3),
        v3 = Shown::fixed(l2, 3),
        v4 = format!("{:.1}", half_angle(10.0)),
        v5 = format!("{:.1}", half_angle(50.0)),
        v6 = format!("{:.1}", half_angle(150.0)),
        v7 = areas[0],
        v8 = areas[1],
        v9 = areas[2],
        measured = format!("{:.1}", measured),
        predicted = format!("{:.1}", predicted)
    );
    Figure {
        file: "lesson4_exponents.png".into(),
        title: t!("lesson4-figures-exponents-figure-9"),
        caption,
        tags: vec!["4.3", "4.4"],
        numbers,
        picture: Picture::Png(panels(&sums, 3)),
    }
}

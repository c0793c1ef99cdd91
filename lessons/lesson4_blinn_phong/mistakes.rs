//! Wrong versions of the terms, written here in the lesson (never in `src/`) for two uses: the
//! figure that shows what each mistake looks like, and the checkpoints' hints, which name the
//! mistake whose numbers the code under test reproduces.

use crate::stages::Reference;
use crate::t;
use glam::Vec3;

use crate::shading::{Light, Material, Terms};

/// A common mistake in (4.1)–(4.4).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Mistake {
    /// `n·l` and `n·h` used without `max(0, ·)`: light from behind becomes negative light.
    NoClamp,
    /// `I/r` instead of `I/r²`.
    OverR,
    /// No falloff at all: `I` instead of `I/r²`.
    NoFalloff,
    /// `h = l + v`, not normalized.
    UnnormalizedHalf,
    /// Phong's reflect vector: `(r·v)^p` with `r = 2(n·l)n − l`, instead of the half vector.
    PhongReflect,
    /// The half vector built from the light alone: `h = l`.
    HalfIsLight,
    /// v pointing from the eye to the point (`p − eye`), so h is built from the wrong side.
    ViewFlipped,
    /// The ambient multiplied by `max(0, n·l)`, as if it came from the light.
    AmbientFromLight,
    /// `l = light − p` used as it is, not normalized: in `n·l` and in the half vector.
    UnnormalizedLight,
    /// `v = eye − p` used as it is in the half vector, not normalized.
    UnnormalizedView,
    /// `l = p − light`, pointing from the light to the point.
    LightFlipped,
    /// l, r and v measured from the origin (`light`, `eye`) instead of from the point `p`.
    FromOrigin,
    /// `max(0, n·h)` without the power `p`.
    NoExponent,
    /// The course's exponent 150 written in place of the material's `p`.
    CourseExponent,
}

impl Mistake {
    /// Every mistake, in the order the hints try them.
    pub const ALL: [Mistake; 14] = [
        Mistake::NoClamp,
        Mistake::OverR,
        Mistake::NoFalloff,
        Mistake::UnnormalizedHalf,
        Mistake::PhongReflect,
        Mistake::HalfIsLight,
        Mistake::ViewFlipped,
        Mistake::AmbientFromLight,
        Mistake::UnnormalizedLight,
        Mistake::UnnormalizedView,
        Mistake::LightFlipped,
        Mistake::FromOrigin,
        Mistake::NoExponent,
        Mistake::CourseExponent,
    ];

    /// The hint a checkpoint prints when the code reproduces this mistake.
    pub fn hint(self) -> String {
        t!(match self {
            Mistake::NoClamp => "lesson4-mistake-NoClamp-hint",
            Mistake::OverR => "lesson4-mistake-OverR-hint",
            Mistake::NoFalloff => "lesson4-mistake-NoFalloff-hint",
            Mistake::UnnormalizedHalf => "lesson4-mistake-UnnormalizedHalf-hint",
            Mistake::PhongReflect => "lesson4-mistake-PhongReflect-hint",
            Mistake::HalfIsLight => "lesson4-mistake-HalfIsLight-hint",
            Mistake::ViewFlipped => "lesson4-mistake-ViewFlipped-hint",
            Mistake::AmbientFromLight => "lesson4-mistake-AmbientFromLight-hint",
            Mistake::UnnormalizedLight => "lesson4-mistake-UnnormalizedLight-hint",
            Mistake::UnnormalizedView => "lesson4-mistake-UnnormalizedView-hint",
            Mistake::LightFlipped => "lesson4-mistake-LightFlipped-hint",
            Mistake::FromOrigin => "lesson4-mistake-FromOrigin-hint",
            Mistake::NoExponent => "lesson4-mistake-NoExponent-hint",
            Mistake::CourseExponent => "lesson4-mistake-CourseExponent-hint",
        })
    }

    /// A short name for figure captions.
    pub fn label(self) -> String {
        t!(match self {
            Mistake::NoClamp => "lesson4-mistake-NoClamp-label",
            Mistake::OverR => "lesson4-mistake-OverR-label",
            Mistake::NoFalloff => "lesson4-mistake-NoFalloff-label",
            Mistake::UnnormalizedHalf => "lesson4-mistake-UnnormalizedHalf-label",
            Mistake::PhongReflect => "lesson4-mistake-PhongReflect-label",
            Mistake::HalfIsLight => "lesson4-mistake-HalfIsLight-label",
            Mistake::ViewFlipped => "lesson4-mistake-ViewFlipped-label",
            Mistake::AmbientFromLight => "lesson4-mistake-AmbientFromLight-label",
            Mistake::UnnormalizedLight => "lesson4-mistake-UnnormalizedLight-label",
            Mistake::UnnormalizedView => "lesson4-mistake-UnnormalizedView-label",
            Mistake::LightFlipped => "lesson4-mistake-LightFlipped-label",
            Mistake::FromOrigin => "lesson4-mistake-FromOrigin-label",
            Mistake::NoExponent => "lesson4-mistake-NoExponent-label",
            Mistake::CourseExponent => "lesson4-mistake-CourseExponent-label",
        })
    }

    /// The three terms of one light at `p`, computed with this mistake. Written out here in
    /// full, independent of `src/shading.rs`, so the hints still work when that code is wrong.
    pub fn terms(
        self,
        p: Vec3,
        n: Vec3,
        eye: Vec3,
        light: &Light,
        ambient_intensity: Vec3,
        m: &Material,
    ) -> Terms {
        let to_light = light.position - p;
        let mut r2 = to_light.length_squared();
        let mut l = to_light / r2.sqrt();
        let mut v = (eye - p).normalize();
        match self {
            Mistake::UnnormalizedLight => l = to_light,
            Mistake::UnnormalizedView => v = eye - p,
            Mistake::LightFlipped => l = -l,
            Mistake::FromOrigin => {
                r2 = light.position.length_squared();
                l = light.position.normalize();
                v = eye.normalize();
            }
            _ => {}
        }
        let mut h = (l + v).normalize();
        let mut falloff = light.intensity / r2;
        let clamp = |x: f32| if self == Mistake::NoClamp { x } else { x.max(0.0) };
        match self {
            Mistake::OverR => falloff = light.intensity / r2.sqrt(),
            Mistake::NoFalloff => falloff = light.intensity,
            Mistake::UnnormalizedHalf => h = l + v,
            Mistake::HalfIsLight => h = l,
            Mistake::ViewFlipped => {
                v = -v;
                h = (l + v).normalize_or_zero();
            }
            _ => {}
        }
        let exponent = match self {
            Mistake::NoExponent => 1.0,
            Mistake::CourseExponent => 150.0,
            _ => m.p,
        };
        let specular_cos = if self == Mistake::PhongReflect {
            let r = 2.0 * n.dot(l) * n - l;
            r.dot(v)
        } else {
            n.dot(h)
        };
        let ambient = if self == Mistake::AmbientFromLight {
            m.ka * ambient_intensity * n.dot(l).max(0.0)
        } else {
            m.ka * ambient_intensity
        };
        Terms {
            ambient,
            diffuse: m.kd * falloff * clamp(n.dot(l)),
            specular: m.ks * falloff * clamp(specular_cos).powf(exponent),
        }
    }
}

/// Which term of [`Terms`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Term {
    /// La.
    Ambient,
    /// Ld.
    Diffuse,
    /// Ls.
    Specular,
}

impl Term {
    /// The term's value.
    pub fn of(self, t: &Terms) -> Vec3 {
        match self {
            Term::Ambient => t.ambient,
            Term::Diffuse => t.diffuse,
            Term::Specular => t.specular,
        }
    }

    /// Its name with its symbol.
    pub fn name(self) -> String {
        t!(match self {
            Term::Ambient => "lesson4-term-Ambient-name",
            Term::Diffuse => "lesson4-term-Diffuse-name",
            Term::Specular => "lesson4-term-Specular-name",
        })
    }
}

/// The hint for a wrong `term` at one configuration: the first mistake whose value matches
/// `actual` (the code under test reproduces it) where it differs from `expected`, else
/// `fallback`.
#[allow(clippy::too_many_arguments)]
pub fn diagnose(
    actual: Vec3,
    expected: Vec3,
    term: Term,
    (p, n, eye): (Vec3, Vec3, Vec3),
    light: &Light,
    ambient_intensity: Vec3,
    m: &Material,
    fallback: &str,
) -> String {
    let close = |a: Vec3, b: Vec3| (a - b).abs().max_element() <= 1e-4 * (1.0 + b.abs().max_element());
    for mistake in Mistake::ALL {
        let wrong = term.of(&mistake.terms(p, n, eye, light, ambient_intensity, m));
        if !close(wrong, expected) && close(actual, wrong) {
            return t!("lesson4-mistakes-diagnose-1", v1 = term.name(), v2 = mistake.hint());
        }
    }
    fallback.to_string()
}

/// Figure (f): the sum as it is, and as five common mistakes make it.
pub fn mistakes_figure(scene: &super::scene::Scene, g: &super::scene::GBuffer) -> crate::lesson::Figure {
    use super::figures::Values;
    use crate::figure::{panels, Panel};
    use crate::lesson::{Figure, Number, Picture};

    let wrong = |mistake: Mistake, s: super::scene::Surface| -> Vec3 {
        let lights = &scene.course.lights;
        lights
            .iter()
            .map(|l| {
                mistake
                    .terms(s.p, s.n, scene.course.eye, l, scene.course.ambient, &scene.course.material)
                    .sum()
            })
            .sum()
    };
    let not_renormalized = |s: super::scene::Surface| -> Vec3 {
        scene.course.blinn_phong(&Reference, s.p, s.n_interpolated, scene.course.material.kd)
    };
    let correct = Values::of(g, |s| scene.shade(s));
    let mut list = vec![Panel::rgb(&correct.image(1.0), t!("lesson4-mistakes-mistakes-figure-1"))];
    let mut numbers = Vec::new();
    // h = l + v: (n·(l + v))^150 passes f32's largest value, 3.4·10³⁸, so the render holds +∞
    // there; its panel says how large the value is, computed in f64.
    let (peak, power) = unnormalized_half_peak(scene, g);
    let overflowed =
        g.pixels().filter(|&(_, _, s)| !wrong(Mistake::UnnormalizedHalf, s).x.is_finite()).count();
    let mut add = |label: &str, values: Values, max_in_f64: Option<f64>| {
        let (r, n) = (values.range(), values.changed_from(&correct));
        let range = match max_in_f64 {
            Some(max) => {
                t!(
                    "lesson4-mistakes-mistakes-figure-2",
                    v1 = crate::lessons::shown::Shown::sig(r.min),
                    v2 = scientific(max)
                )
            }
            None => r.text(),
        };
        list.push(Panel::rgb(
            &values.image(1.0),
            t!("lesson4-mistakes-mistakes-figure-3", label = label, range = range),
        ));
        numbers.push(Number::new(
            t!("lesson4-mistakes-mistakes-figure-4", label = label),
            t!("lesson4-mistakes-mistakes-figure-5", range = range, n = n),
        ));
        n
    };
    for mistake in [Mistake::NoClamp, Mistake::OverR, Mistake::UnnormalizedHalf, Mistake::PhongReflect] {
        let max = (mistake == Mistake::UnnormalizedHalf).then_some(peak);
        add(&mistake.label(), Values::of(g, |s| wrong(mistake, s)), max);
    }
    let n = add(&t!("lesson4-mistakes-mistakes-figure-6"), Values::of(g, not_renormalized), None);
    let shortest = g.pixels().map(|(_, _, s)| s.n_interpolated.length()).fold(f32::INFINITY, f32::min);
    numbers.push(Number::new(t!("lesson4-mistakes-mistakes-figure-7"), format!("{shortest:.5}")));
    numbers.push(Number::new(t!("lesson4-mistakes-mistakes-figure-8"), scientific(power)));
    numbers.push(Number::new(t!("lesson4-mistakes-mistakes-figure-9"), overflowed));
    Figure {
        file: "lesson4_mistakes.png".into(),
        title: t!("lesson4-mistakes-mistakes-figure-10"),
        caption: t!(
            "lesson4-mistakes-mistakes-figure-11",
            v1 = scientific(power),
            overflowed = overflowed,
            v3 = scientific(peak),
            shortest = format!("{:.4}", shortest),
            n = n
        ),
        tags: vec!["4.2", "4.3", "4.4"],
        numbers,
        picture: Picture::Png(panels(&list, 3)),
    }
}

/// The largest red value of the sum with h = l + v not normalized, over the pixels of `g`,
/// and the largest power (n·(l + v))^p on the way, both computed in f64: in f32 the power
/// overflows to +∞.
fn unnormalized_half_peak(scene: &super::scene::Scene, g: &super::scene::GBuffer) -> (f64, f64) {
    let mut power = 0.0f64;
    let c = &scene.course;
    let m = &c.material;
    let d = |v: Vec3| v.as_dvec3();
    let peak = g
        .pixels()
        .map(|(_, _, s)| {
            let (p, n) = (d(s.p), d(s.n));
            let v = (d(c.eye) - p).normalize();
            c.lights
                .iter()
                .map(|light| {
                    let to_light = d(light.position) - p;
                    let r2 = to_light.length_squared();
                    let l = to_light / r2.sqrt();
                    let falloff = light.intensity.x as f64 / r2;
                    let h = l + v;
                    let lobe = n.dot(h).max(0.0).powf(m.p as f64);
                    power = power.max(lobe);
                    m.ka.x as f64 * c.ambient.x as f64
                        + m.kd.x as f64 * falloff * n.dot(l).max(0.0)
                        + m.ks.x as f64 * falloff * lobe
                })
                .sum::<f64>()
        })
        .fold(0.0, f64::max);
    (peak, power)
}

/// `1.2·10⁴⁴`: a large number in scientific notation with a superscript exponent.
pub fn scientific(x: f64) -> String {
    if x.abs() < 1e5 {
        return format!("{x:.3}");
    }
    let e = x.abs().log10().floor() as i32;
    let mantissa = x / 10f64.powi(e);
    let sup: String = e
        .to_string()
        .chars()
        .map(|c| match c {
            '-' => '⁻',
            d => ['⁰', '¹', '²', '³', '⁴', '⁵', '⁶', '⁷', '⁸', '⁹'][d.to_digit(10).unwrap_or(0) as usize],
        })
        .collect();
    format!("{mantissa:.1}·10{sup}")
}

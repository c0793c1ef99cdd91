//! Wrong versions of the terms, written here in the lesson (never in `src/`) for two uses: the
//! figure that shows what each mistake looks like, and the checkpoints' hints, which name the
//! mistake whose numbers the code under test reproduces.

use crate::stages::Reference;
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
    pub fn hint(self) -> &'static str {
        match self {
            Mistake::NoClamp => "missing max(0, ·): a light behind the surface gives negative light (4.2, 4.3)",
            Mistake::OverR => "divided by r instead of r²: the falloff is I/r² with r² = |light − p|² (4.2, 4.3)",
            Mistake::NoFalloff => "no falloff: the light reaching p is I/r², not I (4.2, 4.3)",
            Mistake::UnnormalizedHalf => "h = l + v not normalized: |l + v| is up to 2, so n·h can exceed 1 (4.4)",
            Mistake::PhongReflect => {
                "used the reflect vector (Phong, (r·v)^p) instead of the half vector (Blinn-Phong, (n·h)^p) (4.3, 4.4)"
            }
            Mistake::HalfIsLight => "h built from l alone: h = normalize(l + v) needs the view direction too (4.4)",
            Mistake::ViewFlipped => "v points from the eye to the point: v = normalize(eye − p), toward the eye (4.4)",
            Mistake::AmbientFromLight => "ambient scaled by n·l: La = ka·Ia does not depend on the light (4.1)",
            Mistake::UnnormalizedLight => {
                "l is not normalized: l = (light − p)/r is a unit vector; used as it is, n·l carries a factor r and \
                 tilts h toward the light (4.2, 4.4)"
            }
            Mistake::UnnormalizedView => {
                "v is not normalized: v = (eye − p)/|eye − p| is a unit vector; used as it is, h leans toward the \
                 eye (4.4)"
            }
            Mistake::LightFlipped => {
                "l points from the light to the point: l = normalize(light − p), from p toward the light (4.2)"
            }
            Mistake::FromOrigin => {
                "l, r and v were measured from the origin: they start at the shading point, l = normalize(light − p), \
                 r = |light − p|, v = normalize(eye − p) (4.2, 4.4)"
            }
            Mistake::NoExponent => {
                "the exponent p is missing: Ls = ks·(I/r²)·max(0, n·h)^p — the power makes the highlight small (4.3)"
            }
            Mistake::CourseExponent => {
                "the exponent is fixed to 150, the course's value: raise max(0, n·h) to the exponent passed in (4.3)"
            }
        }
    }

    /// A short name for figure captions.
    pub fn label(self) -> &'static str {
        match self {
            Mistake::NoClamp => "no max(0, ·)",
            Mistake::OverR => "I/r instead of I/r²",
            Mistake::NoFalloff => "no falloff",
            Mistake::UnnormalizedHalf => "h = l + v, not normalized",
            Mistake::PhongReflect => "Phong: (r·v)^p",
            Mistake::HalfIsLight => "h = l",
            Mistake::ViewFlipped => "v = p − eye",
            Mistake::AmbientFromLight => "ambient × n·l",
            Mistake::UnnormalizedLight => "l = light − p, not normalized",
            Mistake::UnnormalizedView => "v = eye − p, not normalized",
            Mistake::LightFlipped => "l = p − light",
            Mistake::FromOrigin => "l, r, v from the origin",
            Mistake::NoExponent => "no exponent",
            Mistake::CourseExponent => "exponent 150",
        }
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
    pub fn name(self) -> &'static str {
        match self {
            Term::Ambient => "ambient La",
            Term::Diffuse => "diffuse Ld",
            Term::Specular => "specular Ls",
        }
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
            return format!("your {} equals that of this mistake: {}", term.name(), mistake.hint());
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
    let mut list = vec![Panel::rgb(&correct.image(1.0), "correct: (4.1)–(4.4) as written")];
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
                format!("{} … {} (in f64)", crate::lessons::shown::Shown::sig(r.min), scientific(max))
            }
            None => r.text(),
        };
        list.push(Panel::rgb(&values.image(1.0), format!("{label}: red {range}")));
        numbers.push(Number::new(format!("{label}: red min … max; pixels changed"), format!("{range}; {n}")));
        n
    };
    for mistake in [Mistake::NoClamp, Mistake::OverR, Mistake::UnnormalizedHalf, Mistake::PhongReflect] {
        let max = (mistake == Mistake::UnnormalizedHalf).then_some(peak);
        add(mistake.label(), Values::of(g, |s| wrong(mistake, s)), max);
    }
    let n = add("n not re-normalized", Values::of(g, not_renormalized), None);
    let shortest = g.pixels().map(|(_, _, s)| s.n_interpolated.length()).fold(f32::INFINITY, f32::min);
    numbers.push(Number::new("shortest interpolated normal", format!("{shortest:.5}")));
    numbers.push(Number::new("h = l + v: largest (n·h)^p, in f64", scientific(power)));
    numbers
        .push(Number::new("h = l + v: pixels where (n·h)^p passes f32's largest value 3.4·10³⁸", overflowed));
    Figure {
        file: "lesson4_mistakes.png".into(),
        title: "What the common mistakes look like".into(),
        caption: format!(
            "The frame as (4.1)–(4.4) make it (top left), then with one mistake each, all shown ×1 and clamped, with \
             the red channel's min … max before clamping. Without max(0, ·) a light behind the surface subtracts \
             light: the side facing away from one light goes darker than the ambient, and values go negative. \
             Dividing by r instead of r² makes the light r times too strong (r ≈ 29 and 39 here), so nearly all is white. An \
             unnormalized h = l + v has a length near 2, so (n·h)^150 explodes into a white disc: (n·h)^150 reaches {}, past \
             f32's largest value 3.4·10³⁸, on {overflowed} pixels, where a float render holds +∞ (the panel's \
             maximum, {}, is the sum computed in f64). Phong's reflect \
             vector with the same p gives a smaller highlight: the angle between r and v is about twice the angle \
             between n and h. Shading with the interpolated normal without re-normalizing it (shortest {shortest:.4}) \
             dims the highlight between vertices ({n} pixels change). The checkpoints' hints name these mistakes \
             when your numbers reproduce one.",
            scientific(power),
            scientific(peak),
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

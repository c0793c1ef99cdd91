//! Learner mode for lesson 4: the three Blinn-Phong terms the learner writes
//! (`learner/lesson4.rs`), their reference versions, the checks — whose hints name the mistake
//! of `mistakes.rs` that the learner's numbers reproduce — and the stage's picture.

use crate::stages::{Reference, Stages};
use glam::Vec3;

use super::mistakes::Mistake;
use super::scene::Scene;
use crate::games101::{AMBIENT, EYE, LIGHTS};
use crate::lesson::{Outcome, RunContext};
use crate::practice::{close3, course_picture, v3, Exercise, PracticeCheck, Task};
use crate::shading::{blinn_phong_terms, Light, Material};

fn material(ka: Vec3, kd: Vec3, ks: Vec3, p: f32) -> Material {
    Material { ka, kd, ks, p }
}

/// (4.1) The reference ambient term `La = ka·Ia`.
pub fn ambient(ka: Vec3, ambient_intensity: Vec3) -> Vec3 {
    blinn_phong_terms(
        &Reference,
        Vec3::ZERO,
        Vec3::Z,
        Vec3::Z,
        &LIGHTS[0],
        ambient_intensity,
        &material(ka, Vec3::ZERO, Vec3::ZERO, 1.0),
    )
    .ambient
}

/// (4.2) The reference diffuse term `Ld = kd·(I/r²)·max(0, n·l)` (the eye does not matter).
pub fn diffuse(kd: Vec3, light: &Light, p: Vec3, n: Vec3) -> Vec3 {
    blinn_phong_terms(&Reference, p, n, p + n, light, Vec3::ZERO, &material(Vec3::ZERO, kd, Vec3::ZERO, 1.0))
        .diffuse
}

/// (4.3) The reference specular term `Ls = ks·(I/r²)·max(0, n·h)^p`.
pub fn specular(ks: Vec3, exponent: f32, light: &Light, p: Vec3, n: Vec3, eye: Vec3) -> Vec3 {
    blinn_phong_terms(
        &Reference,
        p,
        n,
        eye,
        light,
        Vec3::ZERO,
        &material(Vec3::ZERO, Vec3::ZERO, ks, exponent),
    )
    .specular
}

const TASKS: &[Task] = &[
    Task { function: "ambient", what: "(4.1) La = ka·Ia" },
    Task { function: "diffuse", what: "(4.2) Ld = kd·(I/r²)·max(0, n·l), l the unit vector from p to the light, r its distance" },
    Task {
        function: "specular",
        what: "(4.3), (4.4) Ls = ks·(I/r²)·max(0, n·h)^p, h = normalize(l + v), v the unit vector from p to the eye",
    },
];

/// The lesson's exercise.
pub fn exercise() -> Exercise {
    Exercise {
        file: "learner/lesson4.rs",
        tasks: TASKS,
        start: "ambient is one product (Vec3 * Vec3 is component-wise). For diffuse and specular: to_light = \
                light.position − p, r² = to_light.length_squared(), l = to_light / r (unit), the light arriving is \
                light.intensity / r². diffuse: kd · arriving · n.dot(l).max(0.0). specular: v = (eye − p).normalize(), \
                h = (l + v).normalize(), ks · arriving · n.dot(h).max(0.0).powf(exponent).",
        checks,
        picture,
        picture_caption: "The lesson's model in the course's scene (two lights, eye at z = 10), lit with your ambient + diffuse + specular.",
    }
}

/// The exercise checks, in teaching order.
pub fn checks() -> Vec<PracticeCheck> {
    vec![
        PracticeCheck {
            name: "ambient_is_ka_times_ia",
            about: "(4.1) ka = (0.1, 0.2, 0.3), Ia = (2, 2, 2) give La = (0.2, 0.4, 0.6)",
            check: ambient_is_ka_times_ia,
        },
        PracticeCheck {
            name: "diffuse_matches_hand_computed_values",
            about: "(4.2) at three worked points: kd·1, kd·1.6 and kd·3.84 with kd = (0.25, 0.5, 1)",
            check: diffuse_matches_hand_computed_values,
        },
        PracticeCheck {
            name: "specular_matches_hand_computed_values",
            about: "(4.3) at the same points: 0.5, 0.59049 and 1.874048",
            check: specular_matches_hand_computed_values,
        },
        PracticeCheck {
            name: "light_behind_gives_no_diffuse_or_specular",
            about: "(4.2), (4.3) a light below the surface gives exactly zero diffuse and specular",
            check: light_behind_gives_no_diffuse_or_specular,
        },
        PracticeCheck {
            name: "light_falls_off_as_one_over_r_squared",
            about: "(4.2) moving the light from distance 2 to 4 straight above divides the diffuse term by 4",
            check: light_falls_off_as_one_over_r_squared,
        },
    ]
}

/// One worked point: p, n, eye, light and the exponent.
struct Point {
    name: &'static str,
    p: Vec3,
    n: Vec3,
    eye: Vec3,
    light: Light,
    exponent: f32,
}

/// The worked points of the lesson's checkpoints (arithmetic in checks.rs).
fn points() -> [Point; 3] {
    [
        Point {
            name: "point A (light (0, 0, 5), I = 25, eye (0, 0, 10), n = +z, p = 0, exponent 10)",
            p: Vec3::ZERO,
            n: Vec3::Z,
            eye: Vec3::new(0.0, 0.0, 10.0),
            light: Light { position: Vec3::new(0.0, 0.0, 5.0), intensity: Vec3::splat(25.0) },
            exponent: 10.0,
        },
        Point {
            name: "point B (light (3, 0, 4), I = 50, eye (0, 0, 10), n = +z, p = 0, exponent 10)",
            p: Vec3::ZERO,
            n: Vec3::Z,
            eye: Vec3::new(0.0, 0.0, 10.0),
            light: Light { position: Vec3::new(3.0, 0.0, 4.0), intensity: Vec3::splat(50.0) },
            exponent: 10.0,
        },
        Point {
            name: "point C (p = (1, 1, 1), n = (0, 0.6, 0.8), light (1, 5, 4), I = 100, eye (1, 1, 3), exponent 4)",
            p: Vec3::ONE,
            n: Vec3::new(0.0, 0.6, 0.8),
            eye: Vec3::new(1.0, 1.0, 3.0),
            light: Light { position: Vec3::new(1.0, 5.0, 4.0), intensity: Vec3::splat(100.0) },
            exponent: 4.0,
        },
    ]
}

const KD: Vec3 = Vec3::new(0.25, 0.5, 1.0);
const KS: Vec3 = Vec3::splat(0.5);

#[derive(Clone, Copy, PartialEq)]
enum Which {
    Diffuse,
    Specular,
}

/// The hint for a wrong term: the mistake of `mistakes.rs` that gives the learner's value, or
/// one of two more that the list there does not have.
fn hint(which: Which, pt: &Point, actual: Vec3) -> String {
    let m = material(Vec3::ZERO, KD, KS, pt.exponent);
    let mut suspects: Vec<(Vec3, String)> = Mistake::ALL
        .iter()
        .map(|mistake| {
            let t = mistake.terms(pt.p, pt.n, pt.eye, &pt.light, Vec3::ZERO, &m);
            (if which == Which::Diffuse { t.diffuse } else { t.specular }, mistake.hint().to_string())
        })
        .collect();
    let to_light = pt.light.position - pt.p;
    let r2 = to_light.length_squared();
    if which == Which::Diffuse {
        suspects.push((
            KD * pt.light.intensity / r2 * pt.n.dot(to_light).max(0.0),
            "l is not normalized: l = (light − p)/r, a unit vector, or n·l is scaled by the distance (4.2)"
                .into(),
        ));
    } else {
        suspects.push((
            KS * pt.light.intensity / r2 * pt.n.dot((to_light / r2.sqrt() + (pt.eye - pt.p).normalize()).normalize()).max(0.0),
            "the exponent p is missing: Ls = ks·(I/r²)·max(0, n·h)^p — the power makes the highlight small (4.3)".into(),
        ));
    }
    let expected = if which == Which::Diffuse {
        diffuse(KD, &pt.light, pt.p, pt.n)
    } else {
        specular(KS, pt.exponent, &pt.light, pt.p, pt.n, pt.eye)
    };
    suspects
        .into_iter()
        .find(|(value, _)| close3(*value, actual, 1e-5) && !close3(*value, expected, 1e-5))
        .map(|(_, h)| h)
        .unwrap_or_else(|| match which {
            Which::Diffuse => "recompute by hand: l = (light − p)/|light − p|, I/r² with r² = |light − p|², kd·(I/r²)·max(0, n·l)".into(),
            Which::Specular => "recompute by hand: v = normalize(eye − p), h = normalize(l + v), ks·(I/r²)·max(0, n·h)^p".into(),
        })
}

fn compare(which: Which, pt: &Point, stages: &dyn Stages) -> Outcome {
    let (expected, actual, call) = match which {
        Which::Diffuse => (
            diffuse(KD, &pt.light, pt.p, pt.n),
            stages.diffuse(KD, &pt.light, pt.p, pt.n),
            format!("diffuse(kd = {}, …) at {}", v3(KD), pt.name),
        ),
        Which::Specular => (
            specular(KS, pt.exponent, &pt.light, pt.p, pt.n, pt.eye),
            stages.specular(KS, pt.exponent, &pt.light, pt.p, pt.n, pt.eye),
            format!("specular(ks = 0.5, …) at {}", pt.name),
        ),
    };
    let passed = close3(actual, expected, 1e-5 * expected.max_element().max(1.0));
    Outcome::check(
        passed,
        call,
        format!("{} ± 1e-5", v3(expected)),
        v3(actual),
        if passed { String::new() } else { hint(which, pt, actual) },
    )
}

fn ambient_is_ka_times_ia(stages: &dyn Stages) -> Outcome {
    let (ka, ia) = (Vec3::new(0.1, 0.2, 0.3), Vec3::splat(2.0));
    let expected = ambient(ka, ia);
    let actual = stages.ambient(ka, ia);
    let passed = close3(actual, expected, 1e-6);
    let hint = if passed {
        ""
    } else if close3(actual, ka, 1e-6) {
        "Ia is missing: La = ka·Ia (4.1)"
    } else if close3(actual, ia, 1e-6) {
        "ka is missing: La = ka·Ia (4.1)"
    } else if close3(actual, ka + ia, 1e-6) {
        "added instead of multiplied: La = ka·Ia, component by component (4.1)"
    } else {
        "La = ka·Ia, the product of two colours, component by component (4.1)"
    };
    Outcome::check(
        passed,
        format!("ambient(ka = {}, Ia = {})", v3(ka), v3(ia)),
        v3(expected),
        v3(actual),
        hint,
    )
}

fn diffuse_matches_hand_computed_values(stages: &dyn Stages) -> Outcome {
    Outcome::all(points().iter().map(|pt| compare(Which::Diffuse, pt, stages)))
}

fn specular_matches_hand_computed_values(stages: &dyn Stages) -> Outcome {
    Outcome::all(points().iter().map(|pt| compare(Which::Specular, pt, stages)))
}

fn light_behind_gives_no_diffuse_or_specular(stages: &dyn Stages) -> Outcome {
    let pt = Point {
        name: "p = 0, n = +z, light (1, 0, −3) below the surface, I = 10, eye (−1, 0.5, 1), exponent 2",
        p: Vec3::ZERO,
        n: Vec3::Z,
        eye: Vec3::new(-1.0, 0.5, 1.0),
        light: Light { position: Vec3::new(1.0, 0.0, -3.0), intensity: Vec3::splat(10.0) },
        exponent: 2.0,
    };
    let d = stages.diffuse(KD, &pt.light, pt.p, pt.n);
    let s = stages.specular(KS, pt.exponent, &pt.light, pt.p, pt.n, pt.eye);
    let passed = d == Vec3::ZERO && s == Vec3::ZERO;
    let hint = if passed {
        String::new()
    } else if d.min_element() < 0.0 || s.min_element() < 0.0 {
        Mistake::NoClamp.hint().to_string()
    } else if d != Vec3::ZERO {
        hint(Which::Diffuse, &pt, d)
    } else {
        // (n·h) can be positive with the light behind: only max(0, ·) of a negative n·h, or an
        // even power of it, gives a wrong positive value here.
        "the specular term must be zero when n·h ≤ 0; a negative n·h raised to an even power turns positive — clamp \
         with max(0, ·) before the power (4.3)"
            .into()
    };
    Outcome::check(
        passed,
        format!("diffuse and specular at {}", pt.name),
        "diffuse (0, 0, 0) and specular (0, 0, 0)",
        format!("diffuse {}, specular {}", v3(d), v3(s)),
        hint,
    )
}

fn light_falls_off_as_one_over_r_squared(stages: &dyn Stages) -> Outcome {
    let light = |d: f32| Light { position: Vec3::new(0.0, 0.0, d), intensity: Vec3::splat(16.0) };
    let near = stages.diffuse(KD, &light(2.0), Vec3::ZERO, Vec3::Z);
    let far = stages.diffuse(KD, &light(4.0), Vec3::ZERO, Vec3::Z);
    let ratio = near.z / far.z;
    let passed =
        near.is_finite() && far.is_finite() && (ratio - 4.0).abs() <= 1e-4 && close3(near, KD * 4.0, 1e-5);
    let hint = if passed {
        ""
    } else if (ratio - 2.0).abs() <= 1e-4 {
        Mistake::OverR.hint()
    } else if (ratio - 1.0).abs() <= 1e-4 {
        Mistake::NoFalloff.hint()
    } else {
        "the light arriving is I/r² with r² = |light − p|² (4.2)"
    };
    Outcome::check(
        passed,
        "diffuse with kd = (0.25, 0.5, 1), n = +z at p = 0, light I = 16 straight above at distance 2, then 4",
        "(1, 2, 4) then (0.25, 0.5, 1): a ratio of 4",
        format!("{} then {}: a ratio of {ratio:.4}", v3(near), v3(far)),
        hint,
    )
}

/// The lesson's model in the course's scene, lit with `imp`'s three terms over both lights.
pub fn picture(stages: &dyn Stages, ctx: &RunContext) -> anyhow::Result<image::RgbImage> {
    let mesh = ctx.load_model("sphere.obj")?;
    let size = ctx.size_or((400, 400));
    let scene = Scene::course(mesh, size);
    let m = scene.material;
    Ok(course_picture(&scene.mesh, &scene.matrices, size, |frag, n| {
        let p = frag.varyings.p_view;
        LIGHTS
            .iter()
            .map(|light| {
                stages.ambient(m.ka, AMBIENT)
                    + stages.diffuse(m.kd, light, p, n)
                    + stages.specular(m.ks, m.p, light, p, n, EYE)
            })
            .sum()
    }))
}

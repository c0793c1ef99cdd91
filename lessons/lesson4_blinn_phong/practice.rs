//! Learner mode for lesson 4: the three Blinn-Phong terms the learner writes
//! (`learner/lesson4.rs`), the checks — whose hints name the mistake of `mistakes.rs` that the
//! learner's numbers reproduce — and the stage's picture.

use super::mistakes::Mistake;
use crate::games101::{render_with, Frame, Inputs, Shader};
use crate::lesson::{Outcome, RunContext};
use crate::practice::{attempt, close3, suspect, v3, Exercise, PracticeCheck, Task};
use crate::shading::{Light, Material};
use crate::stages::{Reference, Stages};
use glam::Vec3;

fn material(ka: Vec3, kd: Vec3, ks: Vec3, p: f32) -> Material {
    Material { ka, kd, ks, p }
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
            about: "(4.1) ka = (0.1, 0.2, 0.3), Ia = (2, 4, 0.5) give La = (0.2, 0.8, 0.15)",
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

impl Which {
    fn name(self) -> &'static str {
        match self {
            Which::Diffuse => "diffuse",
            Which::Specular => "specular",
        }
    }

    fn other(self) -> Which {
        match self {
            Which::Diffuse => Which::Specular,
            Which::Specular => Which::Diffuse,
        }
    }

    /// This term of `stages` at `pt`.
    fn of(self, stages: &dyn Stages, pt: &Point) -> Vec3 {
        match self {
            Which::Diffuse => stages.diffuse(KD, &pt.light, pt.p, pt.n),
            Which::Specular => stages.specular(KS, pt.exponent, &pt.light, pt.p, pt.n, pt.eye),
        }
    }

    /// This term at `pt` with `mistake`.
    fn with(self, mistake: Mistake, pt: &Point) -> Vec3 {
        let t = mistake.terms(
            pt.p,
            pt.n,
            pt.eye,
            &pt.light,
            Vec3::ZERO,
            &material(Vec3::ZERO, KD, KS, pt.exponent),
        );
        match self {
            Which::Diffuse => t.diffuse,
            Which::Specular => t.specular,
        }
    }
}

/// Equal to a relative 1e-5.
fn same(a: Vec3, b: Vec3) -> bool {
    close3(a, b, 1e-5 * (1.0 + b.abs().max_element()))
}

/// The hint for a wrong term: the mistake of `mistakes.rs` that gives the learner's value at
/// `pt`. Where several mistakes give that value (Phong's r·v and h = l agree when v = n; I/r and
/// an unnormalized l give the same diffuse everywhere), the learner's two terms at the worked
/// points tell them apart.
fn hint(which: Which, pt: &Point, actual: Vec3, stages: &dyn Stages) -> String {
    let expected = which.of(&Reference, pt);
    let mut found: Vec<Mistake> = Mistake::ALL
        .into_iter()
        .filter(|&m| {
            let value = which.with(m, pt);
            same(actual, value) && !same(expected, value)
        })
        .collect();
    for term in [which, which.other()] {
        if found.len() < 2 {
            break;
        }
        // A todo!() or a panic there only means that term cannot tell.
        if let Ok(theirs) = attempt(|| points().map(|q| term.of(stages, &q))) {
            let agree = |m: &Mistake| points().iter().zip(theirs).all(|(q, t)| same(t, term.with(*m, q)));
            let narrowed: Vec<Mistake> = found.iter().copied().filter(agree).collect();
            if !narrowed.is_empty() {
                found = narrowed;
            }
        }
    }
    match found.as_slice() {
        [one] => one.hint().to_string(),
        [] => expected_text(which, pt),
        several => format!(
            "your {} equals that of {} mistakes, which give the same {} here (your {} does not tell them apart): {}",
            which.name(),
            several.len(),
            which.name(),
            which.other().name(),
            several.iter().map(|m| m.hint()).collect::<Vec<_>>().join("; or ")
        ),
    }
}

/// What the term is at `pt`, step by step.
fn expected_text(which: Which, pt: &Point) -> String {
    let to_light = pt.light.position - pt.p;
    let r2 = to_light.length_squared();
    let l = to_light / r2.sqrt();
    match which {
        Which::Diffuse => format!(
            "at this point l = normalize(light − p) = {}, r² = |light − p|² = {r2}, n·l = {:.6}: \
             kd·(I/r²)·max(0, n·l) = {} (4.2)",
            v3(l),
            pt.n.dot(l),
            v3(which.of(&Reference, pt))
        ),
        Which::Specular => {
            let v = (pt.eye - pt.p).normalize();
            let h = (l + v).normalize();
            format!(
                "at this point l = {}, v = normalize(eye − p) = {}, h = normalize(l + v) = {}, n·h = {:.6}, \
                 r² = {r2}: ks·(I/r²)·max(0, n·h)^p = {} (4.3), (4.4)",
                v3(l),
                v3(v),
                v3(h),
                pt.n.dot(h),
                v3(which.of(&Reference, pt))
            )
        }
    }
}

fn compare(which: Which, pt: &Point, stages: &dyn Stages) -> Outcome {
    let (expected, actual) = (which.of(&Reference, pt), which.of(stages, pt));
    let call = match which {
        Which::Diffuse => format!("diffuse(kd = {}, …) at {}", v3(KD), pt.name),
        Which::Specular => format!("specular(ks = 0.5, …) at {}", pt.name),
    };
    let passed = close3(actual, expected, 1e-5 * expected.max_element().max(1.0));
    Outcome::check(
        passed,
        call,
        format!("{} ± 1e-5", v3(expected)),
        v3(actual),
        if passed { String::new() } else { hint(which, pt, actual, stages) },
    )
}

fn ambient_is_ka_times_ia(stages: &dyn Stages) -> Outcome {
    let (ka, ia) = (Vec3::new(0.1, 0.2, 0.3), Vec3::new(2.0, 4.0, 0.5));
    let expected = Reference.ambient(ka, ia);
    let actual = stages.ambient(ka, ia);
    let passed = close3(actual, expected, 1e-6);
    let suspects = [
        (ka, "Ia is missing: La = ka·Ia (4.1)"),
        (ia, "ka is missing: La = ka·Ia (4.1)"),
        (ka + ia, "added instead of multiplied: La = ka·Ia, component by component (4.1)"),
        (
            ka * 10.0,
            "the course's Ia = (10, 10, 10) is written in: use the ambient intensity passed in, La = ka·Ia (4.1)",
        ),
    ];
    let hint = if passed {
        String::new()
    } else {
        suspect(&actual, &expected, &suspects, |a, b| close3(*a, *b, 1e-6))
            .map(str::to_string)
            .unwrap_or_else(|| {
                format!(
                    "La = ka·Ia, the product of two colours, component by component (4.1): here {}",
                    v3(expected)
                )
            })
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
    let d = Which::Diffuse.of(stages, &pt);
    let s = Which::Specular.of(stages, &pt);
    let passed = d == Vec3::ZERO && s == Vec3::ZERO;
    // (n·h) can be positive with the light behind: only max(0, ·) of a negative n·h, or an
    // even power of it, gives a wrong positive value here.
    let hint = if passed {
        String::new()
    } else if d != Vec3::ZERO {
        hint(Which::Diffuse, &pt, d, stages)
    } else {
        hint(Which::Specular, &pt, s, stages)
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
    let above = |d: f32| Point {
        name: "p = 0, n = +z, light I = 16 straight above",
        p: Vec3::ZERO,
        n: Vec3::Z,
        eye: Vec3::new(0.0, 0.0, 10.0),
        light: Light { position: Vec3::new(0.0, 0.0, d), intensity: Vec3::splat(16.0) },
        exponent: 10.0,
    };
    let (near_pt, far_pt) = (above(2.0), above(4.0));
    let near = Which::Diffuse.of(stages, &near_pt);
    let far = Which::Diffuse.of(stages, &far_pt);
    let ratio = near.z / far.z;
    let passed =
        near.is_finite() && far.is_finite() && (ratio - 4.0).abs() <= 1e-4 && close3(near, KD * 4.0, 1e-5);
    let hint = if passed {
        String::new()
    } else if !close3(near, KD * 4.0, 1e-5) {
        hint(Which::Diffuse, &near_pt, near, stages)
    } else {
        hint(Which::Diffuse, &far_pt, far, stages)
    };
    Outcome::check(
        passed,
        "diffuse with kd = (0.25, 0.5, 1), n = +z at p = 0, light I = 16 straight above at distance 2, then 4",
        "(1, 2, 4) then (0.25, 0.5, 1): a ratio of 4",
        format!("{} then {}: a ratio of {ratio:.4}", v3(near), v3(far)),
        hint,
    )
}

/// The lesson's model in the course's scene, drawn by `tutor render --shader phong` with
/// `stages`: their ambient (4.1), diffuse (4.2) and specular (4.3) at every pixel.
pub fn picture(stages: &dyn Stages, ctx: &RunContext) -> anyhow::Result<image::RgbImage> {
    let mesh = ctx.load_model("sphere.obj")?;
    let frame = Frame::fitted(&mesh, ctx.size_or((400, 400)));
    let inputs = Inputs { mesh: &mesh, texture: None, height_map: None };
    Ok(render_with(stages, Shader::Phong, inputs, &frame)?.framebuffer.to_image())
}

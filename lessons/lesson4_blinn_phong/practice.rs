//! Learner mode for lesson 4: the three Blinn-Phong terms the learner writes
//! (`learner/lesson4.rs`), the checks — whose hints name the mistake of `mistakes.rs` that the
//! learner's numbers reproduce — and the stage's picture.

use super::mistakes::Mistake;
use crate::games101::{render_with, Frame, Inputs, Shader};
use crate::lesson::{Outcome, RunContext};
use crate::practice::{attempt, close3, suspect, v3, Exercise, PracticeCheck, Task};
use crate::shading::{Light, Material};
use crate::stages::{Reference, Stages};
use crate::t;
use glam::Vec3;

fn material(ka: Vec3, kd: Vec3, ks: Vec3, p: f32) -> Material {
    Material { ka, kd, ks, p }
}

const TASKS: &[Task] = &[
    Task { function: "ambient", what: "lesson4-practice-task-ambient" },
    Task { function: "diffuse", what: "lesson4-practice-task-diffuse" },
    Task { function: "specular", what: "lesson4-practice-task-specular" },
];

/// The lesson's exercise.
pub fn exercise() -> Exercise {
    Exercise {
        file: "learner/lesson4.rs",
        tasks: TASKS,
        start: "lesson4-practice-start",
        checks,
        picture,
        picture_caption: "lesson4-practice-picture-caption",
    }
}

/// The exercise checks, in teaching order.
pub fn checks() -> Vec<PracticeCheck> {
    vec![
        PracticeCheck {
            name: "ambient_is_ka_times_ia",
            about: "lesson4-practice-ambient_is_ka_times_ia-about",
            check: ambient_is_ka_times_ia,
        },
        PracticeCheck {
            name: "diffuse_matches_hand_computed_values",
            about: "lesson4-practice-diffuse_matches_hand_computed_values-about",
            check: diffuse_matches_hand_computed_values,
        },
        PracticeCheck {
            name: "specular_matches_hand_computed_values",
            about: "lesson4-practice-specular_matches_hand_computed_values-about",
            check: specular_matches_hand_computed_values,
        },
        PracticeCheck {
            name: "light_behind_gives_no_diffuse_or_specular",
            about: "lesson4-practice-light_behind_gives_no_diffuse_or_specular-about",
            check: light_behind_gives_no_diffuse_or_specular,
        },
        PracticeCheck {
            name: "light_falls_off_as_one_over_r_squared",
            about: "lesson4-practice-light_falls_off_as_one_over_r_squared-about",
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
            name: "lesson4-practice-point-a",
            p: Vec3::ZERO,
            n: Vec3::Z,
            eye: Vec3::new(0.0, 0.0, 10.0),
            light: Light { position: Vec3::new(0.0, 0.0, 5.0), intensity: Vec3::splat(25.0) },
            exponent: 10.0,
        },
        Point {
            name: "lesson4-practice-point-b",
            p: Vec3::ZERO,
            n: Vec3::Z,
            eye: Vec3::new(0.0, 0.0, 10.0),
            light: Light { position: Vec3::new(3.0, 0.0, 4.0), intensity: Vec3::splat(50.0) },
            exponent: 10.0,
        },
        Point {
            name: "lesson4-practice-point-c",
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
        several => t!(
            "lesson4-practice-hint-1",
            v1 = which.name(),
            v2 = several.len(),
            v3 = which.name(),
            v4 = which.other().name(),
            v5 = several
                .iter()
                .map(|m| m.hint())
                .collect::<Vec<_>>()
                .join(&crate::i18n::lead(t!("lesson4-practice-hint-or")))
        ),
    }
}

/// What the term is at `pt`, step by step.
fn expected_text(which: Which, pt: &Point) -> String {
    let to_light = pt.light.position - pt.p;
    let r2 = to_light.length_squared();
    let l = to_light / r2.sqrt();
    match which {
        Which::Diffuse => t!(
            "lesson4-practice-expected-text-1",
            v1 = v3(l),
            r2 = r2,
            v3 = format!("{:.6}", pt.n.dot(l)),
            v4 = v3(which.of(&Reference, pt))
        ),
        Which::Specular => {
            let v = (pt.eye - pt.p).normalize();
            let h = (l + v).normalize();
            t!(
                "lesson4-practice-expected-text-2",
                v1 = v3(l),
                v2 = v3(v),
                v3 = v3(h),
                v4 = format!("{:.6}", pt.n.dot(h)),
                r2 = r2,
                v6 = v3(which.of(&Reference, pt))
            )
        }
    }
}

fn compare(which: Which, pt: &Point, stages: &dyn Stages) -> Outcome {
    let (expected, actual) = (which.of(&Reference, pt), which.of(stages, pt));
    let call = match which {
        Which::Diffuse => t!("lesson4-practice-compare-1", v1 = v3(KD), v2 = crate::i18n::localized(pt.name)),
        Which::Specular => t!("lesson4-practice-compare-2", v1 = crate::i18n::localized(pt.name)),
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
        (ka, "lesson4-practice-ambient-is-ka-times-ia-1"),
        (ia, "lesson4-practice-ambient-is-ka-times-ia-2"),
        (ka + ia, "lesson4-practice-ambient-is-ka-times-ia-3"),
        (ka * 10.0, "lesson4-practice-ambient-is-ka-times-ia-4"),
    ];
    let hint = if passed {
        String::new()
    } else {
        suspect(&actual, &expected, &suspects, |a, b| close3(*a, *b, 1e-6))
            .map(|id| t!(id))
            .unwrap_or_else(|| t!("lesson4-practice-ambient-is-ka-times-ia-5", v1 = v3(expected)))
    };
    Outcome::check(
        passed,
        t!("lesson4-practice-ambient-is-ka-times-ia-6", v1 = v3(ka), v2 = v3(ia)),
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
        name: "lesson4-practice-point-behind",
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
        t!(
            "lesson4-practice-light-behind-gives-no-diffuse-or-specular-1",
            v1 = crate::i18n::localized(pt.name)
        ),
        t!("lesson4-practice-light-behind-gives-no-diffuse-or-specular-2"),
        t!("lesson4-practice-light-behind-gives-no-diffuse-or-specular-3", v1 = v3(d), v2 = v3(s)),
        hint,
    )
}

fn light_falls_off_as_one_over_r_squared(stages: &dyn Stages) -> Outcome {
    let above = |d: f32| Point {
        name: "lesson4-practice-point-above",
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
        t!("lesson4-practice-light-falls-off-as-one-over-r-squared-1"),
        t!("lesson4-practice-light-falls-off-as-one-over-r-squared-2"),
        t!(
            "lesson4-practice-light-falls-off-as-one-over-r-squared-3",
            v1 = v3(near),
            v2 = v3(far),
            ratio = format!("{:.4}", ratio)
        ),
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

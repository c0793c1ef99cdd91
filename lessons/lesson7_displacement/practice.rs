//! Learner mode for lesson 7: the displaced shading point the learner writes
//! (`learner/lesson7.rs`), the checks with the mistakes they recognise, and the stage's
//! picture: the course's displacement shader with the learner's point.

use crate::games101::{render_with, Frame, Inputs, Shader, KH, KN};
use crate::lesson::{Outcome, RunContext};
use crate::practice::{close3, suspect, v3, Exercise, PracticeCheck, Task};
use crate::stages::Reference;
use crate::stages::Stages;
use crate::t;
use crate::tangent::{course_tbn, perturbed_normal};
use glam::Vec3;

const TASKS: &[Task] = &[Task { function: "displaced_point", what: "lesson7-practice-task-displaced_point" }];

/// The lesson's exercise.
pub fn exercise() -> Exercise {
    Exercise {
        file: "learner/lesson7.rs",
        tasks: TASKS,
        start: "lesson7-practice-start",
        checks,
        picture,
        picture_caption: "lesson7-practice-picture-caption",
    }
}

/// The exercise checks, in teaching order.
pub fn checks() -> Vec<PracticeCheck> {
    vec![
        PracticeCheck {
            name: "zero_height_leaves_the_point_where_it_is",
            about: "lesson7-practice-zero_height_leaves_the_point_where_it_is-about",
            check: zero_height_leaves_the_point_where_it_is,
        },
        PracticeCheck {
            name: "point_moves_along_n_by_kn_times_h",
            about: "lesson7-practice-point_moves_along_n_by_kn_times_h-about",
            check: point_moves_along_n_by_kn_times_h,
        },
        PracticeCheck {
            name: "move_is_kn_h_long_at_the_course_scale",
            about: "lesson7-practice-move_is_kn_h_long_at_the_course_scale-about",
            check: move_is_kn_h_long_at_the_course_scale,
        },
    ]
}

fn hint(p: Vec3, n: Vec3, n_bumped: Vec3, kn: f32, h: f32, actual: Vec3) -> String {
    let expected = Reference.displaced_point(p, n, n_bumped, kn, h);
    let suspects = [
        (p + kn * h * n_bumped, "lesson7-practice-hint-1"),
        (p + h * n, "lesson7-practice-hint-2"),
        (p + kn * n, "lesson7-practice-hint-3"),
        (p - kn * h * n, "lesson7-practice-hint-4"),
        (kn * h * n, "lesson7-practice-hint-5"),
        (p + KH * kn * h * n, "lesson7-practice-hint-6"),
        (p + KN * h * n, "lesson7-practice-hint-7"),
        (p + KH * h * n, "lesson7-practice-hint-8"),
        (p + kn * h / 255.0 * n, "lesson7-practice-hint-9"),
    ];
    let tol = 1e-5 * (1.0 + expected.abs().max_element());
    suspect(&actual, &expected, &suspects, |a, b| close3(*a, *b, tol))
        .map(|id| t!(id))
        .unwrap_or_else(|| t!("lesson7-practice-hint-10", v1 = kn * h, v2 = v3(kn * h * n)))
}

fn compare(p: Vec3, n: Vec3, n_bumped: Vec3, kn: f32, h: f32, stages: &dyn Stages) -> Outcome {
    let expected = Reference.displaced_point(p, n, n_bumped, kn, h);
    let actual = stages.displaced_point(p, n, n_bumped, kn, h);
    let tol = 1e-5 * (1.0 + expected.abs().max_element());
    let passed = close3(actual, expected, tol);
    Outcome::check(
        passed,
        t!("lesson7-practice-compare-1", v1 = v3(p), v2 = v3(n), v3 = v3(n_bumped), kn = kn, h = h),
        t!("lesson7-practice-compare-2", v1 = v3(expected), tol = format!("{:.0e}", tol)),
        v3(actual),
        if passed { String::new() } else { hint(p, n, n_bumped, kn, h, actual) },
    )
}

fn zero_height_leaves_the_point_where_it_is(stages: &dyn Stages) -> Outcome {
    let p = Vec3::new(1.0, 2.0, 3.0);
    let n = Vec3::new(1.0, 1.0, 0.0).normalize();
    let n_bumped = Vec3::new(0.2, 1.0, 0.3).normalize();
    Outcome::all([0.1, 0.35].map(|kn| {
        let actual = stages.displaced_point(p, n, n_bumped, kn, 0.0);
        let passed = actual == p;
        Outcome::check(
            passed,
            t!("lesson7-practice-zero-height-leaves-the-point-where-it-is-1", v1 = v3(p), kn = kn),
            v3(p),
            v3(actual),
            if passed { String::new() } else { hint(p, n, n_bumped, kn, 0.0, actual) },
        )
    }))
}

fn point_moves_along_n_by_kn_times_h(stages: &dyn Stages) -> Outcome {
    let p = Vec3::new(1.0, 2.0, 3.0);
    let n = Vec3::new(1.0, 1.0, 0.0).normalize();
    let n_bumped = Vec3::new(0.2, 1.0, 0.3).normalize();
    Outcome::all([(0.1, 2.5), (0.4, 1.5)].map(|(kn, h)| compare(p, n, n_bumped, kn, h, stages)))
}

fn move_is_kn_h_long_at_the_course_scale(stages: &dyn Stages) -> Outcome {
    let cases = [
        (Vec3::new(0.5, -0.2, 1.1), Vec3::new(0.0, 0.0, 1.0), KN, 0.0),
        (Vec3::new(-1.0, 0.3, 0.2), Vec3::new(-0.6, 0.0, 0.8), KN, 120.0),
        (Vec3::new(0.1, 2.0, -0.4), Vec3::new(0.0, 1.0, 0.0), KN, 255.0),
        (Vec3::new(1.5, 1.5, 1.5), Vec3::new(1.0, 1.0, 1.0).normalize(), 0.02, 441.0),
        (Vec3::new(0.0, -2.0, 0.0), Vec3::new(0.0, -1.0, 0.0), 0.25, 33.0),
    ];
    Outcome::all(cases.into_iter().map(|(p, n, kn, h)| {
        let n_bumped = perturbed_normal(course_tbn(n), 3.0, -2.0);
        compare(p, n, n_bumped, kn, h, stages)
    }))
}

/// The lesson's model and height map in the course's scene, drawn by `tutor render --shader
/// displacement` with `stages`: Blinn-Phong at their displaced point (7.1) with the bumped normal.
pub fn picture(stages: &dyn Stages, ctx: &RunContext) -> anyhow::Result<image::RgbImage> {
    let mesh = ctx.load_model("sphere.obj")?;
    mesh.require_uvs(&t!("lesson7-practice-picture-1"))?;
    let map = ctx.load_height_map("bricks_height.png")?;
    let frame = Frame::fitted(&mesh, ctx.size_or((400, 400)));
    let inputs = Inputs { mesh: &mesh, texture: None, height_map: Some(&map) };
    Ok(render_with(stages, Shader::Displacement, inputs, &frame)?.framebuffer.to_image())
}

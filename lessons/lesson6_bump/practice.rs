//! Learner mode for lesson 6: the course's TBN frame and the perturbed normal the learner
//! writes (`learner/lesson6.rs`), the checks with the mistakes they recognise, and the stage's
//! picture: the bumped normals of the model as colours.

use crate::games101::{render_shaded_with, Frame, COURSE};
use crate::games101::{KH, KN};
use crate::lesson::{Outcome, RunContext};
use crate::practice::{close3, close_mat3, mat3_cols, suspect, v3, Exercise, PracticeCheck, Task};
use crate::stages::{Reference, Stages};
use crate::t;
use glam::{Mat3, Vec3};

const TASKS: &[Task] = &[
    Task { function: "tbn", what: "lesson6-practice-task-tbn" },
    Task { function: "perturbed_normal", what: "lesson6-practice-task-perturbed_normal" },
];

/// The lesson's exercise.
pub fn exercise() -> Exercise {
    Exercise {
        file: "learner/lesson6.rs",
        tasks: TASKS,
        start: "lesson6-practice-start",
        checks,
        picture,
        picture_caption: "lesson6-practice-picture-caption",
    }
}

/// The exercise checks, in teaching order.
pub fn checks() -> Vec<PracticeCheck> {
    vec![
        PracticeCheck {
            name: "tbn_has_t_b_n_as_its_columns",
            about: "lesson6-practice-tbn_has_t_b_n_as_its_columns-about",
            check: tbn_has_t_b_n_as_its_columns,
        },
        PracticeCheck {
            name: "tbn_has_no_nan_where_x_and_z_are_zero",
            about: "lesson6-practice-tbn_has_no_nan_where_x_and_z_are_zero-about",
            check: tbn_has_no_nan_where_x_and_z_are_zero,
        },
        PracticeCheck {
            name: "flat_heights_leave_the_normal_unchanged",
            about: "lesson6-practice-flat_heights_leave_the_normal_unchanged-about",
            check: flat_heights_leave_the_normal_unchanged,
        },
        PracticeCheck {
            name: "known_slope_gives_a_known_normal",
            about: "lesson6-practice-known_slope_gives_a_known_normal-about",
            check: known_slope_gives_a_known_normal,
        },
    ]
}

fn tilted() -> Vec3 {
    Vec3::new(0.3, 0.5, 0.8).normalize()
}

/// A second normal, facing down and to the left, so that no sign or order passes by luck.
fn tilted_down() -> Vec3 {
    Vec3::new(-0.6, -0.3, 0.2).normalize()
}

fn tbn_hint(n: Vec3, actual: &Mat3) -> String {
    let good = Reference.tbn(n);
    let (t, b) = (good.x_axis, good.y_axis);
    let suspects = [
        (good.transpose(), "lesson6-practice-tbn-hint-1"),
        (Mat3::from_cols(t, -b, n), "lesson6-practice-tbn-hint-2"),
        (Mat3::from_cols(t, b.normalize(), n), "lesson6-practice-tbn-hint-3"),
        (Mat3::from_cols(n, t, b), "lesson6-practice-tbn-hint-4"),
        (Mat3::from_cols(b, t, n), "lesson6-practice-tbn-hint-5"),
    ];
    suspect(actual, &good, &suspects, |a, b| close_mat3(a, b, 1e-5))
        .map(|id| t!(id))
        .unwrap_or_else(|| t!("lesson6-practice-tbn-hint-6", v1 = v3(t), v2 = v3(b)))
}

fn compare_tbn(n: Vec3, stages: &dyn Stages) -> Outcome {
    let expected = Reference.tbn(n);
    let actual = stages.tbn(n);
    let passed = close_mat3(&actual, &expected, 1e-5);
    Outcome::check(
        passed,
        t!("lesson6-practice-compare-tbn-1", v1 = v3(n)),
        format!("{} ± 1e-5", mat3_cols(&expected)),
        mat3_cols(&actual),
        if passed { String::new() } else { tbn_hint(n, &actual) },
    )
}

fn tbn_has_t_b_n_as_its_columns(stages: &dyn Stages) -> Outcome {
    Outcome::all([tilted(), tilted_down()].map(|n| compare_tbn(n, stages)))
}

fn tbn_has_no_nan_where_x_and_z_are_zero(stages: &dyn Stages) -> Outcome {
    Outcome::all([Vec3::Y, Vec3::NEG_Y].map(|n| {
        let actual = stages.tbn(n);
        let finite = actual.is_finite();
        let passed = finite && close3(actual.z_axis, n, 1e-6);
        Outcome::check(
            passed,
            t!("lesson6-practice-tbn-has-no-nan-where-x-and-z-are-zero-1", v1 = v3(n)),
            t!("lesson6-practice-tbn-has-no-nan-where-x-and-z-are-zero-2"),
            mat3_cols(&actual),
            if passed {
                String::new()
            } else if !finite {
                t!("lesson6-practice-tbn-has-no-nan-where-x-and-z-are-zero-3")
            } else {
                tbn_hint(n, &actual)
            },
        )
    }))
}

fn normal_hint(frame: &Mat3, d_u: f32, d_v: f32, actual: Vec3) -> String {
    let expected = Reference.perturbed_normal(*frame, d_u, d_v);
    let twice = KH * KN;
    let suspects = [
        ((*frame * Vec3::new(d_u, d_v, 1.0)).normalize(), "lesson6-practice-normal-hint-1"),
        (*frame * Vec3::new(-d_u, -d_v, 1.0), "lesson6-practice-normal-hint-2"),
        ((*frame * Vec3::new(-d_v, -d_u, 1.0)).normalize(), "lesson6-practice-normal-hint-3"),
        ((frame.transpose() * Vec3::new(-d_u, -d_v, 1.0)).normalize(), "lesson6-practice-normal-hint-4"),
        (Vec3::new(-d_u, -d_v, 1.0).normalize(), "lesson6-practice-normal-hint-5"),
        ((*frame * Vec3::new(-twice * d_u, -twice * d_v, 1.0)).normalize(), "lesson6-practice-normal-hint-6"),
    ];
    suspect(&actual, &expected, &suspects, |a, b| close3(*a, *b, 1e-5))
        .map(|id| t!(id))
        .unwrap_or_else(|| t!("lesson6-practice-normal-hint-7", v1 = v3(*frame * Vec3::new(-d_u, -d_v, 1.0))))
}

fn compare_normal(frame: Mat3, d_u: f32, d_v: f32, what: &str, stages: &dyn Stages) -> Outcome {
    let expected = Reference.perturbed_normal(frame, d_u, d_v);
    let actual = stages.perturbed_normal(frame, d_u, d_v);
    let passed = close3(actual, expected, 1e-5);
    Outcome::check(
        passed,
        t!("lesson6-practice-compare-normal-1", what = what, d_u = d_u, d_v = d_v),
        format!("{} ± 1e-5", v3(expected)),
        v3(actual),
        if passed { String::new() } else { normal_hint(&frame, d_u, d_v, actual) },
    )
}

fn flat_heights_leave_the_normal_unchanged(stages: &dyn Stages) -> Outcome {
    let n = tilted();
    compare_normal(
        Reference.tbn(n),
        0.0,
        0.0,
        &t!("lesson6-practice-flat-heights-leave-the-normal-unchanged-1", v1 = v3(n)),
        stages,
    )
}

fn known_slope_gives_a_known_normal(stages: &dyn Stages) -> Outcome {
    let n = tilted();
    Outcome::all([
        compare_normal(
            Mat3::IDENTITY,
            0.5,
            -0.25,
            &t!("lesson6-practice-known-slope-gives-a-known-normal-1"),
            stages,
        ),
        compare_normal(
            Reference.tbn(n),
            0.3,
            0.7,
            &t!("lesson6-practice-known-slope-gives-a-known-normal-2", v1 = v3(n)),
            stages,
        ),
    ])
}

/// The lesson's model and height map in the course's scene, drawn by the pipeline with
/// `stages`: the course's height differences (6.1), (6.2), then their frame (6.4) and bumped
/// normal (6.3) at every pixel, shown as the colour (n' + 1)/2.
pub fn picture(stages: &dyn Stages, ctx: &RunContext) -> anyhow::Result<image::RgbImage> {
    let mesh = ctx.load_model("sphere.obj")?;
    mesh.require_uvs(&t!("lesson6-practice-picture-1"))?;
    let map = ctx.load_height_map("bricks_height.png")?;
    let frame = Frame::fitted(&mesh, ctx.size_or((400, 400)));
    let rendered = render_shaded_with(stages, &mesh, &frame, |frag, n| {
        (COURSE.bumped(stages, &map, n, frag.varyings.uv).0 + Vec3::ONE) * 0.5
    });
    Ok(rendered.framebuffer.to_image())
}

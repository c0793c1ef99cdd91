//! Learner mode for lesson 7: the displaced shading point the learner writes
//! (`learner/lesson7.rs`), the checks with the mistakes they recognise, and the stage's
//! picture: the course's displacement shader with the learner's point.

use crate::games101::{render_with, Frame, Inputs, Shader, KH, KN};
use crate::lesson::{Outcome, RunContext};
use crate::practice::{close3, suspect, v3, Exercise, PracticeCheck, Task};
use crate::stages::Reference;
use crate::stages::Stages;
use crate::tangent::{course_tbn, perturbed_normal};
use glam::Vec3;

const TASKS: &[Task] = &[Task {
    function: "displaced_point",
    what: "(7.1) the shading point moved by the height: p' = p + kn·n·h(u, v), along the surface normal n (n_bumped is what the point is lit with, not where it moves)",
}];

/// The lesson's exercise.
pub fn exercise() -> Exercise {
    Exercise {
        file: "learner/lesson7.rs",
        tasks: TASKS,
        start: "One line: p + kn * h * n. The function is given both normals because the shader has both at hand; the \
                point moves along the interpolated surface normal n, and is then lit with n_bumped.",
        checks,
        picture,
        picture_caption: "The lesson's model and height map with the course's displacement shader: Blinn-Phong at your displaced point with the bumped normal.",
    }
}

/// The exercise checks, in teaching order.
pub fn checks() -> Vec<PracticeCheck> {
    vec![
        PracticeCheck {
            name: "zero_height_leaves_the_point_where_it_is",
            about: "(7.1) h = 0 gives p' = p exactly, with kn = 0.1 and with kn = 0.35",
            check: zero_height_leaves_the_point_where_it_is,
        },
        PracticeCheck {
            name: "point_moves_along_n_by_kn_times_h",
            about: "(7.1) p = (1, 2, 3), n = normalize(1, 1, 0): kn = 0.1, h = 2.5 give p' = p + 0.25·n and kn = 0.4, h = 1.5 give p + 0.6·n, whatever n_bumped is",
            check: point_moves_along_n_by_kn_times_h,
        },
        PracticeCheck {
            name: "move_is_kn_h_long_at_the_course_scale",
            about: "(7.1) with heights up to 441 as in the course, |p' − p| = kn·h along n at five points, for the course's kn = 0.1 and for kn = 0.02 and 0.25",
            check: move_is_kn_h_long_at_the_course_scale,
        },
    ]
}

fn hint(p: Vec3, n: Vec3, n_bumped: Vec3, kn: f32, h: f32, actual: Vec3) -> String {
    let expected = Reference.displaced_point(p, n, n_bumped, kn, h);
    let suspects = [
        (p + kn * h * n_bumped, "the displacement uses the perturbed normal: move p along the surface normal n (interpolated, unperturbed) — n_bumped is only for lighting the moved point (7.1)"),
        (p + h * n, "kn is missing: p' = p + kn·n·h; without it the point jumps h units (the course's heights go up to 441)"),
        (p + kn * n, "h is missing: p' = p + kn·n·h(u, v), the move is proportional to the height"),
        (p - kn * h * n, "moved against n: p' = p + kn·n·h goes outward for a positive height"),
        (kn * h * n, "returned the offset, not the moved point: p' = p + kn·n·h"),
        (p + KH * kn * h * n, "kh does not belong here: kh·kn scales the bump slopes (6.2); the displacement is kn·h (7.1)"),
        (p + KN * h * n, "kn is fixed to 0.1, the course's value: use the kn passed in, p' = p + kn·n·h"),
        (p + KH * h * n, "kh took kn's place: kh = 0.2 scales the height differences of the bump (6.2); the point moves by kn·h (7.1)"),
        (p + kn * h / 255.0 * n, "the height was divided by 255: h is used as the course reads it, the norm of the texel's colour in 0 … 255 units (up to 441)"),
    ];
    let tol = 1e-5 * (1.0 + expected.abs().max_element());
    suspect(&actual, &expected, &suspects, |a, b| close3(*a, *b, tol)).map(str::to_string).unwrap_or_else(
        || {
            format!(
            "p' = p + kn·n·h(u, v) along the unperturbed n (7.1): here kn·h = {} and the move kn·h·n = {}",
            kn * h,
            v3(kn * h * n)
        )
        },
    )
}

fn compare(p: Vec3, n: Vec3, n_bumped: Vec3, kn: f32, h: f32, stages: &dyn Stages) -> Outcome {
    let expected = Reference.displaced_point(p, n, n_bumped, kn, h);
    let actual = stages.displaced_point(p, n, n_bumped, kn, h);
    let tol = 1e-5 * (1.0 + expected.abs().max_element());
    let passed = close3(actual, expected, tol);
    Outcome::check(
        passed,
        format!(
            "displaced_point(p = {}, n = {}, n_bumped = {}, kn = {kn}, h = {h})",
            v3(p),
            v3(n),
            v3(n_bumped)
        ),
        format!("{} ± {tol:.0e}", v3(expected)),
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
            format!("displaced_point(p = {}, n, n_bumped, kn = {kn}, h = 0)", v3(p)),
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
    mesh.require_uvs("lesson 7's displacement")?;
    let map = ctx.load_height_map("bricks_height.png")?;
    let frame = Frame::fitted(&mesh, ctx.size_or((400, 400)));
    let inputs = Inputs { mesh: &mesh, texture: None, height_map: Some(&map) };
    Ok(render_with(stages, Shader::Displacement, inputs, &frame)?.framebuffer.to_image())
}

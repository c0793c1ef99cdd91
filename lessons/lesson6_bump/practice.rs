//! Learner mode for lesson 6: the course's TBN frame and the perturbed normal the learner
//! writes (`learner/lesson6.rs`), the checks with the mistakes they recognise, and the stage's
//! picture: the bumped normals of the model as colours.

use crate::games101::{render_shaded_with, Frame, COURSE};
use crate::games101::{KH, KN};
use crate::lesson::{Outcome, RunContext};
use crate::practice::{close3, close_mat3, mat3_cols, suspect, v3, Exercise, PracticeCheck, Task};
use crate::stages::{Reference, Stages};
use glam::{Mat3, Vec3};

const TASKS: &[Task] = &[
    Task {
        function: "tbn",
        what: "(6.4) the course's frame from the unit normal n = (x, y, z): t = (x·y/√(x²+z²), √(x²+z²), z·y/√(x²+z²)), b = n × t, TBN with columns t, b, n — and t = (1, 0, 0) where x = z = 0",
    },
    Task { function: "perturbed_normal", what: "(6.3) n' = normalize(TBN · ln) with ln = (−dU, −dV, 1)" },
];

/// The lesson's exercise.
pub fn exercise() -> Exercise {
    Exercise {
        file: "learner/lesson6.rs",
        tasks: TASKS,
        start: "tbn: let s = (x·x + z·z).sqrt(); if s is 0 (the poles) use t = Vec3::X, else t = (x·y/s, s, z·y/s); \
                b = n.cross(t); Mat3::from_cols(t, b, n) — columns, so TBN·(1, 0, 0) = t. perturbed_normal: \
                (tbn * Vec3::new(-d_u, -d_v, 1.0)).normalize().",
        checks,
        picture,
        picture_caption: "The lesson's model with the lesson's height map: your bumped normal n' at each pixel as the colour (n' + 1)/2.",
    }
}

/// The exercise checks, in teaching order.
pub fn checks() -> Vec<PracticeCheck> {
    vec![
        PracticeCheck {
            name: "tbn_has_t_b_n_as_its_columns",
            about: "(6.4) for n = normalize(0.3, 0.5, 0.8) and normalize(−0.6, −0.3, 0.2), TBN·x = t, TBN·y = n × t and TBN·z = n",
            check: tbn_has_t_b_n_as_its_columns,
        },
        PracticeCheck {
            name: "tbn_has_no_nan_where_x_and_z_are_zero",
            about: "(6.4) at n = (0, ±1, 0), where √(x² + z²) = 0, the frame is finite with n as its third column",
            check: tbn_has_no_nan_where_x_and_z_are_zero,
        },
        PracticeCheck {
            name: "flat_heights_leave_the_normal_unchanged",
            about: "(6.3) dU = dV = 0 give n' = n",
            check: flat_heights_leave_the_normal_unchanged,
        },
        PracticeCheck {
            name: "known_slope_gives_a_known_normal",
            about: "(6.3) in the frame [x y z], dU = 0.5, dV = −0.25 give normalize(−0.5, 0.25, 1); and the same in a tilted course frame",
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
        (good.transpose(), "TBN filled as rows instead of columns: Mat3::from_cols(t, b, n) puts t, b, n in the columns, so that TBN·ln = ln.x·t + ln.y·b + ln.z·n; from_cols_array_2d also takes columns"),
        (Mat3::from_cols(t, -b, n), "b = t × n points the wrong way: the course uses b = n × t (6.4); the cross product is not commutative"),
        (Mat3::from_cols(t, b.normalize(), n), "b was normalized: the course's frame uses b = n × t as it is (t is not perpendicular to n, so |b| < 1)"),
        (Mat3::from_cols(n, t, b), "the columns are in the wrong order: TBN = [t b n], the normal last, so ln = (0, 0, 1) maps to n"),
        (Mat3::from_cols(b, t, n), "t and b are swapped: t comes first — dU (the u slope) goes with t"),
    ];
    suspect(actual, &good, &suspects, |a, b| close_mat3(a, b, 1e-5)).map(str::to_string).unwrap_or_else(
        || {
            format!(
                "compute t from (6.4), b = n × t, and return Mat3::from_cols(t, b, n): here t = {}, b = {}",
                v3(t),
                v3(b)
            )
        },
    )
}

fn compare_tbn(n: Vec3, stages: &dyn Stages) -> Outcome {
    let expected = Reference.tbn(n);
    let actual = stages.tbn(n);
    let passed = close_mat3(&actual, &expected, 1e-5);
    Outcome::check(
        passed,
        format!("tbn(n = {})", v3(n)),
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
            format!("tbn(n = {})", v3(n)),
            "finite, third column n",
            mat3_cols(&actual),
            if passed {
                String::new()
            } else if !finite {
                "NaN at the pole: √(x² + z²) = 0 there and t divides by it — use t = (1, 0, 0) when it is 0 (any unit vector works; the course's code has NaN here)".into()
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
        ((*frame * Vec3::new(d_u, d_v, 1.0)).normalize(), "ln = (−dU, −dV, 1), with minus signs: the normal leans away from the uphill direction (6.3)"),
        (*frame * Vec3::new(-d_u, -d_v, 1.0), "not normalized: TBN·ln is longer than 1 on a slope; shading needs normalize(TBN·ln)"),
        ((*frame * Vec3::new(-d_v, -d_u, 1.0)).normalize(), "dU and dV are swapped: dU goes with t (the first column), dV with b"),
        ((frame.transpose() * Vec3::new(-d_u, -d_v, 1.0)).normalize(), "multiplied by the transpose of TBN (ln·TBN, or the frame as rows): it is TBN·ln = −dU·t − dV·b + n"),
        (Vec3::new(-d_u, -d_v, 1.0).normalize(), "ln was not taken to the frame: n' = normalize(TBN·ln), ln is in tangent space"),
        (
            (*frame * Vec3::new(-twice * d_u, -twice * d_v, 1.0)).normalize(),
            "the slopes were scaled by kh·kn again: dU and dV arrive with kh·kn already in them (6.2); use them as they are",
        ),
    ];
    suspect(&actual, &expected, &suspects, |a, b| close3(*a, *b, 1e-5)).map(str::to_string).unwrap_or_else(
        || {
            format!(
                "n' = normalize(TBN · (−dU, −dV, 1)) (6.3): here TBN·ln = {}",
                v3(*frame * Vec3::new(-d_u, -d_v, 1.0))
            )
        },
    )
}

fn compare_normal(frame: Mat3, d_u: f32, d_v: f32, what: &str, stages: &dyn Stages) -> Outcome {
    let expected = Reference.perturbed_normal(frame, d_u, d_v);
    let actual = stages.perturbed_normal(frame, d_u, d_v);
    let passed = close3(actual, expected, 1e-5);
    Outcome::check(
        passed,
        format!("perturbed_normal({what}, dU = {d_u}, dV = {d_v})"),
        format!("{} ± 1e-5", v3(expected)),
        v3(actual),
        if passed { String::new() } else { normal_hint(&frame, d_u, d_v, actual) },
    )
}

fn flat_heights_leave_the_normal_unchanged(stages: &dyn Stages) -> Outcome {
    let n = tilted();
    compare_normal(Reference.tbn(n), 0.0, 0.0, &format!("the course frame at n = {}", v3(n)), stages)
}

fn known_slope_gives_a_known_normal(stages: &dyn Stages) -> Outcome {
    let n = tilted();
    Outcome::all([
        compare_normal(Mat3::IDENTITY, 0.5, -0.25, "the frame [x y z]", stages),
        compare_normal(Reference.tbn(n), 0.3, 0.7, &format!("the course frame at n = {}", v3(n)), stages),
    ])
}

/// The lesson's model and height map in the course's scene, drawn by the pipeline with
/// `stages`: the course's height differences (6.1), (6.2), then their frame (6.4) and bumped
/// normal (6.3) at every pixel, shown as the colour (n' + 1)/2.
pub fn picture(stages: &dyn Stages, ctx: &RunContext) -> anyhow::Result<image::RgbImage> {
    let mesh = ctx.load_model("sphere.obj")?;
    mesh.require_uvs("lesson 6's bump mapping")?;
    let map = ctx.load_height_map("bricks_height.png")?;
    let frame = Frame::fitted(&mesh, ctx.size_or((400, 400)));
    let rendered = render_shaded_with(stages, &mesh, &frame, |frag, n| {
        (COURSE.bumped(stages, &map, n, frag.varyings.uv).0 + Vec3::ONE) * 0.5
    });
    Ok(rendered.framebuffer.to_image())
}

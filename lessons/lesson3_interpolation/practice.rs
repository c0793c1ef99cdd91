//! Learner mode for lesson 3: the function the learner writes (`learner/lesson3.rs`), the
//! checks with the mistakes they recognise, and the stage's picture.

use super::scene::{ground_quad, render_with, with_sky, PlaneScene};
use crate::framebuffer::Framebuffer;
use crate::lesson::{Outcome, RunContext};
use crate::practice::{close3, suspect, v3, Exercise, PracticeCheck, Task};
use crate::raster::{draw, Cull, RasterSettings};
use crate::stages::{Reference, Stages};
use crate::t;
use crate::varyings::{Interpolation, Varyings};
use glam::Vec3;

const TASKS: &[Task] =
    &[Task { function: "perspective_weights", what: "lesson3-practice-task-perspective_weights" }];

/// The lesson's exercise.
pub fn exercise() -> Exercise {
    Exercise {
        file: "learner/lesson3.rs",
        tasks: TASKS,
        start: "lesson3-practice-start",
        checks,
        picture,
        picture_caption: "lesson3-practice-picture-caption",
    }
}

/// The exercise checks, in teaching order.
pub fn checks() -> Vec<PracticeCheck> {
    vec![
        PracticeCheck {
            name: "weights_match_hand_computed_values",
            about: "lesson3-practice-weights_match_hand_computed_values-about",
            check: weights_match_hand_computed_values,
        },
        PracticeCheck {
            name: "weights_sum_to_one",
            about: "lesson3-practice-weights_sum_to_one-about",
            check: weights_sum_to_one,
        },
        PracticeCheck {
            name: "equal_w_leaves_the_screen_weights",
            about: "lesson3-practice-equal_w_leaves_the_screen_weights-about",
            check: equal_w_leaves_the_screen_weights,
        },
        PracticeCheck {
            name: "grazing_quad_uv_matches_the_ray_plane_value",
            about: "lesson3-practice-grazing_quad_uv_matches_the_ray_plane_value-about",
            check: grazing_quad_uv_matches_the_ray_plane_value,
        },
    ]
}

/// The usual mistakes, as what they would return for (b, w), each with its hint.
fn suspects(b: Vec3, w: Vec3) -> Vec<(Vec3, &'static str)> {
    let normalized = |q: Vec3| q / (q.x + q.y + q.z);
    vec![
        (b, "lesson3-practice-suspects-1"),
        (b / w, "lesson3-practice-suspects-2"),
        (normalized(b * w), "lesson3-practice-suspects-3"),
        (b * w, "lesson3-practice-suspects-4"),
        (normalized(b / (w * w)), "lesson3-practice-suspects-5"),
        (b / w / (w.x + w.y + w.z), "lesson3-practice-suspects-6"),
        (b / w * b.dot(w), "lesson3-practice-suspects-7"),
    ]
}

/// The hint for a wrong value at (b, w): the suspect it matches, or what (3.2) gives there.
fn hint(b: Vec3, w: Vec3, actual: Vec3) -> String {
    let expected = Reference.perspective_weights(b, w);
    suspect(&actual, &expected, &suspects(b, w), |a, s| close3(*a, *s, 1e-5))
        .map(crate::i18n::localized)
        .unwrap_or_else(|| {
            let q = b / w;
            t!(
                "lesson3-practice-hint-1",
                q = v3(q),
                sum = format!("{:.6}", q.x + q.y + q.z),
                normalized = v3(expected)
            )
        })
}

fn compare(b: Vec3, w: Vec3, stages: &dyn Stages) -> Outcome {
    compare_with(b, w, Reference.perspective_weights(b, w), stages)
}

fn compare_with(b: Vec3, w: Vec3, expected: Vec3, stages: &dyn Stages) -> Outcome {
    let actual = stages.perspective_weights(b, w);
    let passed = close3(actual, expected, 1e-5);
    Outcome::check(
        passed,
        t!("lesson3-practice-compare-with-1", v1 = v3(b), v2 = v3(w)),
        format!("{} ± 1e-5", v3(expected)),
        v3(actual),
        if passed { String::new() } else { hint(b, w, actual) },
    )
}

fn weights_match_hand_computed_values(stages: &dyn Stages) -> Outcome {
    // q = (0.2/1, 0.3/2, 0.5/4) = (0.2, 0.15, 0.125), sum 0.475.
    let b = Vec3::new(0.2, 0.3, 0.5);
    let w = Vec3::new(1.0, 2.0, 4.0);
    compare_with(b, w, Vec3::new(0.2, 0.15, 0.125) / 0.475, stages)
}

fn weights_sum_to_one(stages: &dyn Stages) -> Outcome {
    let cases = [
        (Vec3::new(0.1, 0.6, 0.3), Vec3::new(0.5, 7.0, 30.0)),
        (Vec3::new(0.45, 0.45, 0.1), Vec3::new(12.0, 2.5, 0.2)),
        (Vec3::new(0.0, 0.25, 0.75), Vec3::new(3.0, 3.5, 49.0)),
    ];
    Outcome::all(cases.into_iter().map(|(b, w)| {
        let actual = stages.perspective_weights(b, w);
        let sum = actual.x + actual.y + actual.z;
        let passed = sum.is_finite() && (sum - 1.0).abs() <= 1e-5;
        let o = compare(b, w, stages);
        Outcome::check(
            passed && o.passed,
            o.input,
            t!("lesson3-practice-weights-sum-to-one-1", expected = o.expected),
            t!("lesson3-practice-weights-sum-to-one-2", actual = o.actual, sum = format!("{:.6}", sum)),
            if passed && o.passed { String::new() } else { hint(b, w, actual) },
        )
    }))
}

fn equal_w_leaves_the_screen_weights(stages: &dyn Stages) -> Outcome {
    let b = Vec3::new(0.25, 0.35, 0.4);
    compare(b, Vec3::splat(3.0), stages)
}

fn grazing_quad_uv_matches_the_ray_plane_value(stages: &dyn Stages) -> Outcome {
    let (width, height) = (200, 150);
    let scene = PlaneScene::grazing(ground_quad(), width, height);
    let mut fb = Framebuffer::new(width, height);
    let settings = RasterSettings { interpolation: Interpolation::Naive, cull: Cull::None };
    // The worst pixel: error, (x, y), screen weights, w, uv drawn, uv exact.
    let mut worst = (0.0f64, (0, 0), Vec3::ZERO, Vec3::ONE, glam::Vec2::ZERO, glam::DVec2::ZERO);
    let mut covered = 0usize;
    draw(&Reference, &mut fb, scene.clip_triangles(), &settings, |frag| {
        let w = frag.inv_w.recip();
        let weights = stages.perspective_weights(frag.bary_screen, w);
        let uv = Varyings::weighted(frag.vertices, weights).uv;
        if let Some(exact) = scene.exact(frag.x, frag.y) {
            covered += 1;
            let err = (uv.as_dvec2() - exact.uv).abs().max_element();
            let err = if err.is_finite() { err } else { f64::INFINITY };
            if err > worst.0 || covered == 1 {
                worst = (err, (frag.x, frag.y), frag.bary_screen, w, uv, exact.uv);
            }
        }
        Vec3::ZERO
    });
    let (err, (x, y), b, w, uv, exact) = worst;
    let passed = covered > 0 && err <= 1e-4;
    let actual = t!(
        "lesson3-practice-grazing-quad-uv-matches-the-ray-plane-value-1",
        err = format!("{:.6}", err),
        x = x,
        y = y,
        x2 = format!("{:.5}", uv.x),
        y2 = format!("{:.5}", uv.y),
        x3 = format!("{:.5}", exact.x),
        y3 = format!("{:.5}", exact.y)
    );
    let hint = if passed {
        String::new()
    } else {
        t!(
            "lesson3-practice-grazing-quad-uv-matches-the-ray-plane-value-2",
            v1 = v3(b),
            v2 = v3(w),
            v3 = hint(b, w, stages.perspective_weights(b, w))
        )
    };
    Outcome::check(
        passed,
        t!(
            "lesson3-practice-grazing-quad-uv-matches-the-ray-plane-value-3",
            width = width,
            height = height,
            covered = covered
        ),
        t!("lesson3-practice-grazing-quad-uv-matches-the-ray-plane-value-4"),
        actual,
        hint,
    )
}

/// The grazing quad with the checker texture, drawn perspective-correctly by the pipeline with
/// `stages`: their weights (3.2) make the uv every pixel reads.
pub fn picture(stages: &dyn Stages, ctx: &RunContext) -> anyhow::Result<image::RgbImage> {
    let texture = ctx.load_texture("checker.png")?;
    let (width, height) = ctx.size_or((400, 300));
    let scene = PlaneScene::grazing(ground_quad(), width, height);
    Ok(with_sky(&render_with(stages, &scene, Some(&texture), Interpolation::PerspectiveCorrect)))
}

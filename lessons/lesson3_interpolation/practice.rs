//! Learner mode for lesson 3: the function the learner writes (`learner/lesson3.rs`), the
//! checks with the mistakes they recognise, and the stage's picture.

use super::scene::{ground_quad, render_with, with_sky, PlaneScene};
use crate::framebuffer::Framebuffer;
use crate::lesson::{Outcome, RunContext};
use crate::practice::{close3, suspect, v3, Exercise, PracticeCheck, Task};
use crate::raster::{draw, Cull, RasterSettings};
use crate::stages::{Reference, Stages};
use crate::varyings::{Interpolation, Varyings};
use glam::Vec3;

const TASKS: &[Task] = &[Task {
    function: "perspective_weights",
    what: "(3.2) the perspective-correct weights from the screen weights (α, β, γ) and the three vertices' clip w: (α/w0, β/w1, γ/w2), divided by their sum",
}];

/// The lesson's exercise.
pub fn exercise() -> Exercise {
    Exercise {
        file: "learner/lesson3.rs",
        tasks: TASKS,
        start: "Each weight is the screen weight divided by its vertex's w: q = (α/w0, β/w1, γ/w2). \
                Those are proportional to the right weights but do not sum to 1; divide q by \
                q.x + q.y + q.z (that sum is 1/Z, (3.3)). Vec3 divides component-wise: `bary_screen / w`.",
        checks,
        picture,
        picture_caption:
            "The grazing checkerboard quad of the lesson, its uv interpolated with perspective_weights.",
    }
}

/// The exercise checks, in teaching order.
pub fn checks() -> Vec<PracticeCheck> {
    vec![
        PracticeCheck {
            name: "weights_match_hand_computed_values",
            about: "(3.2) α, β, γ = (0.2, 0.3, 0.5) with w = (1, 2, 4) give (0.421053, 0.315789, 0.263158)",
            check: weights_match_hand_computed_values,
        },
        PracticeCheck {
            name: "weights_sum_to_one",
            about: "(3.3) the weights sum to 1 for any w, to 1e-5",
            check: weights_sum_to_one,
        },
        PracticeCheck {
            name: "equal_w_leaves_the_screen_weights",
            about: "with w0 = w1 = w2 there is no perspective: the weights are α, β, γ",
            check: equal_w_leaves_the_screen_weights,
        },
        PracticeCheck {
            name: "grazing_quad_uv_matches_the_ray_plane_value",
            about: "uv from your weights equals the exact ray–plane uv at every pixel of the lesson's quad, to 1e-4",
            check: grazing_quad_uv_matches_the_ray_plane_value,
        },
    ]
}

/// The usual mistakes, as what they would return for (b, w), each with its hint.
fn suspects(b: Vec3, w: Vec3) -> Vec<(Vec3, &'static str)> {
    let normalized = |q: Vec3| q / (q.x + q.y + q.z);
    vec![
        (
            b,
            "these are the screen weights (3.1): w was forced to 1 — the course framework's toVector4() \
             trap, Vector4f(x, y, z, 1.0), drops the real w — or w was not used at all; divide each weight \
             by its vertex's w",
        ),
        (
            b / w,
            "α/w0, β/w1, γ/w2 are right up to a factor: divide them by their sum α/w0 + β/w1 + γ/w2 \
             (i.e. multiply by Z, (3.3)) so they sum to 1",
        ),
        (
            normalized(b * w),
            "multiplied by w instead of dividing: the weights are α/w0, β/w1, γ/w2 (1/w is affine on \
             screen, w is not, (3.5))",
        ),
        (b * w, "multiplied by w instead of dividing, and not normalized: use α/wi, then divide by the sum"),
        (
            normalized(b / (w * w)),
            "divided by w twice: the screen weights already went through one divide by w (the \
             projection); divide by w once more, not twice",
        ),
        (
            b / w / (w.x + w.y + w.z),
            "divided by the sum of the w's: the sum to divide by is that of the quotients, \
             α/w0 + β/w1 + γ/w2 (it is 1/Z, (3.3))",
        ),
        (
            b / w * b.dot(w),
            "Z was interpolated linearly, as α·w0 + β·w1 + γ·w2: on screen 1/w is affine, not w, so \
             Z = 1/(α/w0 + β/w1 + γ/w2) (3.3), (3.5)",
        ),
    ]
}

/// The hint for a wrong value at (b, w): the suspect it matches, or what (3.2) gives there.
fn hint(b: Vec3, w: Vec3, actual: Vec3) -> String {
    let expected = Reference.perspective_weights(b, w);
    suspect(&actual, &expected, &suspects(b, w), |a, s| close3(*a, *s, 1e-5))
        .map(str::to_string)
        .unwrap_or_else(|| {
            let q = b / w;
            format!(
                "the weights are neither (3.2) nor a known mistake: here q = bary_screen / w = {}, their sum \
                 {:.6}, and q over that sum is {}",
                v3(q),
                q.x + q.y + q.z,
                v3(expected)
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
        format!("perspective_weights(bary_screen = {}, w = {})", v3(b), v3(w)),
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
            format!("weights summing to 1 ± 1e-5: {}", o.expected),
            format!("{} (sum {sum:.6})", o.actual),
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
    let actual = format!(
        "largest |uv − uv_exact| {err:.6} at pixel ({x}, {y}): uv ({:.5}, {:.5}) against ({:.5}, {:.5})",
        uv.x, uv.y, exact.x, exact.y
    );
    let hint = if passed {
        String::new()
    } else {
        format!(
            "at that pixel (α, β, γ) = {}, w = {}: {}",
            v3(b),
            v3(w),
            hint(b, w, stages.perspective_weights(b, w))
        )
    };
    Outcome::check(
        passed,
        format!("the lesson's grazing quad at {width}×{height}, {covered} covered pixels, uv = weighted vertex uvs"),
        "max |uv − uv_exact| ≤ 1e-4",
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

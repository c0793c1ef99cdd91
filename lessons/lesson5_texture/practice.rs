//! Learner mode for lesson 5: the texel lookup the learner writes (`learner/lesson5.rs`), the
//! checks with the mistakes they recognise, and the stage's picture.

use super::{DEFAULT_MODEL, DEFAULT_TEXTURE};
use crate::games101::{render_with, Frame, Inputs, Shader};
use crate::lesson::{assets_dir, Outcome, RunContext};
use crate::practice::{attempt, v2, Exercise, PracticeCheck, Task};
use crate::stages::Reference;
use crate::stages::Stages;
use crate::t;
use glam::Vec2;

const TASKS: &[Task] = &[Task { function: "texel_index", what: "lesson5-practice-task-texel_index" }];

/// The lesson's exercise.
pub fn exercise() -> Exercise {
    Exercise {
        file: "learner/lesson5.rs",
        tasks: TASKS,
        start: "lesson5-practice-start",
        checks,
        picture,
        picture_caption: "lesson5-practice-picture-caption",
    }
}

/// The exercise checks, in teaching order.
pub fn checks() -> Vec<PracticeCheck> {
    vec![
        PracticeCheck {
            name: "v_is_flipped",
            about: "lesson5-practice-v_is_flipped-about",
            check: v_is_flipped,
        },
        PracticeCheck {
            name: "texel_centres_give_their_own_texel",
            about: "lesson5-practice-texel_centres_give_their_own_texel-about",
            check: texel_centres_give_their_own_texel,
        },
        PracticeCheck {
            name: "uv_is_clamped_to_the_texture",
            about: "lesson5-practice-uv_is_clamped_to_the_texture-about",
            check: uv_is_clamped_to_the_texture,
        },
        PracticeCheck {
            name: "known_texels_of_the_uv_grid_have_their_colours",
            about: "lesson5-practice-known_texels_of_the_uv_grid_have_their_colours-about",
            check: known_texels_of_the_uv_grid_have_their_colours,
        },
    ]
}

/// A texel lookup, right or wrong.
type Lookup = fn(Vec2, u32, u32) -> (u32, u32);

/// ⌊x⌋ as an index: negative values saturate to 0, as Rust's `as u32` does.
fn index(x: f32) -> u32 {
    x.floor() as u32
}

fn clamped(uv: Vec2) -> (f32, f32) {
    (uv.x.clamp(0.0, 1.0), uv.y.clamp(0.0, 1.0))
}

/// The usual wrong lookups, each with the message id of its hint.
fn suspects() -> [(Lookup, &'static str); 9] {
    [
        (
            |uv, w, h| {
                let (u, v) = clamped(uv);
                (index(u * w as f32).min(w - 1), index(v * h as f32).min(h - 1))
            },
            "lesson5-practice-suspects-1",
        ),
        (
            |uv, w, h| {
                let (u, v) = clamped(uv);
                (index(u * w as f32).min(w - 1), (h - 1).saturating_sub(index(v * h as f32)))
            },
            "lesson5-practice-suspects-2",
        ),
        (|uv, w, h| (index(uv.x * w as f32), index((1.0 - uv.y) * h as f32)), "lesson5-practice-suspects-3"),
        (
            |uv, w, h| {
                let (u, v) = clamped(uv);
                (index(u * w as f32), index((1.0 - v) * h as f32))
            },
            "lesson5-practice-suspects-4",
        ),
        (
            |uv, w, h| {
                let (u, v) = clamped(uv);
                (index((u * w as f32).round()).min(w - 1), index(((1.0 - v) * h as f32).round()).min(h - 1))
            },
            "lesson5-practice-suspects-5",
        ),
        (
            |uv, w, h| {
                let (u, v) = clamped(uv);
                (index(u * (w - 1) as f32), index((1.0 - v) * (h - 1) as f32))
            },
            "lesson5-practice-suspects-6",
        ),
        (
            |uv, w, h| {
                let (u, v) = clamped(uv);
                (index(u * w as f32 - 0.5).min(w - 1), index((1.0 - v) * h as f32 - 0.5).min(h - 1))
            },
            "lesson5-practice-suspects-7",
        ),
        (
            |uv, w, h| {
                let (u, v) = clamped(uv);
                (index((1.0 - v) * h as f32).min(h - 1), index(u * w as f32).min(w - 1))
            },
            "lesson5-practice-suspects-8",
        ),
        (
            |uv, w, h| {
                let (u, v) = clamped(uv);
                (index(u * h as f32).min(w - 1), index((1.0 - v) * w as f32).min(h - 1))
            },
            "lesson5-practice-suspects-9",
        ),
    ]
}

/// Inputs where the suspects differ from each other: other sizes, uv on texel boundaries and
/// outside [0, 1].
const PROBES: [(Vec2, u32, u32); 6] = [
    (Vec2::new(0.3, 0.8), 8, 4),
    (Vec2::new(0.62, 0.27), 5, 3),
    (Vec2::new(0.5, 0.5), 6, 4),
    (Vec2::new(0.05, 0.96), 3, 7),
    (Vec2::new(1.3, -0.2), 8, 4),
    (Vec2::new(-0.3, 1.2), 6, 2),
];

/// The hint for a wrong `actual` = texel_index(uv, w, h): the wrong lookup that gives it and
/// the learner's answers at every probe (a probe their code panics on is left out).
fn hint(uv: Vec2, w: u32, h: u32, actual: (u32, u32), stages: &dyn Stages) -> String {
    let expected = Reference.texel_index(uv, w, h);
    let theirs: Vec<_> =
        PROBES.iter().map(|&(q, pw, ph)| attempt(|| stages.texel_index(q, pw, ph)).ok()).collect();
    let found = suspects().into_iter().find(|(f, _)| {
        f(uv, w, h) == actual
            && f(uv, w, h) != expected
            && PROBES.iter().zip(&theirs).all(|(&(q, pw, ph), t)| t.is_none_or(|t| t == f(q, pw, ph)))
    });
    if let Some((_, hint)) = found {
        return crate::i18n::localized(hint);
    }
    let (u, v) = clamped(uv);
    if actual.0 >= w || actual.1 >= h {
        return t!(
            "lesson5-practice-hint-1",
            actual = format!("{:?}", actual),
            w = w,
            h = h,
            v4 = w - 1,
            v5 = h - 1
        );
    }
    t!(
        "lesson5-practice-hint-2",
        v1 = format!("{:.4}", u * w as f32),
        v2 = format!("{:.4}", (1.0 - v) * h as f32),
        expected = format!("{:?}", expected)
    )
}

fn compare(cases: &[(Vec2, u32, u32)], stages: &dyn Stages) -> Outcome {
    Outcome::all(cases.iter().map(|&(uv, w, h)| {
        let expected = Reference.texel_index(uv, w, h);
        let actual = stages.texel_index(uv, w, h);
        Outcome::check(
            actual == expected,
            t!("lesson5-practice-compare-1", v1 = v2(uv), w = w, h = h),
            format!("{expected:?}"),
            format!("{actual:?}"),
            if actual == expected { String::new() } else { hint(uv, w, h, actual, stages) },
        )
    }))
}

fn v_is_flipped(stages: &dyn Stages) -> Outcome {
    compare(&[(Vec2::new(0.3, 0.8), 8, 4), (Vec2::new(0.3, 0.1), 8, 4), (Vec2::new(0.3, 0.5), 8, 4)], stages)
}

fn texel_centres_give_their_own_texel(stages: &dyn Stages) -> Outcome {
    let centres = |(w, h): (u32, u32)| {
        (0..h).flat_map(move |j| {
            (0..w).map(move |i| {
                (Vec2::new((i as f32 + 0.5) / w as f32, 1.0 - (j as f32 + 0.5) / h as f32), w, h)
            })
        })
    };
    let cases: Vec<(Vec2, u32, u32)> = centres((8, 4)).chain(centres((3, 5))).collect();
    compare(&cases, stages)
}

fn uv_is_clamped_to_the_texture(stages: &dyn Stages) -> Outcome {
    let values = [-0.05, 0.0, 1.0, 1.0007];
    let cases: Vec<(Vec2, u32, u32)> =
        values.iter().flat_map(|&u| values.iter().map(move |&v| (Vec2::new(u, v), 8, 4))).collect();
    compare(&cases, stages)
}

fn known_texels_of_the_uv_grid_have_their_colours(stages: &dyn Stages) -> Outcome {
    let path = assets_dir().join(DEFAULT_TEXTURE);
    let texture = match crate::assets::load_texture(DEFAULT_TEXTURE) {
        Ok(t) => t,
        Err(e) => {
            return Outcome::check(
                false,
                path.display().to_string(),
                t!("lesson5-practice-known-texels-of-the-uv-grid-have-their-colours-1"),
                e.to_string(),
                t!("lesson5-practice-known-texels-of-the-uv-grid-have-their-colours-2"),
            )
        }
    };
    Outcome::all([Vec2::new(0.05, 0.05), Vec2::new(0.5, 0.5), Vec2::new(0.95, 0.95)].map(|uv| {
        let (w, h) = (texture.width, texture.height);
        let expected = Reference.texel_index(uv, w, h);
        let actual = stages.texel_index(uv, w, h);
        let colour = |(i, j): (u32, u32)| texture.texel(i as i64, j as i64).truncate() * 255.0;
        let (ce, ca) = (colour(expected), colour(actual));
        let passed = ce == ca;
        Outcome::check(
            passed,
            t!(
                "lesson5-practice-known-texels-of-the-uv-grid-have-their-colours-3",
                DEFAULT_TEXTURE = DEFAULT_TEXTURE,
                w = w,
                h = h,
                v4 = v2(uv)
            ),
            t!(
                "lesson5-practice-known-texels-of-the-uv-grid-have-their-colours-4",
                expected = format!("{:?}", expected),
                x = format!("{:.0}", ce.x),
                y = format!("{:.0}", ce.y),
                z = format!("{:.0}", ce.z)
            ),
            t!(
                "lesson5-practice-known-texels-of-the-uv-grid-have-their-colours-5",
                actual = format!("{:?}", actual),
                x = format!("{:.0}", ca.x),
                y = format!("{:.0}", ca.y),
                z = format!("{:.0}", ca.z)
            ),
            if passed { String::new() } else { hint(uv, w, h, actual, stages) },
        )
    }))
}

/// The lesson's model and texture in the course's scene, drawn by `tutor render --shader
/// texture` with `stages`: kd from the texel their `texel_index` (5.1) picks.
pub fn picture(stages: &dyn Stages, ctx: &RunContext) -> anyhow::Result<image::RgbImage> {
    let mesh = ctx.load_model(DEFAULT_MODEL)?;
    mesh.require_uvs(&t!("lesson5-practice-picture-1"))?;
    let texture = ctx.load_texture(DEFAULT_TEXTURE)?;
    let frame = Frame::fitted(&mesh, ctx.size_or((400, 400)));
    let inputs = Inputs { mesh: &mesh, texture: Some(&texture), height_map: None };
    Ok(render_with(stages, Shader::Texture, inputs, &frame)?.framebuffer.to_image())
}

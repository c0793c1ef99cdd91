//! Learner mode for lesson 5: the texel lookup the learner writes (`learner/lesson5.rs`), the
//! checks with the mistakes they recognise, and the stage's picture.

use super::{DEFAULT_MODEL, DEFAULT_TEXTURE};
use crate::games101::{render_with, Frame, Inputs, Shader};
use crate::lesson::{assets_dir, Outcome, RunContext};
use crate::practice::{attempt, v2, Exercise, PracticeCheck, Task};
use crate::stages::Reference;
use crate::stages::Stages;
use glam::Vec2;

const TASKS: &[Task] = &[Task {
    function: "texel_index",
    what: "(5.1), (5.2) the texel (column, row) that holds (u, v) on a W×H texture, row 0 at the top: u and v clamped to [0, 1], column floor(u·W), row floor((1 − v)·H), each at most W − 1, H − 1",
}];

/// The lesson's exercise.
pub fn exercise() -> Exercise {
    Exercise {
        file: "learner/lesson5.rs",
        tasks: TASKS,
        start: "Clamp first: let u = uv.x.clamp(0.0, 1.0), and the same for v. Then column = floor(u·W) and row = \
                floor((1 − v)·H) — v grows upward, image rows grow downward (5.2). u = 1 gives column W, one past \
                the last, so take the min with W − 1 (and with H − 1 for the row).",
        checks,
        picture,
        picture_caption: "The lesson's model and texture in the course's scene, kd from the texel your texel_index picks.",
    }
}

/// The exercise checks, in teaching order.
pub fn checks() -> Vec<PracticeCheck> {
    vec![
        PracticeCheck {
            name: "v_is_flipped",
            about: "(5.2) on an 8×4 texture, (0.3, 0.8) is texel (2, 0), (0.3, 0.1) is (2, 3) and (0.3, 0.5), on a texel boundary, is (2, 2): row = floor((1 − v)·H)",
            check: v_is_flipped,
        },
        PracticeCheck {
            name: "texel_centres_give_their_own_texel",
            about: "(5.1) the centre ((i + ½)/W, 1 − (j + ½)/H) of every texel of an 8×4 and of a 3×5 texture gives (i, j)",
            check: texel_centres_give_their_own_texel,
        },
        PracticeCheck {
            name: "uv_is_clamped_to_the_texture",
            about: "(5.1) u, v ∈ {−0.05, 0, 1, 1.0007} give texels inside the 8×4 texture, those of the clamped uv",
            check: uv_is_clamped_to_the_texture,
        },
        PracticeCheck {
            name: "known_texels_of_the_uv_grid_have_their_colours",
            about: "(5.1) uv (0.05, 0.05), (0.5, 0.5), (0.95, 0.95) on assets/uv_grid.png give the reference's texel colours",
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

/// The usual wrong lookups, each with its hint.
fn suspects() -> [(Lookup, &'static str); 9] {
    [
        (
            |uv, w, h| {
                let (u, v) = clamped(uv);
                (index(u * w as f32).min(w - 1), index(v * h as f32).min(h - 1))
            },
            "v is not flipped: v runs bottom to top and image rows top to bottom, so row = floor((1 − v)·H) (5.2); \
             with row = floor(v·H) the texture comes out upside down",
        ),
        (
            |uv, w, h| {
                let (u, v) = clamped(uv);
                (index(u * w as f32).min(w - 1), (h - 1).saturating_sub(index(v * h as f32)))
            },
            "the row is H − 1 − floor(v·H): where v·H is a whole number (a texel boundary) that is the texel above the \
             one that holds v; row = floor((1 − v)·H) (5.2)",
        ),
        (
            |uv, w, h| (index(uv.x * w as f32), index((1.0 - uv.y) * h as f32)),
            "uv is not clamped: u = 1 (or v = 0) gives column W (row H), one past the last texel, and uv outside \
             [0, 1] — which interpolation produces at silhouettes — goes further; clamp u and v to [0, 1] and the \
             index to W − 1, H − 1 (5.1)",
        ),
        (
            |uv, w, h| {
                let (u, v) = clamped(uv);
                (index(u * w as f32), index((1.0 - v) * h as f32))
            },
            "the index is not capped: u and v are clamped, but u = 1 gives column W and v = 0 row H, one past the last \
             texel — take the min with W − 1 and H − 1 (5.1)",
        ),
        (
            |uv, w, h| {
                let (u, v) = clamped(uv);
                (index((u * w as f32).round()).min(w - 1), index(((1.0 - v) * h as f32).round()).min(h - 1))
            },
            "rounded instead of floor: texel i covers u·W ∈ [i, i + 1), so its index is floor(u·W), not round(u·W)",
        ),
        (
            |uv, w, h| {
                let (u, v) = clamped(uv);
                (index(u * (w - 1) as f32), index((1.0 - v) * (h - 1) as f32))
            },
            "scaled by W − 1: texel i covers u·W ∈ [i, i + 1), so multiply by W (and H) and clamp the index to W − 1",
        ),
        (
            |uv, w, h| {
                let (u, v) = clamped(uv);
                (index(u * w as f32 - 0.5).min(w - 1), index((1.0 - v) * h as f32 - 0.5).min(h - 1))
            },
            "shifted by half a texel: −½ belongs to bilinear lookup (texel centres at i + ½); nearest is floor(u·W)",
        ),
        (
            |uv, w, h| {
                let (u, v) = clamped(uv);
                (index((1.0 - v) * h as f32).min(h - 1), index(u * w as f32).min(w - 1))
            },
            "column and row are swapped: return (column, row) — u picks the column, v the row",
        ),
        (
            |uv, w, h| {
                let (u, v) = clamped(uv);
                (index(u * h as f32).min(w - 1), index((1.0 - v) * w as f32).min(h - 1))
            },
            "W and H are swapped: u spans the width W (the columns), v the height H (the rows)",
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
        return hint.to_string();
    }
    let (u, v) = clamped(uv);
    if actual.0 >= w || actual.1 >= h {
        return format!(
            "{actual:?} is outside the {w}×{h} texture: columns run 0 … {} and rows 0 … {}; clamp u and v to [0, 1] \
             and the index to W − 1, H − 1 (5.1)",
            w - 1,
            h - 1
        );
    }
    format!(
        "column = floor(u·W), row = floor((1 − v)·H) after clamping u, v to [0, 1] (5.1), (5.2): here u·W = {:.4} and \
         (1 − v)·H = {:.4}, so {expected:?}",
        u * w as f32,
        (1.0 - v) * h as f32
    )
}

fn compare(cases: &[(Vec2, u32, u32)], stages: &dyn Stages) -> Outcome {
    Outcome::all(cases.iter().map(|&(uv, w, h)| {
        let expected = Reference.texel_index(uv, w, h);
        let actual = stages.texel_index(uv, w, h);
        Outcome::check(
            actual == expected,
            format!("texel_index(uv = {}, {w}, {h})", v2(uv)),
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
                "the tutor's asset",
                e.to_string(),
                "reinstall the assets folder",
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
            format!("{DEFAULT_TEXTURE} ({w}×{h}) at uv {}", v2(uv)),
            format!("texel {expected:?}, RGB ({:.0}, {:.0}, {:.0})", ce.x, ce.y, ce.z),
            format!("texel {actual:?}, RGB ({:.0}, {:.0}, {:.0})", ca.x, ca.y, ca.z),
            if passed { String::new() } else { hint(uv, w, h, actual, stages) },
        )
    }))
}

/// The lesson's model and texture in the course's scene, drawn by `tutor render --shader
/// texture` with `stages`: kd from the texel their `texel_index` (5.1) picks.
pub fn picture(stages: &dyn Stages, ctx: &RunContext) -> anyhow::Result<image::RgbImage> {
    let mesh = ctx.load_model(DEFAULT_MODEL)?;
    mesh.require_uvs("lesson 5's texture lookup")?;
    let texture = ctx.load_texture(DEFAULT_TEXTURE)?;
    let frame = Frame::fitted(&mesh, ctx.size_or((400, 400)));
    let inputs = Inputs { mesh: &mesh, texture: Some(&texture), height_map: None };
    Ok(render_with(stages, Shader::Texture, inputs, &frame)?.framebuffer.to_image())
}

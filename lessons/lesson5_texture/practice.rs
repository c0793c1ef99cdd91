//! Learner mode for lesson 5: the texel lookup the learner writes (`learner/lesson5.rs`), its
//! reference version, the checks with the mistakes they recognise, and the stage's picture.

use crate::stages::{Reference, Stages};
use glam::{Vec2, Vec3};

use super::{DEFAULT_MODEL, DEFAULT_TEXTURE};
use crate::games101::{AMBIENT, EYE, LIGHTS};
use crate::lesson::{assets_dir, Outcome, RunContext};
use crate::lessons::lesson4_blinn_phong::scene::Scene;
use crate::practice::{course_picture, v2, Exercise, PracticeCheck, Task};
use crate::shading::blinn_phong;
use crate::texture::Texture;

/// (5.1), (5.2) The reference lookup: the texture's own `texel_index`.
pub fn texel_index(uv: Vec2, width: u32, height: u32) -> (u32, u32) {
    let sized = Texture { width, height, texels: Vec::new() };
    let (col, row) = sized.texel_index(uv);
    (col as u32, row as u32)
}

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
            about: "(5.2) on an 8×4 texture, (0.3, 0.8) is texel (2, 0) and (0.3, 0.1) is texel (2, 3): row = floor((1 − v)·H)",
            check: v_is_flipped,
        },
        PracticeCheck {
            name: "texel_centres_give_their_own_texel",
            about: "(5.1) the centre ((i + ½)/W, 1 − (j + ½)/H) of every texel of an 8×4 texture gives (i, j)",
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

const V_NOT_FLIPPED: &str =
    "v is not flipped: v runs bottom to top and image rows top to bottom, so row = floor((1 − v)·H) \
     (5.2); with row = floor(v·H) the texture comes out upside down";
const NOT_CLAMPED: &str = "uv is not clamped: u = 1 (or v = 0) gives column W (row H), one past the last texel, and uv \
     outside [0, 1] — which interpolation produces at silhouettes — goes further; clamp u and v to [0, 1] and the index \
     to W − 1, H − 1 (5.1)";

fn hint(uv: Vec2, w: u32, h: u32, actual: (u32, u32)) -> String {
    let (u, v) = (uv.x.clamp(0.0, 1.0), uv.y.clamp(0.0, 1.0));
    let (wf, hf) = (w as f32, h as f32);
    let expected = texel_index(uv, w, h);
    if actual.0 >= w || actual.1 >= h {
        return NOT_CLAMPED.into();
    }
    let floor_clamped = |x: f32, n: u32| (x.floor().max(0.0) as u32).min(n - 1);
    let suspects = [
        ((floor_clamped(u * wf, w), floor_clamped(v * hf, h)), V_NOT_FLIPPED),
        (
            (floor_clamped((u * wf).round(), w), floor_clamped(((1.0 - v) * hf).round(), h)),
            "rounded instead of floor: texel i covers u·W ∈ [i, i + 1), so its index is floor(u·W), not round(u·W)",
        ),
        (
            (floor_clamped(u * (wf - 1.0), w), floor_clamped((1.0 - v) * (hf - 1.0), h)),
            "scaled by W − 1: texel i covers u·W ∈ [i, i + 1), so multiply by W (and H) and clamp the index to W − 1",
        ),
        (
            (floor_clamped(u * wf - 0.5, w), floor_clamped((1.0 - v) * hf - 0.5, h)),
            "shifted by half a texel: −½ belongs to bilinear lookup (texel centres at i + ½); nearest is floor(u·W)",
        ),
        ((floor_clamped((1.0 - v) * hf, w), floor_clamped(u * wf, h)), "column and row are swapped: u picks the column, v the row"),
    ];
    suspects.iter().find(|(s, _)| *s == actual && *s != expected).map(|(_, h)| h.to_string()).unwrap_or_else(
        || "column = floor(u·W), row = floor((1 − v)·H), after clamping u, v to [0, 1] (5.1), (5.2)".into(),
    )
}

fn compare(cases: &[(Vec2, u32, u32)], stages: &dyn Stages) -> Outcome {
    Outcome::all(cases.iter().map(|&(uv, w, h)| {
        let expected = texel_index(uv, w, h);
        let actual = stages.texel_index(uv, w, h);
        Outcome::check(
            actual == expected,
            format!("texel_index(uv = {}, {w}, {h})", v2(uv)),
            format!("{expected:?}"),
            format!("{actual:?}"),
            if actual == expected { String::new() } else { hint(uv, w, h, actual) },
        )
    }))
}

fn v_is_flipped(stages: &dyn Stages) -> Outcome {
    compare(&[(Vec2::new(0.3, 0.8), 8, 4), (Vec2::new(0.3, 0.1), 8, 4)], stages)
}

fn texel_centres_give_their_own_texel(stages: &dyn Stages) -> Outcome {
    let (w, h) = (8u32, 4u32);
    let cases: Vec<(Vec2, u32, u32)> = (0..h)
        .flat_map(|j| {
            (0..w).map(move |i| {
                (Vec2::new((i as f32 + 0.5) / w as f32, 1.0 - (j as f32 + 0.5) / h as f32), w, h)
            })
        })
        .collect();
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
        let expected = texel_index(uv, w, h);
        let actual = stages.texel_index(uv, w, h);
        let colour = |(i, j): (u32, u32)| texture.texel(i as i64, j as i64).truncate() * 255.0;
        let (ce, ca) = (colour(expected), colour(actual));
        let passed = ce == ca;
        Outcome::check(
            passed,
            format!("{DEFAULT_TEXTURE} ({w}×{h}) at uv {}", v2(uv)),
            format!("texel {expected:?}, RGB ({:.0}, {:.0}, {:.0})", ce.x, ce.y, ce.z),
            format!("texel {actual:?}, RGB ({:.0}, {:.0}, {:.0})", ca.x, ca.y, ca.z),
            if passed { String::new() } else { hint(uv, w, h, actual) },
        )
    }))
}

/// The lesson's model and texture, lit in the course's scene with kd from `imp`'s texel.
pub fn picture(stages: &dyn Stages, ctx: &RunContext) -> anyhow::Result<image::RgbImage> {
    let mesh = ctx.load_model(DEFAULT_MODEL)?;
    mesh.require_uvs("lesson 5's texture lookup")?;
    let texture = ctx.load_texture(DEFAULT_TEXTURE)?;
    let size = ctx.size_or((400, 400));
    let scene = Scene::course(mesh, size);
    let m = scene.material;
    Ok(course_picture(&scene.mesh, &scene.matrices, size, |frag, n| {
        let (i, j) = stages.texel_index(frag.varyings.uv, texture.width, texture.height);
        let kd: Vec3 = texture.texel(i as i64, j as i64).truncate();
        blinn_phong(
            &Reference,
            frag.varyings.p_view,
            n,
            EYE,
            &LIGHTS,
            AMBIENT,
            &crate::shading::Material { kd, ..m },
        )
    }))
}

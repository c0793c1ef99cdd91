//! Lesson 5: texture mapping. The diffuse colour kd comes from a texture at the interpolated
//! (u, v). The lookup itself lives in `src/texture.rs`, tagged (5.1)–(5.3); this lesson
//! explains it, shows it on the model and in close-ups, and checks it.
//!
//! - `scene.rs`: the camera, lights and renders (the model, and a quad that fills the image).
//! - `figures.rs`: the textured model and a triangle's footprint in uv space.
//! - `closeups.rs`: nearest against bilinear, uv outside [0, 1], the v flip.
//! - `checks.rs`: the checkpoints.

mod checks;
mod checks_mipmap;
mod closeups;
mod figures;
pub mod minify;
pub mod practice;
pub mod scene;

use crate::lesson::{Checkpoint, Explanation, Formula, Lesson, LessonRun, Number, RunContext};
use crate::t;

pub use scene::render_textured;

/// The model when `--model` is not given: a UV sphere, whose uv grid maps onto it visibly.
pub const DEFAULT_MODEL: &str = "sphere.obj";
/// The texture when `--texture` is not given: red = u, green = v, lines every 1/8, so a
/// picture shows which uv landed where.
pub const DEFAULT_TEXTURE: &str = "uv_grid.png";
/// The render size when `--size` is not given.
pub const DEFAULT_SIZE: (u32, u32) = (480, 480);

/// The lesson.
pub struct TextureMapping;

/// The numbered formulas; their meanings are in the catalogue (`lesson5-formula-…-meaning`).
fn formulas() -> Vec<Formula> {
    let f = |tag, text, tex| Formula::in_catalogue("lesson5", tag, text, tex);
    vec![
        f(
            "5.1",
            "i = min(⌊u·W⌋, W − 1),  j = min(⌊(1 − v)·H⌋, H − 1),  with u, v first clamped to [0, 1]",
            r"i = \min(\lfloor u\,W \rfloor,\; W - 1),\quad j = \min(\lfloor (1 - v)\,H \rfloor,\; H - 1),\quad u, v \leftarrow \operatorname{clamp}(u, v;\ 0, 1)",
        ),
        f(
            "5.2",
            "y_image = (1 − v)·H   (v = 0 is the bottom of the image, v = 1 its top)",
            r"y_{\text{image}} = (1 - v)\,H",
        ),
        f(
            "5.3",
            "x = u·W − 0.5, y = (1 − v)·H − 0.5, i = ⌊x⌋, j = ⌊y⌋, s = x − i, t = y − j;  \
               c = (1−s)(1−t)·c(i,j) + s(1−t)·c(i+1,j) + (1−s)t·c(i,j+1) + s·t·c(i+1,j+1)",
            r"x = u\,W - 0.5,\; y = (1 - v)\,H - 0.5,\; i = \lfloor x \rfloor,\; j = \lfloor y \rfloor,\; s = x - i,\; t = y - j:\quad c = (1-s)(1-t)\,c_{i,j} + s\,(1-t)\,c_{i+1,j} + (1-s)\,t\,c_{i,j+1} + s\,t\,c_{i+1,j+1}",
        ),
        f(
            "5.4",
            "kd = texture(u, v);  L = Σ_lights [ ka·Ia + kd·(I/r²)·max(0, n·l) + ks·(I/r²)·max(0, n·h)^p ]",
            r"k_d = \operatorname{texture}(u, v),\quad L = \sum_{\text{lights}} \left[ k_a I_a + k_d \frac{I}{r^2} \max(0, n \cdot l) + k_s \frac{I}{r^2} \max(0, n \cdot h)^p \right]",
        ),
        f(
            "5.5",
            "c_{k+1}(i, j) = ¼·[c_k(2i, 2j) + c_k(2i+1, 2j) + c_k(2i, 2j+1) + c_k(2i+1, 2j+1)],  level k+1 is ⌊W/2^(k+1)⌋ × ⌊H/2^(k+1)⌋ (at least 1)",
            r"c_{k+1}(i, j) = \frac{1}{4}\left[c_k(2i, 2j) + c_k(2i{+}1, 2j) + c_k(2i, 2j{+}1) + c_k(2i{+}1, 2j{+}1)\right]",
        ),
        f(
            "5.6",
            "L = max( |(∂u/∂x·W, ∂v/∂x·H)|, |(∂u/∂y·W, ∂v/∂y·H)| ),  ∂/∂x: the change to the next pixel right, ∂/∂y: up",
            r"L = \max\left( \left\| \left(\frac{\partial u}{\partial x} W,\ \frac{\partial v}{\partial x} H\right) \right\|,\ \left\| \left(\frac{\partial u}{\partial y} W,\ \frac{\partial v}{\partial y} H\right) \right\| \right)",
        ),
        f(
            "5.7",
            "D = log2 L, clamped to [0, last level]  (L ≤ 1: magnification, level 0)",
            r"D = \operatorname{clamp}\left(\log_2 L,\ 0,\ \text{levels} - 1\right)",
        ),
        f(
            "5.8",
            "c = (1 − t)·bilinear_⌊D⌋(u, v) + t·bilinear_⌊D⌋+1(u, v),  t = D − ⌊D⌋",
            r"c = (1 - t)\,\operatorname{bilinear}_{\lfloor D \rfloor}(u, v) + t\,\operatorname{bilinear}_{\lfloor D \rfloor + 1}(u, v),\quad t = D - \lfloor D \rfloor",
        ),
    ]
}

impl Lesson for TextureMapping {
    fn id(&self) -> &'static str {
        "lesson5"
    }
    fn name(&self) -> &'static str {
        "texture"
    }
    fn title(&self) -> String {
        t!("lesson5-title")
    }
    fn inputs(&self) -> &'static [crate::lesson::Input] {
        &[crate::lesson::Input::Model, crate::lesson::Input::Texture]
    }
    fn explanation(&self) -> crate::lesson::Explanation {
        Explanation::in_catalogue("lesson5", formulas())
    }

    fn run(&self, ctx: &RunContext) -> anyhow::Result<LessonRun> {
        let mesh = ctx.load_model(DEFAULT_MODEL)?;
        let uvs = mesh.require_uvs(&t!("lesson5-run-run-1"))?;
        let texture = ctx.load_texture(DEFAULT_TEXTURE)?;
        let checker = crate::assets::texture_in(&ctx.assets, "checker.png")?;
        let size = ctx.size_or(DEFAULT_SIZE);

        let outside =
            uvs.iter().filter(|uv| !(0.0..=1.0).contains(&uv.x) || !(0.0..=1.0).contains(&uv.y)).count();
        let (lo, hi) = uvs
            .iter()
            .fold((glam::Vec2::INFINITY, glam::Vec2::NEG_INFINITY), |(lo, hi), &uv| (lo.min(uv), hi.max(uv)));
        let mut run = LessonRun::default();
        run.numbers.push(Number::new(
            "model",
            t!(
                "lesson5-run-run-2",
                v1 = mesh.path.display(),
                v2 = mesh.positions.len(),
                v3 = mesh.triangles.len()
            ),
        ));
        run.numbers.push(Number::new(
            "texture",
            t!("lesson5-run-run-3", width = texture.width, height = texture.height),
        ));
        run.numbers.push(Number::new(
            t!("lesson5-run-run-4"),
            t!(
                "lesson5-run-run-5",
                outside = outside,
                v2 = uvs.len(),
                v3 = format!("{:.2}", 100.0 * outside as f64 / uvs.len().max(1) as f64)
            ),
        ));
        run.numbers.push(Number::new(
            t!("lesson5-run-run-6"),
            format!("u {:.4} … {:.4}, v {:.4} … {:.4}", lo.x, hi.x, lo.y, hi.y),
        ));

        let figure = figures::textured_model(&mesh, &texture, size);
        run.numbers.extend(figure.numbers.iter().cloned());
        run.figures.push(figure);
        match figures::footprint(&mesh, &texture, size) {
            Some((figure, numbers)) => {
                run.numbers.extend(numbers);
                run.figures.push(figure);
            }
            None => run.numbers.push(Number::new(t!("lesson5-run-run-7"), t!("lesson5-run-run-8"))),
        }
        let figure = closeups::filters(&texture);
        run.numbers.extend(figure.numbers.iter().cloned());
        run.figures.push(figure);
        run.figures.push(closeups::clamp(&texture));
        run.figures.push(closeups::v_flip(&mesh, &texture, &checker, size));
        let figure = minify::figure();
        run.numbers.extend(figure.numbers.iter().cloned());
        run.figures.push(figure);
        Ok(run)
    }

    fn checkpoints(&self) -> Vec<Checkpoint> {
        let mut all = checks::all();
        all.extend(checks_mipmap::all());
        all
    }

    fn exercise(&self) -> crate::practice::Exercise {
        practice::exercise()
    }
}

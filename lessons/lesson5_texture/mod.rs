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

use crate::lesson::{
    Checkpoint, Lesson, LessonRun, Number, RunContext, StaticExplanation as Explanation,
    StaticFormula as Formula,
};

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

const FORMULAS: &[Formula] = &[
    Formula {
        tag: "5.1",
        text: "i = min(⌊u·W⌋, W − 1),  j = min(⌊(1 − v)·H⌋, H − 1),  with u, v first clamped to [0, 1]",
        tex: r"i = \min(\lfloor u\,W \rfloor,\; W - 1),\quad j = \min(\lfloor (1 - v)\,H \rfloor,\; H - 1),\quad u, v \leftarrow \operatorname{clamp}(u, v;\ 0, 1)",
        meaning: "The texel (column i, row j from the top) that holds (u, v): u·W counts texels from the left edge. \
                  Clamping keeps the index inside the image, so uv outside [0, 1] reads the edge texel instead of \
                  index −1 or W.",
    },
    Formula {
        tag: "5.2",
        text: "y_image = (1 − v)·H   (v = 0 is the bottom of the image, v = 1 its top)",
        tex: r"y_{\text{image}} = (1 - v)\,H",
        meaning: "v runs up the texture (OBJ's and GAMES101's convention) but image rows run down, so the row \
                  counts (1 − v)·H from the top. Without the flip the texture appears upside down.",
    },
    Formula {
        tag: "5.3",
        text: "x = u·W − 0.5, y = (1 − v)·H − 0.5, i = ⌊x⌋, j = ⌊y⌋, s = x − i, t = y − j;  \
               c = (1−s)(1−t)·c(i,j) + s(1−t)·c(i+1,j) + (1−s)t·c(i,j+1) + s·t·c(i+1,j+1)",
        tex: r"x = u\,W - 0.5,\; y = (1 - v)\,H - 0.5,\; i = \lfloor x \rfloor,\; j = \lfloor y \rfloor,\; s = x - i,\; t = y - j:\quad c = (1-s)(1-t)\,c_{i,j} + s\,(1-t)\,c_{i+1,j} + (1-s)\,t\,c_{i,j+1} + s\,t\,c_{i+1,j+1}",
        meaning: "Bilinear filtering: texel centres sit at +0.5, so subtracting 0.5 measures from centre to \
                  centre; the four texels around the point are blended by the weights (1−s)(1−t), s(1−t), (1−s)t, \
                  st, which sum to 1. Indices past the edge are clamped (clamp to edge).",
    },
    Formula {
        tag: "5.4",
        text: "kd = texture(u, v);  L = Σ_lights [ ka·Ia + kd·(I/r²)·max(0, n·l) + ks·(I/r²)·max(0, n·h)^p ]",
        tex: r"k_d = \operatorname{texture}(u, v),\quad L = \sum_{\text{lights}} \left[ k_a I_a + k_d \frac{I}{r^2} \max(0, n \cdot l) + k_s \frac{I}{r^2} \max(0, n \cdot h)^p \right]",
        meaning: "The texture colour becomes the diffuse coefficient of Blinn-Phong (lesson 4): the lights still \
                  decide how bright a point is, the texture decides what colour it reflects; ka and ks stay constant, \
                  so highlights keep the light's colour.",
    },
    Formula {
        tag: "5.5",
        text: "c_{k+1}(i, j) = ¼·[c_k(2i, 2j) + c_k(2i+1, 2j) + c_k(2i, 2j+1) + c_k(2i+1, 2j+1)],  level k+1 is ⌊W/2^(k+1)⌋ × ⌊H/2^(k+1)⌋ (at least 1)",
        tex: r"c_{k+1}(i, j) = \frac{1}{4}\left[c_k(2i, 2j) + c_k(2i{+}1, 2j) + c_k(2i, 2j{+}1) + c_k(2i{+}1, 2j{+}1)\right]",
        meaning: "A mipmap: level 0 is the texture, each further level half as wide and high, each of its texels \
                  the mean of the 2×2 texels below it, down to one texel (a 1024² texture has 11 levels).",
    },
    Formula {
        tag: "5.6",
        text: "L = max( |(∂u/∂x·W, ∂v/∂x·H)|, |(∂u/∂y·W, ∂v/∂y·H)| ),  ∂/∂x: the change to the next pixel right, ∂/∂y: up",
        tex: r"L = \max\left( \left\| \left(\frac{\partial u}{\partial x} W,\ \frac{\partial v}{\partial x} H\right) \right\|,\ \left\| \left(\frac{\partial u}{\partial y} W,\ \frac{\partial v}{\partial y} H\right) \right\| \right)",
        meaning: "How many level-0 texels one pixel spans: the uv step to the neighbouring pixel, in texels, the \
                  longer of the two directions. The course's lecture draws it as the pixel's footprint in the texture.",
    },
    Formula {
        tag: "5.7",
        text: "D = log2 L, clamped to [0, last level]  (L ≤ 1: magnification, level 0)",
        tex: r"D = \operatorname{clamp}\left(\log_2 L,\ 0,\ \text{levels} - 1\right)",
        meaning: "The level whose texels are the pixel's size: a footprint of 4 texels reads level 2, whose texels \
                  each average 4×4 texels of level 0.",
    },
    Formula {
        tag: "5.8",
        text: "c = (1 − t)·bilinear_⌊D⌋(u, v) + t·bilinear_⌊D⌋+1(u, v),  t = D − ⌊D⌋",
        tex: r"c = (1 - t)\,\operatorname{bilinear}_{\lfloor D \rfloor}(u, v) + t\,\operatorname{bilinear}_{\lfloor D \rfloor + 1}(u, v),\quad t = D - \lfloor D \rfloor",
        meaning: "Trilinear filtering: bilinear (5.3) on the two levels around D, blended by D's fraction, so the \
                  level changes smoothly from pixel to pixel instead of in visible bands.",
    },
];

const EXPLANATION: Explanation = Explanation {
    summary: "A texture gives every point of a surface its own colour. Each vertex carries texture coordinates \
              (u, v), u left to right and v bottom to top across the image; the rasterizer interpolates them \
              perspective-correctly (lesson 3) to every pixel, and the lookup turns the pixel's (u, v) into a \
              texel: column ⌊u·W⌋ and row ⌊(1 − v)·H⌋ (5.1), the v flipped because image rows run top-down \
              (5.2). uv outside [0, 1] is clamped to the edge texel, never an index −1 or W. Nearest filtering \
              returns that one texel; bilinear filtering blends the four texel centres around the point (5.3), \
              which matters when a texel covers many pixels. The colour found becomes kd in Blinn-Phong (5.4). The \
              course's framework (`Texture::getColor`) does not clamp: a uv just outside [0, 1] reads the next row \
              of the image or memory outside it, so clamp before the lookup. When instead one pixel covers many \
              texels (minification: a plane receding to the horizon), one texel or four cannot stand for them \
              all and the texture aliases; a mipmap keeps the texture at halved sizes (5.5) and each pixel reads \
              the level whose texels match its footprint (5.6), (5.7), blending two levels (5.8).",
    steps: &[
        "Load a model whose vertices have uvs (OBJ `vt` lines) and a W×H texture.",
        "The vertex stage passes each vertex's uv on with its position and normal.",
        "Rasterize; at each covered pixel interpolate uv perspective-correctly (lesson 3, (3.2)).",
        "Clamp u and v to [0, 1]; the texel is column ⌊u·W⌋, row ⌊(1 − v)·H⌋, clamped to W − 1 and H − 1 (5.1), (5.2).",
        "Nearest: take that texel. Bilinear: shift by −0.5 to texel centres, take the 2×2 texels around the point \
         and blend them with the weights s, t (5.3).",
        "Use the colour as kd in Blinn-Phong, with the lights, ka and ks as in lesson 4 (5.4).",
        "For minification, build the mipmap once: each level the 2×2 means of the one below, down to 1×1 (5.5).",
        "After the draw, take each pixel's uv step to its right and upper neighbours, in texels; L is the longer \
         (5.6) and D = log2 L (5.7).",
        "Read bilinear on levels ⌊D⌋ and ⌊D⌋ + 1 and blend them by D − ⌊D⌋ (5.8).",
    ],
    formulas: FORMULAS,
    look_for: &[
        "Figure 1: the texture decides the colour, the lights the brightness; the specular highlight stays white.",
        "Figure 2: one triangle in both spaces. Its three uvs span a patch of the texture; the marked pixel's \
         interpolated uv lands in the highlighted texel, whose colour the pixel shows.",
        "Figure 3: with texels larger than pixels, nearest gives flat 7×7 blocks and bilinear smooth ramps; the \
         difference is 0 at texel centres (rings) and largest on texel borders.",
        "Figure 4: outside the outlined [0, 1]² the edge texels are repeated as stripes, and each corner texel \
         fills its whole corner; \"repeat\", shown for comparison, would tile the texture instead; the course's \
         unclamped getColor reads the neighbouring row right and left of the square, and magenta (outside the \
         image) above and below it.",
        "Figure 5: only with the flip does the checker's blue square, uv (0, 0), land at the bottom-left.",
        "Figure 6: far away nearest and bilinear turn the checker into moiré; trilinear turns it grey, its mean. \
         The level map grows toward the horizon; near the camera it is 0 (magnification).",
    ],
};

impl Lesson for TextureMapping {
    fn id(&self) -> &'static str {
        "lesson5"
    }
    fn name(&self) -> &'static str {
        "texture"
    }
    fn title(&self) -> String {
        "Texture mapping".into()
    }
    fn inputs(&self) -> &'static [crate::lesson::Input] {
        &[crate::lesson::Input::Model, crate::lesson::Input::Texture]
    }
    fn explanation(&self) -> crate::lesson::Explanation {
        EXPLANATION.into()
    }

    fn run(&self, ctx: &RunContext) -> anyhow::Result<LessonRun> {
        let mesh = ctx.load_model(DEFAULT_MODEL)?;
        let uvs = mesh.require_uvs("lesson 5 (texture mapping)")?;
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
            format!(
                "{} ({} vertices, {} triangles)",
                mesh.path.display(),
                mesh.positions.len(),
                mesh.triangles.len()
            ),
        ));
        run.numbers.push(Number::new("texture", format!("{} × {} texels", texture.width, texture.height)));
        run.numbers.push(Number::new(
            "uvs outside [0, 1]",
            format!("{outside} of {} ({:.2}%)", uvs.len(), 100.0 * outside as f64 / uvs.len().max(1) as f64),
        ));
        run.numbers.push(Number::new(
            "uv range",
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
            None => {
                run.numbers.push(Number::new("chosen triangle", "none: no triangle of the model is visible"))
            }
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

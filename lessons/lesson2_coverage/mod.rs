//! Lesson 2: the inside test and barycentric coordinates.
//!
//! The rasterizer's edge functions (2.1), barycentrics (2.2) and top-left rule (2.3) live in
//! `src/raster/`; this lesson calls them and draws what they decide: which pixel centres
//! are covered, what (α, β, γ) are, who owns a centre on a shared edge, and how the
//! bounding-box scan (2.5) walks the pixels. Two wrong inside tests are written here, and
//! only here, to show the gaps and double hits the top-left rule prevents.
//!
//! Parts: [`scene`] (the triangles and coverage counts), [`grid`] (the zoomed pixel grid),
//! [`shading`] (the triangle coloured by its barycentrics), [`shared`] (two triangles on one
//! edge), [`scan`] (the animated scan), the depth buffer — [`zbuffer`] (clear, compare,
//! replace; the painter's algorithm), [`depth`] (what NDC z holds, its precision) — and
//! back-face [`culling`]; [`checkpoints`] with [`tiling`] and [`depth_checks`].

use crate::t;
use glam::{Vec2, Vec4};

use crate::lesson::{Checkpoint, Explanation, Formula, Lesson, LessonRun, Number, RunContext};
use crate::raster::ClipVertex;

pub mod checkpoints;
pub mod clipping;
pub mod culling;
pub mod depth;
pub mod depth_checks;
pub mod grid;
mod mistakes;
pub mod practice;
pub mod scan;
pub mod scene;
pub mod shading;
pub mod shared;
pub mod tiling;
pub mod zbuffer;

use scene::Scene;

/// The lesson.
pub struct Coverage;

/// The numbered formulas; their meanings are in the catalogue (`lesson2-formula-…-meaning`).
fn formulas() -> Vec<Formula> {
    let f = |tag, text, tex| Formula::in_catalogue("lesson2", tag, text, tex);
    vec![
        f(
            "2.1",
            "E_ab(p) = (b − a) × (p − a) = (b_x − a_x)(p_y − a_y) − (b_y − a_y)(p_x − a_x)",
            r"E_{ab}(p) = (b - a) \times (p - a) = (b_x - a_x)(p_y - a_y) - (b_y - a_y)(p_x - a_x)",
        ),
        f(
            "2.2",
            "α = E_bc(p) / E_bc(a),  β = E_ca(p) / E_ca(b),  γ = E_ab(p) / E_ab(c),  α + β + γ = 1",
            r"\alpha = \frac{E_{bc}(p)}{E_{bc}(a)},\quad \beta = \frac{E_{ca}(p)}{E_{ca}(b)},\quad \gamma = \frac{E_{ab}(p)}{E_{ab}(c)},\quad \alpha + \beta + \gamma = 1",
        ),
        f(
            "2.3",
            "covered(p) ⇔ for every edge e: E_e(p) > 0, or E_e(p) = 0 and e is a top or left edge (signs flipped for clockwise triangles)",
            r"\text{covered}(p) \iff \forall e:\; E_e(p) > 0 \;\lor\; \left(E_e(p) = 0 \land e \in \{\text{top}, \text{left}\}\right)",
        ),
        f(
            "2.4",
            "p = α·a + β·b + γ·c",
            r"p = \alpha a + \beta b + \gamma c",
        ),
        f(
            "2.5",
            "x₀ = max(0, ⌈min(a_x, b_x, c_x) − ½⌉),  x₁ = min(W − 1, ⌊max(a_x, b_x, c_x) − ½⌋), the same for y with H",
            r"x_0 = \max\left(0, \left\lceil \min(a_x, b_x, c_x) - \frac{1}{2} \right\rceil\right),\quad x_1 = \min\left(W - 1, \left\lfloor \max(a_x, b_x, c_x) - \frac{1}{2} \right\rfloor\right)",
        ),
        f(
            "2.6",
            "z_buf(x, y) = +∞ for every pixel, before the first triangle",
            r"z_{\mathrm{buf}}(x, y) = +\infty \quad \text{for every pixel}",
        ),
        f(
            "2.7",
            "if z < z_buf(x, y): z_buf(x, y) ← z and colour(x, y) ← shade; otherwise keep both",
            r"z < z_{\mathrm{buf}}(x, y) \;\Rightarrow\; z_{\mathrm{buf}}(x, y) \leftarrow z,\; c(x, y) \leftarrow \text{shade}",
        ),
        f(
            "2.8",
            "z_ndc = (f + n)/(f − n) − 2fn / ((f − n)·d),   d = −z_view = w",
            r"z_{\mathrm{ndc}} = \frac{f + n}{f - n} - \frac{2 f n}{(f - n)\, d}, \qquad d = -z_{\mathrm{view}} = w",
        ),
        f(
            "2.9",
            "Δd ≈ Δz · (f − n)·d² / (2fn)",
            r"\Delta d \approx \Delta z \cdot \frac{(f - n)\, d^2}{2 f n}",
        ),
        f(
            "2.10",
            "front-facing ⇔ E_ab(c) = (b − a) × (c − a) > 0 on screen (counter-clockwise, y up); Cull::Back drops the rest",
            r"\text{front} \iff E_{ab}(c) = (b - a) \times (c - a) > 0",
        ),
        f(
            "2.11",
            "near-plane clipping, in clip space: d = z + w ≥ 0 is visible; an edge from a (d_a ≥ 0) to b (d_b < 0) is cut at p = a + t·(b − a), t = d_a / (d_a − d_b)",
            r"d = z + w \geq 0, \qquad p = a + t\,(b - a), \quad t = \frac{d_a}{d_a - d_b}",
        ),
    ]
}

impl Lesson for Coverage {
    fn id(&self) -> &'static str {
        "lesson2"
    }
    fn name(&self) -> &'static str {
        "coverage"
    }
    fn title(&self) -> String {
        t!("lesson2-title")
    }
    fn inputs(&self) -> &'static [crate::lesson::Input] {
        &[crate::lesson::Input::Scene, crate::lesson::Input::Model]
    }
    fn explanation(&self) -> crate::lesson::Explanation {
        Explanation::in_catalogue("lesson2", formulas())
    }
    fn run(&self, ctx: &RunContext) -> anyhow::Result<LessonRun> {
        let input = Input::from_context(ctx)?;
        let mut run = LessonRun::default();
        if input.learner {
            run.numbers.push(Number::new(t!("lesson2-number-scene"), &input.grid.name));
            run.numbers.push(Number::new(
                t!("lesson2-number-image"),
                t!("lesson2-mod-run-1", width = input.grid.width, height = input.grid.height),
            ));
            run.numbers.push(Number::new(t!("lesson2-mod-run-2"), input.grid.submitted));
            run.numbers.push(Number::new(t!("lesson2-mod-run-3"), input.grid.triangles.len()));
            run.numbers.push(Number::new(t!("lesson2-mod-run-4"), input.grid.skip_summary()));
        }
        let (fig, numbers) = grid::figure(&input.grid, input.learner);
        run.figures.push(fig);
        run.numbers.extend(numbers);
        let (fig, numbers) = shading::figure(input.shaded_size, &input.shaded, input.learner);
        run.figures.push(fig);
        run.numbers.extend(numbers);
        let (figs, numbers) = shared::figures(&input.shared, input.learner);
        run.figures.extend(figs);
        run.numbers.extend(numbers);
        run.figures.push(scan::figure(&input.grid)?);
        // The depth buffer and culling, on the cyclic triangles and on the model (--model).
        let mesh = ctx.load_model("torus.obj")?;
        let model_name =
            mesh.path.file_name().map_or(t!("lesson2-mod-run-5"), |n| n.to_string_lossy().into_owned());
        run.figures.push(zbuffer::painter_figure());
        run.figures.push(zbuffer::steps_figure());
        run.figures.push(depth::buffer_figure(&mesh, &model_name, MODEL_SIZE));
        run.figures.push(depth::precision_figure());
        run.figures.push(clipping::figure());
        run.figures.push(culling::figure(&mesh, &model_name, MODEL_SIZE));
        Ok(run)
    }
    fn checkpoints(&self) -> Vec<Checkpoint> {
        checkpoints::all()
    }

    fn exercise(&self) -> crate::practice::Exercise {
        practice::exercise()
    }
}

/// What one run draws: the lesson's own scenes, or the learner's one scene for every figure.
struct Input {
    /// Figure 1 and the scan.
    grid: Scene,
    /// Figures 3 and 4.
    shared: Scene,
    /// Figure 2, drawn by the library's `draw` from clip space.
    shaded: Vec<[ClipVertex; 3]>,
    shaded_size: (u32, u32),
    learner: bool,
}

/// The size of the model pictures (the depth buffer, culling).
pub const MODEL_SIZE: (u32, u32) = (320, 320);

/// The most pixels lesson 2 draws figures for (it keeps per-pixel counts for three rules).
const MAX_PIXELS: u64 = 2048 * 2048;

impl Input {
    fn from_context(ctx: &RunContext) -> anyhow::Result<Input> {
        if let Some((w, h)) = ctx.size {
            if w as u64 * h as u64 > MAX_PIXELS {
                anyhow::bail!(t!("lesson2-error-size-too-large", w = w, h = h));
            }
        }
        match &ctx.scene {
            Some(path) => {
                let (scene, file) = Scene::load(path, ctx.size)?;
                if scene.width as u64 * scene.height as u64 > MAX_PIXELS {
                    anyhow::bail!(t!(
                        "lesson2-error-scene-too-large",
                        path = path.display(),
                        width = scene.width,
                        height = scene.height
                    ));
                }
                let size = (scene.width, scene.height);
                Ok(Input {
                    grid: scene.clone(),
                    shared: scene,
                    shaded: file.triangles,
                    shaded_size: size,
                    learner: true,
                })
            }
            None => Ok(Input {
                grid: grid_scene(),
                shared: shared_edge_scene(),
                shaded: vec![shading_triangle()],
                shaded_size: ctx.size_or((480, 360)),
                learner: false,
            }),
        }
    }
}

/// The lesson's triangle on a 12×9 pixel grid (figure 1 and the scan): small enough that
/// the scan is 72 frames, large enough to cross 30 pixels.
pub fn grid_scene() -> Scene {
    let (a, b, c) = (Vec2::new(1.3, 1.2), Vec2::new(10.6, 3.1), Vec2::new(4.2, 7.9));
    Scene::from_screen(&t!("lesson2-mod-grid-scene-1"), 12, 9, &[[a, b, c]])
}

/// Two triangles on a 16×12 grid sharing the edge from (2, 0) to (14, 12), the line
/// y = x − 2, which passes exactly through the 12 centres (2.5, 0.5) … (13.5, 11.5). The
/// second is wound clockwise: both windings are drawn.
pub fn shared_edge_scene() -> Scene {
    let (p, q) = (Vec2::new(2.0, 0.0), Vec2::new(14.0, 12.0));
    let (r, s) = (Vec2::new(15.6, 1.4), Vec2::new(0.6, 9.8));
    Scene::from_screen(&t!("lesson2-mod-shared-edge-scene-1"), 16, 12, &[[p, r, q], [p, s, q]])
}

/// The lesson's triangle for figure 2, in clip space (w = 1, so clip = NDC), with the
/// barycentric-coloured vertices' colours in `attr`.
pub fn shading_triangle() -> [ClipVertex; 3] {
    let v = |x: f32, y: f32| ClipVertex { p_clip: Vec4::new(x, y, 0.0, 1.0), ..Default::default() };
    [v(-0.8, -0.75), v(0.85, -0.5), v(-0.15, 0.85)]
}

/// The lesson's figure-2 triangle drawn at `width`×`height`, coloured (α, β, γ) as RGB, with
/// no overlay: what the golden-image test compares.
pub fn barycentric_image(width: u32, height: u32) -> image::RgbImage {
    shading::barycentric_frame(width, height, &[shading_triangle()]).0.to_image()
}

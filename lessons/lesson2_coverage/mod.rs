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

use glam::{Vec2, Vec4};

use crate::lesson::{
    Checkpoint, Lesson, LessonRun, Number, RunContext, StaticExplanation as Explanation,
    StaticFormula as Formula,
};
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

const FORMULAS: &[Formula] = &[
    Formula {
        tag: "2.1",
        text: "E_ab(p) = (b − a) × (p − a) = (b_x − a_x)(p_y − a_y) − (b_y − a_y)(p_x − a_x)",
        tex: r"E_{ab}(p) = (b - a) \times (p - a) = (b_x - a_x)(p_y - a_y) - (b_y - a_y)(p_x - a_x)",
        meaning: "The edge function: positive when p is left of the edge a → b (screen y up), zero on its line, negative right of it; its size is twice the area of the triangle (a, b, p).",
    },
    Formula {
        tag: "2.2",
        text: "α = E_bc(p) / E_bc(a),  β = E_ca(p) / E_ca(b),  γ = E_ab(p) / E_ab(c),  α + β + γ = 1",
        tex: r"\alpha = \frac{E_{bc}(p)}{E_{bc}(a)},\quad \beta = \frac{E_{ca}(p)}{E_{ca}(b)},\quad \gamma = \frac{E_{ab}(p)}{E_{ab}(c)},\quad \alpha + \beta + \gamma = 1",
        meaning: "The barycentric coordinates: each edge function over its value at the opposite vertex, which is the same for all three, twice the signed area; all three are ≥ 0 exactly when p is inside.",
    },
    Formula {
        tag: "2.3",
        text: "covered(p) ⇔ for every edge e: E_e(p) > 0, or E_e(p) = 0 and e is a top or left edge (signs flipped for clockwise triangles)",
        tex: r"\text{covered}(p) \iff \forall e:\; E_e(p) > 0 \;\lor\; \left(E_e(p) = 0 \land e \in \{\text{top}, \text{left}\}\right)",
        meaning: "The top-left rule: a top edge is horizontal with the triangle below it, a left edge has the triangle on its right; an edge shared by two triangles is top or left for exactly one of them.",
    },
    Formula {
        tag: "2.4",
        text: "p = α·a + β·b + γ·c",
        tex: r"p = \alpha a + \beta b + \gamma c",
        meaning: "The barycentrics are weights: mixing the vertices with them rebuilds the point, and mixing depths or colours with them interpolates those (lesson 3).",
    },
    Formula {
        tag: "2.5",
        text: "x₀ = max(0, ⌈min(a_x, b_x, c_x) − ½⌉),  x₁ = min(W − 1, ⌊max(a_x, b_x, c_x) − ½⌋), the same for y with H",
        tex: r"x_0 = \max\left(0, \left\lceil \min(a_x, b_x, c_x) - \frac{1}{2} \right\rceil\right),\quad x_1 = \min\left(W - 1, \left\lfloor \max(a_x, b_x, c_x) - \frac{1}{2} \right\rfloor\right)",
        meaning: "The bounding box: only pixels whose centre x + ½ can lie in the triangle are tested, and never one outside the W×H image.",
    },
    Formula {
        tag: "2.6",
        text: "z_buf(x, y) = +∞ for every pixel, before the first triangle",
        tex: r"z_{\mathrm{buf}}(x, y) = +\infty \quad \text{for every pixel}",
        meaning: "The depth buffer holds, per pixel, the NDC z of the nearest fragment so far; cleared to +∞, so the first fragment at a pixel always passes.",
    },
    Formula {
        tag: "2.7",
        text: "if z < z_buf(x, y): z_buf(x, y) ← z and colour(x, y) ← shade; otherwise keep both",
        tex: r"z < z_{\mathrm{buf}}(x, y) \;\Rightarrow\; z_{\mathrm{buf}}(x, y) \leftarrow z,\; c(x, y) \leftarrow \text{shade}",
        meaning: "The depth test, the stage depth_test: compare the fragment's z with the stored one and replace it only when nearer (smaller); a tie keeps the earlier fragment. The order of the triangles no longer matters.",
    },
    Formula {
        tag: "2.8",
        text: "z_ndc = (f + n)/(f − n) − 2fn / ((f − n)·d),   d = −z_view = w",
        tex: r"z_{\mathrm{ndc}} = \frac{f + n}{f - n} - \frac{2 f n}{(f - n)\, d}, \qquad d = -z_{\mathrm{view}} = w",
        meaning: "What the buffer holds: the third row of the projection (1.5) over w. It is a hyperbola in the view depth d — −1 at the near plane, +1 at the far one, and most of the range spent just behind near — and affine on screen, which is why (3.4) interpolates it with the screen weights.",
    },
    Formula {
        tag: "2.9",
        text: "Δd ≈ Δz · (f − n)·d² / (2fn)",
        tex: r"\Delta d \approx \Delta z \cdot \frac{(f - n)\, d^2}{2 f n}",
        meaning: "The depth difference one step Δz of the stored z spans at depth d, from the slope of (2.8): it grows as d² and as 1/n. Two surfaces closer than that get the same z and the test picks between them at random: z-fighting.",
    },
    Formula {
        tag: "2.10",
        text: "front-facing ⇔ E_ab(c) = (b − a) × (c − a) > 0 on screen (counter-clockwise, y up); Cull::Back drops the rest",
        tex: r"\text{front} \iff E_{ab}(c) = (b - a) \times (c - a) > 0",
        meaning: "The winding on screen is the sign of the doubled area, the denominator of (2.2). A closed mesh listed counter-clockwise from outside shows its back faces clockwise; culling them halves the work before the scan, but does not replace the depth test.",
    },
    Formula {
        tag: "2.11",
        text: "near-plane clipping, in clip space: d = z + w ≥ 0 is visible; an edge from a (d_a ≥ 0) to b (d_b < 0) is cut at p = a + t·(b − a), t = d_a / (d_a − d_b)",
        tex: r"d = z + w \geq 0, \qquad p = a + t\,(b - a), \quad t = \frac{d_a}{d_a - d_b}",
        meaning: "Before the divide, the clipper cuts each triangle where it crosses the near plane z = −w; the attributes are cut at the same t. Dividing first is wrong: a corner behind the eye has w < 0, and x/w, y/w flip it to the other side of the image.",
    },
];

const EXPLANATION: Explanation = Explanation {
    summary: "A pixel is covered when its centre (i + ½, j + ½) lies inside the triangle. Three edge functions (2.1) say on which side of each edge the centre is; divided by the doubled area they are the barycentric coordinates (α, β, γ) (2.2), the weights that rebuild the point from the vertices (2.4) and later interpolate depth and attributes. A centre exactly on an edge goes to one triangle only, by the top-left rule (2.3), so a mesh has no gaps and no double hits. Only the pixels in the triangle's bounding box, clamped to the image, are tested (2.5). Where triangles overlap, the depth buffer decides: cleared to +∞ (2.6), it keeps per pixel the NDC z of the nearest fragment so far, and a new fragment replaces it only when nearer (2.7) — the depth_test stage — so the order of the triangles does not matter, which no sorting can achieve for triangles that overlap in a cycle (the painter's algorithm). What it stores, NDC z, is a hyperbola in the view depth (2.8): precise near the camera, coarse far away (2.9), where surfaces a hair apart fight. Triangles facing away can be dropped first by their winding on screen (2.10). Before the divide by w, triangles are clipped in clip space where they cross the near plane (2.11), so a corner behind the eye never flips to the other side.",
    steps: &[
        "Take the triangle's screen vertices a, b, c (pixels, y up) from `prepare`: near clip, divide by w, viewport (lesson 1).",
        "Compute the bounding box of a, b, c, shrink it to the pixel centres inside it and clamp it to the image (2.5).",
        "For each pixel of the box, bottom row first, evaluate the three edge functions at its centre (2.1).",
        "Flip their signs if the triangle is clockwise, so inside is positive for both windings; the centre is covered when all three are > 0, or one is exactly 0 on a top or left edge (2.3). Screen y is up, and a top edge (triangle below it) is the same edge that is on top in the written image.",
        "Divide the edge functions by the doubled area to get α, β, γ (2.2); they sum to 1 and rebuild the centre (2.4). The depth test and the shader use them next.",
        "Before the first triangle, clear the depth buffer to +∞ and the colour buffer to the background (2.6).",
        "For each covered pixel, interpolate the fragment's NDC z with the screen weights (3.4) and compare it with the stored z: when smaller, store it and the fragment's colour; otherwise drop the fragment (2.7).",
        "Before any of this, `prepare` clips each triangle in clip space where it crosses the near plane z + w = 0 (2.11); only then does it divide by w, which is positive for every corner that is left.",
        "With Cull::Back, drop a triangle whose screen winding is clockwise, E_ab(c) < 0, before its scan (2.10); the depth test is still needed where front faces overlap.",
        "Mind the precision: z_ndc (2.8) crowds toward +1, one f32 step of it spans a depth that grows as d²/n (2.9); keep near as far out as the scene allows.",
    ],
    formulas: FORMULAS,
    look_for: &[
        "Figure 1: a pixel is filled exactly when its centre dot is inside the yellow edges; how much of the square the triangle covers does not matter.",
        "Figure 1: inside, α, β, γ are all ≥ 0; on the pixels outside, one is negative, the one whose edge the centre is beyond.",
        "Figure 2: each vertex is pure red, green or blue (α, β or γ = 1); the colour fades linearly to the opposite edge, where that coordinate is 0.",
        "Figure 3: every centre ringed on the shared edge has the colour of one triangle, the one for which the edge is a left (or top) edge.",
        "Figure 4: with the top-left rule the count is 1 everywhere inside, no red and no ringed hole; the naive ≥ 0 test hits the shared edge twice, the naive > 0 test leaves it empty.",
        "Figure 5: the scan visits every pixel of the box; the signs of E_bc, E_ca, E_ab flip as the centre crosses each edge, and a pixel is covered only when all three are > 0.",
        "lesson2_painter.png: each triangle lies over the next at one corner; whatever order the painter draws them in, the last one covers a corner it should not. The depth test gets all six orders right.",
        "lesson2_zbuffer.png: the buffer starts at +∞ (slate); T0 passes everywhere; T1 and T2 are rejected (red) exactly where an earlier, nearer triangle lies over them.",
        "lesson2_depth_buffer.png: over the whole range [−1, 1] the model is one colour — its depths are squeezed near +1 — and only over its own range does the shape appear.",
        "lesson2_z_precision.png: z_ndc shoots up right behind the near plane; the depth one f32 step resolves grows as d²; the wall shows through the poster only far away, and not at all with near = 1.",
        "lesson2_clipping.png: the green quadrilateral a, b, q, p ends exactly on the near plane; the triangle divided first lies entirely below a–b, where the real one has nothing.",
        "lesson2_culling.png: without a depth test the back faces (red) cover the front ones; culling removes them, yet the inner ring still overlaps wrongly until the depth test is on.",
    ],
};

impl Lesson for Coverage {
    fn id(&self) -> &'static str {
        "lesson2"
    }
    fn name(&self) -> &'static str {
        "coverage"
    }
    fn title(&self) -> String {
        "The inside test and barycentric coordinates".into()
    }
    fn inputs(&self) -> &'static [crate::lesson::Input] {
        &[crate::lesson::Input::Scene, crate::lesson::Input::Model]
    }
    fn explanation(&self) -> crate::lesson::Explanation {
        EXPLANATION.into()
    }
    fn run(&self, ctx: &RunContext) -> anyhow::Result<LessonRun> {
        let input = Input::from_context(ctx)?;
        let mut run = LessonRun::default();
        if input.learner {
            run.numbers.push(Number::new("scene", &input.grid.name));
            run.numbers
                .push(Number::new("image", format!("{} × {} pixels", input.grid.width, input.grid.height)));
            run.numbers.push(Number::new("triangles in the file", input.grid.submitted));
            run.numbers.push(Number::new("pieces drawn (after near clipping)", input.grid.triangles.len()));
            run.numbers.push(Number::new("triangles skipped", input.grid.skip_summary()));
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
            mesh.path.file_name().map_or("the model".into(), |n| n.to_string_lossy().into_owned());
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
                anyhow::bail!(
                    "--size {w}x{h} is too large for lesson 2's pixel-level figures; use at most 2048x2048 pixels"
                );
            }
        }
        match &ctx.scene {
            Some(path) => {
                let (scene, file) = Scene::load(path, ctx.size)?;
                if scene.width as u64 * scene.height as u64 > MAX_PIXELS {
                    anyhow::bail!(
                        "{}: {}x{} is too large for lesson 2's pixel-level figures; use at most 2048x2048 pixels, or draw it smaller with --size",
                        path.display(),
                        scene.width,
                        scene.height
                    );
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
    Scene::from_screen("the lesson's triangle", 12, 9, &[[a, b, c]])
}

/// Two triangles on a 16×12 grid sharing the edge from (2, 0) to (14, 12), the line
/// y = x − 2, which passes exactly through the 12 centres (2.5, 0.5) … (13.5, 11.5). The
/// second is wound clockwise: both windings are drawn.
pub fn shared_edge_scene() -> Scene {
    let (p, q) = (Vec2::new(2.0, 0.0), Vec2::new(14.0, 12.0));
    let (r, s) = (Vec2::new(15.6, 1.4), Vec2::new(0.6, 9.8));
    Scene::from_screen("the lesson's two triangles", 16, 12, &[[p, r, q], [p, s, q]])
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

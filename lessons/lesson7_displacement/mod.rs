//! Lesson 7: displacement mapping. The course's displacement shader moves the shading point
//! along the normal, p' = p + kn·n·h(u, v), and lights it with the bump normal; the outline
//! stays that of the smooth mesh. True displacement subdivides the mesh and moves its
//! vertices, and the outline changes.
//!
//! `shade.rs` holds the scene and the two fragment shaders, `figures.rs` the pictures,
//! `drawing.rs` their overlays, `checks.rs` the checkpoints. Subdivision and vertex displacement are shared code in
//! `src/subdivide.rs`.

mod checks;
mod drawing;
mod figures;
pub mod practice;
pub mod shade;

use crate::lesson::{
    Checkpoint, Lesson, LessonRun, RunContext, StaticExplanation as Explanation, StaticFormula as Formula,
};

/// The lesson.
pub struct Displacement;

/// Render size when `--size` is not given.
pub const DEFAULT_SIZE: (u32, u32) = (400, 400);

pub use figures::golden_image;

const SUMMARY: &str = "Displacement mapping moves the surface by a height map h(u, v) along its normal. \
Bump mapping (lesson 6) only tilts the normal. The GAMES101 displacement shader goes one step further: it \
moves the shading point, p' = p + kn·n·h(u, v) (7.1), along the UNPERTURBED normal n, and lights p' with the \
bump normal (7.2). But it runs in the fragment shader, after the rasterizer has decided which pixels the \
triangle covers and how deep it is: the moved point only feeds l, v and r² of the lighting. Coverage, depth \
and so the silhouette stay exactly those of the smooth mesh — a sphere stays a perfect disc. To change the \
shape, the geometry itself must move: subdivide the mesh until it has vertices where the height map has \
detail, with every edge's midpoint shared by the two triangles on its sides so no crack can open (7.4), then \
move each vertex along its own normal by kn·h(uv) (7.3). Now mortar grooves cut into the outline and bricks \
stand out of it. Scale: the course reads h as |RGB| on the 0–255 scale (up to 441) with kn = 0.1, so its \
shading point moves by up to 44 view units, four times the camera's distance — harmless for a lighting trick, \
but it would tear a mesh apart. The tutor reads h = |RGB|/√3 in [0, 1] with kn = 0.08·R, R the model's \
radius (7.5): moves of up to 8 % of the size, and bump slopes that match the displaced surface (7.6).";

const STEPS: &[&str] = &[
    "Read the height h(u, v) at the fragment's uv (7.5), and one texel to the right and one up.",
    "Bump normal: n' = normalize(TBN·(−dU, −dV, 1)) with the slopes dU, dV of (7.6) (lesson 6's (6.3)).",
    "Displacement in the shader: move the shading point along the unperturbed normal, p' = p + kn·n·h (7.1), and light p' with n' (7.2). Coverage and depth were fixed before the shader ran.",
    "True displacement: subdivide L times (7.4). Each edge gets ONE midpoint, shared by the triangles on both sides; each triangle becomes four. V' = V + E, T' = 4T. The shape does not change yet: the midpoints lie on the flat triangles.",
    "Move every vertex along its own normal: v' = v + kn·h(uv)·n (7.3). The copies of a vertex at a uv seam move by their mean move, so the mesh stays closed.",
    "Recompute the normals from the moved faces and render as usual: coverage, depth and the silhouette now follow the heights.",
];

const FORMULAS: &[Formula] = &[
    Formula {
        tag: "7.1",
        text: "p' = p + kn·n·h(u, v)",
        tex: r"\mathbf{p}' = \mathbf{p} + k_n \, \mathbf{n} \, h(u, v)",
        meaning: "The shader moves the shading point along the interpolated, UNPERTURBED normal n by kn times the height.",
    },
    Formula {
        tag: "7.2",
        text: "L = BlinnPhong(p', n'),  n' = normalize(TBN·(−dU, −dV, 1))",
        tex: r"L = \operatorname{BlinnPhong}(\mathbf{p}', \mathbf{n}'), \quad \mathbf{n}' = \operatorname{normalize}\left(\mathrm{TBN} \, (-dU, -dV, 1)^{T}\right)",
        meaning: "The moved point is lit with the bump normal; only l, v and r² see the move, the pixel does not.",
    },
    Formula {
        tag: "7.3",
        text: "v' = v + kn·h(uv)·n",
        tex: r"\mathbf{v}_i' = \mathbf{v}_i + k_n \, h(\mathbf{uv}_i) \, \mathbf{n}_i",
        meaning: "True displacement: each vertex moves along its own normal by kn times the height at its uv; the rasterizer then sees the new shape.",
    },
    Formula {
        tag: "7.4",
        text: "m_ab = (v_a + v_b)/2,  n_m = normalize(n_a + n_b),  uv_m = (uv_a + uv_b)/2;  V' = V + E,  T' = 4T",
        tex: r"\mathbf{m}_{ab} = \frac{\mathbf{v}_a + \mathbf{v}_b}{2}, \quad \mathbf{n}_m = \frac{\mathbf{n}_a + \mathbf{n}_b}{\|\mathbf{n}_a + \mathbf{n}_b\|}, \quad \mathbf{uv}_m = \frac{\mathbf{uv}_a + \mathbf{uv}_b}{2}, \quad V' = V + E, \; T' = 4T",
        meaning: "Midpoint subdivision: one new vertex per edge, shared by both of its triangles, each triangle split into four.",
    },
    Formula {
        tag: "7.5",
        text: "h = |RGB|/√3 ∈ [0, 1], kn = 0.08·R   (course: h = |RGB|₂₅₅ ∈ [0, 441], kn = 0.1)",
        tex: r"h = \frac{\|\mathrm{RGB}\|}{\sqrt{3}} \in [0, 1], \quad k_n = 0.08 \, R \qquad \left(\mathrm{course}: \quad h = \|\mathrm{RGB}_{255}\| \in [0, 441], \; k_n = 0.1\right)",
        meaning: "The tutor's height scale: a grey texel's value, times 8 % of the model's radius R. The course's raw scale moves points by up to 44 units.",
    },
    Formula {
        tag: "7.6",
        text: "dU = kn·(h(u + 1/W, v) − h(u, v)) / (|∂p/∂u|/W),  dV likewise with v, H",
        tex: r"dU = k_n \, \frac{h(u + 1/W, v) - h(u, v)}{\|\partial \mathbf{p} / \partial u\| / W}, \quad dV = k_n \, \frac{h(u, v + 1/H) - h(u, v)}{\|\partial \mathbf{p} / \partial v\| / H}",
        meaning: "The bump slope as rise over run: the height step over the length of one texel on the surface (the course's kh = 0.2 becomes W/|∂p/∂u|), so n' is the displaced surface's normal.",
    },
];

const LOOK_FOR: &[&str] = &[
    "Figure 1: bump and shader displacement look almost alike. The difference map is mostly rounding noise (0 or 1 of 255); the largest differences sit on bright bevels, where the steep highlight max(0, n·h)^150 reacts to the moved p. The outline is identical pixel for pixel.",
    "Figure 2: with the course's 0–255 heights the shading point moves by tens of units; the light's 1/r² falloff and the highlight change a lot. The outline still does not move.",
    "Figure 3: only the truly displaced mesh has a bumpy outline: notches at the mortar lines, bricks standing out. Its shading comes from the moved faces themselves.",
    "Figure 4: the coverage that true displacement gained (green) and lost (magenta); cyan is the original outline, yellow the displaced one. Heights are ≥ 0, so the surface only grows.",
    "Figure 5: the close-up at the outline: the asset's triangles, the subdivided ones (same flat shape), and the moved vertices reaching past the original outline.",
    "Figure 6: the midpoint rule: the two triangles on an edge share its midpoint, so after the split (and after any move) they still meet.",
];

impl Lesson for Displacement {
    fn id(&self) -> &'static str {
        "lesson7"
    }
    fn name(&self) -> &'static str {
        "displacement"
    }
    fn title(&self) -> String {
        "Displacement mapping".into()
    }
    fn inputs(&self) -> &'static [crate::lesson::Input] {
        &[crate::lesson::Input::Model, crate::lesson::Input::HeightMap]
    }
    fn explanation(&self) -> crate::lesson::Explanation {
        Explanation { summary: SUMMARY, steps: STEPS, formulas: FORMULAS, look_for: LOOK_FOR }.into()
    }
    fn run(&self, ctx: &RunContext) -> anyhow::Result<LessonRun> {
        let size = ctx.size_or(DEFAULT_SIZE);
        crate::lesson::check_size(size)?;
        let mesh = ctx.load_model("sphere.obj")?;
        mesh.require_uvs("lesson 7 (displacement mapping)")?;
        let map = ctx.load_height_map("bricks_height.png")?;
        figures::run(&mesh, &map, size)
    }
    fn checkpoints(&self) -> Vec<Checkpoint> {
        checks::all()
    }

    fn exercise(&self) -> crate::practice::Exercise {
        practice::exercise()
    }
}

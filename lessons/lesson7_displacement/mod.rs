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

use crate::lesson::{Checkpoint, Explanation, Formula, Lesson, LessonRun, RunContext};
use crate::t;

/// The lesson.
pub struct Displacement;

/// Render size when `--size` is not given.
pub const DEFAULT_SIZE: (u32, u32) = (400, 400);

pub use figures::golden_image;

/// The numbered formulas; their meanings are in the catalogue (`lesson7-formula-…-meaning`).
fn formulas() -> Vec<Formula> {
    let f = |tag, text, tex| Formula::in_catalogue("lesson7", tag, text, tex);
    vec![
        f(
            "7.1",
            "p' = p + kn·n·h(u, v)",
            r"\mathbf{p}' = \mathbf{p} + k_n \, \mathbf{n} \, h(u, v)",
        ),
        f(
            "7.2",
            "L = BlinnPhong(p', n'),  n' = normalize(TBN·(−dU, −dV, 1))",
            r"L = \operatorname{BlinnPhong}(\mathbf{p}', \mathbf{n}'), \quad \mathbf{n}' = \operatorname{normalize}\left(\mathrm{TBN} \, (-dU, -dV, 1)^{T}\right)",
        ),
        f(
            "7.3",
            "v' = v + kn·h(uv)·n",
            r"\mathbf{v}_i' = \mathbf{v}_i + k_n \, h(\mathbf{uv}_i) \, \mathbf{n}_i",
        ),
        f(
            "7.4",
            "m_ab = (v_a + v_b)/2,  n_m = normalize(n_a + n_b),  uv_m = (uv_a + uv_b)/2;  V' = V + E,  T' = 4T",
            r"\mathbf{m}_{ab} = \frac{\mathbf{v}_a + \mathbf{v}_b}{2}, \quad \mathbf{n}_m = \frac{\mathbf{n}_a + \mathbf{n}_b}{\|\mathbf{n}_a + \mathbf{n}_b\|}, \quad \mathbf{uv}_m = \frac{\mathbf{uv}_a + \mathbf{uv}_b}{2}, \quad V' = V + E, \; T' = 4T",
        ),
        f(
            "7.5",
            "h = |RGB|/√3 ∈ [0, 1], kn = 0.08·R   (course: h = |RGB|₂₅₅ ∈ [0, 441], kn = 0.1)",
            r"h = \frac{\|\mathrm{RGB}\|}{\sqrt{3}} \in [0, 1], \quad k_n = 0.08 \, R \qquad \left(\mathrm{course}: \quad h = \|\mathrm{RGB}_{255}\| \in [0, 441], \; k_n = 0.1\right)",
        ),
        f(
            "7.6",
            "dU = kn·(h(u + 1/W, v) − h(u, v)) / (|∂p/∂u|/W),  dV likewise with v, H",
            r"dU = k_n \, \frac{h(u + 1/W, v) - h(u, v)}{\|\partial \mathbf{p} / \partial u\| / W}, \quad dV = k_n \, \frac{h(u, v + 1/H) - h(u, v)}{\|\partial \mathbf{p} / \partial v\| / H}",
        ),
    ]
}

impl Lesson for Displacement {
    fn id(&self) -> &'static str {
        "lesson7"
    }
    fn name(&self) -> &'static str {
        "displacement"
    }
    fn title(&self) -> String {
        t!("lesson7-title")
    }
    fn inputs(&self) -> &'static [crate::lesson::Input] {
        &[crate::lesson::Input::Model, crate::lesson::Input::HeightMap]
    }
    fn in_one_line(&self) -> String {
        t!("lesson7-in-one-line")
    }
    fn explanation(&self) -> crate::lesson::Explanation {
        Explanation::in_catalogue("lesson7", formulas())
    }
    fn run(&self, ctx: &RunContext) -> anyhow::Result<LessonRun> {
        let size = ctx.size_or(DEFAULT_SIZE);
        crate::lesson::check_size(size)?;
        let mesh = ctx.load_model("sphere.obj")?;
        mesh.require_uvs(&t!("lesson7-mod-run-1"))?;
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

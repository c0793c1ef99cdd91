//! Lesson 1: MVP transforms and the viewport matrix.
//!
//! The seed's chain, model → view → projection → viewport: the camera at the origin, the
//! object squashed from 3-D onto a 2-D photo. The lesson follows the mesh through every space
//! (`scene.rs`), draws each space (`figures*.rs`) and checks every matrix (`checkpoints.rs`).

mod checkpoints;
mod figures;
mod figures_depth;
pub mod figures_frustum;
mod figures_viewport;
mod mistakes;
mod plot;
pub mod practice;
pub mod scene;

use self::scene::{format_matrix, px, ranges, v3, v4, Projection, Scene, RADIUS, YAW};
use crate::lesson::{
    check_size, Checkpoint, Lesson, LessonRun, Number, RunContext, StaticExplanation as Explanation,
    StaticFormula as Formula, TextBlock,
};
use crate::transform::{orthographic, persp_to_ortho, perspective_closed_form};
use crate::viewport::image_row;

pub use self::scene::render_normals;

/// The lesson.
pub struct Transforms;

/// The default image size.
pub const DEFAULT_SIZE: (u32, u32) = (512, 512);

const FORMULAS: &[Formula] = &[
    Formula {
        tag: "1.1",
        text: "p_clip = P · V · M · p_model",
        tex: r"p_{\mathrm{clip}} = P \cdot V \cdot M \cdot p_{\mathrm{model}}",
        meaning: "One chain of 4×4 matrices, applied right to left to (x, y, z, 1), takes a model point to homogeneous clip space.",
    },
    Formula {
        tag: "1.2",
        text: "M = R·S·T(−c);  V = R_view · T(−e), R_view's rows = right r, up u, −gaze −g",
        tex: r"M = R\,S\,T(-c), \qquad V = \begin{pmatrix} r_x & r_y & r_z & 0 \\ u_x & u_y & u_z & 0 \\ -g_x & -g_y & -g_z & 0 \\ 0 & 0 & 0 & 1 \end{pmatrix} \begin{pmatrix} 1 & 0 & 0 & -e_x \\ 0 & 1 & 0 & -e_y \\ 0 & 0 & 1 & -e_z \\ 0 & 0 & 0 & 1 \end{pmatrix}",
        meaning: "The model matrix places the mesh in the world, right to left: T(−c) moves its centre c to the origin, S scales it, R turns it (the order the steps use); look-at translates by −eye so the camera sits at the origin, then rotates its right, up and backward axes onto x, y, z, so it looks down −z.",
    },
    Formula {
        tag: "1.3",
        text: "M_ortho = S(2/(r−l), 2/(t−b), −2/(f−n)) · T(−(r+l)/2, −(t+b)/2, (n+f)/2)",
        tex: r"M_{\mathrm{ortho}} = \begin{pmatrix} \frac{2}{r-l} & 0 & 0 & 0 \\ 0 & \frac{2}{t-b} & 0 & 0 \\ 0 & 0 & \frac{-2}{f-n} & 0 \\ 0 & 0 & 0 & 1 \end{pmatrix} \begin{pmatrix} 1 & 0 & 0 & -\frac{r+l}{2} \\ 0 & 1 & 0 & -\frac{t+b}{2} \\ 0 & 0 & 1 & \frac{n+f}{2} \\ 0 & 0 & 0 & 1 \end{pmatrix}",
        meaning: "Move the box [l, r]×[b, t]×[−f, −n] (n, f > 0 are the near and far distances) to the origin, then scale it to [−1, 1]³: the near plane z = −n lands on −1, the far plane on +1.",
    },
    Formula {
        tag: "1.4",
        text: "M_persp→ortho = [[n,0,0,0], [0,n,0,0], [0,0,n+f,n·f], [0,0,−1,0]]",
        tex: r"M_{\mathrm{persp}\to\mathrm{ortho}} = \begin{pmatrix} n & 0 & 0 & 0 \\ 0 & n & 0 & 0 \\ 0 & 0 & n+f & n f \\ 0 & 0 & -1 & 0 \end{pmatrix}",
        meaning: "Squish the frustum into the box: after the divide by w = −z, x and y shrink by n/(−z), the near and far planes stay where they are and the depths between move toward far.",
    },
    Formula {
        tag: "1.5",
        text: "M_persp = M_ortho · M_persp→ortho = [[2n/(r−l),0,(r+l)/(r−l),0], [0,2n/(t−b),(t+b)/(t−b),0], [0,0,−(f+n)/(f−n),−2fn/(f−n)], [0,0,−1,0]]",
        tex: r"M_{\mathrm{persp}} = M_{\mathrm{ortho}}\, M_{\mathrm{persp}\to\mathrm{ortho}} = \begin{pmatrix} \frac{2n}{r-l} & 0 & \frac{r+l}{r-l} & 0 \\ 0 & \frac{2n}{t-b} & \frac{t+b}{t-b} & 0 \\ 0 & 0 & -\frac{f+n}{f-n} & -\frac{2 f n}{f-n} \\ 0 & 0 & -1 & 0 \end{pmatrix}",
        meaning: "Perspective is the squish followed by the orthographic box → cube; multiplied out it is OpenGL's closed-form glFrustum matrix.",
    },
    Formula {
        tag: "1.6",
        text: "M_vp = [[W/2,0,0,W/2], [0,H/2,0,H/2], [0,0,1,0], [0,0,0,1]];  image row = H − 1 − floor(y)",
        tex: r"M_{\mathrm{vp}} = \begin{pmatrix} \frac{W}{2} & 0 & 0 & \frac{W}{2} \\ 0 & \frac{H}{2} & 0 & \frac{H}{2} \\ 0 & 0 & 1 & 0 \\ 0 & 0 & 0 & 1 \end{pmatrix}, \qquad \mathrm{row} = H - 1 - \lfloor y \rfloor",
        meaning: "The seed's viewport stretches NDC x, y ∈ [−1, 1] over [0, W]×[0, H] with y up and keeps z for the depth test; only writing the PNG flips rows, once.",
    },
    Formula {
        tag: "1.7",
        text: "p_ndc = (x_c/w_c, y_c/w_c, z_c/w_c),  w_c = −z_view",
        tex: r"p_{\mathrm{ndc}} = \left( \frac{x_c}{w_c}, \frac{y_c}{w_c}, \frac{z_c}{w_c} \right), \qquad w_c = -z_{\mathrm{view}}",
        meaning: "Dividing by w = −z_view, the depth in front of the camera, is what makes far things small; it is not a matrix and comes after P, before the viewport.",
    },
    Formula {
        tag: "1.8",
        text: "t = n·tan(fov_y/2),  b = −t,  r = t·aspect,  l = −r   (aspect = W/H)",
        tex: r"t = n \tan\frac{\mathrm{fov}_y}{2}, \quad b = -t, \quad r = t \cdot \mathrm{aspect}, \quad l = -r",
        meaning: "The near plane's edges from the field of view and the aspect ratio, the l, r, b, t of (1.3) and (1.5); n is the near distance (> 0).",
    },
    Formula {
        tag: "1.9",
        text: "lecture: n, f < 0 are coordinates; M_persp→ortho(lecture) = −M_persp→ortho (the same points after the divide), M_ortho(lecture) = diag(1, 1, −1, 1)·M_ortho; so P(lecture) = −diag(1, 1, −1, 1)·P: z_ndc(lecture) = −z_ndc, near → +1, and w(lecture) = z_view < 0",
        tex: r"P_{\mathrm{lecture}} = -\begin{pmatrix} 1 & 0 & 0 & 0 \\ 0 & 1 & 0 & 0 \\ 0 & 0 & -1 & 0 \\ 0 & 0 & 0 & 1 \end{pmatrix} P, \qquad z_{\mathrm{ndc}}^{\mathrm{lecture}} = -z_{\mathrm{ndc}}",
        meaning: "The course's slides write the squish with n and f as z coordinates (negative) and a last row (0, 0, 1, 0), and map near to +1. Put n = −near, f = −far into it: it is −1 times (1.4), which changes no point after the divide; its orthographic step flips z. So the two conventions differ only in the sign of NDC z (and of clip w): in the lecture's a larger z is nearer, OpenGL's smaller.",
    },
    Formula {
        tag: "1.10",
        text: "n_view = (M_view←model⁻¹)ᵀ · n_model",
        tex: r"n_{\mathrm{view}} = \left(M^{-1}\right)^{\mathsf{T}} n_{\mathrm{model}}",
        meaning: "Normals are not points: a tangent t moves with M, and the normal must stay perpendicular to it, nᵀt = 0. With n' = (M⁻¹)ᵀn, n'ᵀ(Mt) = nᵀM⁻¹Mt = nᵀt = 0. For a rotation (M⁻¹)ᵀ = M; under a non-uniform scale, M itself would tilt the normal off the surface.",
    },
];

const STEPS: &[&str] = &[
    "Load the mesh and build the model matrix M = R_y(140°) · S · T(−centre): centre it, scale it into a sphere of radius 1, turn it (1.2).",
    "Build the view matrix V = look_at(eye, target, up): translate by −eye, then rotate the camera's right, up and backward axes onto x, y, z (1.2).",
    "Build the projection P = M_ortho · M_persp→ortho from the field of view, the aspect W/H, near and far: t = n·tan(fov_y/2), r = t·aspect (1.8), then (1.3, 1.4, 1.5). The lecture writes the same matrices with n, f as negative coordinates and near → +1 (1.9).",
    "Move normals with the inverse transpose of the model-view matrix, not the matrix itself (1.10).",
    "Multiply every vertex: p_clip = P · V · M · p (1.1), with w_c = −z_view.",
    "Divide by w (1.7) to get NDC in the cube [−1, 1]³; anything outside the cube is off screen or clipped.",
    "Apply the seed's viewport (1.6): screen pixels, y up, z kept for the depth test; the rasterizer works here.",
    "Flip rows only when the image is written: row = H − 1 − floor(y) (1.6).",
];

const LOOK_FOR: &[&str] = &[
    "lesson1_spaces.png: the wireframe in world, view, NDC and screen space. In view space the camera is at the origin and the frustum lies along −z; in NDC the frustum has become the cube and the near part of the model has grown; the screen panel is the 2-D photo.",
    "lesson1_frustum.png: the frustum from the side: the near plane at n, its top at t = n·tan(fov_y/2), the far plane at f; the ray from the eye through a vertex meets the near plane at y′ = n·y/(−z), and y′/t is the vertex's NDC y.",
    "lesson1_ortho_vs_persp.png: the yellow bounding box keeps its parallel edges parallel in the orthographic frame and converges in the perspective one; its red nearest and farthest vertical edges have equal pixel lengths only in the orthographic frame.",
    "lesson1_viewport.png: NDC (−1, −1) lands on pixel corner (0, 0) at the BOTTOM left and (1, 1) on (W, H) at the top right; screen y goes up, image rows go down.",
    "lesson1_squish.png: the rays through the eye become parallel after the squish; the near and far slices stay put while the middle ones move toward far.",
    "lesson1_depth.png: NDC z is a hyperbola in the distance; with near 0.1 the whole model is squeezed close to +1.",
    "The printed matrices: P's last row is (0, 0, −1, 0), which copies −z_view into w; the viewport's translation sits in its last column.",
];

impl Lesson for Transforms {
    fn id(&self) -> &'static str {
        "lesson1"
    }
    fn name(&self) -> &'static str {
        "transforms"
    }
    fn title(&self) -> String {
        "MVP transforms and the viewport matrix".into()
    }
    fn inputs(&self) -> &'static [crate::lesson::Input] {
        &[crate::lesson::Input::Model]
    }
    fn in_one_line(&self) -> String {
        "Every point goes through one chain of 4×4 matrices (model, view, projection), then the viewport matrix onto the pixels.".into()
    }
    fn explanation(&self) -> crate::lesson::Explanation {
        Explanation {
            summary: "A mesh is a list of points in its own model space. To photograph it, every point goes through \
                      one chain of 4×4 matrices: the model matrix places it in the world; the view matrix moves the \
                      world so that the camera sits at the origin looking down −z; the projection matrix and the \
                      divide by w squash the view volume (a box, or for perspective a frustum) onto the cube \
                      [−1, 1]³ of normalized device coordinates; and the seed's viewport matrix stretches the cube's \
                      x and y over the W×H pixels, y up. Perspective is built the course's way: squish the frustum \
                      into a box (persp→ortho), then apply the orthographic box → cube, and the lesson checks the \
                      product against the closed form. The near plane goes to NDC z = −1 and the far plane to +1. \
                      Only writing the PNG flips y, in one place: row = H − 1 − floor(y).",
            steps: STEPS,
            formulas: FORMULAS,
            look_for: LOOK_FOR,
        }
        .into()
    }

    fn run(&self, ctx: &RunContext) -> anyhow::Result<LessonRun> {
        let size = check_size(ctx.size_or(DEFAULT_SIZE))?;
        let mesh = ctx.load_model("torus.obj")?;
        let scene = Scene::new(mesh, size);
        let persp = scene.render(Projection::Perspective);
        let ortho = scene.render(Projection::Orthographic);
        let mut figures = vec![figures::spaces_figure(&scene)];
        figures.extend(figures_frustum::frustum_figure(&scene));
        figures.extend([
            figures::projections_figure(&scene, &persp, &ortho),
            figures_viewport::viewport_figure(&scene, &persp),
            figures_depth::squish_figure(&scene),
            figures_depth::depth_figure(&scene),
        ]);
        Ok(LessonRun { figures, numbers: key_numbers(&scene), blocks: blocks(&scene), ..Default::default() })
    }

    fn checkpoints(&self) -> Vec<Checkpoint> {
        checkpoints::all()
    }

    fn exercise(&self) -> crate::practice::Exercise {
        practice::exercise()
    }
}

fn key_numbers(scene: &Scene) -> Vec<Number> {
    let m = &scene.matrices;
    let stages = scene.follow_all(m);
    let f = scene.frustum();
    let (nlo, nhi) = ranges(stages.iter().map(|s| s.p_ndc));
    let depth_lo = stages.iter().map(|s| s.p_clip.w).fold(f32::INFINITY, f32::min);
    let depth_hi = stages.iter().map(|s| s.p_clip.w).fold(f32::NEG_INFINITY, f32::max);
    let (origin, col, row) = figures_viewport::model_origin_pixel(scene);
    let (centre, radius) = scene.bounds;
    let closed = perspective_closed_form(&f);
    let diff = (m.clip_from_view - closed).to_cols_array().iter().map(|x| x.abs()).fold(0.0, f32::max);
    vec![
        Number::new(
            "model",
            format!(
                "{} ({} vertices, {} triangles)",
                scene.mesh.path.display(),
                scene.mesh.positions.len(),
                scene.mesh.triangles.len()
            ),
        ),
        Number::new(
            "model bounding sphere (model space)",
            format!("centre {}, radius {:.4}", v3(centre, 4), radius),
        ),
        Number::new("image", format!("{}×{} (aspect {:.4})", scene.width, scene.height, scene.aspect())),
        Number::new(
            "camera",
            format!(
                "eye {}, target {}, up {}",
                v3(scene.camera.eye, 2),
                v3(scene.camera.target, 2),
                v3(scene.camera.up, 0)
            ),
        ),
        Number::new(
            "frustum",
            format!(
                "fov_y {}°, near {}, far {}; near plane l={:.4} r={:.4} b={:.4} t={:.4}",
                scene.camera.fov_y, f.near, f.far, f.l, f.r, f.b, f.t
            ),
        ),
        Number::new("mesh NDC x range", format!("[{:.4}, {:.4}]", nlo.x, nhi.x)),
        Number::new("mesh NDC y range", format!("[{:.4}, {:.4}]", nlo.y, nhi.y)),
        Number::new("mesh NDC z range", format!("[{:.4}, {:.4}]", nlo.z, nhi.z)),
        Number::new(
            "mesh w = −z_view range (depth in front of the camera)",
            format!("[{depth_lo:.4}, {depth_hi:.4}]"),
        ),
        Number::new("model origin → screen (x, y up)", format!("({}, {})", px(origin.x), px(origin.y))),
        Number::new("model origin → image (column, row)", format!("({col}, {row})")),
        Number::new("max |P − closed form|", format!("{diff:.2e}")),
    ]
}

fn blocks(scene: &Scene) -> Vec<TextBlock> {
    let m = &scene.matrices;
    let f = scene.frustum();
    let (centre, radius) = scene.bounds;
    let k = if radius > 0.0 { RADIUS / radius } else { 1.0 };
    let mvp = m.clip_from_model();
    // One vertex, the frustum figure's, followed through every space.
    let top = figures_frustum::top_vertex(scene);
    let mut out = vec![
        TextBlock {
            title: format!("M = world_from_model = R_y({YAW}°) · S({k:.4}) · T(−c), c = {}  (1.2)", v3(centre, 4)),
            body: format_matrix(&m.world_from_model),
        },
        TextBlock {
            title: format!(
                "V = view_from_world = look_at(eye {}, target {}, up +y)  (1.2)",
                v3(scene.camera.eye, 2),
                v3(scene.camera.target, 2)
            ),
            body: format_matrix(&m.view_from_world),
        },
        TextBlock {
            title: format!(
                "P = clip_from_view = M_ortho · M_persp→ortho  (fov {}°, aspect {:.3}, near {}, far {})  (1.5)",
                scene.camera.fov_y,
                scene.aspect(),
                f.near,
                f.far
            ),
            body: format!(
                "{}\n\nM_persp→ortho  (1.4)\n{}\n\nM_ortho  (1.3)\n{}",
                format_matrix(&m.clip_from_view),
                format_matrix(&persp_to_ortho(f.near, f.far)),
                format_matrix(&orthographic(&f))
            ),
        },
        TextBlock {
            title: format!("viewport = screen_from_ndc({}, {})  (1.6)", scene.width, scene.height),
            body: format_matrix(&scene.screen_from_ndc()),
        },
        TextBlock { title: "P · V · M = clip_from_model  (1.1)".into(), body: format_matrix(&mvp) },
    ];
    if let Some(s) = top {
        let h = scene.height;
        let body = [
            format!("p_model   {}", v3(s.p_model, 4)),
            format!("p_world   {}    = M · p", v3(s.p_world, 4)),
            format!("p_view    {}    = V · p_world", v3(s.p_view, 4)),
            format!("p_clip    {}    = P · p_view, w = −z_view", v4(s.p_clip, 4)),
            format!("p_ndc     {}    = p_clip / w  (1.7)", v3(s.p_ndc, 4)),
            format!(
                "p_screen  ({}, {}, {:.4})    = viewport · p_ndc  (1.6)",
                px(s.p_screen.x),
                px(s.p_screen.y),
                s.p_screen.z
            ),
            format!(
                "pixel     column {}, image row = {} − 1 − {} = {}",
                s.p_screen.x.floor(),
                h,
                s.p_screen.y.floor(),
                image_row(s.p_screen.y, h)
            ),
        ];
        out.push(TextBlock {
            title: "One vertex (the frustum figure's, nearest the picture's upper-right corner) through the chain  (1.1)"
                .into(),
            body: body.join("\n"),
        });
    }
    out
}

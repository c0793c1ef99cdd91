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
    check_size, Checkpoint, Explanation, Formula, Lesson, LessonRun, Number, RunContext, TextBlock,
};
use crate::t;
use crate::transform::{orthographic, persp_to_ortho, perspective_closed_form};
use crate::viewport::image_row;

pub use self::scene::render_normals;

/// The lesson.
pub struct Transforms;

/// The default image size.
pub const DEFAULT_SIZE: (u32, u32) = (512, 512);

/// The numbered formulas; their meanings are in the catalogue (`lesson1-formula-…-meaning`).
fn formulas() -> Vec<Formula> {
    let f = |tag, text, tex| Formula::in_catalogue("lesson1", tag, text, tex);
    vec![
        f(
            "1.1",
            "p_clip = P · V · M · p_model",
            r"p_{\mathrm{clip}} = P \cdot V \cdot M \cdot p_{\mathrm{model}}",
        ),
        f(
            "1.2",
            "M = R·S·T(−c);  V = R_view · T(−e), R_view's rows = right r, up u, −gaze −g",
            r"M = R\,S\,T(-c), \qquad V = \begin{pmatrix} r_x & r_y & r_z & 0 \\ u_x & u_y & u_z & 0 \\ -g_x & -g_y & -g_z & 0 \\ 0 & 0 & 0 & 1 \end{pmatrix} \begin{pmatrix} 1 & 0 & 0 & -e_x \\ 0 & 1 & 0 & -e_y \\ 0 & 0 & 1 & -e_z \\ 0 & 0 & 0 & 1 \end{pmatrix}",
        ),
        f(
            "1.3",
            "M_ortho = S(2/(r−l), 2/(t−b), −2/(f−n)) · T(−(r+l)/2, −(t+b)/2, (n+f)/2)",
            r"M_{\mathrm{ortho}} = \begin{pmatrix} \frac{2}{r-l} & 0 & 0 & 0 \\ 0 & \frac{2}{t-b} & 0 & 0 \\ 0 & 0 & \frac{-2}{f-n} & 0 \\ 0 & 0 & 0 & 1 \end{pmatrix} \begin{pmatrix} 1 & 0 & 0 & -\frac{r+l}{2} \\ 0 & 1 & 0 & -\frac{t+b}{2} \\ 0 & 0 & 1 & \frac{n+f}{2} \\ 0 & 0 & 0 & 1 \end{pmatrix}",
        ),
        f(
            "1.4",
            "M_persp→ortho = [[n,0,0,0], [0,n,0,0], [0,0,n+f,n·f], [0,0,−1,0]]",
            r"M_{\mathrm{persp}\to\mathrm{ortho}} = \begin{pmatrix} n & 0 & 0 & 0 \\ 0 & n & 0 & 0 \\ 0 & 0 & n+f & n f \\ 0 & 0 & -1 & 0 \end{pmatrix}",
        ),
        f(
            "1.5",
            "M_persp = M_ortho · M_persp→ortho = [[2n/(r−l),0,(r+l)/(r−l),0], [0,2n/(t−b),(t+b)/(t−b),0], [0,0,−(f+n)/(f−n),−2fn/(f−n)], [0,0,−1,0]]",
            r"M_{\mathrm{persp}} = M_{\mathrm{ortho}}\, M_{\mathrm{persp}\to\mathrm{ortho}} = \begin{pmatrix} \frac{2n}{r-l} & 0 & \frac{r+l}{r-l} & 0 \\ 0 & \frac{2n}{t-b} & \frac{t+b}{t-b} & 0 \\ 0 & 0 & -\frac{f+n}{f-n} & -\frac{2 f n}{f-n} \\ 0 & 0 & -1 & 0 \end{pmatrix}",
        ),
        f(
            "1.6",
            "M_vp = [[W/2,0,0,W/2], [0,H/2,0,H/2], [0,0,1,0], [0,0,0,1]];  image row = H − 1 − floor(y)",
            r"M_{\mathrm{vp}} = \begin{pmatrix} \frac{W}{2} & 0 & 0 & \frac{W}{2} \\ 0 & \frac{H}{2} & 0 & \frac{H}{2} \\ 0 & 0 & 1 & 0 \\ 0 & 0 & 0 & 1 \end{pmatrix}, \qquad \mathrm{row} = H - 1 - \lfloor y \rfloor",
        ),
        f(
            "1.7",
            "p_ndc = (x_c/w_c, y_c/w_c, z_c/w_c),  w_c = −z_view",
            r"p_{\mathrm{ndc}} = \left( \frac{x_c}{w_c}, \frac{y_c}{w_c}, \frac{z_c}{w_c} \right), \qquad w_c = -z_{\mathrm{view}}",
        ),
        f(
            "1.8",
            "t = n·tan(fov_y/2),  b = −t,  r = t·aspect,  l = −r   (aspect = W/H)",
            r"t = n \tan\frac{\mathrm{fov}_y}{2}, \quad b = -t, \quad r = t \cdot \mathrm{aspect}, \quad l = -r",
        ),
        f(
            "1.9",
            "lecture: n, f < 0 are coordinates; M_persp→ortho(lecture) = −M_persp→ortho (the same points after the divide), M_ortho(lecture) = diag(1, 1, −1, 1)·M_ortho; so P(lecture) = −diag(1, 1, −1, 1)·P: z_ndc(lecture) = −z_ndc, near → +1, and w(lecture) = z_view < 0",
            r"P_{\mathrm{lecture}} = -\begin{pmatrix} 1 & 0 & 0 & 0 \\ 0 & 1 & 0 & 0 \\ 0 & 0 & -1 & 0 \\ 0 & 0 & 0 & 1 \end{pmatrix} P, \qquad z_{\mathrm{ndc}}^{\mathrm{lecture}} = -z_{\mathrm{ndc}}",
        ),
        f(
            "1.10",
            "n_view = (M_view←model⁻¹)ᵀ · n_model",
            r"n_{\mathrm{view}} = \left(M^{-1}\right)^{\mathsf{T}} n_{\mathrm{model}}",
        ),
    ]
}

impl Lesson for Transforms {
    fn id(&self) -> &'static str {
        "lesson1"
    }
    fn name(&self) -> &'static str {
        "transforms"
    }
    fn title(&self) -> String {
        t!("lesson1-title")
    }
    fn inputs(&self) -> &'static [crate::lesson::Input] {
        &[crate::lesson::Input::Model]
    }
    fn in_one_line(&self) -> String {
        t!("lesson1-in-one-line")
    }
    fn explanation(&self) -> crate::lesson::Explanation {
        Explanation::in_catalogue("lesson1", formulas())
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
            t!("lesson1-number-model"),
            t!(
                "lesson1-mod-key-numbers-1",
                v1 = scene.mesh.path.display(),
                v2 = scene.mesh.positions.len(),
                v3 = scene.mesh.triangles.len()
            ),
        ),
        Number::new(
            t!("lesson1-mod-key-numbers-2"),
            t!("lesson1-mod-key-numbers-3", v1 = v3(centre, 4), radius = format!("{:.4}", radius)),
        ),
        Number::new(
            t!("lesson1-number-image"),
            t!(
                "lesson1-mod-key-numbers-4",
                width = scene.width,
                height = scene.height,
                v3 = format!("{:.4}", scene.aspect())
            ),
        ),
        Number::new(
            t!("lesson1-number-camera"),
            t!(
                "lesson1-mod-key-numbers-5",
                v1 = v3(scene.camera.eye, 2),
                v2 = v3(scene.camera.target, 2),
                v3 = v3(scene.camera.up, 0)
            ),
        ),
        Number::new(
            t!("lesson1-number-frustum"),
            t!(
                "lesson1-mod-key-numbers-6",
                fov_y = scene.camera.fov_y,
                near = f.near,
                far = f.far,
                l = format!("{:.4}", f.l),
                r = format!("{:.4}", f.r),
                b = format!("{:.4}", f.b),
                t = format!("{:.4}", f.t)
            ),
        ),
        Number::new(t!("lesson1-mod-key-numbers-7"), format!("[{:.4}, {:.4}]", nlo.x, nhi.x)),
        Number::new(t!("lesson1-mod-key-numbers-8"), format!("[{:.4}, {:.4}]", nlo.y, nhi.y)),
        Number::new(t!("lesson1-mod-key-numbers-9"), format!("[{:.4}, {:.4}]", nlo.z, nhi.z)),
        Number::new(t!("lesson1-mod-key-numbers-10"), format!("[{depth_lo:.4}, {depth_hi:.4}]")),
        Number::new(t!("lesson1-mod-key-numbers-12"), format!("({}, {})", px(origin.x), px(origin.y))),
        Number::new(t!("lesson1-mod-key-numbers-13"), format!("({col}, {row})")),
        Number::new(t!("lesson1-mod-key-numbers-15"), format!("{diff:.2e}")),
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
            title: t!("lesson1-mod-blocks-1", yaw = YAW, k = format!("{:.4}", k), v3 = v3(centre, 4)),
            body: format_matrix(&m.world_from_model),
        },
        TextBlock {
            title: t!("lesson1-mod-blocks-2", v1 = v3(scene.camera.eye, 2), v2 = v3(scene.camera.target, 2)),
            body: format_matrix(&m.view_from_world),
        },
        TextBlock {
            title: t!(
                "lesson1-mod-blocks-3",
                fov_y = scene.camera.fov_y,
                v2 = format!("{:.3}", scene.aspect()),
                near = f.near,
                far = f.far
            ),
            body: format!(
                "{}\n\nM_persp→ortho  (1.4)\n{}\n\nM_ortho  (1.3)\n{}",
                format_matrix(&m.clip_from_view),
                format_matrix(&persp_to_ortho(f.near, f.far)),
                format_matrix(&orthographic(&f))
            ),
        },
        TextBlock {
            title: t!("lesson1-mod-blocks-5", width = scene.width, height = scene.height),
            body: format_matrix(&scene.screen_from_ndc()),
        },
        TextBlock { title: t!("lesson1-mod-blocks-6"), body: format_matrix(&mvp) },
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
            t!(
                "lesson1-mod-blocks-13",
                v1 = s.p_screen.x.floor(),
                h = h,
                v3 = s.p_screen.y.floor(),
                v4 = image_row(s.p_screen.y, h)
            ),
        ];
        out.push(TextBlock { title: t!("lesson1-mod-blocks-14"), body: body.join("\n") });
    }
    out
}

//! Lesson 3: naive versus perspective-correct interpolation.
//!
//! A checkerboard quad of two triangles, seen at a grazing angle, is textured with uv
//! interpolated by the screen weights (3.1) and by the corrected weights (3.2); both are
//! measured against the exact uv and depth of the point where each pixel centre's ray meets
//! the plane. The files: `scene` (the quad, the camera, the render, the ray–plane values),
//! `measure` (errors over the covered pixels), `model` (the forum's shading question on a
//! model), `chart` (line charts), `figures` and `checks`.

pub mod chart;
pub mod checks;
pub mod figures;
pub mod lines;
pub mod measure;
pub mod model;
pub mod practice;
pub mod scene;

use crate::figure::format_number;
use crate::lesson::{Checkpoint, Explanation, Formula, Lesson, LessonRun, Number, RunContext};
use crate::t;
use crate::varyings::Interpolation;
use figures::PlaneRun;
use measure::measure;
use scene::{ground_quad, render, PlaneScene, DEFAULT_SIZE};

/// The lesson.
pub struct InterpolationLesson;

/// The numbered formulas; their meanings are in the catalogue (`lesson3-formula-3_2-meaning`).
fn formulas() -> Vec<Formula> {
    let f = |tag, text, tex| Formula::in_catalogue("lesson3", tag, text, tex);
    vec![
        f("3.1", "f = α·f0 + β·f1 + γ·f2", r"f = \alpha f_0 + \beta f_1 + \gamma f_2"),
        f(
            "3.2",
            "f = (α·f0/w0 + β·f1/w1 + γ·f2/w2) / (α/w0 + β/w1 + γ/w2)",
            r"f = \frac{\alpha f_0 / w_0 + \beta f_1 / w_1 + \gamma f_2 / w_2}{\alpha / w_0 + \beta / w_1 + \gamma / w_2}",
        ),
        f("3.3", "Z = 1 / (α/w0 + β/w1 + γ/w2)", r"Z = \frac{1}{\alpha / w_0 + \beta / w_1 + \gamma / w_2}"),
        f("3.4", "z_ndc = α·z0 + β·z1 + γ·z2", r"z_{\text{ndc}} = \alpha z_0 + \beta z_1 + \gamma z_2"),
        f(
            "3.5",
            "1/w = α/w0 + β/w1 + γ/w2,   f/w = α·f0/w0 + β·f1/w1 + γ·f2/w2",
            r"\frac{1}{w} = \frac{\alpha}{w_0} + \frac{\beta}{w_1} + \frac{\gamma}{w_2}, \quad \frac{f}{w} = \alpha \frac{f_0}{w_0} + \beta \frac{f_1}{w_1} + \gamma \frac{f_2}{w_2}",
        ),
        f(
            "3.6",
            "A·x + B·y + C·w = D on the triangle's plane  ⇒  1/w = (A·x_ndc + B·y_ndc + C) / D",
            r"A x + B y + C w = D \;\Rightarrow\; \frac{1}{w} = \frac{A\, x_{\text{ndc}} + B\, y_{\text{ndc}} + C}{D}",
        ),
    ]
}

impl Lesson for InterpolationLesson {
    fn id(&self) -> &'static str {
        "lesson3"
    }
    fn name(&self) -> &'static str {
        "interpolation"
    }
    fn title(&self) -> String {
        t!("lesson3-title")
    }
    fn inputs(&self) -> &'static [crate::lesson::Input] {
        &[crate::lesson::Input::Model, crate::lesson::Input::Texture]
    }
    fn in_one_line(&self) -> String {
        t!("lesson3-in-one-line")
    }
    fn explanation(&self) -> crate::lesson::Explanation {
        Explanation::in_catalogue("lesson3", formulas())
    }

    fn run(&self, ctx: &RunContext) -> anyhow::Result<LessonRun> {
        let (width, height) = ctx.size_or(DEFAULT_SIZE);
        let texture = ctx.load_texture("checker.png")?;
        let texels = (texture.width, texture.height);
        let scene = PlaneScene::grazing(ground_quad(), width, height);
        let naive = render(&scene, Some(&texture), Interpolation::Naive);
        let correct = render(&scene, Some(&texture), Interpolation::PerspectiveCorrect);
        let errors = measure(&scene, &correct, texels);
        // The same plane cut into 512 small triangles (assets/plane.obj), drawn naively.
        let plane_obj = crate::assets::mesh_in(&ctx.assets, "plane.obj")?;
        let tess_scene = PlaneScene::grazing(plane_obj, width, height);
        let tess = render(&tess_scene, Some(&texture), Interpolation::Naive);
        let tess_errors = measure(&tess_scene, &tess, texels);
        let model = ctx.load_model("torus.obj")?;
        let model_render = model::render_model(&model, width, height);
        let model_name =
            model.path.file_name().map_or(t!("lesson3-run-run-1"), |n| n.to_string_lossy().into_owned());

        let plane = PlaneRun {
            scene: &scene,
            naive: &naive,
            correct: &correct,
            errors: &errors,
            tessellated: (&tess, &tess_errors),
            texels,
            row: measure::chart_line(&correct, true),
            column: measure::chart_line(&correct, false),
        };
        // A lamp just above the quad, for figure 7.
        let lamp =
            model::lamp(scene.matrices.view_from_world.transform_point3(glam::Vec3::new(0.4, 0.8, 0.6)), 1.3);
        let quad_shading = model::shade_both_ways(&scene.mesh, &scene.matrices, &lamp, width, height);
        let mut run = LessonRun::default();
        run.figures = vec![
            figures::checkers(&plane),
            figures::error_map(&plane),
            lines::scanlines(&plane),
            lines::why(&plane),
            figures::depth(&plane),
            figures::model(&model_render, &model_name),
            figures::quad_shading(&quad_shading, &scene),
        ];
        let f = |v: f64| format_number(v as f32);
        run.numbers = vec![
            Number::new(t!("lesson3-run-run-2"), format!("{width}×{height}")),
            Number::new(t!("lesson3-run-run-3"), errors.covered),
            Number::new("texture", t!("lesson3-run-run-4", v1 = texels.0, v2 = texels.1)),
            Number::new(
                t!("lesson3-run-run-5"),
                t!("lesson3-run-run-6", v1 = f(errors.naive_max), v2 = f(errors.naive_max_texels)),
            ),
            Number::new(
                t!("lesson3-run-run-7"),
                t!("lesson3-run-run-8", v1 = f(errors.naive_mean), v2 = f(errors.naive_mean_texels)),
            ),
            Number::new(t!("lesson3-run-run-9"), t!("lesson3-run-run-10", v1 = f(errors.correct_max))),
            Number::new(t!("lesson3-run-run-11"), f(errors.depth_max_rel)),
            Number::new(t!("lesson3-run-run-12"), f(errors.naive_depth_max_rel)),
            Number::new(t!("lesson3-run-run-13"), f(errors.z_ndc_max)),
            Number::new(t!("lesson3-run-run-14"), f(errors.weight_sum_max)),
            Number::new(t!("lesson3-run-run-15"), t!("lesson3-run-run-16", v1 = f(tess_errors.naive_max))),
            Number::new("model", t!("lesson3-run-run-17", name = model_name, v2 = model.triangles.len())),
        ];
        if ctx.scene.is_some() {
            run.numbers.push(Number::new("note", t!("lesson3-run-run-18")));
        }
        Ok(run)
    }

    fn checkpoints(&self) -> Vec<Checkpoint> {
        checks::checkpoints()
    }

    fn exercise(&self) -> crate::practice::Exercise {
        practice::exercise()
    }
}

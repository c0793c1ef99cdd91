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
use crate::mesh::Mesh;
use crate::varyings::Interpolation;
use figures::PlaneRun;
use measure::measure;
use scene::{ground_quad, render, PlaneScene, DEFAULT_SIZE};

/// The lesson.
pub struct InterpolationLesson;

const FORMULAS: &[Formula] = &[
    Formula {
        tag: "3.1",
        text: "f = α·f0 + β·f1 + γ·f2",
        tex: r"f = \alpha f_0 + \beta f_1 + \gamma f_2",
        meaning: "Naive (screen-space) interpolation: the screen-space barycentrics applied to the vertex values. Right only when the three w are equal.",
    },
    Formula {
        tag: "3.2",
        text: "f = (α·f0/w0 + β·f1/w1 + γ·f2/w2) / (α/w0 + β/w1 + γ/w2)",
        tex: r"f = \frac{\alpha f_0 / w_0 + \beta f_1 / w_1 + \gamma f_2 / w_2}{\alpha / w_0 + \beta / w_1 + \gamma / w_2}",
        meaning: "Perspective-correct interpolation: interpolate f/w and 1/w with the screen weights, then divide. wi is vertex i's clip-space w, its view-space depth −z_view: how far in front of the camera it lies along the view axis (not its distance from the eye).",
    },
    Formula {
        tag: "3.3",
        text: "Z = 1 / (α/w0 + β/w1 + γ/w2)",
        tex: r"Z = \frac{1}{\alpha / w_0 + \beta / w_1 + \gamma / w_2}",
        meaning: "The view depth at the pixel. It is 1 over the denominator of (3.2), so the corrected weights are Z·(α/w0, β/w1, γ/w2) and sum to one.",
    },
    Formula {
        tag: "3.4",
        text: "z_ndc = α·z0 + β·z1 + γ·z2",
        tex: r"z_{\text{ndc}} = \alpha z_0 + \beta z_1 + \gamma z_2",
        meaning: "zi is vertex i's NDC z. NDC z is A + B/w: already divided by w, and affine on screen like 1/w, so the plain screen weights interpolate it exactly; the depth test uses it.",
    },
    Formula {
        tag: "3.5",
        text: "1/w = α/w0 + β/w1 + γ/w2,   f/w = α·f0/w0 + β·f1/w1 + γ·f2/w2",
        tex: r"\frac{1}{w} = \frac{\alpha}{w_0} + \frac{\beta}{w_1} + \frac{\gamma}{w_2}, \quad \frac{f}{w} = \alpha \frac{f_0}{w_0} + \beta \frac{f_1}{w_1} + \gamma \frac{f_2}{w_2}",
        meaning: "Why (3.2) works: on a triangle seen in perspective, 1/w and f/w (for any f affine on the triangle) are affine in screen x and y, while f and w themselves are not.",
    },
];

const EXPLANATION: Explanation = Explanation {
    summary: "The rasterizer finds screen-space barycentrics (α, β, γ) at each pixel centre (lesson 2). They are the right weights for the triangle on the screen, but not for the triangle in 3D: the perspective divide squashes the far part of a triangle, so equal steps on screen are unequal steps on the surface. Blending vertex attributes with the screen weights (3.1) bends textures at every triangle edge. The fix divides by w: 1/w and f/w are affine on screen (3.5), so interpolate those and divide (3.2); the same denominator gives the view depth Z (3.3). NDC z is the exception: it was divided by w already and is affine on screen, so the depth test uses the plain screen weights (3.4). The lesson textures a checkerboard at a grazing angle both ways, measures both against the exact answer from a ray–plane intersection, and answers the course forum's question whether the view-space shading position needs the correction too.",
    steps: &[
        "Rasterize as in lesson 2: at each covered pixel centre, the screen-space (α, β, γ) from the edge functions.",
        "Keep 1/w of each vertex from the perspective divide (1.7). Do not throw w away after dividing: GAMES101's Triangle::toVector4() returns w = 1, which silently turns (3.2) into (3.1).",
        "Depth-test with z_ndc interpolated by the screen weights (3.4).",
        "Form (α/w0, β/w1, γ/w2); their sum is 1/Z (3.3).",
        "The corrected weights are Z·(α/w0, β/w1, γ/w2) (3.2); they sum to one. Interpolate uv, normal, colour and the view-space position with them.",
        "Check against the truth: cast the pixel centre's ray back through the inverse projection and view, intersect it with the plane, and compare uv and depth with the hit point.",
    ],
    formulas: FORMULAS,
    look_for: &[
        "Figure 1: the naive checker lines kink at the diagonal, where the two triangles meet, and the squares do not shrink with distance; the corrected lines run straight across the whole quad.",
        "Figure 2: the naive error is zero at the four corners and largest along the diagonal, the edge from the nearest to the farthest corner.",
        "Figure 3: along a row and a column, naive u is straight in each triangle and kinks at the diagonal; corrected u lies on the exact ray–plane dots, and bends with them along the column.",
        "Figure 4: along the column, Z and u bend while 1/Z and u/Z are straight: that is why the correction divides by w.",
        "Figure 5: Z grows smoothly with distance and matches the ray–plane depth to float rounding; interpolating w itself naively is off by tens of per cent; z_ndc needs no correction and crowds toward +1.",
        "Figure 6: on a finely tessellated model the two shadings differ by about one level of 255 at most, yet the naive shading point is off its pixel's ray.",
        "Figure 7: on two big triangles the naive shading point is far off, and the pool of light on the quad lands in the wrong place.",
    ],
};

impl Lesson for InterpolationLesson {
    fn id(&self) -> &'static str {
        "lesson3"
    }
    fn name(&self) -> &'static str {
        "interpolation"
    }
    fn title(&self) -> &'static str {
        "Naive versus perspective-correct interpolation"
    }
    fn inputs(&self) -> &'static [crate::lesson::Input] {
        &[crate::lesson::Input::Model, crate::lesson::Input::Texture]
    }
    fn in_one_line(&self) -> String {
        "Screen-space barycentrics are the wrong weights for a triangle seen in perspective; dividing by w makes them right.".into()
    }
    fn explanation(&self) -> Explanation {
        EXPLANATION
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
        let plane_obj = Mesh::load(&ctx.assets.join("plane.obj"))?;
        let tess_scene = PlaneScene::grazing(plane_obj, width, height);
        let tess = render(&tess_scene, Some(&texture), Interpolation::Naive);
        let tess_errors = measure(&tess_scene, &tess, texels);
        let model = ctx.load_model("torus.obj")?;
        let model_render = model::render_model(&model, width, height);
        let model_name =
            model.path.file_name().map_or("the model".into(), |n| n.to_string_lossy().into_owned());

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
            Number::new("image size", format!("{width}×{height}")),
            Number::new("covered pixels of the quad", errors.covered),
            Number::new("texture", format!("{}×{} texels", texels.0, texels.1)),
            Number::new(
                "naive uv error, max (3.1)",
                format!("{} uv = {} texels", f(errors.naive_max), f(errors.naive_max_texels)),
            ),
            Number::new(
                "naive uv error, mean (3.1)",
                format!("{} uv = {} texels", f(errors.naive_mean), f(errors.naive_mean_texels)),
            ),
            Number::new(
                "corrected uv error vs ray–plane, max (3.2)",
                format!("{} uv", f(errors.correct_max)),
            ),
            Number::new("view depth Z vs ray–plane, max relative (3.3)", f(errors.depth_max_rel)),
            Number::new("naive α·w0+β·w1+γ·w2 as depth, max relative", f(errors.naive_depth_max_rel)),
            Number::new("z_ndc vs ray–plane, max (3.4)", f(errors.z_ndc_max)),
            Number::new("corrected weights: max |sum − 1|", f(errors.weight_sum_max)),
            Number::new(
                "naive uv error with plane.obj's 512 triangles, max",
                format!("{} uv", f(tess_errors.naive_max)),
            ),
            Number::new("model", format!("{} ({} triangles)", model_name, model.triangles.len())),
        ];
        if ctx.scene.is_some() {
            run.numbers.push(Number::new(
                "note",
                "--scene is lesson 2's input; lesson 3 renders its own plane and ignores it",
            ));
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

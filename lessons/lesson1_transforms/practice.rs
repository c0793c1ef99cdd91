//! Learner mode for lesson 1: the viewport and projection matrices the learner writes
//! (`learner/lesson1.rs`), the checks with the mistakes they recognise (`mistakes.rs`), and the
//! stage's picture: the model through the learner's chain.

use super::mistakes::{perspective_hint, viewport_hint, UPSIDE_DOWN};
use super::scene::{frustum_corners, render_normals_with, Projection, Scene};
use crate::lesson::{Outcome, RunContext};
use crate::pipeline::Matrices;
use crate::practice::{mat4_rows, v3, Exercise, PracticeCheck, Task};
use crate::stages::Stages;
use crate::t;
use crate::transform::Frustum;
use crate::viewport::image_row;
use glam::{Mat4, Vec3, Vec4};

const TASKS: &[Task] = &[
    Task { function: "viewport", what: "lesson1-practice-task-viewport" },
    Task { function: "perspective", what: "lesson1-practice-task-perspective" },
];

/// The lesson's exercise.
pub fn exercise() -> Exercise {
    Exercise {
        file: "learner/lesson1.rs",
        tasks: TASKS,
        start: "lesson1-practice-start",
        checks,
        picture,
        picture_caption: "lesson1-practice-picture-caption",
    }
}

/// The exercise checks, in teaching order.
pub fn checks() -> Vec<PracticeCheck> {
    vec![
        PracticeCheck {
            name: "viewport_maps_ndc_corners_to_the_screen_corners",
            about: "lesson1-practice-viewport_maps_ndc_corners_to_the_screen_corners-about",
            check: viewport_maps_ndc_corners_to_the_screen_corners,
        },
        PracticeCheck {
            name: "perspective_maps_the_frustum_corners_onto_the_cube",
            about: "lesson1-practice-perspective_maps_the_frustum_corners_onto_the_cube-about",
            check: perspective_maps_the_frustum_corners_onto_the_cube,
        },
        PracticeCheck {
            name: "clip_w_is_the_depth_in_front_of_the_camera",
            about: "lesson1-practice-clip_w_is_the_depth_in_front_of_the_camera-about",
            check: clip_w_is_the_depth_in_front_of_the_camera,
        },
        PracticeCheck {
            name: "nearer_points_get_smaller_depth",
            about: "lesson1-practice-nearer_points_get_smaller_depth-about",
            check: nearer_points_get_smaller_depth,
        },
        PracticeCheck {
            name: "upright_triangle_is_upright_in_the_image",
            about: "lesson1-practice-upright_triangle_is_upright_in_the_image-about",
            check: upright_triangle_is_upright_in_the_image,
        },
    ]
}

fn viewport_case(w: u32, h: u32, stages: &dyn Stages) -> Outcome {
    let m = stages.viewport(w, h);
    let (wf, hf) = (w as f32, h as f32);
    let points = [Vec3::new(-1.0, -1.0, 0.25), Vec3::new(1.0, 1.0, -0.5), Vec3::new(0.0, 0.0, 0.0)];
    let expected = [Vec3::new(0.0, 0.0, 0.25), Vec3::new(wf, hf, -0.5), Vec3::new(wf / 2.0, hf / 2.0, 0.0)];
    let got: Vec<Vec3> = points.iter().map(|&p| m.transform_point3(p)).collect();
    let passed = got.iter().zip(expected).all(|(g, e)| g.is_finite() && (*g - e).abs().max_element() <= 1e-3)
        && m.row(3).abs_diff_eq(Vec4::W, 1e-6);
    let show = |v: &[Vec3]| v.iter().map(|p| v3(*p)).collect::<Vec<_>>().join(", ");
    let hint = if passed {
        String::new()
    } else {
        let hint = viewport_hint(&m, w, h);
        if hint.is_empty() {
            t!("lesson1-practice-viewport-case-1")
        } else {
            hint
        }
    };
    Outcome::check(
        passed,
        t!("lesson1-practice-viewport-case-2", w = w, h = h, v3 = show(&points)),
        format!("{} (± 0.001)", show(&expected)),
        t!("lesson1-practice-viewport-case-3", v1 = show(&got), v2 = mat4_rows(&m)),
        hint,
    )
}

fn viewport_maps_ndc_corners_to_the_screen_corners(stages: &dyn Stages) -> Outcome {
    Outcome::all([(640, 480), (90, 300)].map(|(w, h)| viewport_case(w, h, stages)))
}

/// The cameras the projection checks use: (fov, aspect, near, far). Not only the course's 45°,
/// 0.1 and 50 and its square image, so that no constant passes by luck.
const CAMERAS: [(f32, f32, f32, f32); 3] =
    [(45.0, 4.0 / 3.0, 0.1, 50.0), (60.0, 16.0 / 9.0, 0.5, 20.0), (90.0, 0.75, 2.0, 7.0)];

fn camera_text((fov, aspect, near, far): (f32, f32, f32, f32)) -> String {
    let aspect = match aspect {
        a if a == 4.0 / 3.0 => "4/3".to_string(),
        a if a == 16.0 / 9.0 => "16/9".to_string(),
        a if a == 0.75 => "3/4".to_string(),
        a => format!("{a}"),
    };
    format!("perspective({fov}, {aspect}, {near}, {far})")
}

/// The hint for a failing projection check: the mistake the matrix shows.
fn projection_hint(m: &Mat4, (fov, aspect, near, far): (f32, f32, f32, f32)) -> String {
    let hint = perspective_hint(m, fov, aspect, near, far);
    if hint.is_empty() {
        t!("lesson1-practice-projection-hint-1")
    } else {
        hint
    }
}

fn corners_case(camera: (f32, f32, f32, f32), stages: &dyn Stages) -> Outcome {
    let (fov, aspect, near, far) = camera;
    let m = stages.perspective(fov, aspect, near, far);
    let f = Frustum::from_fov(fov, aspect, near, far);
    let mut worst = (0.0f32, Vec3::ZERO, Vec3::ZERO, Vec3::ZERO);
    // The scene's corner order: (l, b), (r, b), (r, t), (l, t) on the near plane, then the far.
    let cube = [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)];
    for (k, p) in frustum_corners(&f, Projection::Perspective).into_iter().enumerate() {
        let expected = Vec3::new(cube[k % 4].0, cube[k % 4].1, if k < 4 { -1.0 } else { 1.0 });
        let c = m * p.extend(1.0);
        let got = c.truncate() / c.w;
        let err = if got.is_finite() { (got - expected).abs().max_element() } else { f32::INFINITY };
        if err >= worst.0 {
            worst = (err, p, expected, got);
        }
    }
    let (err, p, expected, got) = worst;
    let passed = err <= 2e-3;
    Outcome::check(
        passed,
        t!("lesson1-practice-corners-case-1", v1 = camera_text(camera), v2 = v3(p)),
        t!("lesson1-practice-corners-case-2", v1 = v3(expected)),
        t!("lesson1-practice-corners-case-3", v1 = v3(got), v2 = mat4_rows(&m)),
        if passed { String::new() } else { projection_hint(&m, camera) },
    )
}

fn perspective_maps_the_frustum_corners_onto_the_cube(stages: &dyn Stages) -> Outcome {
    Outcome::all(CAMERAS.map(|camera| corners_case(camera, stages)))
}

fn clip_w_is_the_depth_in_front_of_the_camera(stages: &dyn Stages) -> Outcome {
    let cases = [(CAMERAS[0], Vec3::new(0.3, -0.2, -7.0)), (CAMERAS[1], Vec3::new(-1.0, 2.0, -3.5))];
    Outcome::all(cases.map(|(camera, p)| {
        let (fov, aspect, near, far) = camera;
        let m = stages.perspective(fov, aspect, near, far);
        let w = (m * p.extend(1.0)).w;
        let passed = (w + p.z).abs() <= 1e-4;
        Outcome::check(
            passed,
            format!("{} · {}", camera_text(camera), v3(p)),
            format!("w = {} (± 1e-4)", -p.z),
            format!("w = {w:.6}"),
            if passed { String::new() } else { projection_hint(&m, camera) },
        )
    }))
}

fn nearer_points_get_smaller_depth(stages: &dyn Stages) -> Outcome {
    let camera = CAMERAS[1];
    let (fov, aspect, near, far) = camera;
    let m = stages.perspective(fov, aspect, near, far);
    let z = |d: f32| {
        let c = m * Vec4::new(0.0, 0.0, -d, 1.0);
        c.z / c.w
    };
    let depths = [near, 2.0, 5.0, far];
    let got: Vec<f32> = depths.iter().map(|&d| z(d)).collect();
    let increasing = got.windows(2).all(|p| p[0] < p[1]);
    let ends = (got[0] + 1.0).abs() <= 1e-4 && (got[3] - 1.0).abs() <= 1e-4;
    let passed = increasing && ends;
    let list = |v: &[f32]| v.iter().map(|x| format!("{x:.5}")).collect::<Vec<_>>().join(", ");
    Outcome::check(
        passed,
        t!("lesson1-practice-nearer-points-get-smaller-depth-1", v1 = camera_text(camera)),
        t!("lesson1-practice-nearer-points-get-smaller-depth-2"),
        list(&got),
        if passed { String::new() } else { projection_hint(&m, camera) },
    )
}

fn upright_triangle_is_upright_in_the_image(stages: &dyn Stages) -> Outcome {
    let (w, h) = (64u32, 48u32);
    let camera = (45.0, w as f32 / h as f32, 0.5, 10.0);
    let clip_from_view = stages.perspective(camera.0, camera.1, camera.2, camera.3);
    let screen_from_ndc = stages.viewport(w, h);
    let row = |p: Vec3| {
        let c = clip_from_view * p.extend(1.0);
        let s = screen_from_ndc.transform_point3(c.truncate() / c.w);
        (s, image_row(s.y, h))
    };
    let (apex, apex_row) = row(Vec3::new(0.0, 0.6, -3.0));
    let (base, base_row) = row(Vec3::new(-0.6, -0.6, -3.0));
    let passed =
        apex.is_finite() && base.is_finite() && apex_row < base_row && (0..h as i64).contains(&apex_row);
    // Which of the two matrices is wrong for this image, and how.
    let hint = || {
        let viewport = viewport_hint(&screen_from_ndc, w, h);
        if !viewport.is_empty() {
            return viewport;
        }
        let projection = perspective_hint(&clip_from_view, camera.0, camera.1, camera.2, camera.3);
        if !projection.is_empty() {
            return projection;
        }
        if apex_row > base_row {
            t!(UPSIDE_DOWN)
        } else {
            t!("lesson1-practice-upright-triangle-is-upright-in-the-image-1").to_string()
        }
    };
    Outcome::check(
        passed,
        t!("lesson1-practice-upright-triangle-is-upright-in-the-image-2", w = w, h = h),
        t!("lesson1-practice-upright-triangle-is-upright-in-the-image-3"),
        t!(
            "lesson1-practice-upright-triangle-is-upright-in-the-image-4",
            v1 = v3(apex),
            apex_row = apex_row,
            v3 = v3(base),
            base_row = base_row
        ),
        if passed { String::new() } else { hint() },
    )
}

/// The lesson's model through the pipeline with `stages`: the lesson's camera projected by
/// their perspective (1.5), drawn by the shared rasterizer with their viewport (1.6) — near-plane
/// clipping, the divide and the depth test as in any frame — and shaded by the view-space normal.
pub fn picture(stages: &dyn Stages, ctx: &RunContext) -> anyhow::Result<image::RgbImage> {
    let mesh = ctx.load_model("torus.obj")?;
    let (width, height) = ctx.size_or((480, 360));
    let scene = Scene::new(mesh, (width, height));
    let m = Matrices {
        clip_from_view: scene.camera.clip_from_view_with(stages, scene.aspect()),
        ..scene.matrices
    };
    Ok(render_normals_with(stages, &scene.mesh, &m, width, height).to_image())
}

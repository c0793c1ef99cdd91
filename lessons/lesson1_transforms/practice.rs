//! Learner mode for lesson 1: the viewport and projection matrices the learner writes
//! (`learner/lesson1.rs`), their reference versions, the checks with the mistakes they
//! recognise, and the stage's picture: the model through the learner's chain.

use glam::{Mat4, Vec3, Vec4};

use super::scene::{frustum_corners, Projection, Scene, BACKGROUND, FAR, FOV_Y, NEAR};
use crate::framebuffer::Framebuffer;
use crate::lesson::{Outcome, RunContext};
use crate::practice::{mat4_rows, v3, Exercise, PracticeCheck, Task};
use crate::raster::ScreenTriangle;
use crate::stages::Stages;
use crate::transform::Frustum;
use crate::viewport::image_row;

/// (1.6) The reference viewport: the seed's matrix.
pub fn viewport(width: u32, height: u32) -> Mat4 {
    crate::viewport::viewport(width, height)
}

/// (1.5) The reference projection: `ortho · persp→ortho` of the symmetric frustum.
pub fn perspective(fov_y_degrees: f32, aspect: f32, near: f32, far: f32) -> Mat4 {
    crate::transform::perspective(&Frustum::from_fov(fov_y_degrees, aspect, near, far))
}

const TASKS: &[Task] = &[
    Task {
        function: "viewport",
        what: "(1.6) the viewport matrix: NDC x, y ∈ [−1, 1] onto [0, W] × [0, H] with y up; z kept",
    },
    Task {
        function: "perspective",
        what: "(1.3)–(1.5) the perspective projection of a vertical field of view in degrees, aspect W/H and the near and far distances (positive): near plane → NDC z = −1, far → +1, w = −z",
    },
];

/// The lesson's exercise.
pub fn exercise() -> Exercise {
    Exercise {
        file: "learner/lesson1.rs",
        tasks: TASKS,
        start: "viewport: x_s = (x + 1)·W/2 and y_s = (y + 1)·H/2, z unchanged — a scale by (W/2, H/2, 1) and a \
                translation by (W/2, H/2, 0); glam's Mat4::from_cols_array_2d takes columns, so the translation \
                is the last array. perspective: t = near·tan(fov/2) (fov in radians: to_radians()), r = t·aspect; \
                build the squish persp→ortho (bottom row (0, 0, −1, 0), so w = −z) and the orthographic box \
                [−r, r] × [−t, t] × [−far, −near] → [−1, 1]³, and return ortho · squish.",
        checks,
        picture,
        picture_caption: "The lesson's model through your perspective and viewport matrices, shaded by its normal.",
    }
}

/// The exercise checks, in teaching order.
pub fn checks() -> Vec<PracticeCheck> {
    vec![
        PracticeCheck {
            name: "viewport_maps_ndc_corners_to_the_screen_corners",
            about: "(1.6) on 640×480, NDC (−1, −1) → (0, 0), (1, 1) → (640, 480), (0, 0) → (320, 240), z kept",
            check: viewport_maps_ndc_corners_to_the_screen_corners,
        },
        PracticeCheck {
            name: "perspective_maps_the_frustum_corners_onto_the_cube",
            about: "(1.5) fov 45°, aspect 4/3, near 0.1, far 50: the 8 frustum corners land on (±1, ±1, ±1), near at z = −1",
            check: perspective_maps_the_frustum_corners_onto_the_cube,
        },
        PracticeCheck {
            name: "clip_w_is_the_distance_in_front_of_the_camera",
            about: "(1.4) w = −z_view: the point (0.3, −0.2, −7) gets w = 7",
            check: clip_w_is_the_distance_in_front_of_the_camera,
        },
        PracticeCheck {
            name: "nearer_points_get_smaller_depth",
            about: "(1.5) NDC z grows with distance, so the depth test (smaller wins) keeps the nearer surface",
            check: nearer_points_get_smaller_depth,
        },
        PracticeCheck {
            name: "upright_triangle_is_upright_in_the_image",
            about: "(1.6) a triangle with its apex up, through your matrices, has its apex in a higher image row (smaller row number)",
            check: upright_triangle_is_upright_in_the_image,
        },
    ]
}

const UPSIDE_DOWN: &str = "upside-down image: NDC y = +1 must go to screen y = H (screen y is up here); the one flip \
     to image rows, row = H − 1 − y, happens when the PNG is written (viewport.rs image_row), so the viewport \
     itself has +H/2, not −H/2";

/// What is wrong with a viewport matrix, judged by where it sends the NDC corners.
fn viewport_hint(m: &Mat4, w: f32, h: f32) -> String {
    let lo = m.transform_point3(Vec3::new(-1.0, -1.0, 0.25));
    let hi = m.transform_point3(Vec3::new(1.0, 1.0, -0.5));
    let near = |a: f32, b: f32| (a - b).abs() <= 1e-3 * w.max(h);
    if !m.row(3).abs_diff_eq(Vec4::W, 1e-6) {
        return "the bottom row of the viewport matrix must be (0, 0, 0, 1); the translation (W/2, H/2, 0) goes in \
                the last column — glam's from_cols_array_2d takes columns, so a matrix typed row by row comes out \
                transposed"
            .into();
    }
    if near(lo.x, 0.0) && near(lo.y, h) && near(hi.y, 0.0) {
        return UPSIDE_DOWN.into();
    }
    if near(lo.x, -w / 2.0) && near(lo.y, -h / 2.0) {
        return "the translation (W/2, H/2) is missing: NDC (0, 0) must land on the image centre, not the \
                corner, or three quarters of the picture falls off the image"
            .into();
    }
    if near(lo.x, 0.0) && near(hi.x, h) && near(hi.y, w) {
        return "W and H are swapped: x spans the width W, y the height H".into();
    }
    if near(hi.x, w - 1.0) || near(hi.y, h - 1.0) {
        return "scaled by (W − 1)/2: NDC ±1 are the outer edges of the image, x = 0 and x = W, not the centres of \
                the end pixels (the centres are at i + ½)"
            .into();
    }
    if (lo.z - 0.25).abs() > 1e-5 || (hi.z + 0.5).abs() > 1e-5 {
        return "z must pass through unchanged: the depth test compares NDC z (−1 near, +1 far); this tutor's \
                viewport does not remap it (the course's framework maps it to [0.1, 50], which the test does not need)"
            .into();
    }
    "the viewport is x_s = (x + 1)·W/2, y_s = (y + 1)·H/2, z_s = z (1.6)".into()
}

fn viewport_maps_ndc_corners_to_the_screen_corners(stages: &dyn Stages) -> Outcome {
    let (w, h) = (640u32, 480u32);
    let m = stages.viewport(w, h);
    let points = [Vec3::new(-1.0, -1.0, 0.25), Vec3::new(1.0, 1.0, -0.5), Vec3::new(0.0, 0.0, 0.0)];
    let expected = [Vec3::new(0.0, 0.0, 0.25), Vec3::new(640.0, 480.0, -0.5), Vec3::new(320.0, 240.0, 0.0)];
    let got: Vec<Vec3> = points.iter().map(|&p| m.transform_point3(p)).collect();
    let passed = got.iter().zip(expected).all(|(g, e)| g.is_finite() && (*g - e).abs().max_element() <= 1e-3)
        && m.row(3).abs_diff_eq(Vec4::W, 1e-6);
    let show = |v: &[Vec3]| v.iter().map(|p| v3(*p)).collect::<Vec<_>>().join(", ");
    Outcome::check(
        passed,
        format!("viewport(640, 480) applied to NDC {}", show(&points)),
        format!("{} (± 0.001)", show(&expected)),
        format!("{}; matrix rows {}", show(&got), mat4_rows(&m)),
        if passed { String::new() } else { viewport_hint(&m, w as f32, h as f32) },
    )
}

/// What is wrong with a projection matrix, judged by where it sends a few view-space points.
fn perspective_hint(m: &Mat4, fov: f32, aspect: f32, near: f32, far: f32) -> String {
    let f = Frustum::from_fov(fov, aspect, near, far);
    let clip = |p: Vec3| *m * p.extend(1.0);
    let ndc = |p: Vec3| {
        let c = clip(p);
        c.truncate() / c.w
    };
    let (a, b) = (clip(Vec3::new(0.1, 0.1, -2.0)), clip(Vec3::new(0.1, 0.1, -9.0)));
    if (a.w - 1.0).abs() < 1e-4 && (b.w - 1.0).abs() < 1e-4 {
        return "w is 1 for every point, so the divide by w does nothing and there is no perspective: the bottom \
                row of the squish persp→ortho must be (0, 0, −1, 0), giving w = −z (forcing w to 1 is the course \
                framework's toVector4() trap)"
            .into();
    }
    if (a.w + 2.0).abs() < 1e-3 && (b.w + 9.0).abs() < 1e-3 {
        return "w = z_view, which is negative in front of the camera: the bottom row must be (0, 0, −1, 0) so that \
                w = −z is the (positive) distance; with negative w the divide turns the image by 180° (the \
                course's upside-down cow) and clipping (−w ≤ z ≤ w) throws everything away"
            .into();
    }
    let near_corner = ndc(Vec3::new(f.r, f.t, -near));
    let (z_near, z_far) = (ndc(Vec3::new(0.0, 0.0, -near)).z, ndc(Vec3::new(0.0, 0.0, -far)).z);
    if (z_near - 1.0).abs() < 1e-3 && (z_far + 1.0).abs() < 1e-3 {
        return "near lands on NDC z = +1 and far on −1: depth is reversed, so the depth test (smaller z wins) keeps \
                the far side of the model and hides the near side. The box's z runs from −near to −far (negative \
                numbers): z = −near must map to −1"
            .into();
    }
    if (near_corner.x + 1.0).abs() < 1e-3 && (near_corner.y + 1.0).abs() < 1e-3 {
        return "x and y come out negated: the image is turned by 180° — check the signs of the squish's bottom row \
                (0, 0, −1, 0) and of the near and far distances (positive numbers here)"
            .into();
    }
    if (near_corner.x - 1.0).abs() < 1e-3 && (near_corner.y + 1.0).abs() < 1e-3 {
        return UPSIDE_DOWN.replace("the viewport itself", "the projection, like the viewport,");
    }
    let half = (fov / 2.0).to_radians().tan();
    let ratios: [(f32, &str); 2] = [
        (
            half / (fov / 2.0).tan(),
            "the field of view went into tan in degrees: convert it with to_radians() first",
        ),
        (
            half / fov.to_radians().tan(),
            "tan(fov) instead of tan(fov/2): t = near·tan(fov/2) is half the height of the near plane",
        ),
    ];
    for (k, hint) in ratios {
        if (near_corner.y - k).abs() < 1e-3 {
            return hint.to_string();
        }
    }
    if (near_corner.y - 1.0).abs() < 1e-3 && (near_corner.x - aspect * aspect).abs() < 1e-3 {
        return "the aspect is inverted: the frustum is wider than high by W/H, r = t·aspect with aspect = W/H".into();
    }
    if (z_near + 1.0).abs() > 1e-3 || (z_far - 1.0).abs() > 1e-3 {
        return format!(
            "x and y look right but z does not: near should land on z = −1 and far on +1, yours give {z_near:.4} and \
             {z_far:.4}; the squish's z row is (0, 0, near + far, near·far) and the box's z scale 2/(−far + near)"
        );
    }
    "compare your matrix with ortho · persp→ortho (1.3)–(1.5); the expected NDC of each corner is listed above".into()
}

fn perspective_maps_the_frustum_corners_onto_the_cube(stages: &dyn Stages) -> Outcome {
    let (fov, aspect, near, far) = (45.0, 4.0 / 3.0, 0.1, 50.0);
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
        format!("perspective(45, 4/3, 0.1, 50); the worst of the 8 frustum corners is view-space {}", v3(p)),
        format!("NDC {} ± 0.002", v3(expected)),
        format!("NDC {}; your matrix, rows: {}", v3(got), mat4_rows(&m)),
        if passed { String::new() } else { perspective_hint(&m, fov, aspect, near, far) },
    )
}

fn clip_w_is_the_distance_in_front_of_the_camera(stages: &dyn Stages) -> Outcome {
    let (fov, aspect, near, far) = (45.0, 4.0 / 3.0, 0.1, 50.0);
    let m = stages.perspective(fov, aspect, near, far);
    let p = Vec3::new(0.3, -0.2, -7.0);
    let w = (m * p.extend(1.0)).w;
    let passed = (w - 7.0).abs() <= 1e-4;
    Outcome::check(
        passed,
        format!("perspective(45, 4/3, 0.1, 50) · {}", v3(p)),
        "w = 7 (± 1e-4)",
        format!("w = {w:.6}"),
        if passed { String::new() } else { perspective_hint(&m, fov, aspect, near, far) },
    )
}

fn nearer_points_get_smaller_depth(stages: &dyn Stages) -> Outcome {
    let (fov, aspect, near, far) = (45.0, 1.0, 0.5, 20.0);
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
        "perspective(45, 1, 0.5, 20): NDC z of the points at distances 0.5, 2, 5, 20 straight ahead",
        "increasing from −1 (near) to +1 (far)",
        list(&got),
        if passed { String::new() } else { perspective_hint(&m, fov, aspect, near, far) },
    )
}

fn upright_triangle_is_upright_in_the_image(stages: &dyn Stages) -> Outcome {
    let (w, h) = (64u32, 48u32);
    let clip_from_view = stages.perspective(45.0, w as f32 / h as f32, 0.5, 10.0);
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
    Outcome::check(
        passed,
        format!("{w}×{h} image, view-space apex (0, 0.6, −3) and base corner (−0.6, −0.6, −3) through your matrices"),
        "the apex in a row above the base's (rows count down from the top), inside the image",
        format!("apex at screen {} → row {apex_row}; base at {} → row {base_row}", v3(apex), v3(base)),
        if passed {
            String::new()
        } else if apex_row > base_row {
            UPSIDE_DOWN.to_string()
        } else {
            "the apex is not where a correct chain puts it: check viewport_maps_ndc_corners_to_the_screen_corners \
             and perspective_maps_the_frustum_corners_onto_the_cube first"
                .to_string()
        },
    )
}

/// The lesson's model through `imp`'s projection and viewport, rasterized with the shared
/// triangle setup and shaded by the view-space normal.
pub fn picture(stages: &dyn Stages, ctx: &RunContext) -> anyhow::Result<image::RgbImage> {
    let mesh = ctx.load_model("torus.obj")?;
    let (width, height) = ctx.size_or((480, 360));
    let scene = Scene::new(mesh, (width, height));
    let m = &scene.matrices;
    let view_from_model = m.view_from_model();
    let clip_from_view = stages.perspective(FOV_Y, width as f32 / height as f32, NEAR, FAR);
    let screen_from_ndc = stages.viewport(width, height);
    let normals = crate::transform::normal_matrix(view_from_model);
    let mut fb = Framebuffer::new(width, height);
    fb.clear_color(BACKGROUND);
    for t in &scene.mesh.triangles {
        let corner = |i: u32| {
            let c = clip_from_view
                * view_from_model.transform_point3(scene.mesh.positions[i as usize]).extend(1.0);
            (c, screen_from_ndc.transform_point3(c.truncate() / c.w))
        };
        let v = t.map(corner);
        // No near clipping here: the lesson's near and far hug the model.
        if v.iter().any(|(c, _)| !(c.w > 0.0)) {
            continue;
        }
        let Some(tri) = ScreenTriangle::new(v.map(|(_, s)| s)) else { continue };
        let n = t.map(|i| (normals * scene.mesh.normals[i as usize]).normalize_or_zero());
        let z = Vec3::new(tri.v[0].z, tri.v[1].z, tri.v[2].z);
        tri.for_each_covered(width, height, |x, y, b| {
            let i = fb.index(x, y);
            let depth = b.dot(z);
            if depth < fb.depth[i] {
                fb.depth[i] = depth;
                let normal = (n[0] * b.x + n[1] * b.y + n[2] * b.z).normalize_or_zero();
                fb.color[i] = (normal + Vec3::ONE) * 0.5;
            }
        });
    }
    Ok(fb.to_image())
}

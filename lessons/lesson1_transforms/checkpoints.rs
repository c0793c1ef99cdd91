//! The lesson's checkpoints: each a plain `fn() -> Outcome` with real numbers and a hint that
//! names the likely mistake. `tutor check lesson1` and `tests/lesson1.rs` run these same ones.

use crate::t;
use glam::{Mat4, Vec3};

use super::scene::{follow, frustum_corners, render_normals, v3, Projection, BACKGROUND};
use crate::framebuffer::to_rgb8;
use crate::lesson::{Checkpoint, Outcome};
use crate::mesh::Mesh;
use crate::pipeline::{triangles, vertex_stage, Matrices};
use crate::raster::{prepare, Cull};
use crate::transform::{
    look_at, normal_matrix, orthographic, persp_to_ortho, perspective, perspective_closed_form,
    perspective_lecture, rotate_z, scale, Frustum,
};
use crate::viewport::{image_row, screen_from_ndc, viewport};

/// Every checkpoint of lesson 1, in teaching order.
pub fn all() -> Vec<Checkpoint> {
    vec![
        Checkpoint {
            name: "look_at_puts_the_eye_at_the_origin_looking_down_minus_z",
            about: "lesson1-check-look_at_puts_the_eye_at_the_origin_looking_down_minus_z-about",
            check: look_at_puts_the_eye_at_the_origin_looking_down_minus_z,
        },
        Checkpoint {
            name: "lecture_perspective_is_the_tutors_with_ndc_z_flipped",
            about: "lesson1-check-lecture_perspective_is_the_tutors_with_ndc_z_flipped-about",
            check: lecture_perspective_is_the_tutors_with_ndc_z_flipped,
        },
        Checkpoint {
            name: "a_vertex_lands_on_the_near_plane_at_its_ndc_times_t",
            about: "lesson1-check-a_vertex_lands_on_the_near_plane_at_its_ndc_times_t-about",
            check: a_vertex_lands_on_the_near_plane_at_its_ndc_times_t,
        },
        Checkpoint {
            name: "normal_matrix_keeps_normals_perpendicular_under_non_uniform_scale",
            about: "lesson1-check-normal_matrix_keeps_normals_perpendicular_under_non_uniform_scale-about",
            check: normal_matrix_keeps_normals_perpendicular_under_non_uniform_scale,
        },
        Checkpoint {
            name: "orthographic_maps_the_box_corners_onto_the_cube",
            about: "lesson1-check-orthographic_maps_the_box_corners_onto_the_cube-about",
            check: orthographic_maps_the_box_corners_onto_the_cube,
        },
        Checkpoint {
            name: "squish_keeps_near_and_far_planes_and_pushes_the_middle_back",
            about: "lesson1-check-squish_keeps_near_and_far_planes_and_pushes_the_middle_back-about",
            check: squish_keeps_near_and_far_planes_and_pushes_the_middle_back,
        },
        Checkpoint {
            name: "persp_to_ortho_then_ortho_equals_the_closed_form",
            about: "lesson1-check-persp_to_ortho_then_ortho_equals_the_closed_form-about",
            check: persp_to_ortho_then_ortho_equals_the_closed_form,
        },
        Checkpoint {
            name: "perspective_maps_near_and_far_corners_onto_the_cube",
            about: "lesson1-check-perspective_maps_near_and_far_corners_onto_the_cube-about",
            check: perspective_maps_near_and_far_corners_onto_the_cube,
        },
        Checkpoint {
            name: "points_inside_the_frustum_land_inside_the_cube",
            about: "lesson1-check-points_inside_the_frustum_land_inside_the_cube-about",
            check: points_inside_the_frustum_land_inside_the_cube,
        },
        Checkpoint {
            name: "viewport_matrix_is_the_seeds",
            about: "lesson1-check-viewport_matrix_is_the_seeds-about",
            check: viewport_matrix_is_the_seeds,
        },
        Checkpoint {
            name: "lessons_chain_agrees_with_the_rasterizers_vertex_stage",
            about: "lesson1-check-lessons_chain_agrees_with_the_rasterizers_vertex_stage-about",
            check: lessons_chain_agrees_with_the_rasterizers_vertex_stage,
        },
        Checkpoint {
            name: "model_up_is_up_in_the_image",
            about: "lesson1-check-model_up_is_up_in_the_image-about",
            check: model_up_is_up_in_the_image,
        },
    ]
}

/// A matrix on one line, row by row: `[[a, b, c, d], …]`.
fn inline_rows(m: &Mat4) -> String {
    let rows: Vec<String> = (0..4)
        .map(|i| {
            let r = m.row(i);
            format!("[{}, {}, {}, {}]", short(r.x), short(r.y), short(r.z), short(r.w))
        })
        .collect();
    format!("[{}]", rows.join(", "))
}

fn short(v: f32) -> String {
    let s = format!("{v:.4}");
    let s = s.trim_end_matches('0').trim_end_matches('.');
    if s == "-0" {
        "0".into()
    } else {
        s.into()
    }
}

/// The largest entry-wise difference of two matrices.
fn max_diff(a: &Mat4, b: &Mat4) -> f32 {
    (a.to_cols_array().iter().zip(b.to_cols_array().iter())).map(|(x, y)| (x - y).abs()).fold(0.0, f32::max)
}

/// The frusta the projection checks run on: a symmetric one (4:3) and an off-centre one,
/// which catches a missing (r + l) or (t + b) term.
fn test_frusta() -> [Frustum; 2] {
    [
        Frustum::from_fov(60.0, 4.0 / 3.0, 0.5, 20.0),
        Frustum { l: -0.3, r: 0.5, b: -0.2, t: 0.4, near: 0.5, far: 10.0 },
    ]
}

fn describe(f: &Frustum) -> String {
    t!("lesson1-check-describe-1", l = f.l, r = f.r, b = f.b, t = f.t, near = f.near, far = f.far)
}

/// The NDC point of a view-space point under `clip_from_view`.
fn to_ndc(clip_from_view: &Mat4, p_view: Vec3) -> Vec3 {
    let p_clip = *clip_from_view * p_view.extend(1.0);
    // (1.7)
    p_clip.truncate() / p_clip.w
}

/// The 8 cube corners in [`frustum_corners`]' order: near face (z = −1) first.
fn cube_corners() -> [Vec3; 8] {
    let xy = [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)];
    std::array::from_fn(|k| Vec3::new(xy[k % 4].0, xy[k % 4].1, if k < 4 { -1.0 } else { 1.0 }))
}

/// The worst corner of a projection: (error, corner index, NDC).
fn worst_corner(clip_from_view: &Mat4, f: &Frustum, kind: Projection) -> (f32, usize, Vec3) {
    let want = cube_corners();
    frustum_corners(f, kind)
        .iter()
        .enumerate()
        .map(|(k, &p)| {
            let got = to_ndc(clip_from_view, p);
            ((got - want[k]).abs().max_element(), k, got)
        })
        .fold((0.0, 0, Vec3::ZERO), |a, b| if b.0 > a.0 || b.0.is_nan() { b } else { a })
}

fn look_at_puts_the_eye_at_the_origin_looking_down_minus_z() -> Outcome {
    let (eye, target, up) = (Vec3::new(3.0, 2.0, 5.0), Vec3::new(-1.0, 0.5, 0.0), Vec3::Y);
    let v = look_at(eye, target, up);
    let e = v.transform_point3(eye);
    let t = v.transform_point3(target);
    let dist = (target - eye).length();
    let u = v.transform_vector3(up);
    let det = Mat4::from_mat3(glam::Mat3::from_mat4(v)).determinant();
    let err = e.length().max((t - Vec3::new(0.0, 0.0, -dist)).length()).max(u.x.abs()).max((det - 1.0).abs());
    Outcome::check(
        err < 1e-4 && u.y > 0.0,
        t!(
            "lesson1-check-look-at-puts-the-eye-at-the-origin-looking-down-minus-z-1",
            v1 = v3(eye, 1),
            v2 = v3(target, 1)
        ),
        t!(
            "lesson1-check-look-at-puts-the-eye-at-the-origin-looking-down-minus-z-2",
            dist = format!("{:.4}", dist)
        ),
        t!(
            "lesson1-check-look-at-puts-the-eye-at-the-origin-looking-down-minus-z-3",
            v1 = v3(e, 4),
            v2 = v3(t, 4),
            v3 = v3(u, 4),
            det = format!("{:.5}", det)
        ),
        t!("lesson1-check-look-at-puts-the-eye-at-the-origin-looking-down-minus-z-4"),
    )
}

fn normal_matrix_keeps_normals_perpendicular_under_non_uniform_scale() -> Outcome {
    // The plane x + y = 0: normal (1, 1, 0)/√2, tangents (1, −1, 0) and (0, 0, 1).
    let m = scale(Vec3::new(4.0, 1.0, 0.5)) * rotate_z(30.0);
    let n = Vec3::new(1.0, 1.0, 0.0).normalize();
    let tangents = [Vec3::new(1.0, -1.0, 0.0).normalize(), Vec3::Z];
    let cos = |n2: Vec3| {
        tangents
            .iter()
            .map(|&t| m.transform_vector3(t).normalize().dot(n2.normalize()).abs())
            .fold(0.0, f32::max)
    };
    let good = cos(normal_matrix(m) * n);
    let naive = cos(m.transform_vector3(n));
    Outcome::check(
        good < 1e-5,
        t!("lesson1-check-normal-matrix-keeps-normals-perpendicular-under-non-uniform-scale-1"),
        t!("lesson1-check-normal-matrix-keeps-normals-perpendicular-under-non-uniform-scale-2"),
        t!(
            "lesson1-check-normal-matrix-keeps-normals-perpendicular-under-non-uniform-scale-3",
            good = format!("{:.2e}", good),
            naive = format!("{:.3}", naive)
        ),
        t!("lesson1-check-normal-matrix-keeps-normals-perpendicular-under-non-uniform-scale-4"),
    )
}

fn orthographic_maps_the_box_corners_onto_the_cube() -> Outcome {
    let f = Frustum { l: -3.0, r: 1.0, b: -0.5, t: 2.5, near: 2.0, far: 7.0 };
    let (err, k, got) = worst_corner(&orthographic(&f), &f, Projection::Orthographic);
    let centre = to_ndc(&orthographic(&f), Vec3::new(-1.0, 1.0, -4.5));
    let err = err.max(centre.length());
    Outcome::check(
        err < 1e-5,
        t!("lesson1-check-orthographic-maps-the-box-corners-onto-the-cube-1", v1 = describe(&f)),
        t!("lesson1-check-orthographic-maps-the-box-corners-onto-the-cube-2"),
        t!(
            "lesson1-check-orthographic-maps-the-box-corners-onto-the-cube-3",
            k = k,
            v2 = v3(got, 5),
            v3 = v3(centre, 5),
            err = format!("{:.2e}", err)
        ),
        t!("lesson1-check-orthographic-maps-the-box-corners-onto-the-cube-4"),
    )
}

fn squish_keeps_near_and_far_planes_and_pushes_the_middle_back() -> Outcome {
    let (n, f) = (1.0, 10.0);
    let squish = |p: Vec3| {
        // (1.4) then the divide.
        let q = persp_to_ortho(n, f) * p.extend(1.0);
        q.truncate() / q.w
    };
    let near_p = squish(Vec3::new(0.3, -0.2, -n));
    let far_p = squish(Vec3::new(4.0, 2.0, -f));
    let mid = squish(Vec3::new(0.0, 0.0, -(n + f) / 2.0));
    let err = (near_p - Vec3::new(0.3, -0.2, -n)).length().max((far_p - Vec3::new(0.4, 0.2, -f)).length());
    let expected_mid = -(n + f) + 2.0 * n * f / (n + f);
    let passed = err < 1e-4 && (mid.z - expected_mid).abs() < 1e-4 && mid.z < -(n + f) / 2.0;
    Outcome::check(
        passed,
        t!("lesson1-check-squish-keeps-near-and-far-planes-and-pushes-the-middle-back-1"),
        t!(
            "lesson1-check-squish-keeps-near-and-far-planes-and-pushes-the-middle-back-2",
            expected_mid = format!("{:.4}", expected_mid)
        ),
        format!("{}; {}; {}", v3(near_p, 4), v3(far_p, 4), v3(mid, 4)),
        t!("lesson1-check-squish-keeps-near-and-far-planes-and-pushes-the-middle-back-3"),
    )
}

fn persp_to_ortho_then_ortho_equals_the_closed_form() -> Outcome {
    let results: Vec<(Frustum, f32, Mat4)> = test_frusta()
        .into_iter()
        .map(|f| (f, max_diff(&perspective(&f), &perspective_closed_form(&f)), perspective(&f)))
        .collect();
    let (f, err, m) =
        results.iter().copied().fold(results[0], |a, b| if b.1 > a.1 || b.1.is_nan() { b } else { a });
    Outcome::check(
        err < 1e-5,
        t!(
            "lesson1-check-persp-to-ortho-then-ortho-equals-the-closed-form-1",
            v1 = describe(&test_frusta()[0]),
            v2 = describe(&test_frusta()[1])
        ),
        t!("lesson1-check-persp-to-ortho-then-ortho-equals-the-closed-form-2"),
        t!(
            "lesson1-check-persp-to-ortho-then-ortho-equals-the-closed-form-3",
            err = format!("{:.2e}", err),
            v2 = describe(&f),
            v3 = inline_rows(&m)
        ),
        t!("lesson1-check-persp-to-ortho-then-ortho-equals-the-closed-form-4"),
    )
}

fn perspective_maps_near_and_far_corners_onto_the_cube() -> Outcome {
    let worst = test_frusta().map(|f| (f, worst_corner(&perspective(&f), &f, Projection::Perspective)));
    let (f, (err, k, got)) =
        if worst[1].1 .0 > worst[0].1 .0 || worst[1].1 .0.is_nan() { worst[1] } else { worst[0] };
    let want = cube_corners()[k];
    Outcome::check(
        err < 1e-4,
        t!(
            "lesson1-check-perspective-maps-near-and-far-corners-onto-the-cube-1",
            v1 = describe(&test_frusta()[0]),
            v2 = describe(&test_frusta()[1])
        ),
        t!("lesson1-check-perspective-maps-near-and-far-corners-onto-the-cube-2", k = k, v2 = v3(want, 0)),
        t!(
            "lesson1-check-perspective-maps-near-and-far-corners-onto-the-cube-3",
            k = k,
            v2 = describe(&f),
            v3 = v3(got, 5),
            err = format!("{:.2e}", err)
        ),
        t!("lesson1-check-perspective-maps-near-and-far-corners-onto-the-cube-4"),
    )
}

fn points_inside_the_frustum_land_inside_the_cube() -> Outcome {
    let mut seed = 0x2545_f491_u32;
    let mut next = move || {
        seed = seed.wrapping_mul(1_664_525).wrapping_add(1_013_904_223);
        (seed >> 8) as f32 / (1u32 << 24) as f32
    };
    let (mut inside, mut outside, mut total_in, mut total_out) = (0, 0, 0, 0);
    let mut first_bad: Option<(Vec3, Vec3, bool)> = None;
    for f in test_frusta() {
        let p = perspective(&f);
        for _ in 0..500 {
            // A point at distance d, at fractions (u, v) of the frustum's cross-section there; |u|, |v|
            // and d within the frustum for the "inside" points, one of them beyond it for the others.
            let d = f.near + (f.far - f.near) * (0.01 + 0.98 * next());
            let (u, v) = (next() * 1.98 - 0.99, next() * 1.98 - 0.99);
            let at = |u: f32, v: f32, d: f32| {
                let k = d / f.near;
                let (cx, cy) = ((f.l + f.r) / 2.0, (f.b + f.t) / 2.0);
                Vec3::new((cx + u * (f.r - f.l) / 2.0) * k, (cy + v * (f.t - f.b) / 2.0) * k, -d)
            };
            let p_in = at(u, v, d);
            let out_kind = (next() * 4.0) as u32;
            let p_out = match out_kind {
                0 => at(1.03 + next(), v, d),
                1 => at(u, -1.03 - next(), d),
                2 => at(u, v, f.near * (0.2 + 0.75 * next())),
                _ => at(u, v, f.far * (1.05 + next())),
            };
            for (q, want_inside) in [(p_in, true), (p_out, false)] {
                let ndc = to_ndc(&p, q);
                let is_inside = ndc.abs().max_element() <= 1.0;
                if want_inside {
                    total_in += 1;
                    inside += is_inside as usize;
                } else {
                    total_out += 1;
                    outside += !is_inside as usize;
                }
                if is_inside != want_inside && first_bad.is_none() {
                    first_bad = Some((q, ndc, want_inside));
                }
            }
        }
    }
    let actual = match first_bad {
        None => {
            t!(
                "lesson1-check-points-inside-the-frustum-land-inside-the-cube-1",
                inside = inside,
                total_in = total_in,
                outside = outside,
                total_out = total_out
            )
        }
        Some((q, ndc, want)) => t!(
            "lesson1-check-points-inside-the-frustum-land-inside-the-cube-2",
            inside = inside,
            total_in = total_in,
            outside = outside,
            total_out = total_out,
            v5 = v3(q, 3),
            v6 = v3(ndc, 3),
            v7 = if want { t!("lesson1-check-inside") } else { t!("lesson1-check-outside") }
        ),
    };
    Outcome::check(
        first_bad.is_none(),
        t!("lesson1-check-points-inside-the-frustum-land-inside-the-cube-3"),
        t!(
            "lesson1-check-points-inside-the-frustum-land-inside-the-cube-4",
            total_in = total_in,
            total_out = total_out
        ),
        actual,
        t!("lesson1-check-points-inside-the-frustum-land-inside-the-cube-5"),
    )
}

fn viewport_matrix_is_the_seeds() -> Outcome {
    let (w, h) = (640u32, 480u32);
    let (wf, hf) = (w as f32, h as f32);
    let seed = Mat4::from_cols_array_2d(&[
        [wf / 2.0, 0.0, 0.0, 0.0],
        [0.0, hf / 2.0, 0.0, 0.0],
        [0.0, 0.0, 1.0, 0.0],
        [wf / 2.0, hf / 2.0, 0.0, 1.0],
    ]);
    let m = viewport(w, h);
    let bl = m.transform_point3(Vec3::new(-1.0, -1.0, 0.3));
    let tr = m.transform_point3(Vec3::new(1.0, 1.0, -0.2));
    let via_fn = screen_from_ndc(Vec3::new(0.5, -0.25, 0.7), w, h);
    let via_m = m.transform_point3(Vec3::new(0.5, -0.25, 0.7));
    let err = max_diff(&m, &seed)
        .max((bl - Vec3::new(0.0, 0.0, 0.3)).length())
        .max((tr - Vec3::new(wf, hf, -0.2)).length())
        .max((via_fn - via_m).length());
    Outcome::check(
        err < 1e-4,
        t!("lesson1-check-viewport-matrix-is-the-seeds-1"),
        t!("lesson1-check-viewport-matrix-is-the-seeds-2", w = w, h = h),
        t!(
            "lesson1-check-viewport-matrix-is-the-seeds-3",
            v1 = inline_rows(&m),
            v2 = v3(bl, 2),
            v3 = v3(tr, 2),
            v4 = v3(via_fn, 2),
            v5 = v3(via_m, 2)
        ),
        t!("lesson1-check-viewport-matrix-is-the-seeds-4"),
    )
}

/// A one-triangle mesh, apex up (+y), facing +z.
fn upright_triangle() -> Mesh {
    Mesh {
        positions: vec![Vec3::new(-0.5, -0.5, 0.0), Vec3::new(0.5, -0.5, 0.0), Vec3::new(0.0, 0.7, 0.0)],
        normals: vec![Vec3::Z; 3],
        triangles: vec![[0, 1, 2]],
        ..Mesh::default()
    }
}

/// The matrices of the small checks: identity model, camera at (0, 0, 3), fov 45°, W/H aspect.
fn small_camera(aspect: f32) -> Matrices {
    Matrices {
        world_from_model: Mat4::IDENTITY,
        view_from_world: look_at(Vec3::new(0.0, 0.0, 3.0), Vec3::ZERO, Vec3::Y),
        clip_from_view: perspective(&Frustum::from_fov(45.0, aspect, 0.5, 10.0)),
    }
}

fn lessons_chain_agrees_with_the_rasterizers_vertex_stage() -> Outcome {
    let (w, h) = (96, 64);
    let mesh = upright_triangle();
    let m =
        Matrices { world_from_model: rotate_z(20.0) * scale(Vec3::new(1.5, 1.0, 1.0)), ..small_camera(1.5) };
    let verts = vertex_stage(&mesh, &m);
    let tri = triangles(&mesh, &verts).next().expect("one triangle");
    let mine: Vec<_> = mesh.positions.iter().map(|&p| follow(p, &m, w, h)).collect();
    let clip_err = (0..3).map(|i| (verts[i].p_clip - mine[i].p_clip).abs().max_element()).fold(0.0, f32::max);
    let (screen_err, theirs) = match prepare(&tri, w, h, Cull::None) {
        Ok((pieces, _)) => {
            let v = pieces[0].screen.v;
            ((0..3).map(|i| (v[i] - mine[i].p_screen).abs().max_element()).fold(0.0, f32::max), v3(v[2], 3))
        }
        Err(skip) => (
            f32::INFINITY,
            t!(
                "lesson1-check-lessons-chain-agrees-with-the-rasterizers-vertex-stage-1",
                skip = format!("{:?}", skip)
            ),
        ),
    };
    Outcome::check(
        clip_err < 1e-4 && screen_err < 1e-3,
        t!("lesson1-check-lessons-chain-agrees-with-the-rasterizers-vertex-stage-2", w = w, h = h),
        t!(
            "lesson1-check-lessons-chain-agrees-with-the-rasterizers-vertex-stage-3",
            v1 = v3(mine[2].p_screen, 3)
        ),
        t!(
            "lesson1-check-lessons-chain-agrees-with-the-rasterizers-vertex-stage-4",
            clip_err = format!("{:.2e}", clip_err),
            screen_err = format!("{:.2e}", screen_err),
            theirs = theirs
        ),
        t!("lesson1-check-lessons-chain-agrees-with-the-rasterizers-vertex-stage-5"),
    )
}

fn model_up_is_up_in_the_image() -> Outcome {
    let (w, h) = (64u32, 48u32);
    let mesh = upright_triangle();
    let m = small_camera(w as f32 / h as f32);
    let img = render_normals(&mesh, &m, w, h).to_image();
    let bg = to_rgb8(BACKGROUND);
    // Each covered image row with its number of covered pixels, top row first.
    let rows: Vec<(u32, u32)> = (0..h)
        .map(|r| (r, (0..w).filter(|&c| img.get_pixel(c, r).0 != bg).count() as u32))
        .filter(|&(_, n)| n > 0)
        .collect();
    // Where a correct chain puts the apex and the base, worked out by hand: the triangle lies
    // in the plane 3 units in front of the camera, so y_ndc = y / (3·tan 22.5°), then (1.6).
    let screen_y = |y: f32| (y / (3.0 * 22.5f32.to_radians().tan()) + 1.0) * h as f32 / 2.0;
    let (apex_y, base_y) = (screen_y(mesh.positions[2].y), screen_y(mesh.positions[0].y));
    let (apex_row, base_row) = (image_row(apex_y, h), image_row(base_y, h));
    let (passed, actual) = match (rows.first(), rows.last()) {
        (Some(&(top, top_n)), Some(&(bottom, bottom_n))) => (
            top < bottom
                && top_n < bottom_n
                && (0..=3).contains(&(top as i64 - apex_row))
                && (bottom as i64 - base_row).abs() <= 1,
            t!(
                "lesson1-check-model-up-is-up-in-the-image-1",
                top = top,
                bottom = bottom,
                top_n = top_n,
                bottom_n = bottom_n
            ),
        ),
        _ => (false, t!("lesson1-check-model-up-is-up-in-the-image-2")),
    };
    Outcome::check(
        passed,
        t!("lesson1-check-model-up-is-up-in-the-image-3", w = w, h = h),
        t!(
            "lesson1-check-model-up-is-up-in-the-image-4",
            y = format!("{:.2}", apex_y),
            apex_row = apex_row,
            v3 = apex_row + 3,
            y2 = format!("{:.2}", base_y),
            base_row = base_row
        ),
        actual,
        t!("lesson1-check-model-up-is-up-in-the-image-5"),
    )
}

/// (1.8), (1.9) The lecture's perspective matrix is the tutor's with NDC z (and clip w) flipped.
fn lecture_perspective_is_the_tutors_with_ndc_z_flipped() -> Outcome {
    let f = Frustum::from_fov(45.0, 1.5, 0.1, 50.0);
    let (p, lecture) = (perspective(&f), perspective_lecture(&f));
    let flip = Mat4::from_diagonal(glam::Vec4::new(1.0, 1.0, -1.0, 1.0));
    let want = -(flip * p);
    let worst = (0..4).map(|c| (lecture.col(c) - want.col(c)).abs().max_element()).fold(0.0, f32::max);
    let point = glam::Vec4::new(0.02, -0.01, -0.1, 1.0);
    let (a, b) = (p * point, lecture * point);
    let (a, b) = (a.truncate() / a.w, b.truncate() / b.w);
    let ok = worst < 1e-5
        && (f.t - 0.041_421_4).abs() < 1e-6
        && (f.r - 0.062_132_0).abs() < 1e-6
        && (a.z + 1.0).abs() < 1e-4
        && (b.z - 1.0).abs() < 1e-4
        && (a.truncate() - b.truncate()).abs().max_element() < 1e-5;
    Outcome::check(
        ok,
        t!("lesson1-check-lecture-perspective-is-the-tutors-with-ndc-z-flipped-1"),
        t!("lesson1-check-lecture-perspective-is-the-tutors-with-ndc-z-flipped-2"),
        t!(
            "lesson1-check-lecture-perspective-is-the-tutors-with-ndc-z-flipped-3",
            t = format!("{:.7}", f.t),
            r = format!("{:.7}", f.r),
            worst = format!("{:.1e}", worst),
            v4 = v3(a, 4),
            v5 = v3(b, 4)
        ),
        t!("lesson1-check-lecture-perspective-is-the-tutors-with-ndc-z-flipped-4"),
    )
}

/// The frustum figure's arithmetic on one point: the near plane's half sizes t and r (1.8), the
/// ray through the eye meeting the near plane at n·(x, y)/(−z) (similar triangles), and that
/// point divided by (r, t) being the NDC x, y that the projection and the divide give.
fn a_vertex_lands_on_the_near_plane_at_its_ndc_times_t() -> Outcome {
    let f = Frustum::from_fov(45.0, 1.5, 1.5, 4.5);
    let p_view = Vec3::new(0.4, 0.3, -2.5);
    let p_clip = perspective(&f) * p_view.extend(1.0);
    let p_ndc = p_clip.truncate() / p_clip.w;
    // Hand-worked: t = 1.5·tan 22.5° = 0.621320, r = 1.5·t = 0.931981; x′ = 1.5·0.4/2.5 = 0.24,
    // y′ = 1.5·0.3/2.5 = 0.18; x_ndc = 0.24/0.931981 = 0.257515, y_ndc = 0.18/0.621320 = 0.289706.
    let (t, r) = (0.621_320_3, 0.931_980_5);
    let want = Vec3::new(0.24 / r, 0.18 / t, p_ndc.z);
    let ok = (f.t - t).abs() < 1e-5
        && (f.r - r).abs() < 1e-5
        && (p_ndc.x - 0.257_515).abs() < 1e-5
        && (p_ndc.y - 0.289_706).abs() < 1e-5
        && (p_ndc.truncate() - want.truncate()).abs().max_element() < 1e-5;
    Outcome::check(
        ok,
        t!("lesson1-check-a-vertex-lands-on-the-near-plane-at-its-ndc-times-t-1"),
        t!("lesson1-check-a-vertex-lands-on-the-near-plane-at-its-ndc-times-t-2"),
        t!(
            "lesson1-check-a-vertex-lands-on-the-near-plane-at-its-ndc-times-t-3",
            t = format!("{:.6}", f.t),
            r = format!("{:.6}", f.r),
            v3 = v3(p_ndc, 6)
        ),
        t!("lesson1-check-a-vertex-lands-on-the-near-plane-at-its-ndc-times-t-4"),
    )
}

//! The checkpoints of lesson 6: each builds a small case whose answer is known by hand and
//! compares the shared code (`src/tangent.rs`) or the lesson's per-pixel step with it.

use crate::t;
use glam::{Mat3, Vec2, Vec3, Vec4};

use crate::lesson::{Checkpoint, Outcome};
use crate::tangent::{
    course_tbn, height, height_differences, orthonormal_frame, perturbed_normal, triangle_tangents,
    vertex_tangents,
};
use crate::texture::Texture;
use crate::transform::{normal_matrix, scale};

use super::figures::v3;
use super::scene::{rasterize, tangent_to_view, Sample, TangentFrame};
use crate::games101::COURSE;

/// The lesson's checkpoints, in teaching order.
pub fn all() -> Vec<Checkpoint> {
    vec![
        Checkpoint {
            name: "height_is_the_length_of_rgb_on_the_0_255_scale",
            about: "lesson6-checks-height_is_the_length_of_rgb_on_the_0_255_scale-about",
            check: height_is_the_length_of_rgb_on_the_0_255_scale,
        },
        Checkpoint {
            name: "flat_height_map_leaves_the_normal_unchanged",
            about: "lesson6-checks-flat_height_map_leaves_the_normal_unchanged-about",
            check: flat_height_map_leaves_the_normal_unchanged,
        },
        Checkpoint {
            name: "known_slope_gives_a_known_normal",
            about: "lesson6-checks-known_slope_gives_a_known_normal-about",
            check: known_slope_gives_a_known_normal,
        },
        Checkpoint {
            name: "tbn_maps_ln_with_columns_not_rows",
            about: "lesson6-checks-tbn_maps_ln_with_columns_not_rows-about",
            check: tbn_maps_ln_with_columns_not_rows,
        },
        Checkpoint {
            name: "tbn_columns_are_orthogonal_and_n_has_unit_length",
            about: "lesson6-checks-tbn_columns_are_orthogonal_and_n_has_unit_length-about",
            check: tbn_columns_are_orthogonal_and_n_has_unit_length,
        },
        Checkpoint {
            name: "course_t_is_not_perpendicular_to_n_off_the_equator",
            about: "lesson6-checks-course_t_is_not_perpendicular_to_n_off_the_equator-about",
            check: course_t_is_not_perpendicular_to_n_off_the_equator,
        },
        Checkpoint {
            name: "no_nan_where_x_and_z_are_zero",
            about: "lesson6-checks-no_nan_where_x_and_z_are_zero-about",
            check: no_nan_where_x_and_z_are_zero,
        },
        Checkpoint {
            name: "uv_tangent_points_where_u_grows",
            about: "lesson6-checks-uv_tangent_points_where_u_grows-about",
            check: uv_tangent_points_where_u_grows,
        },
        Checkpoint {
            name: "tangent_goes_to_view_space_with_the_model_view_matrix",
            about: "lesson6-checks-tangent_goes_to_view_space_with_the_model_view_matrix-about",
            check: tangent_goes_to_view_space_with_the_model_view_matrix,
        },
        Checkpoint {
            name: "bumped_normals_are_finite_unit_vectors_on_the_sphere",
            about: "lesson6-checks-bumped_normals_are_finite_unit_vectors_on_the_sphere-about",
            check: bumped_normals_are_finite_unit_vectors_on_the_sphere,
        },
    ]
}

/// A texture from a function of (column, row) giving 8-bit RGB.
fn texture(w: u32, h: u32, f: impl Fn(u32, u32) -> [u8; 3]) -> Texture {
    Texture::from_image(&image::RgbaImage::from_fn(w, h, |x, y| {
        let [r, g, b] = f(x, y);
        image::Rgba([r, g, b, 255])
    }))
}

/// A sample with a given normal and uv frame tangent (handedness +1).
fn sample(n: Vec3, t: Vec3, uv: Vec2) -> Sample {
    Sample { p_view: Vec3::new(0.0, 0.0, -5.0), n, uv, tangent: t.extend(1.0) }
}

fn height_is_the_length_of_rgb_on_the_0_255_scale() -> Outcome {
    let map = texture(2, 1, |x, _| if x == 0 { [255, 255, 255] } else { [200, 100, 50] });
    let white = height(&map, Vec2::new(0.25, 0.5));
    let brown = height(&map, Vec2::new(0.75, 0.5));
    let hint = t!("lesson6-checks-height-is-the-length-of-rgb-on-the-0-255-scale-1");
    Outcome::all([
        Outcome::close(
            t!("lesson6-checks-height-is-the-length-of-rgb-on-the-0-255-scale-2"),
            white as f64,
            255.0 * 3f64.sqrt(),
            0.01,
            hint.clone(),
        ),
        Outcome::close(
            t!("lesson6-checks-height-is-the-length-of-rgb-on-the-0-255-scale-3"),
            brown as f64,
            (200f64 * 200.0 + 100.0 * 100.0 + 50.0 * 50.0).sqrt(),
            0.01,
            hint,
        ),
    ])
}

fn flat_height_map_leaves_the_normal_unchanged() -> Outcome {
    let map = texture(16, 16, |_, _| [128, 128, 128]);
    let n = Vec3::new(0.3, 0.5, 0.8).normalize();
    let t = n.any_orthonormal_vector();
    let mut worst = (0.0f32, String::new());
    for uv in [Vec2::new(0.5, 0.5), Vec2::ZERO, Vec2::new(0.999, 0.999), Vec2::new(1.0, 0.3)] {
        let (d_u, d_v) = height_differences(&map, uv, COURSE.kh, COURSE.kn);
        for frame in [TangentFrame::Course, TangentFrame::UvDerivatives] {
            let n2 = sample(n, t, uv).bumped_normal(&map, frame);
            let err =
                if n2.is_finite() { (n2 - n).length().max(d_u.abs()).max(d_v.abs()) } else { f32::INFINITY };
            if err > worst.0 || worst.1.is_empty() {
                worst = (
                    err,
                    t!(
                        "lesson6-checks-flat-height-map-leaves-the-normal-unchanged-1",
                        uv = format!("{:?}", uv),
                        v2 = frame.name(),
                        d_u = d_u,
                        d_v = d_v,
                        v5 = v3(n2)
                    ),
                );
            }
        }
    }
    Outcome::check(
        worst.0 <= 1e-6,
        t!("lesson6-checks-flat-height-map-leaves-the-normal-unchanged-2", v1 = v3(n)),
        t!("lesson6-checks-flat-height-map-leaves-the-normal-unchanged-3"),
        t!(
            "lesson6-checks-flat-height-map-leaves-the-normal-unchanged-4",
            v1 = format!("{:.2e}", worst.0),
            v2 = worst.1
        ),
        t!("lesson6-checks-flat-height-map-leaves-the-normal-unchanged-5"),
    )
}

fn known_slope_gives_a_known_normal() -> Outcome {
    // Column i has grey 2i, so h = 2√3·i and one texel to the right adds 2√3; rows are equal.
    let ramp_u = texture(64, 8, |x, _| [2 * x as u8; 3]);
    // Row j (0 at the top) has grey 2·(63 − j): the height grows upward, with v.
    let ramp_v = texture(8, 64, |_, y| [2 * (63 - y) as u8; 3]);
    let step = COURSE.kh * COURSE.kn * 2.0 * 3f32.sqrt();
    let n = Vec3::Z;
    let s_u = sample(n, Vec3::X, Vec2::new(10.5 / 64.0, 0.5));
    let s_v = sample(n, Vec3::X, Vec2::new(0.5, 20.5 / 64.0));
    let (d_u, d_v_flat) = s_u.slopes(&ramp_u);
    let (d_u_flat, d_v) = s_v.slopes(&ramp_v);
    let n_u = s_u.bumped_normal(&ramp_u, TangentFrame::UvDerivatives);
    let n_v = s_v.bumped_normal(&ramp_v, TangentFrame::UvDerivatives);
    let want_u = Vec3::new(-step, 0.0, 1.0).normalize();
    let want_v = Vec3::new(0.0, -step, 1.0).normalize();
    let wrong_step = COURSE.kh * COURSE.kn * (height(&ramp_u, s_u.uv + Vec2::X) - height(&ramp_u, s_u.uv));
    let hint = t!(
        "lesson6-checks-known-slope-gives-a-known-normal-1",
        step = format!("{:.5}", step),
        wrong_step = format!("{:.3}", wrong_step),
        step2 = format!("{:.4}", step)
    );
    Outcome::all([
        Outcome::close(
            t!("lesson6-checks-known-slope-gives-a-known-normal-2"),
            d_u as f64,
            step as f64,
            1e-4,
            hint.clone(),
        ),
        Outcome::close(
            t!("lesson6-checks-known-slope-gives-a-known-normal-3"),
            d_v_flat as f64,
            0.0,
            1e-6,
            hint.clone(),
        ),
        Outcome::close(
            t!("lesson6-checks-known-slope-gives-a-known-normal-4"),
            d_v as f64,
            step as f64,
            1e-4,
            t!("lesson6-checks-known-slope-gives-a-known-normal-5"),
        ),
        Outcome::close(
            t!("lesson6-checks-known-slope-gives-a-known-normal-6"),
            d_u_flat as f64,
            0.0,
            1e-6,
            hint.clone(),
        ),
        Outcome::close(
            t!("lesson6-checks-known-slope-gives-a-known-normal-7", v1 = v3(n_u)),
            n_u.x as f64,
            want_u.x as f64,
            1e-5,
            hint.clone(),
        ),
        Outcome::close(
            t!("lesson6-checks-known-slope-gives-a-known-normal-8", v1 = v3(n_u)),
            n_u.z as f64,
            want_u.z as f64,
            1e-5,
            hint.clone(),
        ),
        Outcome::close(
            t!("lesson6-checks-known-slope-gives-a-known-normal-9", v1 = v3(n_v)),
            n_v.y as f64,
            want_v.y as f64,
            1e-5,
            hint,
        ),
    ])
}

fn tbn_maps_ln_with_columns_not_rows() -> Outcome {
    // The course's frame at n = +z: t = +y, b = n × t = −x.
    let tbn = course_tbn(Vec3::Z);
    let (d_u, d_v) = (0.5, 0.25);
    let ln = Vec3::new(-d_u, -d_v, 1.0);
    let by_hand = (-d_u * tbn.x_axis - d_v * tbn.y_axis + tbn.z_axis).normalize();
    let rows = (tbn.transpose() * ln).normalize();
    let got = perturbed_normal(tbn, d_u, d_v);
    let input = t!(
        "lesson6-checks-tbn-maps-ln-with-columns-not-rows-1",
        v1 = v3(tbn.x_axis),
        v2 = v3(tbn.y_axis),
        v3 = v3(tbn.z_axis),
        d_u = d_u,
        d_v = d_v
    );
    let hint = t!("lesson6-checks-tbn-maps-ln-with-columns-not-rows-2", v1 = v3(by_hand), v2 = v3(rows));
    Outcome::all([
        Outcome::check(
            (by_hand - rows).length() > 0.1,
            input.clone(),
            t!("lesson6-checks-tbn-maps-ln-with-columns-not-rows-3"),
            t!("lesson6-checks-tbn-maps-ln-with-columns-not-rows-4", v1 = v3(by_hand), v2 = v3(rows)),
            t!("lesson6-checks-tbn-maps-ln-with-columns-not-rows-5"),
        ),
        Outcome::close(input, (got - by_hand).length() as f64, 0.0, 1e-6, hint),
    ])
}

fn tbn_columns_are_orthogonal_and_n_has_unit_length() -> Outcome {
    // A sheared, stretched uv layout on a tilted triangle, and a vertex normal off the face's.
    let p = [Vec3::ZERO, Vec3::new(2.0, 0.0, 0.3), Vec3::new(0.5, 1.5, 0.0)];
    let uv = [Vec2::ZERO, Vec2::new(1.0, 0.2), Vec2::new(0.1, 1.0)];
    let face = (p[1] - p[0]).cross(p[2] - p[0]).normalize();
    let n = (face + Vec3::new(0.1, -0.05, 0.0)).normalize();
    let Some((t, b)) = triangle_tangents(p, uv) else {
        return Outcome::check(
            false,
            t!("lesson6-checks-tbn-columns-are-orthogonal-and-n-has-unit-length-1"),
            t!("lesson6-checks-tbn-columns-are-orthogonal-and-n-has-unit-length-2"),
            "None",
            t!("lesson6-checks-tbn-columns-are-orthogonal-and-n-has-unit-length-3"),
        );
    };
    let f: Mat3 = orthonormal_frame(n, t, b);
    let (t2, b2, n2) = (f.x_axis, f.y_axis, f.z_axis);
    let worst_dot = t2.dot(b2).abs().max(t2.dot(n2).abs()).max(b2.dot(n2).abs());
    let worst_len = [t2, b2, n2].iter().map(|v| (v.length() - 1.0).abs()).fold(0.0f32, f32::max);
    let course = course_tbn(Vec3::new(0.3, 0.5, 0.8).normalize());
    let (ct, cb, cn) = (course.x_axis, course.y_axis, course.z_axis);
    let cross_err = (cb - cn.cross(ct)).length();
    let uv_input = t!(
        "lesson6-checks-tbn-columns-are-orthogonal-and-n-has-unit-length-4",
        p = format!("{:?}", p),
        uv = format!("{:?}", uv),
        v3 = v3(n)
    );
    let course_input = t!("lesson6-checks-tbn-columns-are-orthogonal-and-n-has-unit-length-5", v1 = v3(cn));
    Outcome::all([
        Outcome::close(
            uv_input.clone(),
            worst_dot as f64,
            0.0,
            1e-5,
            t!("lesson6-checks-tbn-columns-are-orthogonal-and-n-has-unit-length-6"),
        ),
        Outcome::close(
            uv_input.clone(),
            worst_len as f64,
            0.0,
            1e-5,
            t!("lesson6-checks-tbn-columns-are-orthogonal-and-n-has-unit-length-7"),
        ),
        Outcome::check(
            t2.dot(t) > 0.0 && n2.dot(n) > 0.999,
            uv_input,
            t!("lesson6-checks-tbn-columns-are-orthogonal-and-n-has-unit-length-8"),
            format!("t'·t = {:.3}, n'·n = {:.4}", t2.dot(t), n2.dot(n)),
            t!("lesson6-checks-tbn-columns-are-orthogonal-and-n-has-unit-length-9"),
        ),
        Outcome::close(
            course_input.clone(),
            cross_err as f64,
            0.0,
            1e-6,
            t!("lesson6-checks-tbn-columns-are-orthogonal-and-n-has-unit-length-10"),
        ),
        Outcome::close(
            course_input,
            cb.dot(ct).abs().max(cb.dot(cn).abs()) as f64,
            0.0,
            1e-6,
            t!("lesson6-checks-tbn-columns-are-orthogonal-and-n-has-unit-length-11"),
        ),
    ])
}

fn course_t_is_not_perpendicular_to_n_off_the_equator() -> Outcome {
    let mut out = Vec::new();
    for n in
        [Vec3::new(0.3, 0.5, 0.8).normalize(), Vec3::new(0.6, 0.0, 0.8), Vec3::new(0.5, 0.5f32.sqrt(), 0.5)]
    {
        let t = course_tbn(n).x_axis;
        let s = (n.x * n.x + n.z * n.z).sqrt();
        out.push(Outcome::close(
            format!("n = {}: t = {}, t·n", v3(n), v3(t)),
            t.dot(n) as f64,
            (2.0 * n.y * s) as f64,
            1e-5,
            t!("lesson6-checks-course-t-is-not-perpendicular-to-n-off-the-equator-1"),
        ));
        out.push(Outcome::close(
            format!("n = {}: |t|", v3(n)),
            t.length() as f64,
            1.0,
            1e-5,
            t!("lesson6-checks-course-t-is-not-perpendicular-to-n-off-the-equator-2"),
        ));
    }
    Outcome::all(out)
}

fn no_nan_where_x_and_z_are_zero() -> Outcome {
    let mut out = Vec::new();
    for n in [Vec3::Y, -Vec3::Y, Vec3::new(1e-30, 1.0, 0.0)] {
        let tbn = course_tbn(n);
        let n2 = perturbed_normal(tbn, 0.3, -0.2);
        let finite = tbn.is_finite() && n2.is_finite();
        let hint = if finite {
            t!("lesson6-checks-no-nan-where-x-and-z-are-zero-1")
        } else {
            t!("lesson6-checks-no-nan-where-x-and-z-are-zero-2")
        };
        out.push(Outcome::check(
            finite && (n2.length() - 1.0).abs() < 1e-5,
            t!("lesson6-checks-no-nan-where-x-and-z-are-zero-3", n = format!("{:?}", n)),
            t!("lesson6-checks-no-nan-where-x-and-z-are-zero-4"),
            format!("t = {}, b = {}, n' = {}", v3(tbn.x_axis), v3(tbn.y_axis), v3(n2)),
            hint,
        ));
    }
    let sphere = match crate::assets::load_mesh("sphere.obj") {
        Ok(m) => m,
        Err(e) => {
            return Outcome::check(
                false,
                "assets/sphere.obj",
                t!("lesson6-checks-no-nan-where-x-and-z-are-zero-5"),
                e.to_string(),
                t!("lesson6-checks-no-nan-where-x-and-z-are-zero-6"),
            )
        }
    };
    let uvs = sphere.uvs.clone().unwrap_or_default();
    let tangents = vertex_tangents(&sphere, &uvs).tangents;
    let bad =
        tangents.iter().filter(|t| !t.is_finite() || (t.truncate().length() - 1.0).abs() > 1e-4).count();
    let pole = tangents[0];
    out.push(Outcome::check(
        bad == 0,
        t!("lesson6-checks-no-nan-where-x-and-z-are-zero-7"),
        t!("lesson6-checks-no-nan-where-x-and-z-are-zero-8"),
        t!("lesson6-checks-no-nan-where-x-and-z-are-zero-9", bad = bad, v2 = v3(pole.truncate()), w = pole.w),
        t!("lesson6-checks-no-nan-where-x-and-z-are-zero-10"),
    ));
    Outcome::all(out)
}

fn uv_tangent_points_where_u_grows() -> Outcome {
    let plane = match crate::assets::load_mesh("plane.obj") {
        Ok(m) => m,
        Err(e) => {
            return Outcome::check(
                false,
                "assets/plane.obj",
                t!("lesson6-checks-uv-tangent-points-where-u-grows-1"),
                e.to_string(),
                t!("lesson6-checks-uv-tangent-points-where-u-grows-2"),
            )
        }
    };
    let uvs = plane.uvs.clone().unwrap_or_default();
    let tangents = vertex_tangents(&plane, &uvs).tangents;
    let (mut worst_t, mut worst_b) = (1.0f32, 1.0f32);
    for (t, n) in tangents.iter().zip(&plane.normals) {
        let b = n.cross(t.truncate()) * t.w;
        worst_t = worst_t.min(t.truncate().dot(Vec3::X));
        worst_b = worst_b.min(b.dot(-Vec3::Z));
    }
    let hint = t!("lesson6-checks-uv-tangent-points-where-u-grows-3");
    Outcome::all([
        Outcome::close(
            t!("lesson6-checks-uv-tangent-points-where-u-grows-4"),
            worst_t as f64,
            1.0,
            1e-4,
            hint,
        ),
        Outcome::close(
            t!("lesson6-checks-uv-tangent-points-where-u-grows-5"),
            worst_b as f64,
            1.0,
            1e-4,
            t!("lesson6-checks-uv-tangent-points-where-u-grows-6"),
        ),
    ])
}

fn tangent_goes_to_view_space_with_the_model_view_matrix() -> Outcome {
    let m = scale(Vec3::new(3.0, 1.0, 1.0));
    let t = Vec3::new(1.0, 1.0, 0.0).normalize();
    let n = Vec3::new(1.0, -1.0, 0.0).normalize();
    let n_view = (normal_matrix(m) * n).normalize();
    let t_view = tangent_to_view(m, t);
    let t_wrong = (normal_matrix(m) * t).normalize();
    Outcome::close(
        t!("lesson6-checks-tangent-goes-to-view-space-with-the-model-view-matrix-1", v1 = v3(t), v2 = v3(n)),
        t_view.dot(n_view) as f64,
        0.0,
        1e-5,
        t!(
            "lesson6-checks-tangent-goes-to-view-space-with-the-model-view-matrix-2",
            v1 = v3(t_wrong),
            v2 = format!("{:.3}", t_wrong.dot(n_view))
        ),
    )
}

fn bumped_normals_are_finite_unit_vectors_on_the_sphere() -> Outcome {
    let (sphere, map) =
        match (crate::assets::load_mesh("sphere.obj"), crate::assets::load_texture("bricks_height.png")) {
            (Ok(m), Ok(t)) => (m, t),
            (Err(e), _) | (_, Err(e)) => {
                return Outcome::check(
                    false,
                    "assets",
                    t!("lesson6-checks-bumped-normals-are-finite-unit-vectors-on-the-sphere-1"),
                    e.to_string(),
                    t!("lesson6-checks-bumped-normals-are-finite-unit-vectors-on-the-sphere-2"),
                )
            }
        };
    let uvs = sphere.uvs.clone().unwrap_or_default();
    let samples = rasterize(&sphere, &uvs, (96, 96));
    let mut worst = (0.0f32, Vec4::ZERO);
    let mut count = 0;
    for (_, _, s) in samples.iter() {
        for frame in [TangentFrame::Course, TangentFrame::UvDerivatives] {
            let n2 = s.bumped_normal(&map, frame);
            let err = if n2.is_finite() { (n2.length() - 1.0).abs() } else { f32::INFINITY };
            if err > worst.0 {
                worst = (err, n2.extend(0.0));
            }
            count += 1;
        }
    }
    Outcome::check(
        worst.0 <= 1e-5 && count > 1000,
        t!("lesson6-checks-bumped-normals-are-finite-unit-vectors-on-the-sphere-3", count = count),
        t!("lesson6-checks-bumped-normals-are-finite-unit-vectors-on-the-sphere-4"),
        t!(
            "lesson6-checks-bumped-normals-are-finite-unit-vectors-on-the-sphere-5",
            v1 = format!("{:.2e}", worst.0),
            v2 = v3(worst.1.truncate())
        ),
        t!("lesson6-checks-bumped-normals-are-finite-unit-vectors-on-the-sphere-6"),
    )
}

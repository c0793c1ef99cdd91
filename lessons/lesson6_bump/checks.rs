//! The checkpoints of lesson 6: each builds a small case whose answer is known by hand and
//! compares the shared code (`src/tangent.rs`) or the lesson's per-pixel step with it.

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
            about: "(6.1) h = |RGB| with channels 0–255: white is 255·√3 ≈ 441.7",
            check: height_is_the_length_of_rgb_on_the_0_255_scale,
        },
        Checkpoint {
            name: "flat_height_map_leaves_the_normal_unchanged",
            about: "(6.2), (6.3) dU = dV = 0 on a constant map, so n' = n in either frame",
            check: flat_height_map_leaves_the_normal_unchanged,
        },
        Checkpoint {
            name: "known_slope_gives_a_known_normal",
            about: "(6.2), (6.3) a linear ramp of 2 grey levels per texel gives dU = 0.02·2√3 and n' by hand",
            check: known_slope_gives_a_known_normal,
        },
        Checkpoint {
            name: "tbn_maps_ln_with_columns_not_rows",
            about: "(6.3) TBN·ln = −dU·t − dV·b + n, which the transposed matrix gets wrong",
            check: tbn_maps_ln_with_columns_not_rows,
        },
        Checkpoint {
            name: "tbn_columns_are_orthogonal_and_n_has_unit_length",
            about: "(6.6), (6.7) the uv frame is orthonormal; (6.4) the course's b = n × t",
            check: tbn_columns_are_orthogonal_and_n_has_unit_length,
        },
        Checkpoint {
            name: "course_t_is_not_perpendicular_to_n_off_the_equator",
            about: "(6.5) the course's t has t·n = 2y·√(x²+z²): it is a tangent only where y = 0",
            check: course_t_is_not_perpendicular_to_n_off_the_equator,
        },
        Checkpoint {
            name: "no_nan_where_x_and_z_are_zero",
            about: "(6.4) the course's frame and the bumped normal stay finite at n = ±y",
            check: no_nan_where_x_and_z_are_zero,
        },
        Checkpoint {
            name: "uv_tangent_points_where_u_grows",
            about: "(6.6) on plane.obj (u along +x, v along −z) every vertex has t = +x and b = −z",
            check: uv_tangent_points_where_u_grows,
        },
        Checkpoint {
            name: "tangent_goes_to_view_space_with_the_model_view_matrix",
            about: "under a non-uniform scale, M·t stays perpendicular to the normal's M⁻ᵀ·n",
            check: tangent_goes_to_view_space_with_the_model_view_matrix,
        },
        Checkpoint {
            name: "bumped_normals_are_finite_unit_vectors_on_the_sphere",
            about: "(6.3) every bumped normal of the rendered sphere, in both frames, has length 1",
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
    let hint = "h is the length of the texel's (R, G, B) on the 0–255 scale: √(R²+G²+B²). 0.577·441.7 = 255 means the mean was taken; a value near 1.7 means the 0–1 scale (×255 missing)";
    Outcome::all([
        Outcome::close("texel (255, 255, 255)", white as f64, 255.0 * 3f64.sqrt(), 0.01, hint),
        Outcome::close(
            "texel (200, 100, 50)",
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
                worst =
                    (err, format!("uv {uv:?}, {}: dU = {d_u}, dV = {d_v}, n' = {}", frame.name(), v3(n2)));
            }
        }
    }
    Outcome::check(
        worst.0 <= 1e-6,
        format!("a 16×16 map of grey 128, n = {}, four uvs including the edges, both frames", v3(n)),
        "dU = dV = 0 and n' = n",
        format!("largest |n' − n| or |dU|, |dV| = {:.2e} ({})", worst.0, worst.1),
        "dU and dV must subtract h(u, v) and so vanish on a flat map; then TBN·(0, 0, 1) is TBN's third column, which must be n itself (not t or b)",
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
    let hint = format!(
        "dU = kh·kn·(h(u + 1/W, v) − h(u, v)) = 0.02·2√3 = {step:.5}; stepping by 1 instead of 1/W, h(u + 1, v) clamps to the last column and gives dU = {wrong_step:.3}. ln = (−dU, −dV, 1): the normal leans away from the uphill side, so with t = +x, b = +y it is (−{step:.4}, 0, 1) normalized (without normalizing, n'.z stays 1)"
    );
    Outcome::all([
        Outcome::close("u ramp: dU at texel 10", d_u as f64, step as f64, 1e-4, hint.clone()),
        Outcome::close("u ramp: dV (rows are equal)", d_v_flat as f64, 0.0, 1e-6, hint.clone()),
        Outcome::close("v ramp: dV at row 43 (v grows upward)", d_v as f64, step as f64, 1e-4, "v runs bottom to top, so h(u, v + 1/H) is the texel one row UP (row − 1); a negative dV means the rows were read top-down"),
        Outcome::close("v ramp: dU (columns are equal)", d_u_flat as f64, 0.0, 1e-6, hint.clone()),
        Outcome::close(format!("u ramp: n'.x, n' = {}", v3(n_u)), n_u.x as f64, want_u.x as f64, 1e-5, hint.clone()),
        Outcome::close(format!("u ramp: n'.z, n' = {}", v3(n_u)), n_u.z as f64, want_u.z as f64, 1e-5, hint.clone()),
        Outcome::close(format!("v ramp: n'.y, n' = {}", v3(n_v)), n_v.y as f64, want_v.y as f64, 1e-5, hint),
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
    let input = format!(
        "t = {}, b = {}, n = {}, dU = {d_u}, dV = {d_v}",
        v3(tbn.x_axis),
        v3(tbn.y_axis),
        v3(tbn.z_axis)
    );
    let hint = format!(
        "TBN filled as rows instead of columns (transposed): TBN = Mat3::from_cols(t, b, n), so TBN·ln = −dU·t − dV·b + n = {}; the rows version gives {}",
        v3(by_hand),
        v3(rows)
    );
    Outcome::all([
        Outcome::check(
            (by_hand - rows).length() > 0.1,
            input.clone(),
            "a case where rows and columns differ",
            format!("columns {} vs rows {}", v3(by_hand), v3(rows)),
            "this case must tell the two apart",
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
            "a triangle with uv area 0.98",
            "a tangent and bitangent",
            "None",
            "triangle_tangents rejected a valid uv layout: the determinant is Δu1·Δv2 − Δu2·Δv1",
        );
    };
    let f: Mat3 = orthonormal_frame(n, t, b);
    let (t2, b2, n2) = (f.x_axis, f.y_axis, f.z_axis);
    let worst_dot = t2.dot(b2).abs().max(t2.dot(n2).abs()).max(b2.dot(n2).abs());
    let worst_len = [t2, b2, n2].iter().map(|v| (v.length() - 1.0).abs()).fold(0.0f32, f32::max);
    let course = course_tbn(Vec3::new(0.3, 0.5, 0.8).normalize());
    let (ct, cb, cn) = (course.x_axis, course.y_axis, course.z_axis);
    let cross_err = (cb - cn.cross(ct)).length();
    let uv_input = format!("triangle {p:?}, uvs {uv:?}, vertex normal {}", v3(n));
    let course_input = format!("the course's frame at n = {}", v3(cn));
    Outcome::all([
        Outcome::close(uv_input.clone(), worst_dot as f64, 0.0, 1e-5, "Gram-Schmidt: t' = normalize(t − (n·t)·n), then b' = ±n × t'; using the raw t and b of (6.6) leaves them skewed wherever the uvs are sheared"),
        Outcome::close(uv_input.clone(), worst_len as f64, 0.0, 1e-5, "forgot to normalize: t' and n must be unit vectors, and b' = n × t' then is one too"),
        Outcome::check(t2.dot(t) > 0.0 && n2.dot(n) > 0.999, uv_input, "t' along the raw t, n' = n", format!("t'·t = {:.3}, n'·n = {:.4}", t2.dot(t), n2.dot(n)), "orthonormalize t against n, not n against t: the normal must not move"),
        Outcome::close(course_input.clone(), cross_err as f64, 0.0, 1e-6, "the course's b = n × t (in that order); t × n points the other way"),
        Outcome::close(course_input, cb.dot(ct).abs().max(cb.dot(cn).abs()) as f64, 0.0, 1e-6, "b = n × t is perpendicular to both n and t"),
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
            "the course's t = (x·y/s, s, z·y/s), s = √(x²+z²), as the assignment writes it: a unit vector with t·n = 2y·s, so it is a tangent only at y = 0 and equals n at y = 1/√2 (a minus sign on its middle component would make t·n = 0)",
        ));
        out.push(Outcome::close(
            format!("n = {}: |t|", v3(n)),
            t.length() as f64,
            1.0,
            1e-5,
            "for a unit n the course's t has length 1; normalize n first",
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
            "the frame is finite but n' is not a unit vector: forgot to normalize TBN·ln"
        } else {
            "NaN at the poles: √(x²+z²) = 0 there and x·y/0 is NaN; guard the division (tutor's course_tbn uses t = +x where x = z = 0)"
        };
        out.push(Outcome::check(
            finite && (n2.length() - 1.0).abs() < 1e-5,
            format!("n = {n:?}, dU = 0.3, dV = −0.2"),
            "a finite frame and a unit n'",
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
                "the sphere loads",
                e.to_string(),
                "the tutor's assets must be in place",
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
        "assets/sphere.obj: the uv frame at all 1223 vertices, the poles included",
        "finite unit tangents",
        format!("{bad} bad; at the north pole's first vertex t = {}, w = {}", v3(pole.truncate()), pole.w),
        "a vertex whose summed tangent is zero or parallel to n needs a fallback (any unit vector ⟂ n) instead of normalize(0) = NaN",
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
                "the plane loads",
                e.to_string(),
                "the tutor's assets must be in place",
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
    let hint = "t must be ∂p/∂u: t = (Δv2·e1 − Δv1·e2)/det and b = (Δu1·e2 − Δu2·e1)/det with det = Δu1·Δv2 − Δu2·Δv1; swapping the two edges' uv differences, or dropping det's sign, turns or flips the frame";
    Outcome::all([
        Outcome::close("plane.obj, 289 vertices: min over vertices of t·(+x)", worst_t as f64, 1.0, 1e-4, hint),
        Outcome::close("plane.obj: min over vertices of b·(−z), b = w·(n × t)", worst_b as f64, 1.0, 1e-4, "the handedness w must make w·(n × t) point where v grows: on the plane n × t = y × x = −z, so w = +1"),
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
        format!("model-view = scale(3, 1, 1), t = {}, n = {}", v3(t), v3(n)),
        t_view.dot(n_view) as f64,
        0.0,
        1e-5,
        format!(
            "a tangent is a difference of points, so it goes with M itself; with the normals' inverse transpose it would be {} and t·n = {:.3}",
            v3(t_wrong),
            t_wrong.dot(n_view)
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
                    "sphere.obj and bricks_height.png load",
                    e.to_string(),
                    "the tutor's assets must be in place",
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
        format!("the lesson's sphere with bricks_height.png at 96×96: {count} bumped normals"),
        "all finite with |n'| = 1 ± 1e-5",
        format!("largest ||n'| − 1| = {:.2e} (n' = {})", worst.0, v3(worst.1.truncate())),
        "forgot to normalize: TBN·ln has length √(dU² + dV² + 1) in an orthonormal frame and anything in the course's",
    )
}

//! The checkpoints of lesson 7, each on a small input with real numbers, and a hint that names
//! the likely mistake.

use crate::t;
use glam::{Vec2, Vec3, Vec4};

use super::shade::{
    frame, render_mapped, render_phong, shading_point, tutor_height, HeightScale, Mode, SurfacePoint,
};
use crate::framebuffer::{to_rgb8, Framebuffer};
use crate::games101::{self, Inputs, Shader};
use crate::lesson::{Checkpoint, Outcome};
use crate::mesh::Mesh;
use crate::subdivide::{
    displace, edge_sharing, edges_in_order, seam_gap, subdivide, subdivide_levels, weld, Seams,
};
use crate::tangent::triangle_tangents;
use crate::texture::Texture;

/// The checkpoints, in teaching order.
pub fn all() -> Vec<Checkpoint> {
    vec![
        Checkpoint {
            name: "zero_height_map_changes_nothing",
            about: "lesson7-checks-zero_height_map_changes_nothing-about",
            check: zero_height_map_changes_nothing,
        },
        Checkpoint {
            name: "shading_point_moves_along_n_by_kn_times_h",
            about: "lesson7-checks-shading_point_moves_along_n_by_kn_times_h-about",
            check: shading_point_moves_along_n_by_kn_times_h,
        },
        Checkpoint {
            name: "displacement_uses_the_unperturbed_normal",
            about: "lesson7-checks-displacement_uses_the_unperturbed_normal-about",
            check: displacement_uses_the_unperturbed_normal,
        },
        Checkpoint {
            name: "displaced_vertices_move_by_exactly_kn_h_along_their_normals",
            about: "lesson7-checks-displaced_vertices_move_by_exactly_kn_h_along_their_normals-about",
            check: displaced_vertices_move_by_exactly_kn_h_along_their_normals,
        },
        Checkpoint {
            name: "subdivision_keeps_the_mesh_watertight",
            about: "lesson7-checks-subdivision_keeps_the_mesh_watertight-about",
            check: subdivision_keeps_the_mesh_watertight,
        },
        Checkpoint {
            name: "midpoints_have_unit_normals_and_averaged_uvs",
            about: "lesson7-checks-midpoints_have_unit_normals_and_averaged_uvs-about",
            check: midpoints_have_unit_normals_and_averaged_uvs,
        },
        Checkpoint {
            name: "subdivision_alone_keeps_the_silhouette",
            about: "lesson7-checks-subdivision_alone_keeps_the_silhouette-about",
            check: subdivision_alone_keeps_the_silhouette,
        },
        Checkpoint {
            name: "shader_keeps_the_silhouette_but_true_displacement_changes_it",
            about: "lesson7-checks-shader_keeps_the_silhouette_but_true_displacement_changes_it-about",
            check: shader_keeps_the_silhouette_but_true_displacement_changes_it,
        },
        Checkpoint {
            name: "seam_copies_move_together_so_no_crack_opens",
            about: "lesson7-checks-seam_copies_move_together_so_no_crack_opens-about",
            check: seam_copies_move_together_so_no_crack_opens,
        },
        Checkpoint {
            name: "course_constants_reproduce_the_games101_displacement_shader",
            about: "lesson7-checks-course_constants_reproduce_the_games101_displacement_shader-about",
            check: course_constants_reproduce_the_games101_displacement_shader,
        },
        Checkpoint {
            name: "bump_normal_matches_the_truly_displaced_surface",
            about: "lesson7-checks-bump_normal_matches_the_truly_displaced_surface-about",
            check: bump_normal_matches_the_truly_displaced_surface,
        },
    ]
}

fn asset(name: &str) -> Result<Mesh, Outcome> {
    crate::assets::load_mesh(name).map_err(|e| {
        Outcome::check(false, name, t!("lesson7-checks-asset-1"), e.to_string(), t!("lesson7-checks-asset-2"))
    })
}

fn bricks() -> Result<Texture, Outcome> {
    let name = "bricks_height.png";
    crate::assets::load_texture(name).map_err(|e| {
        Outcome::check(
            false,
            name,
            t!("lesson7-checks-bricks-1"),
            e.to_string(),
            t!("lesson7-checks-bricks-2"),
        )
    })
}

/// A grey height map of `w`×`h` texels (row 0 at the top) with value `f(column, row)`.
fn grey_map(w: u32, h: u32, f: impl Fn(u32, u32) -> f32) -> Texture {
    let texels = (0..h)
        .flat_map(|j| (0..w).map(move |i| (i, j)))
        .map(|(i, j)| Vec4::new(f(i, j), f(i, j), f(i, j), 1.0))
        .collect();
    Texture { width: w, height: h, texels }
}

/// A surface point at `p` with normal `n` and an orthogonal uv frame of the given lengths.
fn point(p: Vec3, n: Vec3, uv: Vec2, du_len: f32, dv_len: f32) -> SurfacePoint {
    let t = n.any_orthonormal_vector();
    SurfacePoint { p, n, uv, dp_du: t * du_len, dp_dv: n.cross(t) * dv_len }
}

/// The angle between two vectors in degrees, accurate for tiny angles too (acos is not).
fn angle_deg(a: Vec3, b: Vec3) -> f32 {
    a.cross(b).length().atan2(a.dot(b)).to_degrees()
}

fn max_colour_difference(a: &Framebuffer, b: &Framebuffer) -> f32 {
    a.color.iter().zip(&b.color).map(|(x, y)| (*x - *y).abs().max_element()).fold(0.0, f32::max)
}

fn coverage_changes(a: &Framebuffer, b: &Framebuffer) -> (usize, usize) {
    let gained = a.id.iter().zip(&b.id).filter(|(x, y)| **x < 0 && **y >= 0).count();
    let lost = a.id.iter().zip(&b.id).filter(|(x, y)| **x >= 0 && **y < 0).count();
    (gained, lost)
}

fn zero_height_map_changes_nothing() -> Outcome {
    let (mesh, zero) = match asset("sphere.obj") {
        Ok(m) => (m, grey_map(8, 8, |_, _| 0.0)),
        Err(o) => return o,
    };
    let f = frame((64, 64));
    let tutor = HeightScale::Tutor { kn: 0.2 };
    let bump = render_mapped(&mesh, &zero, &f, tutor, Mode::Bump);
    let shader = render_mapped(&mesh, &zero, &f, tutor, Mode::ShaderDisplacement);
    let colour = max_colour_difference(&bump.framebuffer, &shader.framebuffer);
    let shader_move = shader.moved.values().copied().fold(0.0, f32::max);
    let sub = subdivide(&mesh);
    let moved = match displace(&sub, 0.1, Seams::Shared, |uv| tutor_height(&zero, uv)) {
        Ok(d) => d.mesh.positions.iter().zip(&sub.positions).map(|(a, b)| a.distance(*b)).fold(0.0, f32::max),
        Err(e) => {
            return Outcome::check(
                false,
                "sphere.obj",
                "uvs",
                e.to_string(),
                t!("lesson7-checks-zero-height-map-changes-nothing-1"),
            )
        }
    };
    Outcome::check(
        colour == 0.0 && shader_move == 0.0 && moved == 0.0,
        t!("lesson7-checks-zero-height-map-changes-nothing-2"),
        t!("lesson7-checks-zero-height-map-changes-nothing-3"),
        t!(
            "lesson7-checks-zero-height-map-changes-nothing-4",
            colour = format!("{:e}", colour),
            shader_move = format!("{:e}", shader_move),
            moved = format!("{:e}", moved)
        ),
        t!("lesson7-checks-zero-height-map-changes-nothing-5"),
    )
}

fn shading_point_moves_along_n_by_kn_times_h() -> Outcome {
    let grey = 128.0 / 255.0;
    let map = grey_map(4, 4, |_, _| grey);
    let n = Vec3::new(1.0, 2.0, 2.0) / 3.0;
    let s = point(Vec3::new(0.3, -0.2, -9.0), n, Vec2::new(0.4, 0.6), 2.0, 3.0);
    let kn = 0.2;
    let (mut expected_text, mut actual_text, mut worst) = (Vec::new(), Vec::new(), (0.0f32, String::new()));
    for (scale, h, what) in [
        (HeightScale::Tutor { kn }, grey, t!("lesson7-label-tutor")),
        (HeightScale::Course, 128.0 * 3f32.sqrt(), t!("lesson7-label-course")),
    ] {
        let moved = shading_point(&s, &map, scale, Mode::ShaderDisplacement).p - s.p;
        let expected = scale.kn() * h * n;
        let error = (moved - expected).length() / expected.length();
        expected_text.push(t!(
            "lesson7-checks-shading-point-moves-along-n-by-kn-times-h-1",
            what = what,
            v2 = format!("{:.6}", expected.length())
        ));
        actual_text.push(t!(
            "lesson7-checks-shading-point-moves-along-n-by-kn-times-h-2",
            what = what,
            v2 = format!("{:.6}", moved.length()),
            error = format!("{:.1e}", error)
        ));
        let ratio = moved.length() / expected.length();
        let hint = if (ratio - 255.0).abs() < 1.0 {
            t!("lesson7-checks-shading-point-moves-along-n-by-kn-times-h-3")
        } else if (ratio - 3f32.sqrt()).abs() < 0.01 || (ratio - 1.0 / 3f32.sqrt()).abs() < 0.01 {
            t!("lesson7-checks-shading-point-moves-along-n-by-kn-times-h-4")
        } else if moved.length() < 1e-9 {
            t!("lesson7-checks-shading-point-moves-along-n-by-kn-times-h-5")
        } else {
            t!(
                "lesson7-checks-shading-point-moves-along-n-by-kn-times-h-6",
                what = what,
                ratio = format!("{:.4}", ratio)
            )
        };
        if error.is_nan() || error >= worst.0 {
            worst = (error, hint);
        }
    }
    Outcome::check(
        worst.0 <= 1e-4,
        t!("lesson7-checks-shading-point-moves-along-n-by-kn-times-h-7"),
        t!("lesson7-checks-shading-point-moves-along-n-by-kn-times-h-8", v1 = expected_text.join(", ")),
        actual_text.join(", "),
        worst.1,
    )
}

fn displacement_uses_the_unperturbed_normal() -> Outcome {
    let map = grey_map(64, 4, |i, _| i as f32 / 63.0);
    let n = Vec3::new(0.0, 0.6, 0.8);
    let s = point(Vec3::new(0.1, 0.2, -8.0), n, Vec2::new(0.5, 0.5), 0.5, 0.5);
    let shaded = shading_point(&s, &map, HeightScale::Tutor { kn: 0.2 }, Mode::ShaderDisplacement);
    let moved = shaded.p - s.p;
    let off_n = angle_deg(moved, n);
    let tilt = angle_deg(shaded.n, n);
    let off_bumped = angle_deg(moved, shaded.n);
    let hint = if off_bumped < 0.01 {
        t!("lesson7-checks-displacement-uses-the-unperturbed-normal-1")
    } else {
        t!("lesson7-checks-displacement-uses-the-unperturbed-normal-2")
    };
    Outcome::check(
        off_n < 0.01 && tilt > 5.0,
        t!("lesson7-checks-displacement-uses-the-unperturbed-normal-3"),
        t!("lesson7-checks-displacement-uses-the-unperturbed-normal-4"),
        t!(
            "lesson7-checks-displacement-uses-the-unperturbed-normal-5",
            off_n = format!("{:.4}", off_n),
            off_bumped = format!("{:.2}", off_bumped),
            tilt = format!("{:.2}", tilt)
        ),
        hint,
    )
}

fn displaced_vertices_move_by_exactly_kn_h_along_their_normals() -> Outcome {
    let (torus, map) = match (asset("torus.obj"), bricks()) {
        (Ok(t), Ok(m)) => (t, m),
        (Err(o), _) | (_, Err(o)) => return o,
    };
    let sub = subdivide(&torus);
    let kn = 0.05;
    let d = match displace(&sub, kn, Seams::Split, |uv| tutor_height(&map, uv)) {
        Ok(d) => d,
        Err(e) => {
            return Outcome::check(
                false,
                "torus.obj",
                "uvs",
                e.to_string(),
                t!("lesson7-checks-displaced-vertices-move-by-exactly-kn-h-along-their-normals-1"),
            )
        }
    };
    let uvs = sub.uvs.as_deref().unwrap_or(&[]);
    let (mut max_err, mut max_angle, mut max_move) = (0.0f32, 0.0f32, 0.0f32);
    for i in 0..sub.positions.len() {
        let moved = d.mesh.positions[i] - sub.positions[i];
        let expected = kn * tutor_height(&map, uvs[i]) * sub.normals[i];
        max_err = max_err.max((moved - expected).length());
        max_move = max_move.max(moved.length());
        if moved.length() > 1e-6 {
            max_angle = max_angle.max(angle_deg(moved, sub.normals[i]));
        }
    }
    let hint = if max_angle > 0.01 {
        t!("lesson7-checks-displaced-vertices-move-by-exactly-kn-h-along-their-normals-2")
    } else if max_move > kn {
        t!("lesson7-checks-displaced-vertices-move-by-exactly-kn-h-along-their-normals-3")
    } else {
        t!("lesson7-checks-displaced-vertices-move-by-exactly-kn-h-along-their-normals-4")
    };
    Outcome::check(
        max_err <= 1e-6 && max_move <= kn,
        t!(
            "lesson7-checks-displaced-vertices-move-by-exactly-kn-h-along-their-normals-5",
            v1 = sub.positions.len()
        ),
        t!("lesson7-checks-displaced-vertices-move-by-exactly-kn-h-along-their-normals-6"),
        t!(
            "lesson7-checks-displaced-vertices-move-by-exactly-kn-h-along-their-normals-7",
            max_err = format!("{:e}", max_err),
            max_angle = format!("{:.4}", max_angle),
            max_move = format!("{:.4}", max_move)
        ),
        hint,
    )
}

/// The octahedron: closed, no seams, 6 vertices, 12 edges, 8 triangles.
fn octahedron() -> Mesh {
    let positions = vec![Vec3::X, -Vec3::X, Vec3::Y, -Vec3::Y, Vec3::Z, -Vec3::Z];
    let triangles =
        vec![[0, 2, 4], [2, 1, 4], [1, 3, 4], [3, 0, 4], [2, 0, 5], [1, 2, 5], [3, 1, 5], [0, 3, 5]];
    Mesh { normals: positions.clone(), positions, triangles, ..Mesh::default() }
}

fn subdivision_keeps_the_mesh_watertight() -> Outcome {
    let mut m = octahedron();
    let mut counts = vec![m.positions.len().to_string()];
    for level in 1..=3 {
        let (v, e, t) = (m.positions.len(), edges_in_order(&m).len(), m.triangles.len());
        let next = subdivide(&m);
        let s = edge_sharing(&next, None);
        let (v2, e2, t2) = (next.positions.len(), s.edges, next.triangles.len());
        let euler = v2 as i64 - e2 as i64 + t2 as i64;
        if v2 != v + e || t2 != 4 * t || !s.watertight() || euler != 2 {
            return Outcome::check(
                false,
                t!("lesson7-checks-subdivision-keeps-the-mesh-watertight-1", level = level),
                t!("lesson7-checks-subdivision-keeps-the-mesh-watertight-2", v1 = v + e, v2 = 4 * t),
                t!(
                    "lesson7-checks-subdivision-keeps-the-mesh-watertight-3",
                    v2 = v2,
                    t2 = t2,
                    open = s.open,
                    over_shared = s.over_shared,
                    e2 = e2,
                    euler = euler
                ),
                t!("lesson7-checks-subdivision-keeps-the-mesh-watertight-4"),
            );
        }
        counts.push(v2.to_string());
        m = next;
    }
    let sphere = match asset("sphere.obj") {
        Ok(s) => s,
        Err(o) => return o,
    };
    let e = edges_in_order(&sphere).len();
    let sub = subdivide(&sphere);
    let welded = edge_sharing(&sub, Some(&weld(&sub.positions)));
    Outcome::check(
        sub.positions.len() == sphere.positions.len() + e && welded.watertight(),
        t!("lesson7-checks-subdivision-keeps-the-mesh-watertight-5"),
        t!("lesson7-checks-subdivision-keeps-the-mesh-watertight-6"),
        t!(
            "lesson7-checks-subdivision-keeps-the-mesh-watertight-7",
            v1 = counts.join(" → "),
            v2 = sphere.positions.len(),
            e = e,
            v4 = sub.positions.len(),
            shared_by_two = welded.shared_by_two,
            edges = welded.edges
        ),
        t!("lesson7-checks-subdivision-keeps-the-mesh-watertight-8"),
    )
}

fn midpoints_have_unit_normals_and_averaged_uvs() -> Outcome {
    let sphere = match asset("sphere.obj") {
        Ok(s) => s,
        Err(o) => return o,
    };
    let edges = edges_in_order(&sphere);
    let sub = subdivide(&sphere);
    let (uv0, uv1) = (sphere.uvs.as_deref().unwrap_or(&[]), sub.uvs.as_deref().unwrap_or(&[]));
    let (mut min_len, mut n_err, mut uv_err, mut p_err) = (f32::INFINITY, 0.0f32, 0.0f32, 0.0f32);
    for (k, &[a, b]) in edges.iter().enumerate() {
        let (a, b, m) = (a as usize, b as usize, sphere.positions.len() + k);
        let n = sub.normals[m];
        min_len = min_len.min(n.length());
        n_err = n_err.max((n - (sphere.normals[a] + sphere.normals[b]).normalize()).length());
        uv_err = uv_err.max((uv1[m] - (uv0[a] + uv0[b]) / 2.0).length());
        p_err = p_err.max((sub.positions[m] - (sphere.positions[a] + sphere.positions[b]) / 2.0).length());
    }
    let hint = if min_len < 0.9999 {
        t!("lesson7-checks-midpoints-have-unit-normals-and-averaged-uvs-1")
    } else {
        t!("lesson7-checks-midpoints-have-unit-normals-and-averaged-uvs-2")
    };
    Outcome::check(
        (min_len - 1.0).abs() < 1e-5 && n_err < 1e-5 && uv_err < 1e-6 && p_err < 1e-6,
        t!("lesson7-checks-midpoints-have-unit-normals-and-averaged-uvs-3", v1 = edges.len()),
        t!("lesson7-checks-midpoints-have-unit-normals-and-averaged-uvs-4"),
        t!(
            "lesson7-checks-midpoints-have-unit-normals-and-averaged-uvs-5",
            min_len = format!("{:.6}", min_len),
            n_err = format!("{:e}", n_err),
            uv_err = format!("{:e}", uv_err),
            p_err = format!("{:e}", p_err)
        ),
        hint,
    )
}

fn subdivision_alone_keeps_the_silhouette() -> Outcome {
    let sphere = match asset("sphere.obj") {
        Ok(s) => s,
        Err(o) => return o,
    };
    let f = frame((96, 96));
    let (a, b) = (render_phong(&sphere, &f), render_phong(&subdivide_levels(&sphere, 2), &f));
    let (gained, lost) = coverage_changes(&a, &b);
    Outcome::check(
        gained + lost <= 2,
        t!("lesson7-checks-subdivision-alone-keeps-the-silhouette-1", v1 = a.covered_count()),
        t!("lesson7-checks-subdivision-alone-keeps-the-silhouette-2"),
        t!("lesson7-checks-subdivision-alone-keeps-the-silhouette-3", gained = gained, lost = lost),
        t!("lesson7-checks-subdivision-alone-keeps-the-silhouette-4"),
    )
}

fn shader_keeps_the_silhouette_but_true_displacement_changes_it() -> Outcome {
    let (sphere, map) = match (asset("sphere.obj"), bricks()) {
        (Ok(s), Ok(m)) => (s, m),
        (Err(o), _) | (_, Err(o)) => return o,
    };
    let f = frame((96, 96));
    let kn = 0.08;
    let tutor = HeightScale::Tutor { kn: kn * super::shade::view_units_per_model_unit(&f) };
    let bump = render_mapped(&sphere, &map, &f, tutor, Mode::Bump).framebuffer;
    let shader = render_mapped(&sphere, &map, &f, tutor, Mode::ShaderDisplacement).framebuffer;
    let ids_differ = bump.id.iter().zip(&shader.id).filter(|(a, b)| a != b).count();
    let sub = subdivide_levels(&sphere, 2);
    let displaced = match displace(&sub, kn, Seams::Shared, |uv| tutor_height(&map, uv)) {
        Ok(d) => render_phong(&d.mesh, &f),
        Err(e) => {
            return Outcome::check(
                false,
                "sphere.obj",
                "uvs",
                e.to_string(),
                t!("lesson7-checks-shader-keeps-the-silhouette-but-true-displacement-changes-it-1"),
            )
        }
    };
    let (gained, lost) = coverage_changes(&bump, &displaced);
    // Every point moves out by at least kn·h_mortar (h ≈ 0.16) and at most kn·0.8: the disc's
    // area grows by between 2·kn·0.16 and 2·kn·0.8 (+ the square) of its own.
    let area = bump.covered_count() as f32;
    let (low, high) = (area * 2.0 * kn * 0.16 * 0.8, area * ((1.0 + kn * 0.8f32).powi(2) - 1.0) * 1.2);
    let ok_shader = ids_differ == 0;
    let ok_true = (gained as f32) >= low && (gained as f32) <= high && lost <= 2;
    let hint = if !ok_shader {
        t!("lesson7-checks-shader-keeps-the-silhouette-but-true-displacement-changes-it-2")
    } else if (gained as f32) < low {
        t!("lesson7-checks-shader-keeps-the-silhouette-but-true-displacement-changes-it-3")
    } else {
        t!("lesson7-checks-shader-keeps-the-silhouette-but-true-displacement-changes-it-4")
    };
    Outcome::check(
        ok_shader && ok_true,
        t!("lesson7-checks-shader-keeps-the-silhouette-but-true-displacement-changes-it-5", area = area),
        t!(
            "lesson7-checks-shader-keeps-the-silhouette-but-true-displacement-changes-it-6",
            low = format!("{:.0}", low),
            high = format!("{:.0}", high)
        ),
        t!(
            "lesson7-checks-shader-keeps-the-silhouette-but-true-displacement-changes-it-7",
            ids_differ = ids_differ,
            gained = gained,
            lost = lost
        ),
        hint,
    )
}

fn seam_copies_move_together_so_no_crack_opens() -> Outcome {
    let sphere = match asset("sphere.obj") {
        Ok(s) => s,
        Err(o) => return o,
    };
    let ramp = grey_map(64, 4, |i, _| i as f32 / 63.0);
    let sub = subdivide(&sphere);
    let groups = weld(&sub.positions);
    let before = seam_gap(&sub.positions, &groups);
    let kn = 0.1;
    let mut gaps = Vec::new();
    for seams in [Seams::Split, Seams::Shared] {
        match displace(&sub, kn, seams, |uv| tutor_height(&ramp, uv)) {
            Ok(d) => gaps.push((seam_gap(&d.mesh.positions, &groups), edge_sharing(&d.mesh, Some(&groups)))),
            Err(e) => {
                return Outcome::check(
                    false,
                    "sphere.obj",
                    "uvs",
                    e.to_string(),
                    t!("lesson7-checks-seam-copies-move-together-so-no-crack-opens-1"),
                )
            }
        }
    }
    let (split, shared) = (gaps[0].0, gaps[1].0);
    Outcome::check(
        split > 0.5 * kn && shared <= before + 1e-6 && gaps[1].1.watertight(),
        t!("lesson7-checks-seam-copies-move-together-so-no-crack-opens-2"),
        t!(
            "lesson7-checks-seam-copies-move-together-so-no-crack-opens-3",
            kn = kn,
            before = format!("{:e}", before)
        ),
        t!(
            "lesson7-checks-seam-copies-move-together-so-no-crack-opens-4",
            split = format!("{:.4}", split),
            shared = format!("{:e}", shared),
            v3 = gaps[1].1.open
        ),
        t!("lesson7-checks-seam-copies-move-together-so-no-crack-opens-5"),
    )
}

fn course_constants_reproduce_the_games101_displacement_shader() -> Outcome {
    let (sphere, map) = match (asset("sphere.obj"), bricks()) {
        (Ok(s), Ok(m)) => (s, m),
        (Err(o), _) | (_, Err(o)) => return o,
    };
    let f = frame((96, 96));
    let ours = render_mapped(&sphere, &map, &f, HeightScale::Course, Mode::ShaderDisplacement).framebuffer;
    let inputs = Inputs { mesh: &sphere, texture: None, height_map: Some(&map) };
    let theirs = match games101::render(Shader::Displacement, inputs, &f) {
        Ok(r) => r.framebuffer,
        Err(e) => {
            return Outcome::check(
                false,
                "games101::render",
                t!("lesson7-checks-course-constants-reproduce-the-games101-displacement-shader-1"),
                e.to_string(),
                t!("lesson7-checks-course-constants-reproduce-the-games101-displacement-shader-2"),
            )
        }
    };
    let differ = (0..ours.color.len())
        .filter(|&i| {
            let (a, b) = (to_rgb8(ours.color[i]), to_rgb8(theirs.color[i]));
            (0..3).any(|k| a[k].abs_diff(b[k]) > 1)
        })
        .count();
    let ids = ours.id.iter().zip(&theirs.id).filter(|(a, b)| a != b).count();
    Outcome::check(
        differ == 0 && ids == 0,
        t!("lesson7-checks-course-constants-reproduce-the-games101-displacement-shader-3"),
        t!("lesson7-checks-course-constants-reproduce-the-games101-displacement-shader-4"),
        t!(
            "lesson7-checks-course-constants-reproduce-the-games101-displacement-shader-5",
            differ = differ,
            ids = ids
        ),
        t!("lesson7-checks-course-constants-reproduce-the-games101-displacement-shader-6"),
    )
}

fn bump_normal_matches_the_truly_displaced_surface() -> Outcome {
    let plane = match asset("plane.obj") {
        Ok(p) => p,
        Err(o) => return o,
    };
    let ramp = grey_map(256, 4, |i, _| i as f32 / 255.0);
    let kn = 0.1;
    let d = match displace(&plane, kn, Seams::Shared, |uv| tutor_height(&ramp, uv)) {
        Ok(d) => d,
        Err(e) => {
            return Outcome::check(
                false,
                "plane.obj",
                "uvs",
                e.to_string(),
                t!("lesson7-checks-bump-normal-matches-the-truly-displaced-surface-1"),
            )
        }
    };
    let uvs = plane.uvs.as_deref().unwrap_or(&[]);
    // The vertex nearest the plane's centre, uv (0.5, 0.5).
    let centre = (0..uvs.len())
        .min_by(|&a, &b| (uvs[a] - 0.5).length().total_cmp(&(uvs[b] - 0.5).length()))
        .unwrap_or(0);
    let t = plane.triangles.iter().find(|t| t.contains(&(centre as u32))).copied().unwrap_or([0, 1, 2]);
    let Some((dp_du, dp_dv)) =
        triangle_tangents(t.map(|i| plane.positions[i as usize]), t.map(|i| uvs[i as usize]))
    else {
        return Outcome::check(
            false,
            "plane.obj",
            t!("lesson7-checks-bump-normal-matches-the-truly-displaced-surface-2"),
            t!("lesson7-checks-bump-normal-matches-the-truly-displaced-surface-3"),
            t!("lesson7-checks-bump-normal-matches-the-truly-displaced-surface-4"),
        );
    };
    let s =
        SurfacePoint { p: plane.positions[centre], n: plane.normals[centre], uv: uvs[centre], dp_du, dp_dv };
    let bumped = shading_point(&s, &ramp, HeightScale::Tutor { kn }, Mode::Bump).n;
    let truth = d.mesh.normals[centre];
    let angle = angle_deg(bumped, truth);
    Outcome::check(
        angle < 0.2,
        t!("lesson7-checks-bump-normal-matches-the-truly-displaced-surface-5"),
        t!("lesson7-checks-bump-normal-matches-the-truly-displaced-surface-6"),
        t!(
            "lesson7-checks-bump-normal-matches-the-truly-displaced-surface-7",
            angle = format!("{:.3}", angle),
            v2 = format!("{:.3}", angle_deg(truth, s.n)),
            v3 = format!("{:.3}", angle_deg(bumped, s.n))
        ),
        t!("lesson7-checks-bump-normal-matches-the-truly-displaced-surface-8"),
    )
}

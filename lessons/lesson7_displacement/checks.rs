//! The checkpoints of lesson 7, each on a small input with real numbers, and a hint that names
//! the likely mistake.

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
            about: "h ≡ 0: the displacement shader's image equals bump's, true displacement moves no vertex",
            check: zero_height_map_changes_nothing,
        },
        Checkpoint {
            name: "shading_point_moves_along_n_by_kn_times_h",
            about: "(7.1) p' − p = kn·h·n on both height scales (7.5)",
            check: shading_point_moves_along_n_by_kn_times_h,
        },
        Checkpoint {
            name: "displacement_uses_the_unperturbed_normal",
            about: "(7.1) p moves along n even where the bump normal n' is tilted",
            check: displacement_uses_the_unperturbed_normal,
        },
        Checkpoint {
            name: "displaced_vertices_move_by_exactly_kn_h_along_their_normals",
            about: "(7.3) v' − v = kn·h(uv)·n for every vertex of a subdivided torus",
            check: displaced_vertices_move_by_exactly_kn_h_along_their_normals,
        },
        Checkpoint {
            name: "subdivision_keeps_the_mesh_watertight",
            about: "(7.4) every edge shared by two triangles, V' = V + E, T' = 4T",
            check: subdivision_keeps_the_mesh_watertight,
        },
        Checkpoint {
            name: "midpoints_have_unit_normals_and_averaged_uvs",
            about: "(7.4) n_m = normalize(n_a + n_b), uv_m and m the averages",
            check: midpoints_have_unit_normals_and_averaged_uvs,
        },
        Checkpoint {
            name: "subdivision_alone_keeps_the_silhouette",
            about: "(7.4) midpoints lie on the flat triangles: coverage unchanged",
            check: subdivision_alone_keeps_the_silhouette,
        },
        Checkpoint {
            name: "shader_keeps_the_silhouette_but_true_displacement_changes_it",
            about: "(7.1) moves no pixel; (7.3) grows the outline by the expected amount",
            check: shader_keeps_the_silhouette_but_true_displacement_changes_it,
        },
        Checkpoint {
            name: "seam_copies_move_together_so_no_crack_opens",
            about: "uv seam copies move by one shared vector; split, they crack",
            check: seam_copies_move_together_so_no_crack_opens,
        },
        Checkpoint {
            name: "course_constants_reproduce_the_games101_displacement_shader",
            about: "the lesson's course-scale shader equals src/games101.rs's",
            check: course_constants_reproduce_the_games101_displacement_shader,
        },
        Checkpoint {
            name: "bump_normal_matches_the_truly_displaced_surface",
            about: "(7.6) the bump slope equals the slope of the displaced surface",
            check: bump_normal_matches_the_truly_displaced_surface,
        },
    ]
}

fn asset(name: &str) -> Result<Mesh, Outcome> {
    crate::assets::load_mesh(name).map_err(|e| {
        Outcome::check(
            false,
            name,
            "the asset loads",
            e.to_string(),
            "run `cargo run --release --bin make-assets`",
        )
    })
}

fn bricks() -> Result<Texture, Outcome> {
    let name = "bricks_height.png";
    crate::assets::load_texture(name).map_err(|e| {
        Outcome::check(
            false,
            name,
            "the asset loads",
            e.to_string(),
            "run `cargo run --release --bin make-assets`",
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
            return Outcome::check(false, "sphere.obj", "uvs", e.to_string(), "the sphere asset has uvs")
        }
    };
    Outcome::check(
        colour == 0.0 && shader_move == 0.0 && moved == 0.0,
        "sphere.obj, an all-black height map (h = 0), kn = 0.2, 64×64; true displacement of level 1",
        "largest colour difference 0, largest shading-point move 0, largest vertex move 0",
        format!("colour {colour:e}, shading point {shader_move:e}, vertex {moved:e}"),
        "with h = 0 nothing may move: look for an offset that does not vanish with h — heights centred as h − 0.5, kn added instead of multiplied, or the point moved by kn·n alone",
    )
}

fn shading_point_moves_along_n_by_kn_times_h() -> Outcome {
    let grey = 128.0 / 255.0;
    let map = grey_map(4, 4, |_, _| grey);
    let n = Vec3::new(1.0, 2.0, 2.0) / 3.0;
    let s = point(Vec3::new(0.3, -0.2, -9.0), n, Vec2::new(0.4, 0.6), 2.0, 3.0);
    let kn = 0.2;
    let (mut expected_text, mut actual_text, mut worst) = (Vec::new(), Vec::new(), (0.0f32, String::new()));
    for (scale, h, what) in
        [(HeightScale::Tutor { kn }, grey, "tutor"), (HeightScale::Course, 128.0 * 3f32.sqrt(), "course")]
    {
        let moved = shading_point(&s, &map, scale, Mode::ShaderDisplacement).p - s.p;
        let expected = scale.kn() * h * n;
        let error = (moved - expected).length() / expected.length();
        expected_text.push(format!("{what} {:.6}", expected.length()));
        actual_text.push(format!("{what} {:.6} (error {error:.1e})", moved.length()));
        let ratio = moved.length() / expected.length();
        let hint = if (ratio - 255.0).abs() < 1.0 {
            "h taken as the raw 0–255 value where the scale expects 0–1 (7.5)".to_string()
        } else if (ratio - 3f32.sqrt()).abs() < 0.01 || (ratio - 1.0 / 3f32.sqrt()).abs() < 0.01 {
            "h off by √3: the tutor's h is |RGB|/√3, the course's |RGB| on 0–255 (7.5)".to_string()
        } else if moved.length() < 1e-9 {
            "the shading point did not move: p' = p + kn·n·h (7.1) must be the point that is lit".to_string()
        } else {
            format!("on the {what} scale p' − p is {ratio:.4} times kn·h·n: p' = p + kn·n·h(u, v) (7.1), h read at the fragment's uv")
        };
        if error.is_nan() || error >= worst.0 {
            worst = (error, hint);
        }
    }
    Outcome::check(
        worst.0 <= 1e-4,
        "grey texel 128, n = (1, 2, 2)/3; tutor: h = |RGB|/√3 = 0.502, kn = 0.2; course: h = |RGB| on 0–255 = 221.7, kn = 0.1",
        format!("p' − p = kn·h·n, |p' − p|: {} (relative error ≤ 1e-4)", expected_text.join(", ")),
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
        "displaced along the perturbed normal instead of the unperturbed one: (7.1) moves p along the interpolated n; the bump normal n' is only for the lighting (7.2)"
    } else {
        "p' − p must point along the interpolated, unperturbed normal n (7.1)"
    };
    Outcome::check(
        off_n < 0.01 && tilt > 5.0,
        "a ramp height map (h = u), n = (0, 0.6, 0.8), kn = 0.2",
        "p' − p within 0.01° of n, while n' is tilted more than 5° from n",
        format!("p' − p is {off_n:.4}° from n and {off_bumped:.2}° from n'; n' is tilted {tilt:.2}°"),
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
        Err(e) => return Outcome::check(false, "torus.obj", "uvs", e.to_string(), "the torus asset has uvs"),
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
        "moved the vertex but not along its normal (along the position vector, or a recomputed normal?): v' = v + kn·h(uv)·n with the vertex's own n (7.3)"
    } else if max_move > kn {
        "h taken as the raw 0–255 value where the scale expects 0–1: no vertex may move further than kn (7.5)"
    } else {
        "moved along n by the wrong amount: kn·h(uv) with h on the tutor's 0–1 scale, read at the vertex's uv (7.3) (7.5)"
    };
    Outcome::check(
        max_err <= 1e-6 && max_move <= kn,
        format!(
            "torus.obj subdivided once ({} vertices), bricks height map, kn = 0.05, seams split",
            sub.positions.len()
        ),
        "|v' − v − kn·h(uv)·n| ≤ 1e-6 for every vertex, and no move beyond kn (h ≤ 1)",
        format!("largest error {max_err:e}, largest angle to n {max_angle:.4}°, largest move {max_move:.4}"),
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
                format!("octahedron, level {level}"),
                format!("V' = V + E = {}, T' = 4T = {}, every edge shared by two triangles, V − E + T = 2", v + e, 4 * t),
                format!("V' = {v2}, T' = {t2}, {} open and {} over-shared of {e2} edges, V − E + T = {euler}", s.open, s.over_shared),
                "a midpoint made per triangle instead of per edge: the two triangles on an edge must share ONE new vertex, or the edge splits in two and a crack opens",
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
        "octahedron at levels 1–3; sphere.obj (uv seams welded by position) at level 1",
        "V' = V + E at every level, every edge shared by exactly two triangles",
        format!(
            "octahedron V {}; sphere V {} + E {e} = {}, {} of {} welded edges shared by two",
            counts.join(" → "),
            sphere.positions.len(),
            sub.positions.len(),
            welded.shared_by_two,
            welded.edges
        ),
        "on the sphere, seam copies have the same position but different uvs: a watertight split gives seam edges coinciding midpoints",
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
        "normals averaged but not renormalized: |(n_a + n_b)/2| = cos(θ/2) < 1, which darkens the diffuse term at every midpoint (7.4)"
    } else {
        "the midpoint's uv and position are the averages of the edge's two ends (7.4)"
    };
    Outcome::check(
        (min_len - 1.0).abs() < 1e-5 && n_err < 1e-5 && uv_err < 1e-6 && p_err < 1e-6,
        format!("sphere.obj subdivided once: {} midpoints", edges.len()),
        "|n_m| = 1, n_m = normalize(n_a + n_b), uv_m and m the averages (errors < 1e-5)",
        format!("smallest |n_m| {min_len:.6}, errors: normal {n_err:e}, uv {uv_err:e}, position {p_err:e}"),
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
        format!("sphere.obj at 96×96 ({} pixels covered), as loaded and subdivided twice", a.covered_count()),
        "at most 2 pixels of coverage differ (rounding at the outline)",
        format!("{gained} gained, {lost} lost"),
        "midpoints pushed out (normalized onto the sphere, or moved along their normals): subdivision alone must keep each midpoint on its flat edge; the moving is (7.3)'s job",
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
            return Outcome::check(false, "sphere.obj", "uvs", e.to_string(), "the sphere asset has uvs")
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
        "the displacement shader changed which triangle won a pixel: p' may only feed the lighting (7.2); coverage and depth come from the vertices"
    } else if (gained as f32) < low {
        "true displacement grew the outline too little: were the vertices moved (7.3), and by kn·h with h in [0, 1]?"
    } else {
        "true displacement moved the outline too far (or inward): kn·h(uv) along the outward normal, h on the 0–1 scale (7.5)"
    };
    Outcome::check(
        ok_shader && ok_true,
        format!("sphere.obj with the bricks height map, kn = 0.08, 96×96 ({area} pixels covered)"),
        format!(
            "shader: 0 pixels change owner; true (level 2): {low:.0} to {high:.0} pixels gained, ≤ 2 lost"
        ),
        format!("shader: {ids_differ} pixels changed owner; true: {gained} gained, {lost} lost"),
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
                return Outcome::check(false, "sphere.obj", "uvs", e.to_string(), "the sphere asset has uvs")
            }
        }
    }
    let (split, shared) = (gaps[0].0, gaps[1].0);
    Outcome::check(
        split > 0.5 * kn && shared <= before + 1e-6 && gaps[1].1.watertight(),
        "sphere.obj subdivided once, height h = u (0 on one side of the seam, 1 on the other), kn = 0.1",
        format!("split: a crack near kn = {kn}; shared: no wider than before ({before:e}), every welded edge shared by two"),
        format!("split: crack {split:.4}; shared: {shared:e}, {} open edges", gaps[1].1.open),
        "each copy of a seam vertex sampled its own uv and moved alone: give the copies at one position one move (their mean), or the surface tears along the seam",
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
            return Outcome::check(false, "games101::render", "a frame", e.to_string(), "see src/games101.rs")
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
        "sphere.obj with the bricks height map at 96×96: the lesson's course-scale shader and games101::render(displacement)",
        "no pixel differs by more than 1/255, the same triangles win",
        format!("{differ} pixels differ, {ids} pixels won by another triangle"),
        "the course's scale drifted from src/games101.rs: h = |RGB|·255 of the nearest texel, dU = kh·kn·Δh, the frame course_tbn(n), p' = p + kn·n·h",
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
        Err(e) => return Outcome::check(false, "plane.obj", "uvs", e.to_string(), "the plane asset has uvs"),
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
        return Outcome::check(false, "plane.obj", "uv derivatives", "degenerate uvs", "plane.obj's uvs");
    };
    let s =
        SurfacePoint { p: plane.positions[centre], n: plane.normals[centre], uv: uvs[centre], dp_du, dp_dv };
    let bumped = shading_point(&s, &ramp, HeightScale::Tutor { kn }, Mode::Bump).n;
    let truth = d.mesh.normals[centre];
    let angle = angle_deg(bumped, truth);
    Outcome::check(
        angle < 0.2,
        "plane.obj (2 units across, u along +x), height h = u, kn = 0.1: the bump normal at its centre against the normal of the truly displaced plane",
        "within 0.2° of each other",
        format!(
            "{angle:.3}° apart; displaced surface tilted {:.3}°, bump normal {:.3}°",
            angle_deg(truth, s.n),
            angle_deg(bumped, s.n)
        ),
        "the bump slope is rise over run (7.6): kn·Δh divided by the surface length of one texel, |∂p/∂u|/W — not the course's fixed kh = 0.2 (or the true displacement did not move the plane's vertices along n by kn·h)",
    )
}

//! The checkpoints: the rasterizer's uv, depth and weights against the exact ray–plane values,
//! with hints that recognise the usual mistakes by the numbers they produce.

use glam::{Vec2, Vec3};

use super::lines::bend;
use super::measure::{chart_line, measure, Line, PlaneErrors};
use super::model::render_model;
use super::scene::{ground_quad, render, PlaneRender, PlaneScene, Sample, DEFAULT_SIZE};
use crate::lesson::{Checkpoint, Outcome};
use crate::raster::{weights, ClipVertex};
use crate::varyings::{Interpolation, Varyings};

/// The uv tolerance of the corrected uv against the ray–plane value.
const UV_TOL: f64 = 1e-4;
/// The naive uv must be off by more than this somewhere on the quad (it is about 0.36).
const NAIVE_MARGIN: f64 = 0.2;
/// The relative tolerance of the view depth.
const DEPTH_TOL: f64 = 1e-4;

/// The lesson's checkpoints, in teaching order.
pub fn checkpoints() -> Vec<Checkpoint> {
    vec![
        Checkpoint {
            name: "one_over_w_from_the_plane_equation_equals_the_interpolated_one",
            about: "(3.6) on each triangle of the quad, (A·x_ndc + B·y_ndc + C)/D equals α/w0 + β/w1 + γ/w2 (3.5) at 4 screen points, relative 1e-6",
            check: one_over_w_from_the_plane_equation_equals_the_interpolated_one,
        },
        Checkpoint {
            name: "the_swapped_depth_formula_pairs_alpha_with_the_wrong_vertex",
            about: "w = (1, 2, 4), (α, β, γ) = (0.5, 0.3, 0.2): Z = 1/0.7 = 1.428571 (3.3); 1/(α/w2 + β/w1 + γ/w0) = 1/0.475 = 2.105263; at α = 1 it gives w2 = 4, not w0 = 1",
            check: the_swapped_depth_formula_pairs_alpha_with_the_wrong_vertex,
        },
        Checkpoint {
            name: "perspective_correct_uv_matches_the_ray_plane_value",
            about: "(3.2) uv at every covered pixel equals the exact uv of the ray–plane hit, to 1e-4",
            check: perspective_correct_uv_matches_the_ray_plane_value,
        },
        Checkpoint {
            name: "naive_uv_is_off_on_the_grazing_plane",
            about: "(3.1) the screen weights put uv more than 0.2 off somewhere on the grazing quad",
            check: naive_uv_is_off_on_the_grazing_plane,
        },
        Checkpoint {
            name: "interpolated_depth_matches_the_exact_view_depth",
            about: "(3.3) Z = 1/(α/w0+β/w1+γ/w2) equals the ray–plane distance along −z, relative 1e-4",
            check: interpolated_depth_matches_the_exact_view_depth,
        },
        Checkpoint {
            name: "ndc_depth_with_screen_weights_is_exact",
            about: "(3.4) the depth-tested z_ndc equals the hit point's NDC z, to 1e-5",
            check: ndc_depth_with_screen_weights_is_exact,
        },
        Checkpoint {
            name: "both_modes_agree_under_an_orthographic_camera",
            about: "every w is 1 under an orthographic camera, so (3.1) = (3.2) = the exact uv",
            check: both_modes_agree_under_an_orthographic_camera,
        },
        Checkpoint {
            name: "corrected_weights_sum_to_one",
            about: "the weights (3.2) used at every pixel sum to 1, to 1e-5",
            check: corrected_weights_sum_to_one,
        },
        Checkpoint {
            name: "at_the_vertices_both_modes_give_the_vertex_values",
            about: "with (α, β, γ) = (1, 0, 0) etc. both modes return the vertex's own attributes",
            check: at_the_vertices_both_modes_give_the_vertex_values,
        },
        Checkpoint {
            name: "draw_interpolates_with_the_mode_it_is_given",
            about: "draw's Naive gives (3.1) and its PerspectiveCorrect gives (3.2) at every pixel",
            check: draw_interpolates_with_the_mode_it_is_given,
        },
        Checkpoint {
            name: "one_over_w_is_affine_on_screen_but_w_is_not",
            about:
                "(3.5) along a column, exact 1/Z lies on a straight line (1e-9) and Z bends off it by > 5%",
            check: one_over_w_is_affine_on_screen_but_w_is_not,
        },
        Checkpoint {
            name: "corrected_view_position_lies_on_the_pixel_ray",
            about: "on the torus, the corrected p_view projects back into its pixel centre (< 0.01 px)",
            check: corrected_view_position_lies_on_the_pixel_ray,
        },
    ]
}

/// The grazing quad at the lesson's size, rendered with `mode` (uv as colour, no texture).
fn quad(mode: Interpolation) -> (PlaneScene, PlaneRender, PlaneErrors) {
    let (w, h) = DEFAULT_SIZE;
    let scene = PlaneScene::grazing(ground_quad(), w, h);
    let r = render(&scene, None, mode);
    let e = measure(&scene, &r, (512, 512));
    (scene, r, e)
}

fn input(scene: &PlaneScene, e: &PlaneErrors) -> String {
    format!(
        "the 6×6 ground quad (2 triangles) at a grazing angle, {}×{}, all {} covered pixels",
        scene.width, scene.height, e.covered
    )
}

/// What the common mistakes would have given at one pixel, from the clip-space vertices.
struct Suspects {
    /// (3.1): w forced to 1, or the screen weights used.
    naive: Vec2,
    /// Weights α/z_ndc,i instead of α/wi, normalized.
    by_z_ndc: Vec2,
    /// Σ αi·fi/wi without dividing by Σ αi/wi.
    unnormalized: Vec2,
    /// Weights α·wi instead of α/wi, normalized.
    times_w: Vec2,
}

fn suspects(tri: &[ClipVertex; 3], s: &Sample) -> Suspects {
    let b = s.bary_screen;
    let w = Vec3::from_array(tri.map(|v| v.p_clip.w));
    let z_ndc = Vec3::from_array(tri.map(|v| v.p_clip.z / v.p_clip.w));
    let uv = tri.map(|v| v.varyings.uv);
    let blend = |q: Vec3| uv[0] * q.x + uv[1] * q.y + uv[2] * q.z;
    let normalized = |q: Vec3| blend(q / (q.x + q.y + q.z));
    Suspects {
        naive: blend(b),
        by_z_ndc: normalized(b / z_ndc),
        unnormalized: blend(b / w),
        times_w: normalized(b * w),
    }
}

/// The hint for a wrong corrected uv: the suspect that matches, or the general advice.
fn uv_hint(scene: &PlaneScene, r: &PlaneRender, at: (u32, u32)) -> String {
    let general = "the uv is neither (3.2) nor a known mistake: check perspective_weights (varyings.rs) and that prepare keeps inv_w = 1/w of each vertex (src/raster/clip.rs)".to_string();
    let Some(s) = r.at(at.0, at.1) else { return general };
    let tri = scene.clip_triangles()[s.triangle];
    let sus = suspects(&tri, s);
    let found = [
        (sus.naive, "it equals the naive value (3.1): w was forced to 1 (the course's toVector4() trap: Vector4f(x, y, z, 1) drops w) or the screen weights were used"),
        (sus.by_z_ndc, "it matches weights α/z_ndc: divided by z_ndc instead of w (w is the clip w, the view distance; NDC z is already divided)"),
        (sus.unnormalized, "it matches α·f0/w0 + β·f1/w1 + γ·f2/w2 alone: forgot to divide by the sum of the weights α/w0 + β/w1 + γ/w2 (i.e. to multiply by Z, (3.3))"),
        (sus.times_w, "it matches weights α·w: multiplied by w instead of dividing (pass 1/w, the reciprocal, into the weights)"),
    ];
    let best = found.iter().min_by(|a, b| (a.0 - s.uv).length().total_cmp(&(b.0 - s.uv).length()));
    match best {
        Some((value, hint)) if (*value - s.uv).length() < 1e-3 => {
            format!("at pixel ({}, {}) {hint}", at.0, at.1)
        }
        _ => general,
    }
}

/// (3.2) The drawn uv of the perspective-correct mode against the ray–plane value.
pub fn perspective_correct_uv_matches_the_ray_plane_value() -> Outcome {
    let (scene, r, e) = quad(Interpolation::PerspectiveCorrect);
    let passed = e.covered > 0 && e.drawn_max <= UV_TOL;
    Outcome::check(
        passed,
        input(&scene, &e),
        format!("max |uv − uv_exact| ≤ {UV_TOL:e}"),
        format!("max {:.3e} uv at pixel {:?}", e.drawn_max, e.drawn_worst),
        uv_hint(&scene, &r, e.drawn_worst),
    )
}

/// (3.1) The naive uv is visibly wrong on the grazing quad.
pub fn naive_uv_is_off_on_the_grazing_plane() -> Outcome {
    let (scene, _, e) = quad(Interpolation::Naive);
    let passed = e.drawn_max > NAIVE_MARGIN;
    let hint = if e.drawn_max < UV_TOL {
        "the Naive mode matches the exact uv, so it is dividing by w: check that draw uses the screen weights bary_screen for Interpolation::Naive (src/raster/draw.rs)"
    } else {
        "the naive error is smaller than expected: is the camera perspective, and is the quad still two big triangles?"
    };
    Outcome::check(
        passed,
        input(&scene, &e),
        format!("max |uv_naive − uv_exact| > {NAIVE_MARGIN}"),
        format!("max {:.4} uv at pixel {:?} (mean {:.4})", e.drawn_max, e.drawn_worst, e.naive_mean),
        hint,
    )
}

/// (3.3) The view depth against the ray–plane distance.
pub fn interpolated_depth_matches_the_exact_view_depth() -> Outcome {
    let (scene, r, e) = quad(Interpolation::PerspectiveCorrect);
    let passed = e.covered > 0 && e.depth_max_rel <= DEPTH_TOL;
    let mut hint =
        "Z must be 1/(α/w0 + β/w1 + γ/w2) (3.3): check perspective_weights (varyings.rs)".to_string();
    if let (Some(s), Some(exact)) =
        (r.at(e.depth_worst.0, e.depth_worst.1), scene.exact(e.depth_worst.0, e.depth_worst.1))
    {
        let tri = scene.clip_triangles()[s.triangle];
        let w = Vec3::from_array(tri.map(|v| v.p_clip.w));
        let near = |v: f32| (v as f64 - s.view_depth as f64).abs() <= 1e-4 * exact.view_depth;
        if (s.view_depth - 1.0).abs() < 1e-6 {
            hint = "Z is 1: every w was forced to 1 (the course's toVector4() trap: Vector4f(x, y, z, 1) drops w); keep 1/w of each vertex from the divide".into();
        } else if near(s.bary_screen.dot(w)) {
            hint = "Z equals α·w0 + β·w1 + γ·w2: w was interpolated with the screen weights; interpolate 1/w and take the reciprocal (3.3)".into();
        } else if near(1.0 / s.bary_screen.dot(Vec3::from_array(tri.map(|v| v.p_clip.w / v.p_clip.z)))) {
            hint = "Z matches 1/(α/z0 + β/z1 + γ/z2) with NDC z: divided by z_ndc instead of w (3.3)".into();
        } else if near(s.bary_screen.dot(Vec3::ONE / w)) {
            hint =
                "Z equals α/w0 + β/w1 + γ/w2: forgot the reciprocal, Z = 1/(α/w0 + β/w1 + γ/w2) (3.3)".into();
        }
    }
    Outcome::check(
        passed,
        input(&scene, &e),
        format!("max |Z − Z_exact| / Z_exact ≤ {DEPTH_TOL:e}"),
        format!("max {:.3e} at pixel {:?}", e.depth_max_rel, e.depth_worst),
        hint,
    )
}

/// (3.4) The depth-tested NDC z against the hit point's NDC z.
pub fn ndc_depth_with_screen_weights_is_exact() -> Outcome {
    let (scene, r, e) = quad(Interpolation::PerspectiveCorrect);
    let passed = e.covered > 0 && e.z_ndc_max <= 1e-5;
    let mut hint = "z_ndc must be α·z0 + β·z1 + γ·z2 with the screen weights and NDC z of the vertices (3.4): check draw_with (src/raster/draw.rs)".to_string();
    if let Some(s) = r.at(e.z_ndc_worst.0, e.z_ndc_worst.1) {
        let tri = scene.clip_triangles()[s.triangle];
        let z = Vec3::from_array(tri.map(|v| v.p_clip.z / v.p_clip.w));
        let q = s.bary_screen * Vec3::from_array(tri.map(|v| 1.0 / v.p_clip.w));
        if (q.dot(z) / (q.x + q.y + q.z) - s.z_ndc).abs() < 1e-6 {
            hint = "z_ndc was perspective-corrected: NDC z is already divided by w and affine on screen, so it takes the plain screen weights (3.4)".into();
        } else if (s.z_ndc - s.view_depth).abs() < 1e-4 {
            hint = "the depth buffer holds the view depth Z, not z_ndc (3.4)".into();
        }
    }
    Outcome::check(
        passed,
        input(&scene, &e),
        "max |z_ndc − z_ndc_exact| ≤ 1e-5",
        format!("max {:.3e} at pixel {:?}", e.z_ndc_max, e.z_ndc_worst),
        hint,
    )
}

/// Under an orthographic camera w = 1 everywhere: the modes agree, and both are exact.
pub fn both_modes_agree_under_an_orthographic_camera() -> Outcome {
    let (w, h) = DEFAULT_SIZE;
    let scene = PlaneScene::orthographic(ground_quad(), w, h);
    let r = render(&scene, None, Interpolation::PerspectiveCorrect);
    let e = measure(&scene, &r, (512, 512));
    let passed =
        e.covered > 0 && e.naive_vs_correct_max <= 1e-5 && e.drawn_max <= UV_TOL && e.naive_max <= UV_TOL;
    Outcome::check(
        passed,
        format!("the quad under an orthographic camera, {w}×{h}, all {} covered pixels", e.covered),
        "max |uv_naive − uv_correct| ≤ 1e-5, both within 1e-4 of the exact uv",
        format!("|naive − correct| {:.2e}, correct vs exact {:.2e}, naive vs exact {:.2e}", e.naive_vs_correct_max, e.drawn_max, e.naive_max),
        "with every w = 1, (3.2) is (3.1): a difference means the corrected weights are not normalized by their sum, or w is not the clip w (is it taken from z?)",
    )
}

/// The weights a perspective-correct draw used sum to one.
pub fn corrected_weights_sum_to_one() -> Outcome {
    let (scene, _, e) = quad(Interpolation::PerspectiveCorrect);
    Outcome::check(
        e.covered > 0 && e.weight_sum_max <= 1e-5,
        input(&scene, &e),
        "max |Σ weights − 1| ≤ 1e-5",
        format!("max {:.3e}", e.weight_sum_max),
        "the weights Z·(α/w0, β/w1, γ/w2) sum to one only when divided by their sum: forgot to divide by α/w0 + β/w1 + γ/w2 (3.2)",
    )
}

/// At each vertex both modes return that vertex's attributes.
pub fn at_the_vertices_both_modes_give_the_vertex_values() -> Outcome {
    let (w, h) = DEFAULT_SIZE;
    let scene = PlaneScene::grazing(ground_quad(), w, h);
    let mut worst = (0.0f32, String::new());
    for tri in scene.clip_triangles() {
        let inv_w = Vec3::from_array(tri.map(|v| 1.0 / v.p_clip.w));
        let vertices: [Varyings; 3] = tri.map(|v| v.varyings);
        for (i, corner) in [Vec3::X, Vec3::Y, Vec3::Z].into_iter().enumerate() {
            for mode in [Interpolation::Naive, Interpolation::PerspectiveCorrect] {
                let v = Varyings::weighted(&vertices, weights(corner, inv_w, mode));
                let d = (v.uv - vertices[i].uv).length().max((v.p_view - vertices[i].p_view).length());
                if d >= worst.0 {
                    worst = (d, format!("{mode:?} at vertex {i}"));
                }
            }
        }
    }
    Outcome::check(
        worst.0 <= 1e-5,
        "the quad's two triangles, (α, β, γ) = (1, 0, 0), (0, 1, 0), (0, 0, 1), both modes",
        "uv and p_view equal the vertex's, to 1e-5",
        format!("largest difference {:.2e} ({})", worst.0, worst.1),
        "at a vertex the corrected weights are (1/w0, 0, 0)·w0 = (1, 0, 0): a different value means the weights are not divided by their sum, or 1/w belongs to another vertex (order of inv_w)",
    )
}

/// draw's mode switch: the drawn uv is (3.1) for Naive and (3.2) for PerspectiveCorrect.
pub fn draw_interpolates_with_the_mode_it_is_given() -> Outcome {
    let mut worst = (0.0f32, "");
    for (mode, name) in
        [(Interpolation::Naive, "Naive"), (Interpolation::PerspectiveCorrect, "PerspectiveCorrect")]
    {
        let (_, r, _) = quad(mode);
        for (_, _, s) in r.covered() {
            let expected = if mode == Interpolation::Naive { s.uv_naive } else { s.uv_correct };
            let d = (s.uv - expected).length();
            if d >= worst.0 {
                worst = (d, name);
            }
        }
    }
    Outcome::check(
        worst.0 <= 1e-6,
        "the grazing quad drawn with each mode; Fragment::varyings against Fragment::interpolate(mode)",
        "equal to 1e-6",
        format!("largest difference {:.2e} (mode {})", worst.0, worst.1),
        "draw picks its weights by the mode in draw_with (src/raster/draw.rs): are Naive and PerspectiveCorrect swapped, or one mode always used?",
    )
}

/// (3.5) Along a column, the exact 1/Z is affine in screen y and Z is not.
pub fn one_over_w_is_affine_on_screen_but_w_is_not() -> Outcome {
    let (scene, r, _) = quad(Interpolation::PerspectiveCorrect);
    let line = chart_line(&r, false);
    let depths: Vec<(f64, f64)> = line
        .pixels(scene.width, scene.height)
        .into_iter()
        .filter(|&(x, y)| r.at(x, y).is_some())
        .filter_map(|(x, y)| scene.exact(x, y).map(|e| (y as f64 + 0.5, e.view_depth)))
        .collect();
    let Line::Column(x) = line else { unreachable!("chart_line(_, false) is a column") };
    if depths.len() < 3 {
        return Outcome::check(
            false,
            format!("column x = {x}"),
            "covered pixels",
            "fewer than 3",
            "the quad covers too few pixels in this column: is the camera still the lesson's?",
        );
    }
    // (3.5)
    let (inv, z) = (bend(&depths, |_, z| 1.0 / z), bend(&depths, |_, z| z));
    Outcome::check(
        inv <= 1e-9 && z > 0.05,
        format!("the exact view depth at the {} covered pixel centres of column x = {x}", depths.len()),
        "1/Z off the straight line through its ends ≤ 1e-9 of its range, Z off it by > 0.05",
        format!("1/Z {inv:.2e}, Z {z:.3}"),
        "the ray–plane values come from the inverse of clip_from_view: is the projection's w row (0, 0, −1, 0), so that w = −z_view (transform.rs, (1.4))?",
    )
}

/// The corrected view-space position is on the pixel's ray: it projects into the pixel centre.
pub fn corrected_view_position_lies_on_the_pixel_ray() -> Outcome {
    let mesh = match crate::assets::load_mesh("torus.obj") {
        Ok(m) => m,
        Err(e) => {
            return Outcome::check(
                false,
                "assets/torus.obj",
                "a model",
                e.to_string(),
                "the tutor's assets are missing: set TUTOR_ASSETS or run from the source tree",
            )
        }
    };
    let (w, h) = DEFAULT_SIZE;
    let r = render_model(&mesh, w, h);
    let correct = r.covered().map(|s| s.correct_offset_px).fold(0.0, f32::max);
    let naive = r.covered().map(|s| s.naive_offset_px).fold(0.0, f32::max);
    let same =
        r.covered().map(|s| (s.correct_offset_px - s.naive_offset_px).abs()).fold(0.0, f32::max) < 1e-3;
    let hint = if same && naive > 0.01 {
        "the corrected p_view is the naive one: w was forced to 1 (the course's toVector4() trap) or the screen weights were used (3.1)"
    } else {
        "p_view must be interpolated with the corrected weights (3.2): a shading point off the pixel's ray means its weights are not Z·(α/w0, β/w1, γ/w2), e.g. not divided by their sum"
    };
    Outcome::check(
        r.covered().count() > 0 && correct < 0.01,
        format!(
            "assets/torus.obj at {w}×{h}, {} covered pixels: p_view projected with clip_from_view and the viewport",
            r.covered().count()
        ),
        "corrected p_view within 0.01 px of its pixel centre",
        format!("corrected {correct:.4} px, naive {naive:.3} px"),
        hint,
    )
}

/// (3.6) 1/w from the plane of the triangle's clip-space corners is the screen-interpolated
/// 1/w of (3.5): the derivation of why (3.2) works, checked on the lesson's own quad.
pub fn one_over_w_from_the_plane_equation_equals_the_interpolated_one() -> Outcome {
    let scene = PlaneScene::grazing(ground_quad(), DEFAULT_SIZE.0, DEFAULT_SIZE.1);
    let weights_at = [
        Vec3::splat(1.0 / 3.0),
        Vec3::new(0.7, 0.2, 0.1),
        Vec3::new(0.1, 0.1, 0.8),
        Vec3::new(0.25, 0.6, 0.15),
    ];
    let mut worst = 0.0f64;
    let mut shown = Vec::new();
    for tri in scene.clip_triangles() {
        let clip = tri.map(|v| glam::DVec3::new(v.p_clip.x as f64, v.p_clip.y as f64, v.p_clip.w as f64));
        let ndc = clip.map(|c| glam::DVec2::new(c.x / c.z, c.y / c.z));
        for b in weights_at {
            let b = b.as_dvec3();
            // A point given by its screen (NDC) barycentrics, and (3.5) there.
            let p = ndc[0] * b.x + ndc[1] * b.y + ndc[2] * b.z;
            let interpolated = b.x / clip[0].z + b.y / clip[1].z + b.z / clip[2].z;
            let from_plane = super::lines::inv_w_on_plane(clip, p.x, p.y);
            worst = worst.max((from_plane - interpolated).abs() / interpolated.abs());
            if shown.len() < 3 {
                shown.push(format!("({:.3}, {:.3}): {from_plane:.6} vs {interpolated:.6}", p.x, p.y));
            }
        }
    }
    Outcome::check(
        worst < 1e-6,
        "the grazing quad's two triangles, at the screen points with weights (⅓, ⅓, ⅓), (0.7, 0.2, 0.1), (0.1, 0.1, 0.8), (0.25, 0.6, 0.15)",
        "1/w from the plane A·x + B·y + C·w = D through the clip-space corners, (A·x_ndc + B·y_ndc + C)/D, equal to α/w0 + β/w1 + γ/w2, relative 1e-6",
        format!("worst relative difference {worst:.2e}; {}", shown.join(", ")),
        "(3.6) divide the plane equation by w: A·x/w + B·y/w + C = D/w; x/w and y/w are the NDC coordinates, so 1/w is affine on screen",
    )
}

/// The formula as it circulates in students' notes on the assignment,
/// `Z = 1/(α/w[2] + β/w[1] + γ/w[0])`, weights vertex 0's α with vertex 2's w.
pub fn the_swapped_depth_formula_pairs_alpha_with_the_wrong_vertex() -> Outcome {
    let (bary, w) = (Vec3::new(0.5, 0.3, 0.2), Vec3::new(1.0, 2.0, 4.0));
    let z = crate::varyings::perspective_weights(bary, w.recip()).1;
    let swapped = |b: Vec3| 1.0 / (b.x / w.z + b.y / w.y + b.z / w.x);
    let (z_vertex, swapped_vertex) =
        (crate::varyings::perspective_weights(Vec3::X, w.recip()).1, swapped(Vec3::X));
    let ok = (z - 1.0 / 0.7).abs() < 1e-5
        && (swapped(bary) - 1.0 / 0.475).abs() < 1e-5
        && (z_vertex - 1.0).abs() < 1e-6
        && (swapped_vertex - 4.0).abs() < 1e-6;
    Outcome::check(
        ok,
        "w = (1, 2, 4) at vertices 0, 1, 2; (α, β, γ) = (0.5, 0.3, 0.2), and the vertex 0 itself (1, 0, 0)",
        "(3.3): 1/(0.5/1 + 0.3/2 + 0.2/4) = 1/0.7 = 1.428571 and 1 at vertex 0; swapped: 1/(0.5/4 + 0.3/2 + 0.2/1) = 1/0.475 = 2.105263 and 4 at vertex 0",
        format!("(3.3) {z:.6}, at vertex 0 {z_vertex:.6}; swapped {:.6}, at vertex 0 {swapped_vertex:.6}", swapped(bary)),
        "α belongs to vertex 0, so it divides by w0: Z = 1/(α/w0 + β/w1 + γ/w2); the swapped form agrees only where w0 = w2",
    )
}

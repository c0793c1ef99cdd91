//! The checkpoints: the rasterizer's uv, depth and weights against the exact ray–plane values,
//! with hints that recognise the usual mistakes by the numbers they produce.

use crate::t;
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
            about: "lesson3-check-one_over_w_from_the_plane_equation_equals_the_interpolated_one-about",
            check: one_over_w_from_the_plane_equation_equals_the_interpolated_one,
        },
        Checkpoint {
            name: "the_swapped_depth_formula_pairs_alpha_with_the_wrong_vertex",
            about: "lesson3-check-the_swapped_depth_formula_pairs_alpha_with_the_wrong_vertex-about",
            check: the_swapped_depth_formula_pairs_alpha_with_the_wrong_vertex,
        },
        Checkpoint {
            name: "perspective_correct_uv_matches_the_ray_plane_value",
            about: "lesson3-check-perspective_correct_uv_matches_the_ray_plane_value-about",
            check: perspective_correct_uv_matches_the_ray_plane_value,
        },
        Checkpoint {
            name: "naive_uv_is_off_on_the_grazing_plane",
            about: "lesson3-check-naive_uv_is_off_on_the_grazing_plane-about",
            check: naive_uv_is_off_on_the_grazing_plane,
        },
        Checkpoint {
            name: "interpolated_depth_matches_the_exact_view_depth",
            about: "lesson3-check-interpolated_depth_matches_the_exact_view_depth-about",
            check: interpolated_depth_matches_the_exact_view_depth,
        },
        Checkpoint {
            name: "ndc_depth_with_screen_weights_is_exact",
            about: "lesson3-check-ndc_depth_with_screen_weights_is_exact-about",
            check: ndc_depth_with_screen_weights_is_exact,
        },
        Checkpoint {
            name: "both_modes_agree_under_an_orthographic_camera",
            about: "lesson3-check-both_modes_agree_under_an_orthographic_camera-about",
            check: both_modes_agree_under_an_orthographic_camera,
        },
        Checkpoint {
            name: "corrected_weights_sum_to_one",
            about: "lesson3-check-corrected_weights_sum_to_one-about",
            check: corrected_weights_sum_to_one,
        },
        Checkpoint {
            name: "at_the_vertices_both_modes_give_the_vertex_values",
            about: "lesson3-check-at_the_vertices_both_modes_give_the_vertex_values-about",
            check: at_the_vertices_both_modes_give_the_vertex_values,
        },
        Checkpoint {
            name: "draw_interpolates_with_the_mode_it_is_given",
            about: "lesson3-check-draw_interpolates_with_the_mode_it_is_given-about",
            check: draw_interpolates_with_the_mode_it_is_given,
        },
        Checkpoint {
            name: "one_over_w_is_affine_on_screen_but_w_is_not",
            about: "lesson3-check-one_over_w_is_affine_on_screen_but_w_is_not-about",
            check: one_over_w_is_affine_on_screen_but_w_is_not,
        },
        Checkpoint {
            name: "corrected_view_position_lies_on_the_pixel_ray",
            about: "lesson3-check-corrected_view_position_lies_on_the_pixel_ray-about",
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
    t!("lesson3-check-input-1", width = scene.width, height = scene.height, covered = e.covered)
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
    let general = t!("lesson3-check-uv-hint-1");
    let Some(s) = r.at(at.0, at.1) else { return general };
    let tri = scene.clip_triangles()[s.triangle];
    let sus = suspects(&tri, s);
    let found = [
        (sus.naive, t!("lesson3-check-uv-hint-2")),
        (sus.by_z_ndc, t!("lesson3-check-uv-hint-3")),
        (sus.unnormalized, t!("lesson3-check-uv-hint-4")),
        (sus.times_w, t!("lesson3-check-uv-hint-5")),
    ];
    let best = found.iter().min_by(|a, b| (a.0 - s.uv).length().total_cmp(&(b.0 - s.uv).length()));
    match best {
        Some((value, hint)) if (*value - s.uv).length() < 1e-3 => {
            t!("lesson3-check-uv-hint-6", v1 = at.0, v2 = at.1, hint = hint)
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
        t!(
            "lesson3-check-perspective-correct-uv-matches-the-ray-plane-value-1",
            UV_TOL = format!("{:e}", UV_TOL)
        ),
        t!(
            "lesson3-check-perspective-correct-uv-matches-the-ray-plane-value-2",
            drawn_max = format!("{:.3e}", e.drawn_max),
            drawn_worst = format!("{:?}", e.drawn_worst)
        ),
        uv_hint(&scene, &r, e.drawn_worst),
    )
}

/// (3.1) The naive uv is visibly wrong on the grazing quad.
pub fn naive_uv_is_off_on_the_grazing_plane() -> Outcome {
    let (scene, _, e) = quad(Interpolation::Naive);
    let passed = e.drawn_max > NAIVE_MARGIN;
    let hint = if e.drawn_max < UV_TOL {
        t!("lesson3-check-naive-uv-is-off-on-the-grazing-plane-1")
    } else {
        t!("lesson3-check-naive-uv-is-off-on-the-grazing-plane-2")
    };
    Outcome::check(
        passed,
        input(&scene, &e),
        t!("lesson3-check-naive-uv-is-off-on-the-grazing-plane-3", NAIVE_MARGIN = NAIVE_MARGIN),
        t!(
            "lesson3-check-naive-uv-is-off-on-the-grazing-plane-4",
            drawn_max = format!("{:.4}", e.drawn_max),
            drawn_worst = format!("{:?}", e.drawn_worst),
            naive_mean = format!("{:.4}", e.naive_mean)
        ),
        hint,
    )
}

/// (3.3) The view depth against the ray–plane distance.
pub fn interpolated_depth_matches_the_exact_view_depth() -> Outcome {
    let (scene, r, e) = quad(Interpolation::PerspectiveCorrect);
    let passed = e.covered > 0 && e.depth_max_rel <= DEPTH_TOL;
    let mut hint = t!("lesson3-check-interpolated-depth-matches-the-exact-view-depth-1");
    if let (Some(s), Some(exact)) =
        (r.at(e.depth_worst.0, e.depth_worst.1), scene.exact(e.depth_worst.0, e.depth_worst.1))
    {
        let tri = scene.clip_triangles()[s.triangle];
        let w = Vec3::from_array(tri.map(|v| v.p_clip.w));
        let near = |v: f32| (v as f64 - s.view_depth as f64).abs() <= 1e-4 * exact.view_depth;
        if (s.view_depth - 1.0).abs() < 1e-6 {
            hint = t!("lesson3-check-interpolated-depth-matches-the-exact-view-depth-2");
        } else if near(s.bary_screen.dot(w)) {
            hint = t!("lesson3-check-interpolated-depth-matches-the-exact-view-depth-3");
        } else if near(1.0 / s.bary_screen.dot(Vec3::from_array(tri.map(|v| v.p_clip.w / v.p_clip.z)))) {
            hint = t!("lesson3-check-interpolated-depth-matches-the-exact-view-depth-4");
        } else if near(s.bary_screen.dot(Vec3::ONE / w)) {
            hint = t!("lesson3-check-interpolated-depth-matches-the-exact-view-depth-5");
        }
    }
    Outcome::check(
        passed,
        input(&scene, &e),
        t!(
            "lesson3-check-interpolated-depth-matches-the-exact-view-depth-6",
            DEPTH_TOL = format!("{:e}", DEPTH_TOL)
        ),
        t!(
            "lesson3-check-interpolated-depth-matches-the-exact-view-depth-7",
            depth_max_rel = format!("{:.3e}", e.depth_max_rel),
            depth_worst = format!("{:?}", e.depth_worst)
        ),
        hint,
    )
}

/// (3.4) The depth-tested NDC z against the hit point's NDC z.
pub fn ndc_depth_with_screen_weights_is_exact() -> Outcome {
    let (scene, r, e) = quad(Interpolation::PerspectiveCorrect);
    let passed = e.covered > 0 && e.z_ndc_max <= 1e-5;
    let mut hint = t!("lesson3-check-ndc-depth-with-screen-weights-is-exact-1");
    if let Some(s) = r.at(e.z_ndc_worst.0, e.z_ndc_worst.1) {
        let tri = scene.clip_triangles()[s.triangle];
        let z = Vec3::from_array(tri.map(|v| v.p_clip.z / v.p_clip.w));
        let q = s.bary_screen * Vec3::from_array(tri.map(|v| 1.0 / v.p_clip.w));
        if (q.dot(z) / (q.x + q.y + q.z) - s.z_ndc).abs() < 1e-6 {
            hint = t!("lesson3-check-ndc-depth-with-screen-weights-is-exact-2");
        } else if (s.z_ndc - s.view_depth).abs() < 1e-4 {
            hint = t!("lesson3-check-ndc-depth-with-screen-weights-is-exact-3");
        }
    }
    Outcome::check(
        passed,
        input(&scene, &e),
        t!("lesson3-check-ndc-depth-with-screen-weights-is-exact-4"),
        t!(
            "lesson3-check-ndc-depth-with-screen-weights-is-exact-5",
            z_ndc_max = format!("{:.3e}", e.z_ndc_max),
            z_ndc_worst = format!("{:?}", e.z_ndc_worst)
        ),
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
        t!(
            "lesson3-check-both-modes-agree-under-an-orthographic-camera-1",
            w = w,
            h = h,
            covered = e.covered
        ),
        t!("lesson3-check-both-modes-agree-under-an-orthographic-camera-2"),
        t!(
            "lesson3-check-both-modes-agree-under-an-orthographic-camera-3",
            naive_vs_correct_max = format!("{:.2e}", e.naive_vs_correct_max),
            drawn_max = format!("{:.2e}", e.drawn_max),
            naive_max = format!("{:.2e}", e.naive_max)
        ),
        t!("lesson3-check-both-modes-agree-under-an-orthographic-camera-4"),
    )
}

/// The weights a perspective-correct draw used sum to one.
pub fn corrected_weights_sum_to_one() -> Outcome {
    let (scene, _, e) = quad(Interpolation::PerspectiveCorrect);
    Outcome::check(
        e.covered > 0 && e.weight_sum_max <= 1e-5,
        input(&scene, &e),
        t!("lesson3-check-corrected-weights-sum-to-one-1"),
        t!(
            "lesson3-check-corrected-weights-sum-to-one-2",
            weight_sum_max = format!("{:.3e}", e.weight_sum_max)
        ),
        t!("lesson3-check-corrected-weights-sum-to-one-3"),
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
                    worst = (
                        d,
                        t!(
                            "lesson3-check-at-the-vertices-both-modes-give-the-vertex-values-1",
                            mode = format!("{:?}", mode),
                            i = i
                        ),
                    );
                }
            }
        }
    }
    Outcome::check(
        worst.0 <= 1e-5,
        t!("lesson3-check-at-the-vertices-both-modes-give-the-vertex-values-2"),
        t!("lesson3-check-at-the-vertices-both-modes-give-the-vertex-values-3"),
        t!(
            "lesson3-check-at-the-vertices-both-modes-give-the-vertex-values-4",
            v1 = format!("{:.2e}", worst.0),
            v2 = worst.1
        ),
        t!("lesson3-check-at-the-vertices-both-modes-give-the-vertex-values-5"),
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
        t!("lesson3-check-draw-interpolates-with-the-mode-it-is-given-1"),
        t!("lesson3-check-draw-interpolates-with-the-mode-it-is-given-2"),
        t!(
            "lesson3-check-draw-interpolates-with-the-mode-it-is-given-3",
            v1 = format!("{:.2e}", worst.0),
            v2 = worst.1
        ),
        t!("lesson3-check-draw-interpolates-with-the-mode-it-is-given-4"),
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
            t!("lesson3-check-one-over-w-is-affine-on-screen-but-w-is-not-1", x = x),
            t!("lesson3-check-one-over-w-is-affine-on-screen-but-w-is-not-2"),
            t!("lesson3-check-one-over-w-is-affine-on-screen-but-w-is-not-3"),
            t!("lesson3-check-one-over-w-is-affine-on-screen-but-w-is-not-4"),
        );
    }
    // (3.5)
    let (inv, z) = (bend(&depths, |_, z| 1.0 / z), bend(&depths, |_, z| z));
    Outcome::check(
        inv <= 1e-9 && z > 0.05,
        t!("lesson3-check-one-over-w-is-affine-on-screen-but-w-is-not-5", v1 = depths.len(), x = x),
        t!("lesson3-check-one-over-w-is-affine-on-screen-but-w-is-not-6"),
        t!(
            "lesson3-check-one-over-w-is-affine-on-screen-but-w-is-not-7",
            inv = format!("{:.2e}", inv),
            z = format!("{:.3}", z)
        ),
        t!("lesson3-check-one-over-w-is-affine-on-screen-but-w-is-not-8"),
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
                t!("lesson3-check-corrected-view-position-lies-on-the-pixel-ray-1"),
                e.to_string(),
                t!("lesson3-check-corrected-view-position-lies-on-the-pixel-ray-2"),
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
        t!("lesson3-check-corrected-view-position-lies-on-the-pixel-ray-3")
    } else {
        t!("lesson3-check-corrected-view-position-lies-on-the-pixel-ray-4")
    };
    Outcome::check(
        r.covered().count() > 0 && correct < 0.01,
        t!(
            "lesson3-check-corrected-view-position-lies-on-the-pixel-ray-5",
            w = w,
            h = h,
            v3 = r.covered().count()
        ),
        t!("lesson3-check-corrected-view-position-lies-on-the-pixel-ray-6"),
        t!(
            "lesson3-check-corrected-view-position-lies-on-the-pixel-ray-7",
            correct = format!("{:.4}", correct),
            naive = format!("{:.3}", naive)
        ),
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
                shown.push(t!(
                    "lesson3-check-one-over-w-from-the-plane-equation-equals-the-interpolated-one-1",
                    x = format!("{:.3}", p.x),
                    y = format!("{:.3}", p.y),
                    from_plane = format!("{:.6}", from_plane),
                    interpolated = format!("{:.6}", interpolated)
                ));
            }
        }
    }
    Outcome::check(
        worst < 1e-6,
        t!("lesson3-check-one-over-w-from-the-plane-equation-equals-the-interpolated-one-2"),
        t!("lesson3-check-one-over-w-from-the-plane-equation-equals-the-interpolated-one-3"),
        t!(
            "lesson3-check-one-over-w-from-the-plane-equation-equals-the-interpolated-one-4",
            worst = format!("{:.2e}", worst),
            v2 = shown.join(", ")
        ),
        t!("lesson3-check-one-over-w-from-the-plane-equation-equals-the-interpolated-one-5"),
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
        t!("lesson3-check-the-swapped-depth-formula-pairs-alpha-with-the-wrong-vertex-1"),
        t!("lesson3-check-the-swapped-depth-formula-pairs-alpha-with-the-wrong-vertex-2"),
        t!(
            "lesson3-check-the-swapped-depth-formula-pairs-alpha-with-the-wrong-vertex-3",
            z = format!("{:.6}", z),
            z_vertex = format!("{:.6}", z_vertex),
            v3 = format!("{:.6}", swapped(bary)),
            swapped_vertex = format!("{:.6}", swapped_vertex)
        ),
        t!("lesson3-check-the-swapped-depth-formula-pairs-alpha-with-the-wrong-vertex-4"),
    )
}

//! Learner mode: every lesson's exercise checks pass with the reference functions, catch
//! deliberately wrong implementations — written here, independently of the hints' own
//! suspects — with the hint that names the mistake, draw the mistake where it shows, and
//! report the shipped `todo!()` stubs as "not written yet" without a panic trace.

use std::path::PathBuf;
use std::process::Command;

use glam::{Mat3, Mat4, Vec2, Vec3, Vec4};
use tutor::learner::{Functions, Mine};
use tutor::lesson::RunContext;
use tutor::practice::{attempt, comparison_figure, picture_within, Caught, Report, State, Verdict};
use tutor::shading::Light;
use tutor::{lessons, Lesson};

fn lesson(id: &str) -> &'static dyn Lesson {
    lessons::find(id).unwrap()
}

/// The checks of lesson `id` with `functions` for that lesson's stages.
fn report(id: &str, functions: Functions) -> Report {
    let l = lesson(id);
    Report::run(&l.exercise(), &Mine::lesson(functions, l.number()))
}

/// `imp` fails at least one check of `id`, and the first failing check's hint contains `phrase`.
fn assert_caught(id: &str, imp: Functions, phrase: &str) {
    let r = report(id, imp);
    let (check, verdict) =
        r.first_failure().unwrap_or_else(|| panic!("{id}: {} passes every check", imp.label));
    match verdict {
        Verdict::Ran(o) => assert!(
            o.hint.contains(phrase),
            "{id}: {} fails {} with the hint\n  {}\nwhich does not name the mistake ('{phrase}')",
            imp.label,
            check.name,
            o.hint
        ),
        Verdict::Stopped(c) => panic!("{id}: {} stopped in {}: {}", imp.label, check.name, c.message()),
    }
}

/// The reference's functions, to replace one of them with a mistake.
fn wrong(label: &'static str) -> Functions {
    Functions::reference(label)
}

#[test]
fn the_reference_passes_every_exercise_check() {
    for l in lessons::all() {
        let r = Report::run(&l.exercise(), &tutor::Reference);
        assert!(r.results.len() >= 3, "{}: only {} exercise checks", l.id(), r.results.len());
        if let Some((c, v)) = r.first_failure() {
            panic!("{}: the reference fails {}: {v:?}", l.id(), c.name);
        }
        assert_eq!(r.state(), State::Passing);
    }
}

// Lesson 1 ------------------------------------------------------------------------------

fn viewport_upside_down(w: u32, h: u32) -> Mat4 {
    let (w, h) = (w as f32, h as f32);
    Mat4::from_cols(
        Vec4::new(w / 2.0, 0.0, 0.0, 0.0),
        Vec4::new(0.0, -h / 2.0, 0.0, 0.0),
        Vec4::Z,
        Vec4::new(w / 2.0, h / 2.0, 0.0, 1.0),
    )
}

fn viewport_typed_as_rows(w: u32, h: u32) -> Mat4 {
    let (w, h) = (w as f32, h as f32);
    // Rows typed into a constructor that takes columns.
    Mat4::from_cols_array_2d(&[
        [w / 2.0, 0.0, 0.0, w / 2.0],
        [0.0, h / 2.0, 0.0, h / 2.0],
        [0.0, 0.0, 1.0, 0.0],
        [0.0, 0.0, 0.0, 1.0],
    ])
}

/// glFrustum's symmetric matrix written out, with half-height `t`, the sign of its z row and
/// its bottom row given, so that each wrong version changes one thing.
fn frustum_matrix(aspect: f32, n: f32, f: f32, t: f32, z_sign: f32, w_row: Vec4) -> Mat4 {
    let r = t * aspect;
    Mat4::from_cols(
        Vec4::new(n / r, 0.0, 0.0, w_row.x),
        Vec4::new(0.0, n / t, 0.0, w_row.y),
        Vec4::new(0.0, 0.0, z_sign * -(f + n) / (f - n), w_row.z),
        Vec4::new(0.0, 0.0, z_sign * -2.0 * f * n / (f - n), w_row.w),
    )
}

fn perspective_reversed_depth(fov: f32, aspect: f32, n: f32, f: f32) -> Mat4 {
    let t = n * (fov / 2.0).to_radians().tan();
    frustum_matrix(aspect, n, f, t, -1.0, Vec4::new(0.0, 0.0, -1.0, 0.0))
}

fn perspective_w_forced_to_one(fov: f32, aspect: f32, n: f32, f: f32) -> Mat4 {
    let t = n * (fov / 2.0).to_radians().tan();
    frustum_matrix(aspect, n, f, t, 1.0, Vec4::W)
}

fn perspective_fov_in_degrees(fov: f32, aspect: f32, n: f32, f: f32) -> Mat4 {
    let t = n * (fov / 2.0).tan();
    frustum_matrix(aspect, n, f, t, 1.0, Vec4::new(0.0, 0.0, -1.0, 0.0))
}

#[test]
fn lesson1_catches_an_upside_down_viewport() {
    assert_caught(
        "lesson1",
        Functions { viewport: Some(viewport_upside_down), ..wrong("upside-down") },
        "upside-down image",
    );
}

#[test]
fn lesson1_catches_a_viewport_typed_row_by_row() {
    assert_caught(
        "lesson1",
        Functions { viewport: Some(viewport_typed_as_rows), ..wrong("rows") },
        "transposed",
    );
}

#[test]
fn lesson1_catches_a_reversed_depth_projection() {
    assert_caught(
        "lesson1",
        Functions { perspective: Some(perspective_reversed_depth), ..wrong("reversed depth") },
        "depth is reversed",
    );
}

#[test]
fn lesson1_catches_w_forced_to_one() {
    assert_caught(
        "lesson1",
        Functions { perspective: Some(perspective_w_forced_to_one), ..wrong("w = 1") },
        "w is 1",
    );
}

#[test]
fn lesson1_catches_the_field_of_view_in_degrees() {
    assert_caught(
        "lesson1",
        Functions { perspective: Some(perspective_fov_in_degrees), ..wrong("degrees") },
        "in degrees",
    );
}

// Lesson 2 ------------------------------------------------------------------------------

fn edge(a: Vec2, b: Vec2, p: Vec2) -> f32 {
    (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x)
}

fn bary_not_divided(t: [Vec2; 3], p: Vec2) -> Vec3 {
    Vec3::new(edge(t[1], t[2], p), edge(t[2], t[0], p), edge(t[0], t[1], p))
}

fn signed_edges(t: [Vec2; 3], p: Vec2) -> Vec3 {
    bary_not_divided(t, p) * edge(t[0], t[1], t[2]).signum()
}

fn inside_inclusive(t: [Vec2; 3], p: Vec2) -> bool {
    signed_edges(t, p).min_element() >= 0.0
}

fn inside_counter_clockwise_only(t: [Vec2; 3], p: Vec2) -> bool {
    let e = bary_not_divided(t, p);
    e.min_element() > 0.0
        || (e.min_element() == 0.0 && inside_inclusive(t, p) && edge(t[0], t[1], t[2]) > 0.0)
}

fn depth_reversed(z: f32, stored: f32) -> bool {
    z > stored || stored.is_infinite()
}

#[test]
fn lesson2_catches_barycentrics_not_divided_by_the_area() {
    assert_caught(
        "lesson2",
        Functions { barycentric: Some(bary_not_divided), ..wrong("no area") },
        "doubled area",
    );
}

#[test]
fn lesson2_catches_ties_on_every_edge() {
    assert_caught("lesson2", Functions { inside: Some(inside_inclusive), ..wrong(">= 0") }, "double hits");
}

#[test]
fn lesson2_catches_counter_clockwise_only_coverage() {
    assert_caught(
        "lesson2",
        Functions { inside: Some(inside_counter_clockwise_only), ..wrong("ccw only") },
        "only counter-clockwise",
    );
}

#[test]
fn lesson2_catches_a_reversed_depth_test() {
    assert_caught(
        "lesson2",
        Functions { depth_test: Some(depth_reversed), ..wrong("reversed") },
        "reversed depth test",
    );
}

// Lesson 3 ------------------------------------------------------------------------------

fn weights_w_forced_to_one(b: Vec3, _w: Vec3) -> Vec3 {
    // The course's toVector4(): every w is 1, so b / 1 / (sum of b) = b.
    let w = Vec3::ONE;
    let q = b / w;
    q / (q.x + q.y + q.z)
}

fn weights_not_normalized(b: Vec3, w: Vec3) -> Vec3 {
    Vec3::new(b.x / w.x, b.y / w.y, b.z / w.z)
}

fn weights_times_w(b: Vec3, w: Vec3) -> Vec3 {
    let q = Vec3::new(b.x * w.x, b.y * w.y, b.z * w.z);
    q / (q.x + q.y + q.z)
}

#[test]
fn lesson3_catches_w_forced_to_one() {
    assert_caught(
        "lesson3",
        Functions { perspective_weights: Some(weights_w_forced_to_one), ..wrong("w = 1") },
        "w was forced to 1",
    );
}

#[test]
fn lesson3_catches_weights_that_are_not_normalized() {
    assert_caught(
        "lesson3",
        Functions { perspective_weights: Some(weights_not_normalized), ..wrong("not normalized") },
        "divide them by their sum",
    );
}

#[test]
fn lesson3_catches_weights_multiplied_by_w() {
    assert_caught(
        "lesson3",
        Functions { perspective_weights: Some(weights_times_w), ..wrong("× w") },
        "multiplied by w",
    );
}

// Lesson 4 ------------------------------------------------------------------------------

fn diffuse_no_clamp(kd: Vec3, light: &Light, p: Vec3, n: Vec3) -> Vec3 {
    let d = light.position - p;
    kd * light.intensity / d.length_squared() * n.dot(d.normalize())
}

fn diffuse_over_r(kd: Vec3, light: &Light, p: Vec3, n: Vec3) -> Vec3 {
    let d = light.position - p;
    kd * light.intensity / d.length() * n.dot(d.normalize()).max(0.0)
}

fn specular_half_not_normalized(ks: Vec3, e: f32, light: &Light, p: Vec3, n: Vec3, eye: Vec3) -> Vec3 {
    let d = light.position - p;
    let h = d.normalize() + (eye - p).normalize();
    ks * light.intensity / d.length_squared() * n.dot(h).max(0.0).powf(e)
}

fn specular_phong(ks: Vec3, e: f32, light: &Light, p: Vec3, n: Vec3, eye: Vec3) -> Vec3 {
    let d = light.position - p;
    let l = d.normalize();
    let r = 2.0 * n.dot(l) * n - l;
    ks * light.intensity / d.length_squared() * r.dot((eye - p).normalize()).max(0.0).powf(e)
}

#[test]
fn lesson4_catches_a_missing_max() {
    assert_caught(
        "lesson4",
        Functions { diffuse: Some(diffuse_no_clamp), ..wrong("no max") },
        "missing max(0, ·)",
    );
}

#[test]
fn lesson4_catches_r_instead_of_r_squared() {
    assert_caught(
        "lesson4",
        Functions { diffuse: Some(diffuse_over_r), ..wrong("I/r") },
        "divided by r instead of r²",
    );
}

#[test]
fn lesson4_catches_an_unnormalized_half_vector() {
    assert_caught(
        "lesson4",
        Functions { specular: Some(specular_half_not_normalized), ..wrong("l + v") },
        "not normalized",
    );
}

#[test]
fn lesson4_catches_phong_instead_of_blinn_phong() {
    assert_caught(
        "lesson4",
        Functions { specular: Some(specular_phong), ..wrong("phong") },
        "reflect vector",
    );
}

// Lesson 5 ------------------------------------------------------------------------------

fn index_v_not_flipped(uv: Vec2, w: u32, h: u32) -> (u32, u32) {
    let (u, v) = (uv.x.clamp(0.0, 1.0), uv.y.clamp(0.0, 1.0));
    (((u * w as f32) as u32).min(w - 1), ((v * h as f32) as u32).min(h - 1))
}

fn index_not_clamped(uv: Vec2, w: u32, h: u32) -> (u32, u32) {
    ((uv.x * w as f32).floor() as u32, ((1.0 - uv.y) * h as f32).floor() as u32)
}

fn index_rounded(uv: Vec2, w: u32, h: u32) -> (u32, u32) {
    let (u, v) = (uv.x.clamp(0.0, 1.0), uv.y.clamp(0.0, 1.0));
    (((u * w as f32).round() as u32).min(w - 1), (((1.0 - v) * h as f32).round() as u32).min(h - 1))
}

#[test]
fn lesson5_catches_v_not_flipped() {
    assert_caught(
        "lesson5",
        Functions { texel_index: Some(index_v_not_flipped), ..wrong("v") },
        "v is not flipped",
    );
}

#[test]
fn lesson5_catches_uv_not_clamped() {
    assert_caught(
        "lesson5",
        Functions { texel_index: Some(index_not_clamped), ..wrong("clamp") },
        "uv is not clamped",
    );
}

#[test]
fn lesson5_catches_rounding_instead_of_floor() {
    assert_caught(
        "lesson5",
        Functions { texel_index: Some(index_rounded), ..wrong("round") },
        "rounded instead of floor",
    );
}

// Lesson 6 ------------------------------------------------------------------------------

fn course_t(n: Vec3) -> Vec3 {
    let s = (n.x * n.x + n.z * n.z).sqrt();
    Vec3::new(n.x * n.y / s, s, n.z * n.y / s)
}

fn tbn_as_rows(n: Vec3) -> Mat3 {
    let t = if n.x == 0.0 && n.z == 0.0 { Vec3::X } else { course_t(n) };
    let b = n.cross(t);
    Mat3::from_cols_array_2d(&[[t.x, b.x, n.x], [t.y, b.y, n.y], [t.z, b.z, n.z]])
}

fn tbn_t_cross_n(n: Vec3) -> Mat3 {
    let t = if n.x == 0.0 && n.z == 0.0 { Vec3::X } else { course_t(n) };
    Mat3::from_cols(t, t.cross(n), n)
}

fn tbn_without_the_pole_guard(n: Vec3) -> Mat3 {
    let t = course_t(n);
    Mat3::from_cols(t, n.cross(t), n)
}

fn normal_signs_flipped(tbn: Mat3, d_u: f32, d_v: f32) -> Vec3 {
    (tbn * Vec3::new(d_u, d_v, 1.0)).normalize()
}

#[test]
fn lesson6_catches_the_tbn_filled_as_rows() {
    assert_caught("lesson6", Functions { tbn: Some(tbn_as_rows), ..wrong("rows") }, "filled as rows");
}

#[test]
fn lesson6_catches_b_equals_t_cross_n() {
    assert_caught("lesson6", Functions { tbn: Some(tbn_t_cross_n), ..wrong("t × n") }, "b = t × n");
}

#[test]
fn lesson6_catches_nan_at_the_poles() {
    assert_caught(
        "lesson6",
        Functions { tbn: Some(tbn_without_the_pole_guard), ..wrong("pole") },
        "NaN at the pole",
    );
}

#[test]
fn lesson6_catches_ln_without_minus_signs() {
    assert_caught(
        "lesson6",
        Functions { perturbed_normal: Some(normal_signs_flipped), ..wrong("signs") },
        "with minus signs",
    );
}

// Lesson 7 ------------------------------------------------------------------------------

fn displaced_along_the_bumped_normal(p: Vec3, _n: Vec3, n_bumped: Vec3, kn: f32, h: f32) -> Vec3 {
    p + kn * h * n_bumped
}

fn displaced_without_kn(p: Vec3, n: Vec3, _n_bumped: Vec3, _kn: f32, h: f32) -> Vec3 {
    p + h * n
}

#[test]
fn lesson7_catches_the_displacement_along_the_perturbed_normal() {
    assert_caught(
        "lesson7",
        Functions { displaced_point: Some(displaced_along_the_bumped_normal), ..wrong("n'") },
        "uses the perturbed normal",
    );
}

#[test]
fn lesson7_catches_a_missing_kn() {
    assert_caught(
        "lesson7",
        Functions { displaced_point: Some(displaced_without_kn), ..wrong("no kn") },
        "kn is missing",
    );
}

// The stubs, panics and pictures --------------------------------------------------------

fn panics(_: Vec3, _: Vec3) -> Vec3 {
    let v: Vec<f32> = Vec::new();
    Vec3::splat(v[3])
}

#[test]
fn a_panic_in_the_code_under_test_is_caught_with_its_place() {
    let imp = Functions { perspective_weights: Some(panics), ..wrong("panics") };
    let r = report("lesson3", imp);
    let Some((_, Verdict::Stopped(Caught::Panicked { message, location }))) = r.first_failure() else {
        panic!("expected a caught panic, got {:?}", r.first_failure().map(|f| &f.1))
    };
    assert!(message.contains("index out of bounds"), "{message}");
    assert!(location.starts_with("tests/practice.rs:"), "{location}");
    assert_eq!(r.state(), State::Failing);
    // Panics outside attempt() still reach the usual hook (and this test's harness).
    assert!(std::panic::catch_unwind(|| panics(Vec3::ZERO, Vec3::ZERO)).is_err());
    assert_eq!(attempt(|| 7), Ok(7));
}

/// The comparison figure of a wrong implementation shows the mistake; of the reference, none.
#[test]
fn the_comparison_figure_shows_where_a_mistake_differs() {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("practice");
    std::fs::create_dir_all(&dir).unwrap();
    let ctx = RunContext { size: Some((160, 120)), ..RunContext::default() };
    let cases: [(&str, Functions); 7] = [
        ("lesson1", Functions { viewport: Some(viewport_upside_down), ..wrong("upside-down") }),
        ("lesson2", Functions { inside: Some(inside_counter_clockwise_only), ..wrong("ccw only") }),
        ("lesson3", Functions { perspective_weights: Some(weights_w_forced_to_one), ..wrong("w = 1") }),
        ("lesson4", Functions { diffuse: Some(diffuse_over_r), ..wrong("I/r") }),
        ("lesson5", Functions { texel_index: Some(index_v_not_flipped), ..wrong("v") }),
        ("lesson6", Functions { tbn: Some(tbn_as_rows), ..wrong("rows") }),
        ("lesson7", Functions { displaced_point: Some(displaced_along_the_bumped_normal), ..wrong("n'") }),
    ];
    for (id, imp) in cases {
        let l = lesson(id);
        let limit = std::time::Duration::from_secs(60);
        let theirs = picture_within(l, Mine::lesson(imp, l.number()), &ctx, limit).unwrap();
        let (fig, stopped) = comparison_figure(l, theirs, imp.label, &ctx).unwrap();
        assert!(stopped.is_ok());
        if let tutor::lesson::Picture::Png(img) = &fig.picture {
            img.save(dir.join(format!("{id}_{}.png", imp.label.replace(['/', ' ', '\''], "_")))).unwrap();
        }
        let differing = fig.numbers.iter().find(|n| n.name == "pixels that differ at all").unwrap();
        let count: usize = differing.value.parse().unwrap();
        assert!(count >= 20, "{id}: {} differs from the reference in only {count} pixels", imp.label);
        let reference =
            picture_within(l, Mine::lesson(Functions::reference("reference"), l.number()), &ctx, limit);
        let (same, _) = comparison_figure(l, reference.unwrap(), "reference", &ctx).unwrap();
        let psnr = same.numbers.iter().find(|n| n.name == "PSNR yours vs reference").unwrap();
        assert!(psnr.value.starts_with('∞'), "{id}: the reference against itself gives {}", psnr.value);
    }
}

fn tutor(args: &[&str], state: &std::path::Path) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_tutor")).args(args).env("TUTOR_STATE", state).output().unwrap()
}

#[test]
fn list_shows_each_lessons_state_from_the_progress_file() {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("practice-list");
    std::fs::create_dir_all(&dir).unwrap();
    let state = dir.join("progress.json");
    std::fs::write(
        &state,
        r#"{"lesson2": {"state": "failing", "passed": 2, "total": 5},
            "lesson3": {"state": "passing", "passed": 4, "total": 4}}"#,
    )
    .unwrap();
    let out = tutor(&["list"], &state);
    let stdout = String::from_utf8_lossy(&out.stdout);
    let line = |id: &str| stdout.lines().find(|l| l.starts_with(id)).unwrap().to_string();
    assert!(line("lesson1").ends_with("not started"), "{stdout}");
    assert!(line("lesson2").ends_with("failing 2/5"), "{stdout}");
    assert!(line("lesson3").ends_with("passing"), "{stdout}");
    // A damaged file reads as no progress, not as an error.
    std::fs::write(&state, "{not json").unwrap();
    let out = tutor(&["list"], &state);
    assert!(out.status.success());
    assert!(String::from_utf8_lossy(&out.stdout).lines().nth(3).unwrap().ends_with("not started"));
}

// More of the named mistakes, one test each -------------------------------------------------

fn viewport_without_offset(w: u32, h: u32) -> Mat4 {
    Mat4::from_scale(Vec3::new(w as f32 / 2.0, h as f32 / 2.0, 1.0))
}

fn bary_rotated(t: [Vec2; 3], p: Vec2) -> Vec3 {
    let a = edge(t[0], t[1], t[2]);
    Vec3::new(edge(t[2], t[0], p), edge(t[0], t[1], p), edge(t[1], t[2], p)) / a
}

fn specular_view_flipped(ks: Vec3, e: f32, light: &Light, p: Vec3, n: Vec3, eye: Vec3) -> Vec3 {
    let d = light.position - p;
    let h = (d.normalize() + (p - eye).normalize()).normalize();
    ks * light.intensity / d.length_squared() * n.dot(h).max(0.0).powf(e)
}

fn index_scaled_by_w_minus_one(uv: Vec2, w: u32, h: u32) -> (u32, u32) {
    let (u, v) = (uv.x.clamp(0.0, 1.0), uv.y.clamp(0.0, 1.0));
    ((u * (w - 1) as f32) as u32, ((1.0 - v) * (h - 1) as f32) as u32)
}

fn normal_not_normalized(tbn: Mat3, d_u: f32, d_v: f32) -> Vec3 {
    tbn * Vec3::new(-d_u, -d_v, 1.0)
}

fn displaced_inward(p: Vec3, n: Vec3, _n_bumped: Vec3, kn: f32, h: f32) -> Vec3 {
    p - n * (kn * h)
}

#[test]
fn lesson1_catches_a_viewport_without_its_translation() {
    assert_caught(
        "lesson1",
        Functions { viewport: Some(viewport_without_offset), ..wrong("no offset") },
        "translation",
    );
}

#[test]
fn lesson2_catches_rotated_barycentrics() {
    assert_caught("lesson2", Functions { barycentric: Some(bary_rotated), ..wrong("rotated") }, "rotated");
}

#[test]
fn lesson4_catches_the_view_vector_pointing_away_from_the_eye() {
    assert_caught(
        "lesson4",
        Functions { specular: Some(specular_view_flipped), ..wrong("p − eye") },
        "toward the eye",
    );
}

#[test]
fn lesson5_catches_scaling_by_w_minus_one() {
    assert_caught(
        "lesson5",
        Functions { texel_index: Some(index_scaled_by_w_minus_one), ..wrong("W − 1") },
        "scaled by W − 1",
    );
}

#[test]
fn lesson6_catches_a_perturbed_normal_that_is_not_normalized() {
    assert_caught(
        "lesson6",
        Functions { perturbed_normal: Some(normal_not_normalized), ..wrong("not unit") },
        "not normalized",
    );
}

#[test]
fn lesson7_catches_a_move_against_the_normal() {
    assert_caught(
        "lesson7",
        Functions { displaced_point: Some(displaced_inward), ..wrong("inward") },
        "against n",
    );
}

//! Lesson 6's mistakes: tangent frames and bumped normals as students get them wrong, each
//! written out by hand, and the hint each must get.

use glam::{Mat3, Vec3};
use tutor::learner::Functions;

use super::{assert_caught, assert_each_named, wrong};

fn course_t(n: Vec3) -> Vec3 {
    let s = (n.x * n.x + n.z * n.z).sqrt();
    Vec3::new(n.x * n.y / s, s, n.z * n.y / s)
}

pub fn tbn_as_rows(n: Vec3) -> Mat3 {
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

fn normal_not_normalized(tbn: Mat3, d_u: f32, d_v: f32) -> Vec3 {
    tbn * Vec3::new(-d_u, -d_v, 1.0)
}

#[test]
fn lesson6_catches_a_perturbed_normal_that_is_not_normalized() {
    assert_caught(
        "lesson6",
        Functions { perturbed_normal: Some(normal_not_normalized), ..wrong("not unit") },
        "not normalized",
    );
}

/// The course's t, and +x at the poles.
fn guarded_t(n: Vec3) -> Vec3 {
    if n.x == 0.0 && n.z == 0.0 {
        Vec3::X
    } else {
        course_t(n)
    }
}

fn tbn_b_normalized(n: Vec3) -> Mat3 {
    let t = guarded_t(n);
    Mat3::from_cols(t, n.cross(t).normalize(), n)
}

fn tbn_normal_first(n: Vec3) -> Mat3 {
    let t = guarded_t(n);
    Mat3::from_cols(n, t, n.cross(t))
}

fn tbn_t_and_b_swapped(n: Vec3) -> Mat3 {
    let t = guarded_t(n);
    Mat3::from_cols(n.cross(t), t, n)
}

fn normal_slopes_swapped(tbn: Mat3, d_u: f32, d_v: f32) -> Vec3 {
    (tbn * Vec3::new(-d_v, -d_u, 1.0)).normalize()
}

fn normal_times_the_transpose(tbn: Mat3, d_u: f32, d_v: f32) -> Vec3 {
    // ln·TBN, a row vector times the matrix.
    let ln = Vec3::new(-d_u, -d_v, 1.0);
    Vec3::new(ln.dot(tbn.x_axis), ln.dot(tbn.y_axis), ln.dot(tbn.z_axis)).normalize()
}

fn normal_left_in_tangent_space(_tbn: Mat3, d_u: f32, d_v: f32) -> Vec3 {
    Vec3::new(-d_u, -d_v, 1.0).normalize()
}

fn normal_scaled_by_kh_kn_again(tbn: Mat3, d_u: f32, d_v: f32) -> Vec3 {
    // The course's kh = 0.2, kn = 0.1, applied a second time.
    let (kh, kn) = (0.2, 0.1);
    (tbn * Vec3::new(-kh * kn * d_u, -kh * kn * d_v, 1.0)).normalize()
}

#[test]
fn lesson6_catches_t_and_b_swapped() {
    assert_caught(
        "lesson6",
        Functions { tbn: Some(tbn_t_and_b_swapped), ..wrong("b t n") },
        "t and b are swapped",
    );
}

#[test]
fn each_lesson6_mistake_gets_its_own_hint_and_no_other() {
    let t = |f: fn(Vec3) -> Mat3, label| Functions { tbn: Some(f), ..wrong(label) };
    let n = |f: fn(Mat3, f32, f32) -> Vec3, label| Functions { perturbed_normal: Some(f), ..wrong(label) };
    assert_each_named(
        "lesson6",
        &[
            (t(tbn_as_rows, "rows"), "filled as rows"),
            (t(tbn_t_cross_n, "t × n"), "b = t × n"),
            (t(tbn_b_normalized, "b normalized"), "b was normalized"),
            (t(tbn_normal_first, "[n t b]"), "columns are in the wrong order"),
            (t(tbn_t_and_b_swapped, "[b t n]"), "t and b are swapped"),
            (t(tbn_without_the_pole_guard, "no pole guard"), "NaN at the pole"),
            (n(normal_signs_flipped, "(dU, dV, 1)"), "with minus signs"),
            (n(normal_not_normalized, "not unit"), "not normalized: TBN·ln"),
            (n(normal_slopes_swapped, "dU ↔ dV"), "dU and dV are swapped"),
            (n(normal_times_the_transpose, "ln·TBN"), "transpose of TBN"),
            (n(normal_left_in_tangent_space, "no TBN"), "not taken to the frame"),
            (n(normal_scaled_by_kh_kn_again, "kh·kn twice"), "scaled by kh·kn again"),
        ],
    );
}

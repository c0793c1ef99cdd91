//! Lesson 6's mistakes, each written out by hand, and the hint each must get.

use glam::{Mat3, Vec3};
use tutor::learner::Functions;

use super::{assert_caught, wrong};

// Lesson 6 ------------------------------------------------------------------------------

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

//! Lesson 7's mistakes: displaced points as students get them wrong, each written out by hand,
//! and the hint each must get.

use glam::Vec3;
use tutor::learner::Functions;

use super::{assert_caught, assert_each_named, wrong};

pub fn displaced_along_the_bumped_normal(p: Vec3, _n: Vec3, n_bumped: Vec3, kn: f32, h: f32) -> Vec3 {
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

fn displaced_inward(p: Vec3, n: Vec3, _n_bumped: Vec3, kn: f32, h: f32) -> Vec3 {
    p - n * (kn * h)
}

#[test]
fn lesson7_catches_a_move_against_the_normal() {
    assert_caught(
        "lesson7",
        Functions { displaced_point: Some(displaced_inward), ..wrong("inward") },
        "against n",
    );
}

fn displaced_with_the_courses_kn(p: Vec3, n: Vec3, _n_bumped: Vec3, _kn: f32, h: f32) -> Vec3 {
    // float kn = 0.1; copied from the course's displacement shader.
    let kn = 0.1;
    p + kn * n * h
}

fn displaced_with_kh_for_kn(p: Vec3, n: Vec3, _n_bumped: Vec3, _kn: f32, h: f32) -> Vec3 {
    let kh = 0.2;
    p + kh * n * h
}

fn displaced_by_kh_kn_h(p: Vec3, n: Vec3, _n_bumped: Vec3, kn: f32, h: f32) -> Vec3 {
    p + 0.2 * kn * h * n
}

fn displaced_without_h(p: Vec3, n: Vec3, _n_bumped: Vec3, kn: f32, _h: f32) -> Vec3 {
    p + kn * n
}

fn displacement_alone(_p: Vec3, n: Vec3, _n_bumped: Vec3, kn: f32, h: f32) -> Vec3 {
    kn * h * n
}

fn displaced_by_the_height_over_255(p: Vec3, n: Vec3, _n_bumped: Vec3, kn: f32, h: f32) -> Vec3 {
    p + kn * (h / 255.0) * n
}

#[test]
fn lesson7_catches_kn_fixed_to_the_courses_value() {
    assert_caught(
        "lesson7",
        Functions { displaced_point: Some(displaced_with_the_courses_kn), ..wrong("kn = 0.1") },
        "kn is fixed to 0.1",
    );
}

#[test]
fn each_lesson7_mistake_gets_its_own_hint_and_no_other() {
    let d = |f: fn(Vec3, Vec3, Vec3, f32, f32) -> Vec3, label| Functions {
        displaced_point: Some(f),
        ..wrong(label)
    };
    assert_each_named(
        "lesson7",
        &[
            (d(displaced_along_the_bumped_normal, "along n'"), "uses the perturbed normal"),
            (d(displaced_without_kn, "no kn"), "kn is missing"),
            (d(displaced_without_h, "no h"), "h is missing"),
            (d(displaced_inward, "inward"), "against n"),
            (d(displacement_alone, "offset only"), "returned the offset"),
            (d(displaced_by_kh_kn_h, "kh·kn·h"), "kh does not belong here"),
            (d(displaced_with_the_courses_kn, "kn = 0.1"), "kn is fixed to 0.1"),
            (d(displaced_with_kh_for_kn, "kh for kn"), "kh took kn's place"),
            (d(displaced_by_the_height_over_255, "h/255"), "divided by 255"),
        ],
    );
}

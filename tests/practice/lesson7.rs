//! Lesson 7's mistakes, each written out by hand, and the hint each must get.

use glam::Vec3;
use tutor::learner::Functions;

use super::{assert_caught, wrong};

// Lesson 7 ------------------------------------------------------------------------------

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

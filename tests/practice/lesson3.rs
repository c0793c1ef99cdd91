//! Lesson 3's mistakes: perspective-correct weights as students get them wrong, each written
//! out by hand, and the hint each must get.

use glam::Vec3;
use tutor::learner::Functions;

use super::{assert_caught, assert_each_named, wrong};

pub fn weights_w_forced_to_one(b: Vec3, _w: Vec3) -> Vec3 {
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

fn weights_times_w_not_normalized(b: Vec3, w: Vec3) -> Vec3 {
    b * w
}

fn weights_divided_twice(b: Vec3, w: Vec3) -> Vec3 {
    let q = b / w / w;
    q / q.element_sum()
}

fn weights_over_the_sum_of_w(b: Vec3, w: Vec3) -> Vec3 {
    (b / w) / (w.x + w.y + w.z)
}

fn weights_with_z_interpolated_linearly(b: Vec3, w: Vec3) -> Vec3 {
    // Z as the screen-weighted w, then f = Z·(α/w0, β/w1, γ/w2).
    let z = b.x * w.x + b.y * w.y + b.z * w.z;
    Vec3::new(b.x / w.x, b.y / w.y, b.z / w.z) * z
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

#[test]
fn each_lesson3_mistake_gets_its_own_hint_and_no_other() {
    let f = |f: fn(Vec3, Vec3) -> Vec3, label| Functions { perspective_weights: Some(f), ..wrong(label) };
    assert_each_named(
        "lesson3",
        &[
            (f(weights_w_forced_to_one, "w = 1"), "w was forced to 1"),
            (f(weights_not_normalized, "not normalized"), "divide them by their sum"),
            (f(weights_times_w, "× w"), "multiplied by w instead of dividing: the weights"),
            (f(weights_times_w_not_normalized, "× w, not normalized"), "and not normalized"),
            (f(weights_divided_twice, "÷ w²"), "divided by w twice"),
            (f(weights_over_the_sum_of_w, "÷ Σw"), "divided by the sum of the w's"),
            (f(weights_with_z_interpolated_linearly, "Z linear"), "Z was interpolated linearly"),
        ],
    );
}

//! Lesson 3's mistakes, each written out by hand, and the hint each must get.

use glam::Vec3;
use tutor::learner::Functions;

use super::{assert_caught, wrong};

// Lesson 3 ------------------------------------------------------------------------------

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

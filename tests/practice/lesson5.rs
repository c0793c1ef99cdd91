//! Lesson 5's mistakes, each written out by hand, and the hint each must get.

use glam::Vec2;
use tutor::learner::Functions;

use super::{assert_caught, wrong};

// Lesson 5 ------------------------------------------------------------------------------

pub fn index_v_not_flipped(uv: Vec2, w: u32, h: u32) -> (u32, u32) {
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

fn index_scaled_by_w_minus_one(uv: Vec2, w: u32, h: u32) -> (u32, u32) {
    let (u, v) = (uv.x.clamp(0.0, 1.0), uv.y.clamp(0.0, 1.0));
    ((u * (w - 1) as f32) as u32, ((1.0 - v) * (h - 1) as f32) as u32)
}

#[test]
fn lesson5_catches_scaling_by_w_minus_one() {
    assert_caught(
        "lesson5",
        Functions { texel_index: Some(index_scaled_by_w_minus_one), ..wrong("W − 1") },
        "scaled by W − 1",
    );
}

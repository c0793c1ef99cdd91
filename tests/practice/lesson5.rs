//! Lesson 5's mistakes: texel lookups as students get them wrong, each written out by hand,
//! and the hint each must get.

use glam::Vec2;
use tutor::learner::Functions;

use super::{assert_caught, assert_each_named, wrong};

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

fn index_not_capped(uv: Vec2, w: u32, h: u32) -> (u32, u32) {
    let (u, v) = (uv.x.clamp(0.0, 1.0), uv.y.clamp(0.0, 1.0));
    ((u * w as f32) as u32, ((1.0 - v) * h as f32) as u32)
}

fn index_row_from_the_bottom_row(uv: Vec2, w: u32, h: u32) -> (u32, u32) {
    // The flip done on the index instead of on v.
    let (u, v) = (uv.x.clamp(0.0, 1.0), uv.y.clamp(0.0, 1.0));
    let row = (h as i32 - 1 - (v * h as f32) as i32).max(0) as u32;
    (((u * w as f32) as u32).min(w - 1), row)
}

fn index_half_texel_shift(uv: Vec2, w: u32, h: u32) -> (u32, u32) {
    let (u, v) = (uv.x.clamp(0.0, 1.0), uv.y.clamp(0.0, 1.0));
    let i = (u * w as f32 - 0.5).floor().max(0.0) as u32;
    let j = ((1.0 - v) * h as f32 - 0.5).floor().max(0.0) as u32;
    (i.min(w - 1), j.min(h - 1))
}

fn index_row_and_column_swapped(uv: Vec2, w: u32, h: u32) -> (u32, u32) {
    let (u, v) = (uv.x.clamp(0.0, 1.0), uv.y.clamp(0.0, 1.0));
    ((((1.0 - v) * h as f32) as u32).min(h - 1), ((u * w as f32) as u32).min(w - 1))
}

fn index_w_and_h_swapped(uv: Vec2, w: u32, h: u32) -> (u32, u32) {
    let (u, v) = (uv.x.clamp(0.0, 1.0), uv.y.clamp(0.0, 1.0));
    (((u * h as f32) as u32).min(w - 1), (((1.0 - v) * w as f32) as u32).min(h - 1))
}

#[test]
fn each_lesson5_mistake_gets_its_own_hint_and_no_other() {
    let t = |f: fn(Vec2, u32, u32) -> (u32, u32), label| Functions { texel_index: Some(f), ..wrong(label) };
    assert_each_named(
        "lesson5",
        &[
            (t(index_v_not_flipped, "row = v·H"), "v is not flipped"),
            (t(index_row_from_the_bottom_row, "row = H − 1 − v·H"), "the row is H − 1 − floor(v·H)"),
            (t(index_not_clamped, "no clamp"), "uv is not clamped"),
            (t(index_not_capped, "no min(W − 1)"), "the index is not capped"),
            (t(index_rounded, "round"), "rounded instead of floor"),
            (t(index_scaled_by_w_minus_one, "× (W − 1)"), "scaled by W − 1"),
            (t(index_half_texel_shift, "− ½"), "shifted by half a texel"),
            (t(index_row_and_column_swapped, "(row, column)"), "column and row are swapped"),
            (t(index_w_and_h_swapped, "u·H"), "W and H are swapped"),
        ],
    );
}

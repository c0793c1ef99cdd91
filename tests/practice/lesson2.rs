//! Lesson 2's mistakes: barycentrics, coverage rules and depth tests as students get them
//! wrong, each written out by hand, and the hint each must get.

use glam::{Vec2, Vec3};
use tutor::learner::Functions;

use super::{assert_caught, assert_each_named, wrong};

fn edge(a: Vec2, b: Vec2, p: Vec2) -> f32 {
    (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x)
}

fn bary_not_divided(t: [Vec2; 3], p: Vec2) -> Vec3 {
    Vec3::new(edge(t[1], t[2], p), edge(t[2], t[0], p), edge(t[0], t[1], p))
}

fn bary(t: [Vec2; 3], p: Vec2) -> Vec3 {
    bary_not_divided(t, p) / edge(t[0], t[1], t[2])
}

fn bary_rotated(t: [Vec2; 3], p: Vec2) -> Vec3 {
    let a = edge(t[0], t[1], t[2]);
    Vec3::new(edge(t[2], t[0], p), edge(t[0], t[1], p), edge(t[1], t[2], p)) / a
}

fn bary_alpha_gamma_swapped(t: [Vec2; 3], p: Vec2) -> Vec3 {
    // γ's edge written where α's goes and the other way round.
    let a = edge(t[0], t[1], t[2]);
    Vec3::new(edge(t[0], t[1], p), edge(t[2], t[0], p), edge(t[1], t[2], p)) / a
}

fn bary_alpha_beta_swapped(t: [Vec2; 3], p: Vec2) -> Vec3 {
    let a = edge(t[0], t[1], t[2]);
    Vec3::new(edge(t[2], t[0], p), edge(t[1], t[2], p), edge(t[0], t[1], p)) / a
}

fn bary_beta_gamma_swapped(t: [Vec2; 3], p: Vec2) -> Vec3 {
    let b = bary(t, p);
    Vec3::new(b.x, b.z, b.y)
}

fn bary_over_the_area(t: [Vec2; 3], p: Vec2) -> Vec3 {
    let area = 0.5 * edge(t[0], t[1], t[2]);
    bary_not_divided(t, p) / area
}

fn bary_edges_reversed(t: [Vec2; 3], p: Vec2) -> Vec3 {
    // E(c, b, p) for α and so on: each edge walked the other way.
    let a = edge(t[0], t[1], t[2]);
    Vec3::new(edge(t[2], t[1], p), edge(t[0], t[2], p), edge(t[1], t[0], p)) / a
}

fn bary_over_the_unsigned_area(t: [Vec2; 3], p: Vec2) -> Vec3 {
    bary_not_divided(t, p) / edge(t[0], t[1], t[2]).abs()
}

fn signed_edges(t: [Vec2; 3], p: Vec2) -> Vec3 {
    bary_not_divided(t, p) * edge(t[0], t[1], t[2]).signum()
}

fn inside_inclusive(t: [Vec2; 3], p: Vec2) -> bool {
    signed_edges(t, p).min_element() >= 0.0
}

fn inside_exclusive(t: [Vec2; 3], p: Vec2) -> bool {
    signed_edges(t, p).min_element() > 0.0
}

pub fn inside_counter_clockwise_only(t: [Vec2; 3], p: Vec2) -> bool {
    let e = bary_not_divided(t, p);
    e.min_element() > 0.0
        || (e.min_element() == 0.0 && inside_inclusive(t, p) && edge(t[0], t[1], t[2]) > 0.0)
}

fn inside_clockwise_only(t: [Vec2; 3], p: Vec2) -> bool {
    bary_not_divided(t, p).max_element() < 0.0
}

/// Coverage with a tie rule `owns(d)` for the edge vector `d` that the rule looks at: `turned`
/// says whether that is the edge turned counter-clockwise (the rule) or as listed.
fn inside_with_ties(t: [Vec2; 3], p: Vec2, turned: bool, owns: fn(Vec2) -> bool) -> bool {
    let sign = edge(t[0], t[1], t[2]).signum();
    let e = signed_edges(t, p);
    let d = [t[2] - t[1], t[0] - t[2], t[1] - t[0]].map(|d| if turned { d * sign } else { d });
    (0..3).all(|k| e[k] > 0.0 || (e[k] == 0.0 && owns(d[k])))
}

fn inside_bottom_left(t: [Vec2; 3], p: Vec2) -> bool {
    // "Top" taken as the horizontal edge going right: that is the bottom edge.
    inside_with_ties(t, p, true, |d| d.y < 0.0 || (d.y == 0.0 && d.x > 0.0))
}

fn inside_top_right(t: [Vec2; 3], p: Vec2) -> bool {
    inside_with_ties(t, p, true, |d| d.y > 0.0 || (d.y == 0.0 && d.x < 0.0))
}

fn inside_rule_on_the_listed_edges(t: [Vec2; 3], p: Vec2) -> bool {
    inside_with_ties(t, p, false, |d| d.y < 0.0 || (d.y == 0.0 && d.x < 0.0))
}

fn depth_reversed(z: f32, stored: f32) -> bool {
    z > stored || stored.is_infinite()
}

fn depth_ties_replace(z: f32, stored: f32) -> bool {
    z <= stored
}

fn depth_by_magnitude(z: f32, stored: f32) -> bool {
    z.abs() < stored.abs()
}

fn depth_always(_: f32, _: f32) -> bool {
    true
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

#[test]
fn lesson2_catches_rotated_barycentrics() {
    assert_caught("lesson2", Functions { barycentric: Some(bary_rotated), ..wrong("rotated") }, "rotated");
}

#[test]
fn lesson2_tells_swapped_alpha_and_gamma_from_a_rotation() {
    assert_caught(
        "lesson2",
        Functions { barycentric: Some(bary_alpha_gamma_swapped), ..wrong("α ↔ γ") },
        "α and γ are swapped",
    );
}

#[test]
fn each_lesson2_mistake_gets_its_own_hint_and_no_other() {
    let b = |f: fn([Vec2; 3], Vec2) -> Vec3, label| Functions { barycentric: Some(f), ..wrong(label) };
    let i = |f: fn([Vec2; 3], Vec2) -> bool, label| Functions { inside: Some(f), ..wrong(label) };
    let d = |f: fn(f32, f32) -> bool, label| Functions { depth_test: Some(f), ..wrong(label) };
    assert_each_named(
        "lesson2",
        &[
            (b(bary_not_divided, "E, not E/A"), "not divided by the doubled area"),
            (b(bary_over_the_area, "E/(A/2)"), "not its doubled area"),
            (b(bary_rotated, "rotated"), "rotated"),
            (b(bary_alpha_beta_swapped, "α ↔ β"), "α and β are swapped"),
            (b(bary_alpha_gamma_swapped, "α ↔ γ"), "α and γ are swapped"),
            (b(bary_beta_gamma_swapped, "β ↔ γ"), "β and γ are swapped"),
            (b(bary_edges_reversed, "E(c, b, p)"), "the signs are flipped"),
            (b(bary_over_the_unsigned_area, "E/|A|"), "divided by |A|"),
            (i(inside_counter_clockwise_only, "ccw only"), "only counter-clockwise"),
            (i(inside_clockwise_only, "cw only"), "only clockwise"),
            (i(inside_inclusive, ">= 0"), "double hits"),
            (i(inside_exclusive, "> 0"), "(gaps)"),
            (i(inside_bottom_left, "bottom-left"), "horizontal edges go to the triangle below"),
            (i(inside_top_right, "top-right"), "go to the triangle on the right"),
            (
                i(inside_rule_on_the_listed_edges, "rule on listed edges"),
                "clockwise triangles go to the wrong side",
            ),
            (d(depth_reversed, "z > stored"), "reversed depth test"),
            (d(depth_ties_replace, "z <= stored"), "a tie replaced the stored fragment"),
            (d(depth_by_magnitude, "|z| < |stored|"), "compared |z|"),
            (d(depth_always, "no depth test"), "that is no depth test"),
        ],
    );
}

//! The mistakes lesson 2's exercise hints recognise, each by the value it gives for the check's
//! own input: wrong barycentrics at the failing point and at a second point where α, β, γ all
//! differ (so no permutation passes for another), coverage rules by the coverage count they
//! give every pixel centre of the fan, depth tests by their answers to every case.

use crate::t;
use glam::{Vec2, Vec3};

use crate::practice::{attempt, close3, suspect, v3};
use crate::raster::ScreenTriangle;
use crate::stages::{Reference, Stages};

/// The usual wrong barycentrics of `p` in `tri`, each with its hint.
fn bary_suspects(tri: [Vec2; 3], p: Vec2) -> Vec<(Vec3, &'static str)> {
    let Some(t) = ScreenTriangle::flat(tri) else { return Vec::new() };
    let e = t.edge_values(p);
    let g = Reference.barycentric(tri, p);
    const ROTATED: &str = "lesson2-mistakes-bary-suspects-1";
    let negated =
        if t.area2 > 0.0 { "lesson2-mistakes-bary-suspects-2" } else { "lesson2-mistakes-bary-suspects-3" };
    vec![
        (e, "lesson2-mistakes-bary-suspects-4"),
        (2.0 * g, "lesson2-mistakes-bary-suspects-5"),
        (Vec3::new(g.y, g.z, g.x), ROTATED),
        (Vec3::new(g.z, g.x, g.y), ROTATED),
        (Vec3::new(g.y, g.x, g.z), "lesson2-mistakes-bary-suspects-6"),
        (Vec3::new(g.z, g.y, g.x), "lesson2-mistakes-bary-suspects-7"),
        (Vec3::new(g.x, g.z, g.y), "lesson2-mistakes-bary-suspects-8"),
        (-g, negated),
        (e.abs() / e.abs().element_sum(), "lesson2-mistakes-bary-suspects-9"),
    ]
}

/// The hint for a wrong `actual` = barycentric(tri, p): the mistake whose value the learner's
/// function gives both at `p` and at a second point of the triangle with weights (0.2, 0.3, 0.5).
pub fn bary_hint(tri: [Vec2; 3], p: Vec2, actual: Vec3, stages: &dyn Stages) -> String {
    let q = tri[0] * 0.2 + tri[1] * 0.3 + tri[2] * 0.5;
    // A panic there leaves only the failing point to judge by.
    let at_q = attempt(|| stages.barycentric(tri, q)).ok();
    let same = |a: Vec3, b: Vec3| close3(a, b, 1e-4);
    let (good_p, good_q) = (Reference.barycentric(tri, p), Reference.barycentric(tri, q));
    let found = bary_suspects(tri, p).into_iter().zip(bary_suspects(tri, q)).find(|((sp, _), (sq, _))| {
        same(actual, *sp) && at_q.is_none_or(|t| same(t, *sq)) && !(same(good_p, *sp) && same(good_q, *sq))
    });
    match found {
        Some(((_, hint), _)) => t!(hint),
        None => {
            let a = ScreenTriangle::flat(tri).map_or(f32::NAN, |t| t.area2);
            t!("lesson2-mistakes-bary-hint-1", a = a, v2 = v3(good_p))
        }
    }
}

/// The hint for the inside test's four answers: the centroid of the counter-clockwise and the
/// clockwise triangle (both covered), and a point beyond an edge of each (not covered).
pub fn inside_hint(got: [bool; 4]) -> String {
    let hint = match got {
        [true, true, false, false] => return String::new(),
        [true, false, false, false] => "lesson2-mistakes-inside-hint-1",
        [false, true, false, false] => "lesson2-mistakes-inside-hint-2",
        [false, false, false, false] => "lesson2-mistakes-inside-hint-3",
        [true, true, ..] => "lesson2-mistakes-inside-hint-4",
        _ => "",
    };
    if hint.is_empty() {
        t!("lesson2-mistakes-inside-hint-5", v1 = got[0], v2 = got[1], v3 = got[2], v4 = got[3])
    } else {
        t!(hint)
    }
}

/// A tie rule: whether a centre exactly on an edge (E = 0) belongs to the triangle, given the
/// edge walked counter-clockwise (`ccw`, screen y up) and walked as listed (`listed`).
type TieRule = fn(ccw: Vec2, listed: Vec2) -> bool;

/// Coverage with the edge functions turned positive inside and ties (E = 0) decided by `rule`,
/// or without one all kept (`>= 0`, `keep_ties`) or all refused (`> 0`).
fn covers(tri: [Vec2; 3], p: Vec2, rule: Option<TieRule>, keep_ties: bool) -> bool {
    let Some(t) = ScreenTriangle::flat(tri) else { return false };
    let sign = t.area2.signum();
    let e = t.edge_values(p) * sign;
    (0..3).all(|k| {
        let listed = tri[(k + 2) % 3] - tri[(k + 1) % 3];
        e[k] > 0.0 || (e[k] == 0.0 && rule.map_or(keep_ties, |r| r(listed * sign, listed)))
    })
}

fn left(d: Vec2) -> bool {
    d.y < 0.0
}
fn top(d: Vec2) -> bool {
    d.y == 0.0 && d.x < 0.0
}

/// The usual wrong coverage rules, each with its hint.
fn coverage_suspects() -> [(Option<TieRule>, bool, &'static str); 5] {
    [
        (None, true, "lesson2-mistakes-coverage-suspects-1"),
        (None, false, "lesson2-mistakes-coverage-suspects-2"),
        (
            Some(|ccw, _| left(ccw) || (ccw.y == 0.0 && ccw.x > 0.0)),
            false,
            "lesson2-mistakes-coverage-suspects-3",
        ),
        (Some(|ccw, _| top(ccw) || ccw.y > 0.0), false, "lesson2-mistakes-coverage-suspects-4"),
        (Some(|_, listed| left(listed) || top(listed)), false, "lesson2-mistakes-coverage-suspects-5"),
    ]
}

/// The hint for the fan: the rule whose coverage count matches the learner's at every pixel
/// centre of the `w`×`h` grid; `all_on_edges` says whether every wrong centre lies on an edge.
pub fn fan_hint(tris: &[[Vec2; 3]], (w, h): (u32, u32), stages: &dyn Stages, all_on_edges: bool) -> String {
    let counts = |inside: &dyn Fn([Vec2; 3], Vec2) -> bool| -> Vec<usize> {
        (0..h)
            .flat_map(|j| (0..w).map(move |i| Vec2::new(i as f32 + 0.5, j as f32 + 0.5)))
            .map(|p| tris.iter().filter(|&&t| inside(t, p)).count())
            .collect()
    };
    let theirs = counts(&|t, p| stages.inside(t, p));
    let expected = counts(&|t, p| Reference.inside(t, p));
    let suspects: Vec<(Vec<usize>, &str)> = coverage_suspects()
        .into_iter()
        .map(|(rule, keep, hint)| (counts(&|t, p| covers(t, p, rule, keep)), hint))
        .collect();
    suspect(&theirs, &expected, &suspects, |a, b| a == b).map(|id| t!(id)).unwrap_or_else(|| {
        if all_on_edges {
            t!("lesson2-mistakes-fan-hint-1")
        } else {
            t!("lesson2-mistakes-fan-hint-2")
        }
    })
}

/// The depth test's cases: (z, stored, answer).
pub const DEPTH_CASES: [(f32, f32, bool); 5] = [
    (-0.5, 0.3, true),
    (0.3, -0.5, false),
    (0.2, 0.2, false),
    (0.999, f32::INFINITY, true),
    (-0.2, 0.6, true),
];

/// The hint for the depth test's answers to [`DEPTH_CASES`]: the wrong test that gives them all.
pub fn depth_hint(got: &[bool]) -> String {
    const REVERSED: &str = "lesson2-mistakes-depth-hint-1";
    let suspects: [(fn(f32, f32) -> bool, &str); 7] = [
        (|z, s| z > s, REVERSED),
        (|z, s| z > s || s.is_infinite(), REVERSED),
        (|z, s| z >= s, REVERSED),
        (|z, s| z <= s, "lesson2-mistakes-depth-hint-2"),
        (|z: f32, s: f32| z.abs() < s.abs(), "lesson2-mistakes-depth-hint-3"),
        (|_, _| true, "lesson2-mistakes-depth-hint-4"),
        (|z, s| z < s && s.is_finite(), "lesson2-mistakes-depth-hint-5"),
    ];
    let answers = |f: fn(f32, f32) -> bool| DEPTH_CASES.iter().map(|&(z, s, _)| f(z, s)).collect::<Vec<_>>();
    let expected: Vec<bool> = DEPTH_CASES.iter().map(|c| c.2).collect();
    let suspects: Vec<(Vec<bool>, &str)> = suspects.iter().map(|(f, h)| (answers(*f), *h)).collect();
    suspect(&got.to_vec(), &expected, &suspects, |a, b| a == b)
        .map(|id| t!(id))
        .unwrap_or_else(|| t!("lesson2-mistakes-depth-hint-6"))
}

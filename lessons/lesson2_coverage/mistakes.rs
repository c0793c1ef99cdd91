//! The mistakes lesson 2's exercise hints recognise, each by the value it gives for the check's
//! own input: wrong barycentrics at the failing point and at a second point where α, β, γ all
//! differ (so no permutation passes for another), coverage rules by the coverage count they
//! give every pixel centre of the fan, depth tests by their answers to every case.

use glam::{Vec2, Vec3};

use crate::practice::{attempt, close3, suspect, v3};
use crate::raster::ScreenTriangle;
use crate::stages::{Reference, Stages};

/// The usual wrong barycentrics of `p` in `tri`, each with its hint.
fn bary_suspects(tri: [Vec2; 3], p: Vec2) -> Vec<(Vec3, &'static str)> {
    let Some(t) = ScreenTriangle::flat(tri) else { return Vec::new() };
    let e = t.edge_values(p);
    let g = Reference.barycentric(tri, p);
    const ROTATED: &str =
        "the weights are rotated: α belongs to vertex a and comes from the edge opposite it, E(b, c, p) (2.1)";
    let negated = if t.area2 > 0.0 {
        "the signs are flipped: each edge function must be taken the way round (2.1) gives it — α from E(b, c, p) = \
         (c − b) × (p − b), β from E(c, a, p), γ from E(a, b, p) — and divided by A = E(a, b, c), not −A"
    } else {
        "divided by |A|: for a clockwise triangle the edge functions and A = E(a, b, c) are both negative, so divide \
         by the signed A, not |A|, and α, β, γ stay positive inside"
    };
    vec![
        (e, "the edge functions were not divided by the doubled area: α, β, γ = E/A must sum to 1 (2.2)"),
        (
            2.0 * g,
            "divided by the triangle's area, not its doubled area: A = E(a, b, c) is twice the area, and α, β, γ \
             = E/A sum to 1 (2.2)",
        ),
        (Vec3::new(g.y, g.z, g.x), ROTATED),
        (Vec3::new(g.z, g.x, g.y), ROTATED),
        (
            Vec3::new(g.y, g.x, g.z),
            "α and β are swapped: α = E(b, c, p)/A belongs to a, β = E(c, a, p)/A to b (each weight comes from the \
             edge opposite its vertex)",
        ),
        (
            Vec3::new(g.z, g.y, g.x),
            "α and γ are swapped: α = E(b, c, p)/A belongs to a, γ = E(a, b, p)/A to c (each weight comes from the \
             edge opposite its vertex)",
        ),
        (Vec3::new(g.x, g.z, g.y), "β and γ are swapped: β = E(c, a, p)/A belongs to b, γ = E(a, b, p)/A to c"),
        (-g, negated),
        (
            e.abs() / e.abs().element_sum(),
            "absolute values were taken: the weights are signed (negative outside the triangle), divide by the signed area",
        ),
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
        Some(((_, hint), _)) => hint.into(),
        None => {
            let a = ScreenTriangle::flat(tri).map_or(f32::NAN, |t| t.area2);
            format!(
                "α, β, γ are E(b, c, p)/A, E(c, a, p)/A, E(a, b, p)/A with E(a, b, p) = (b − a) × (p − a) and \
                 A = E(a, b, c) = {a} here (2.1), (2.2): at p that is {}",
                v3(good_p)
            )
        }
    }
}

/// The hint for the inside test's four answers: the centroid of the counter-clockwise and the
/// clockwise triangle (both covered), and a point beyond an edge of each (not covered).
pub fn inside_hint(got: [bool; 4]) -> String {
    let hint = match got {
        [true, true, false, false] => return String::new(),
        [true, false, false, false] => {
            "only counter-clockwise triangles are covered: when the doubled area A is negative (clockwise), flip the \
             edge functions' signs before testing them — a model seen from behind is clockwise"
        }
        [false, true, false, false] => {
            "only clockwise triangles are covered: your test wants the edge functions negative inside, which they are \
             only for a clockwise triangle; multiply them by the sign of A so that inside is positive for both windings"
        }
        [false, false, false, false] => {
            "nothing is covered, not even a centroid: inside means all three edge functions have the sign of A, \
             multiplied by that sign all three are positive (2.3)"
        }
        [true, true, ..] => {
            "a point beyond the edge b–c is covered: all three edge functions must pass, not one or two (2.3)"
        }
        _ => "",
    };
    if hint.is_empty() {
        format!(
            "expected both centroids covered and the point beyond b–c not, for either winding; yours answered {}, {} \
             (centroids) and {}, {} (beyond b–c): a pixel is covered when E·sign(A) > 0 for all three edges (2.3)",
            got[0], got[1], got[2], got[3]
        )
    } else {
        hint.into()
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
        (
            None,
            true,
            "centres exactly on a shared edge are covered by both triangles (double hits): a tie, an edge function of \
             exactly 0, counts only on a top or left edge (2.3) — `>= 0` on every edge is the usual cause",
        ),
        (
            None,
            false,
            "centres exactly on an edge are covered by no triangle (gaps): a tie, an edge function of exactly 0, must \
             count on a top or left edge (2.3) — `> 0` on every edge is the usual cause",
        ),
        (
            Some(|ccw, _| left(ccw) || (ccw.y == 0.0 && ccw.x > 0.0)),
            false,
            "ties on horizontal edges go to the triangle below: a top edge, walked counter-clockwise with screen y up, \
             is horizontal and goes left (b.x < a.x); yours takes the bottom edges (2.3)",
        ),
        (
            Some(|ccw, _| top(ccw) || ccw.y > 0.0),
            false,
            "ties on slanted and vertical edges go to the triangle on the right: a left edge, walked \
             counter-clockwise with screen y up, goes down (b.y < a.y); yours takes the edges that go up (2.3)",
        ),
        (
            Some(|_, listed| left(listed) || top(listed)),
            false,
            "ties on the clockwise triangles go to the wrong side: ask whether an edge is top or left after turning \
             it counter-clockwise — flip a → b together with the edge function's sign when A < 0 (2.3)",
        ),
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
    suspect(&theirs, &expected, &suspects, |a, b| a == b).map(str::to_string).unwrap_or_else(|| {
        if all_on_edges {
            "ties go to the wrong triangle: walking a counter-clockwise triangle's edge a → b, a left edge goes down \
             (b.y < a.y) and a top edge is horizontal going left (b.y = a.y, b.x < a.x), screen y up (2.3); flip \
             the edge's direction together with its sign for clockwise triangles"
                .into()
        } else {
            "centres away from the edges are wrong too: check inside_covers_both_windings first".into()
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
    const REVERSED: &str =
        "reversed depth test: the smaller NDC z is nearer (near plane → −1, far → +1), so \
         `z < stored` wins; `z > stored` keeps the farthest surface and the model is drawn inside out";
    let suspects: [(fn(f32, f32) -> bool, &str); 7] = [
        (|z, s| z > s, REVERSED),
        (|z, s| z > s || s.is_infinite(), REVERSED),
        (|z, s| z >= s, REVERSED),
        (
            |z, s| z <= s,
            "a tie replaced the stored fragment: use z < stored, not ≤, so the earlier triangle keeps a pixel of \
             equal depth",
        ),
        (
            |z: f32, s: f32| z.abs() < s.abs(),
            "compared |z|: NDC z is signed, −1 at the near plane, so −0.2 is nearer than 0.6 and −0.5 nearer than \
             0.3 — compare z itself",
        ),
        (|_, _| true, "every fragment replaces the stored one: that is no depth test, the last triangle drawn wins"),
        (
            |z, s| z < s && s.is_finite(),
            "nothing beats the cleared buffer: the depth buffer starts at +∞ and any finite z is nearer",
        ),
    ];
    let answers = |f: fn(f32, f32) -> bool| DEPTH_CASES.iter().map(|&(z, s, _)| f(z, s)).collect::<Vec<_>>();
    let expected: Vec<bool> = DEPTH_CASES.iter().map(|c| c.2).collect();
    let suspects: Vec<(Vec<bool>, &str)> = suspects.iter().map(|(f, h)| (answers(*f), *h)).collect();
    suspect(&got.to_vec(), &expected, &suspects, |a, b| a == b).map(str::to_string).unwrap_or_else(|| {
        "the depth test is one comparison, z < stored_z: true when the fragment is nearer (smaller z), false on a \
         tie, true against the cleared +∞"
            .into()
    })
}

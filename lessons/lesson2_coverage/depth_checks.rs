//! The checkpoints of the depth buffer and of culling: the clear value, the cyclic triangles in
//! every order, the painter's algorithm failing on them, NDC z of known depths, z-fighting far
//! away, and back-face culling. `tests/lesson2.rs` runs each under the same name.

use glam::{DVec2, Vec4};

use super::culling::model_triangles;
use super::depth::{fighting_by_band, ndc_z_of_the_pipeline, view_depth, z_fighting, BANDS};
use super::zbuffer::{
    corner_pixel, differing_pixels, draw_order, plane_z, steps, wrong_corners, Painter, ORDERS, SIZE,
};
use crate::framebuffer::Framebuffer;
use crate::games101::COURSE;
use crate::lesson::{assets_dir, Outcome};
use crate::mesh::Mesh;
use crate::raster::{prepare, ClipVertex, Cull, Skip};
use crate::stages::Reference;

/// (2.6), (2.7) Cleared to +∞; after the three triangles, +∞ only where none drew, and at each
/// corner the nearer triangle's depth.
pub fn depth_buffer_starts_at_infinity_and_keeps_the_nearest() -> Outcome {
    let fresh = Framebuffer::new(SIZE.0, SIZE.1);
    let all_infinite = fresh.depth.iter().all(|z| *z == f32::INFINITY);
    let last = steps().pop().expect("three steps").fb;
    let (mut bad, mut report) = (!all_infinite, Vec::new());
    for k in 0..3 {
        let ((x, y), nearer) = corner_pixel(k);
        let p = DVec2::new(
            (x as f64 + 0.5) / SIZE.0 as f64 * 2.0 - 1.0,
            (y as f64 + 0.5) / SIZE.1 as f64 * 2.0 - 1.0,
        );
        let want = plane_z(nearer, p);
        let got = last.depth[last.index(x, y)];
        bad |= (got as f64 - want).abs() > 1e-5;
        report.push(format!("corner {k} pixel ({x}, {y}): {got:+.5} (T{nearer}'s plane {want:+.5})"));
    }
    let empty = last.id.iter().zip(&last.depth).filter(|(id, _)| **id < 0).all(|(_, z)| z.is_infinite());
    bad |= !empty;
    Outcome::check(
        !bad,
        format!("a fresh {}×{} buffer; then T0, T1, T2 of the cyclic overlap drawn into it", SIZE.0, SIZE.1),
        "every depth +∞ at first (2.6); afterwards +∞ exactly where nothing drew, and at each corner the nearer \
         triangle's z (±1e-5), about −0.4 against the other's +0.4",
        format!(
            "fresh buffer all +∞: {all_infinite}; uncovered pixels still +∞: {empty}; {}",
            report.join("; ")
        ),
        "(2.6) clear the depth buffer to +∞ (f32::INFINITY), not 0 or 1: with 0 no fragment passes z < 0 behind the \
         camera's half of NDC; (2.7) on a pass store the fragment's z, else leave the buffer as it is.",
    )
}

/// (2.7) The depth test gives the cyclic triangles the same, right, picture in all six orders.
pub fn cyclic_triangles_are_drawn_correctly_in_every_submission_order() -> Outcome {
    let (first, _) = draw_order(&Reference, ORDERS[0]);
    let mut worst = (0usize, ORDERS[0], Vec::new());
    for order in ORDERS {
        let (fb, _) = draw_order(&Reference, order);
        let d = differing_pixels(&fb, &first);
        let wrong = wrong_corners(&fb);
        if d > worst.0 || !wrong.is_empty() {
            worst = (d, order, wrong);
        }
    }
    let (d, order, wrong) = worst;
    Outcome::check(
        d == 0 && wrong.is_empty(),
        "the three cyclic triangles (T0 over T1 over T2 over T0), drawn in each of the 6 orders",
        "the same winner at every pixel in every order; at corner k the triangle k − 1 (z −0.4 against +0.4)",
        format!(
            "order T{} T{} T{}: {d} pixels differ from order T0 T1 T2; corners with the wrong winner {wrong:?}",
            order[0], order[1], order[2]
        ),
        "with a depth test the order must not matter: if it does, the test is not z < stored (2.7) — `<=` lets a \
         later triangle win ties, a missing store keeps comparing against +∞ — or the stored depth is not NDC z",
    )
}

/// The painter's algorithm (last drawn wins) gets one corner wrong in every order.
pub fn painters_algorithm_fails_on_the_cyclic_overlap_in_every_order() -> Outcome {
    let results: Vec<([usize; 3], Vec<usize>)> =
        ORDERS.iter().map(|&o| (o, wrong_corners(&draw_order(&Painter, o).0))).collect();
    let text: Vec<String> =
        results.iter().map(|(o, w)| format!("T{}T{}T{} wrong at {w:?}", o[0], o[1], o[2])).collect();
    Outcome::check(
        results.iter().all(|(_, w)| !w.is_empty()),
        "the cyclic triangles drawn with no depth test (each fragment replaces the stored one), in all 6 orders",
        "at least one corner wrong in every order: somewhere a triangle is drawn after one it should lie under",
        text.join("; "),
        "the painter's pipeline must overwrite unconditionally (depth_test → true); if an order comes out right, \
         the triangles are no longer cyclic (check z_at_corner: each is nearer at one corner, farther at the other)",
    )
}

/// (2.8) NDC z of known view depths with the course's near 0.1 and far 50.
pub fn ndc_z_of_known_view_depths_follows_the_hyperbola() -> Outcome {
    let (n, f) = (COURSE.near, COURSE.far);
    // By hand: (f + n)/(f − n) = 50.1/49.9 = 1.0040080, 2fn/(f − n) = 10/49.9 = 0.2004008.
    let cases = [(0.1, -1.0), (10.0 / 50.1, 0.0), (1.0, 0.803_607_2), (10.0, 0.983_967_9), (50.0, 1.0)];
    let got: Vec<(f32, f32, f32)> =
        cases.iter().map(|&(d, z)| (d, z, ndc_z_of_the_pipeline(n, f, d))).collect();
    let worst = got.iter().map(|(_, want, z)| (z - want).abs()).fold(0.0, f32::max);
    let back = got.iter().map(|&(d, _, z)| (view_depth(n, f, z) - d).abs() / d).fold(0.0, f32::max);
    Outcome::check(
        worst < 2e-6 && back < 1e-4,
        "the pipeline's perspective (1.5) with near 0.1, far 50, at view depths 0.1, 10/50.1, 1, 10, 50",
        "z_ndc = 1.0040080 − 0.2004008/d: −1, 0, 0.8036072, 0.9839679, +1; and d back from z (2.8)",
        format!(
            "{}; d from z within {back:.1e} (relative)",
            got.iter().map(|(d, _, z)| format!("d {d:.4} → {z:.7}")).collect::<Vec<_>>().join(", ")
        ),
        "z_ndc = (f + n)/(f − n) − 2fn/((f − n)·d) is the third row of (1.5) divided by w = d: a linear z means w was \
         not −z_view; near → +1 means the z scale of M_ortho has the lecture's sign (1.9)",
    )
}

/// (2.9) Two walls 2e-5 apart fight far away, not near; a near plane at 1 instead of 0.1 calms them.
pub fn z_fighting_appears_far_away_and_a_farther_near_plane_removes_it() -> Outcome {
    let size = (440, 300);
    let course = fighting_by_band(&z_fighting(COURSE.near, size).1);
    let pushed = fighting_by_band(&z_fighting(1.0, size).1);
    let share = |(n, w): (usize, usize)| if n == 0 { 0.0 } else { w as f64 / n as f64 };
    let (near_band, far_band) = (share(course[0]), share(course[3]));
    let pushed_total: usize = pushed.iter().map(|b| b.1).sum();
    let describe = |c: &[(usize, usize)]| {
        BANDS
            .iter()
            .zip(c)
            .map(|(b, (n, w))| format!("d {}–{}: {w}/{n}", b.0, b.1))
            .collect::<Vec<_>>()
            .join(", ")
    };
    Outcome::check(
        near_band < 1e-3 && far_band > 0.1 && (pushed_total as f64) < 0.05 * course.iter().map(|b| b.1).sum::<usize>() as f64,
        "a poster 2e-5 in front of a wall, both from depth 2 to 50, drawn wall first, 440×300, near 0.1 and near 1",
        "near 0.1: under 0.1% of the poster shows the wall at d < 5, over 10% at d ≥ 20; near 1: under 5% as many wall pixels",
        format!("near 0.1: {}; near 1: {}", describe(&course), describe(&pushed)),
        "z-fighting comes from the rounding of z_ndc far away (2.9); none at all means the poster does not lie in \
         front (check GAP and the draw order), fighting near the camera means the depth is not interpolated in \
         f32 NDC z with the screen weights (3.4)",
    )
}

/// (2.10) Cull::Back drops clockwise triangles only, and on a closed mesh the visible picture stays.
pub fn back_face_culling_drops_the_clockwise_triangles() -> Outcome {
    let v = |x: f32, y: f32| ClipVertex { p_clip: Vec4::new(x, y, 0.0, 1.0), ..Default::default() };
    let ccw = [v(-0.5, -0.5), v(0.5, -0.5), v(0.0, 0.5)];
    let cw = [ccw[0], ccw[2], ccw[1]];
    let kept = prepare(&ccw, 64, 64, Cull::Back).map(|(p, _)| p.len());
    let dropped = prepare(&cw, 64, 64, Cull::Back).err();
    let both = prepare(&cw, 64, 64, Cull::None).map(|(p, _)| p.len());
    let mesh = match Mesh::load(&assets_dir().join("torus.obj")) {
        Ok(m) => m,
        Err(e) => {
            return Outcome::check(
                false,
                "assets/torus.obj",
                "a model",
                e.to_string(),
                "the tutor's assets are missing",
            )
        }
    };
    let size = (160, 160);
    let (tris, front) = model_triangles(&mesh, size);
    let draw = |cull| {
        let mut fb = Framebuffer::new(size.0, size.1);
        let settings = crate::raster::RasterSettings { cull, ..Default::default() };
        let stats =
            crate::raster::draw(&Reference, &mut fb, tris.iter().copied(), &settings, |_| glam::Vec3::ONE);
        (fb, stats)
    };
    let ((culled_fb, culled), (plain_fb, _)) = (draw(Cull::Back), draw(Cull::None));
    let back = front.iter().filter(|f| !**f).count();
    let differ = culled_fb.id.iter().zip(&plain_fb.id).filter(|(a, b)| a != b).count();
    let passed = kept == Ok(1)
        && dropped == Some(Skip::Culled)
        && both == Ok(1)
        && culled.culled == back
        && differ <= 2;
    Outcome::check(
        passed,
        "a counter-clockwise triangle and its reverse; the torus with the course's camera at 160×160",
        format!("the counter-clockwise one drawn, the clockwise one culled (drawn with Cull::None); on the torus the {back} clockwise triangles culled and the picture the same (≤ 2 pixels)"),
        format!(
            "ccw: {kept:?} pieces, cw: {dropped:?} (Cull::None: {both:?}); torus: {} culled, {differ} pixels differ",
            culled.culled
        ),
        "(2.10) a triangle faces away when its screen winding is clockwise, E_ab(c) = area2 < 0 with y up; culling \
         the positive ones drops the front faces, and testing before the divide by w gets triangles that cross \
         w = 0 wrong",
    )
}

/// (2.11) The shared clipper cuts the triangle with a corner behind the eye at t = 0.6 on the
/// near plane, and the draw covers nothing below a–b; divided first, it covers only there.
pub fn near_plane_clipping_cuts_at_t_and_dividing_first_flips_the_corner() -> Outcome {
    use super::clipping::{
        clip_triangle, covered_below_ab, draw_clipped, draw_divided_first, near_distance, SIZE,
    };
    let tri = clip_triangle();
    let d = tri.map(|v| near_distance(v.p_clip));
    // By hand: z + w = (20/9)·(depth − 1): 20/3 at depth 4, −40/9 at depth −1; t = (20/3)/(20/3 + 40/9) = 0.6.
    let t = d[0] / (d[0] - d[2]);
    let polygon = crate::raster::clipped_polygon(&tri, SIZE.0, SIZE.1);
    let want = [Vec4::new(-0.3, 0.64, -1.0, 1.0), Vec4::new(0.9, 0.64, -1.0, 1.0)];
    let found = want.iter().all(|w| polygon.iter().any(|p| (*p - *w).abs().max_element() < 1e-5));
    let (right, right_stats) = draw_clipped();
    let (wrong, _) = draw_divided_first();
    let (right_below, wrong_below) = (covered_below_ab(&right), covered_below_ab(&wrong));
    let ok = (d[0] - 20.0 / 3.0).abs() < 1e-4
        && (d[2] + 40.0 / 9.0).abs() < 1e-4
        && (t - 0.6).abs() < 1e-5
        && polygon.len() == 4
        && found
        && right_below == 0
        && right_stats.fragments > 0
        && wrong_below > 1000;
    Outcome::check(
        ok,
        "a = (−1.5, −0.8, −4), b = (1.5, −0.8, −4), c = (0.5, 1.6, 1) in view space; 90° field of view, near 1, far 10; 240×240",
        "z + w = 6.6667 at a and b, −4.4444 at c; t = 0.6; a 4-corner polygon with p = (−0.3, 0.64, −1, 1) and q = (0.9, 0.64, −1, 1) (±1e-5); \
         the draw covers no pixel below a–b, the triangle divided first more than 1000 there",
        format!(
            "z + w = {:.4}, {:.4}, {:.4}; t = {t:.6}; polygon {polygon:?}; below a–b: clipped {right_below}, divided first {wrong_below}",
            d[0], d[1], d[2]
        ),
        "(2.11) clip before the divide: d = z + w, t = d_a/(d_a − d_b) from the inside corner, cut the position and \
         the attributes at the same t; dividing by a negative w flips the corner through the eye",
    )
}

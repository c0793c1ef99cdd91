//! The checkpoints of the depth buffer and of culling: the clear value, the cyclic triangles in
//! every order, the painter's algorithm failing on them, NDC z of known depths, z-fighting far
//! away, and back-face culling. `tests/lesson2.rs` runs each under the same name.

use crate::t;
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
        report.push(t!(
            "lesson2-depth_checks-depth-buffer-starts-at-infinity-and-keeps-the-nearest-1",
            k = k,
            x = x,
            y = y,
            got = format!("{:+.5}", got),
            nearer = nearer,
            want = format!("{:+.5}", want)
        ));
    }
    let empty = last.id.iter().zip(&last.depth).filter(|(id, _)| **id < 0).all(|(_, z)| z.is_infinite());
    bad |= !empty;
    Outcome::check(
        !bad,
        t!(
            "lesson2-depth_checks-depth-buffer-starts-at-infinity-and-keeps-the-nearest-2",
            v1 = SIZE.0,
            v2 = SIZE.1
        ),
        t!("lesson2-depth_checks-depth-buffer-starts-at-infinity-and-keeps-the-nearest-3"),
        t!(
            "lesson2-depth_checks-depth-buffer-starts-at-infinity-and-keeps-the-nearest-4",
            all_infinite = all_infinite,
            empty = empty,
            v3 = report.join("; ")
        ),
        t!("lesson2-depth_checks-depth-buffer-starts-at-infinity-and-keeps-the-nearest-5"),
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
        t!("lesson2-depth_checks-cyclic-triangles-are-drawn-correctly-in-every-submission-order-1"),
        t!("lesson2-depth_checks-cyclic-triangles-are-drawn-correctly-in-every-submission-order-2"),
        t!(
            "lesson2-depth_checks-cyclic-triangles-are-drawn-correctly-in-every-submission-order-3",
            v1 = order[0],
            v2 = order[1],
            v3 = order[2],
            d = d,
            wrong = format!("{:?}", wrong)
        ),
        t!("lesson2-depth_checks-cyclic-triangles-are-drawn-correctly-in-every-submission-order-4"),
    )
}

/// The painter's algorithm (last drawn wins) gets one corner wrong in every order.
pub fn painters_algorithm_fails_on_the_cyclic_overlap_in_every_order() -> Outcome {
    let results: Vec<([usize; 3], Vec<usize>)> =
        ORDERS.iter().map(|&o| (o, wrong_corners(&draw_order(&Painter, o).0))).collect();
    let text: Vec<String> = results
        .iter()
        .map(|(o, w)| {
            t!(
                "lesson2-depth_checks-painters-algorithm-fails-on-the-cyclic-overlap-in-every-order-1",
                v1 = o[0],
                v2 = o[1],
                v3 = o[2],
                w = format!("{:?}", w)
            )
        })
        .collect();
    Outcome::check(
        results.iter().all(|(_, w)| !w.is_empty()),
        t!("lesson2-depth_checks-painters-algorithm-fails-on-the-cyclic-overlap-in-every-order-2"),
        t!("lesson2-depth_checks-painters-algorithm-fails-on-the-cyclic-overlap-in-every-order-3"),
        text.join("; "),
        t!("lesson2-depth_checks-painters-algorithm-fails-on-the-cyclic-overlap-in-every-order-4"),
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
        t!("lesson2-depth_checks-ndc-z-of-known-view-depths-follows-the-hyperbola-1"),
        t!("lesson2-depth_checks-ndc-z-of-known-view-depths-follows-the-hyperbola-2"),
        t!(
            "lesson2-depth_checks-ndc-z-of-known-view-depths-follows-the-hyperbola-3",
            v1 = got.iter().map(|(d, _, z)| format!("d {d:.4} → {z:.7}")).collect::<Vec<_>>().join(", "),
            back = format!("{:.1e}", back)
        ),
        t!("lesson2-depth_checks-ndc-z-of-known-view-depths-follows-the-hyperbola-4"),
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
        near_band < 1e-3
            && far_band > 0.1
            && (pushed_total as f64) < 0.05 * course.iter().map(|b| b.1).sum::<usize>() as f64,
        t!("lesson2-depth_checks-z-fighting-appears-far-away-and-a-farther-near-plane-removes-it-1"),
        t!("lesson2-depth_checks-z-fighting-appears-far-away-and-a-farther-near-plane-removes-it-2"),
        t!(
            "lesson2-depth_checks-z-fighting-appears-far-away-and-a-farther-near-plane-removes-it-3",
            v1 = describe(&course),
            v2 = describe(&pushed)
        ),
        t!("lesson2-depth_checks-z-fighting-appears-far-away-and-a-farther-near-plane-removes-it-4"),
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
                t!("lesson2-depth_checks-back-face-culling-drops-the-clockwise-triangles-1"),
                e.to_string(),
                t!("lesson2-depth_checks-back-face-culling-drops-the-clockwise-triangles-2"),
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
        t!("lesson2-depth_checks-back-face-culling-drops-the-clockwise-triangles-3"),
        t!("lesson2-depth_checks-back-face-culling-drops-the-clockwise-triangles-4", back = back),
        t!(
            "lesson2-depth_checks-back-face-culling-drops-the-clockwise-triangles-5",
            kept = format!("{:?}", kept),
            dropped = format!("{:?}", dropped),
            both = format!("{:?}", both),
            culled = culled.culled,
            differ = differ
        ),
        t!("lesson2-depth_checks-back-face-culling-drops-the-clockwise-triangles-6"),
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
        t!("lesson2-depth_checks-near-plane-clipping-cuts-at-t-and-dividing-first-flips-the-corner-1"),
        t!("lesson2-depth_checks-near-plane-clipping-cuts-at-t-and-dividing-first-flips-the-corner-2"),
        t!(
            "lesson2-depth_checks-near-plane-clipping-cuts-at-t-and-dividing-first-flips-the-corner-3",
            v1 = format!("{:.4}", d[0]),
            v2 = format!("{:.4}", d[1]),
            v3 = format!("{:.4}", d[2]),
            t = format!("{:.6}", t),
            polygon = format!("{:?}", polygon),
            right_below = right_below,
            wrong_below = wrong_below
        ),
        t!("lesson2-depth_checks-near-plane-clipping-cuts-at-t-and-dividing-first-flips-the-corner-4"),
    )
}

//! The checkpoints of lesson 2 on whole meshes: a jittered grid, slivers, degenerate
//! triangles and triangles larger than the image. Listed by [`super::checkpoints::all`].

use crate::stages::Reference;
use crate::t;
use glam::{Vec2, Vec3};

use super::checkpoints::{clip_at, clip_counts, clip_tri, Rng};
use super::scene::{centre, count, oriented_edges, InsideRule, Scene};
use crate::framebuffer::Framebuffer;
use crate::lesson::Outcome;
use crate::raster::{draw, ClipVertex, PixelRect, RasterSettings, ScreenTriangle};

/// One triangulated, jittered grid of `n`×`n` quads on a 64×64 image, spacing 8 from 4.
fn jittered_grid(rng: &mut Rng, quarter_pixels: bool) -> Vec<[ClipVertex; 3]> {
    let n = 7;
    let mut verts = vec![Vec2::ZERO; (n + 1) * (n + 1)];
    let mut ws = vec![1.0f32; verts.len()];
    for j in 0..=n {
        for i in 0..=n {
            let mut p = Vec2::new(4.0 + 8.0 * i as f32, 4.0 + 8.0 * j as f32);
            // The boundary stays on a rectangle; interior vertices move by up to 1.5 px.
            if i > 0 && i < n && j > 0 && j < n {
                let d = Vec2::new(rng.range(-1.5, 1.5), rng.range(-1.5, 1.5));
                p += if quarter_pixels { (d * 4.0).round() / 4.0 } else { d };
            }
            verts[j * (n + 1) + i] = p;
            if !quarter_pixels {
                ws[j * (n + 1) + i] = rng.range(0.5, 3.0);
            }
        }
    }
    let at = |i: usize, j: usize| clip_at(verts[j * (n + 1) + i], 64, ws[j * (n + 1) + i]);
    let mut tris = Vec::new();
    for j in 0..n {
        for i in 0..n {
            let (a, b, c, d) = (at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1));
            let pair = if rng.coin() { [[a, b, c], [a, c, d]] } else { [[a, b, d], [b, c, d]] };
            for t in pair {
                tris.push(if rng.coin() { t } else { [t[0], t[2], t[1]] });
            }
        }
    }
    tris
}

/// (2.3) A jittered, triangulated grid covers every pixel centre inside it exactly once.
pub fn jittered_triangulated_grid_has_no_gaps_and_no_double_hits() -> Outcome {
    let mut rng = Rng(2024);
    let mut parts = Vec::new();
    let mut passed = true;
    for (name, quarter) in [
        (t!("lesson2-tiling-jittered-triangulated-grid-has-no-gaps-and-no-double-hits-1"), true),
        (t!("lesson2-tiling-jittered-triangulated-grid-has-no-gaps-and-no-double-hits-2"), false),
    ] {
        let tris = jittered_grid(&mut rng, quarter);
        let scene = Scene::from_clip("grid", 64, 64, &tris);
        let counts = count(&scene, InsideRule::TopLeft);
        // The grid spans 4…60 on both axes; check the centres strictly inside it.
        let (mut holes, mut doubled, mut on_edge, mut n) = (0, 0, 0, 0);
        for y in 4..60 {
            for x in 4..60 {
                n += 1;
                match counts.at(x, y) {
                    0 => holes += 1,
                    1 => {}
                    _ => doubled += 1,
                }
                let p = centre(x, y);
                on_edge += scene.triangles.iter().any(|t| {
                    let e = oriented_edges(t, p);
                    e.min_element() == 0.0 && e.max_element() > 0.0
                }) as usize;
            }
        }
        passed &= holes == 0 && doubled == 0 && scene.triangles.len() == 98 && (!quarter || on_edge > 0);
        parts.push(t!(
            "lesson2-tiling-jittered-triangulated-grid-has-no-gaps-and-no-double-hits-3",
            name = name,
            n = n,
            holes = holes,
            doubled = doubled,
            on_edge = on_edge,
            v6 = scene.triangles.len()
        ));
    }
    Outcome::check(
        passed,
        t!("lesson2-tiling-jittered-triangulated-grid-has-no-gaps-and-no-double-hits-4"),
        t!("lesson2-tiling-jittered-triangulated-grid-has-no-gaps-and-no-double-hits-5"),
        parts.join("; "),
        t!("lesson2-tiling-jittered-triangulated-grid-has-no-gaps-and-no-double-hits-6"),
    )
}

/// (2.3) Very thin triangles still tile: a fan of 1000 slivers and a strip of 400 needles.
pub fn sliver_triangles_are_not_lost_or_doubled() -> Outcome {
    let mut rng = Rng(7);
    let hub = Vec2::new(32.5, 32.5);
    let (n, radius) = (1000usize, 28.0f32);
    let rim: Vec<Vec2> = (0..n)
        .map(|k| hub + radius * Vec2::from_angle(k as f32 / n as f32 * std::f32::consts::TAU))
        .collect();
    let mut tris: Vec<[ClipVertex; 3]> = (0..n)
        .map(|k| {
            let t = [hub, rim[k], rim[(k + 1) % n]];
            clip_tri(if rng.coin() { t } else { [t[0], t[2], t[1]] }, 64)
        })
        .collect();
    // A strip from y = 0.8 to 3.2 cut into 400 needles, each 0.15 px wide at its base.
    let m = 400;
    let xs: Vec<f32> = (0..=m / 2).map(|i| 2.0 + 60.0 * i as f32 / (m / 2) as f32).collect();
    for i in 0..m / 2 {
        let (b0, b1) = (Vec2::new(xs[i], 0.8), Vec2::new(xs[i + 1], 0.8));
        let (t0, t1) = (Vec2::new(xs[i], 3.2), Vec2::new(xs[i + 1], 3.2));
        tris.push(clip_tri([b0, b1, t1], 64));
        tris.push(clip_tri([b0, t1, t0], 64));
    }
    let counts = clip_counts(64, &tris);
    let inner = radius * (std::f32::consts::PI / n as f32).cos() - 1e-3;
    let (mut lost, mut doubled, mut outside, mut checked) = (0, 0, 0, 0);
    for y in 0..64 {
        for x in 0..64 {
            let p = centre(x, y);
            let c = counts.at(x, y);
            doubled += (c > 1) as usize;
            let in_fan = p.distance(hub) < inner;
            let in_strip = p.x > 2.0 && p.x < 62.0 && p.y > 0.8 && p.y < 3.2;
            if in_fan || in_strip {
                checked += 1;
                lost += (c == 0) as usize;
            } else if p.distance(hub) > radius + 1e-3 {
                outside += (c > 0) as usize;
            }
        }
    }
    Outcome::check(
        lost == 0 && doubled == 0 && outside == 0,
        t!(
            "lesson2-tiling-sliver-triangles-are-not-lost-or-doubled-1",
            n = n,
            v2 = format!("{:.3}", 2.0 * radius * (std::f32::consts::PI / n as f32).sin()),
            m = m
        ),
        t!("lesson2-tiling-sliver-triangles-are-not-lost-or-doubled-2", checked = checked),
        t!(
            "lesson2-tiling-sliver-triangles-are-not-lost-or-doubled-3",
            lost = lost,
            doubled = doubled,
            outside = outside,
            checked = checked
        ),
        t!("lesson2-tiling-sliver-triangles-are-not-lost-or-doubled-4"),
    )
}

/// Zero-area triangles draw nothing and are counted as skipped.
pub fn degenerate_triangles_cover_nothing() -> Outcome {
    let v = |x: f32, y: f32| Vec2::new(x, y);
    let flat = [
        [v(0.5, 0.5), v(4.5, 4.5), v(8.5, 8.5)],
        [v(3.5, 3.5), v(3.5, 3.5), v(10.5, 6.5)],
        [v(5.5, 5.5), v(5.5, 5.5), v(5.5, 5.5)],
        [v(1.5, 2.5), v(7.5, 2.5), v(12.5, 2.5)],
    ];
    let screen_none = flat.iter().filter(|t| ScreenTriangle::new(t.map(|p| p.extend(0.0))).is_none()).count();
    let tris: Vec<[ClipVertex; 3]> = flat.iter().map(|t| clip_tri(*t, 16)).collect();
    let mut fb = Framebuffer::new(16, 16);
    let stats = draw(&Reference, &mut fb, tris, &RasterSettings::default(), |_| Vec3::ONE);
    Outcome::check(
        screen_none == 4 && stats.fragments == 0 && fb.covered_count() == 0 && stats.skipped() == 4,
        t!("lesson2-tiling-degenerate-triangles-cover-nothing-1"),
        t!("lesson2-tiling-degenerate-triangles-cover-nothing-2"),
        t!(
            "lesson2-tiling-degenerate-triangles-cover-nothing-3",
            screen_none = screen_none,
            fragments = stats.fragments,
            v3 = fb.covered_count(),
            v4 = stats.skipped(),
            degenerate = stats.degenerate,
            non_finite = stats.non_finite
        ),
        t!("lesson2-tiling-degenerate-triangles-cover-nothing-4"),
    )
}

/// (2.5) The bounding box is clamped to the image, and the scan stays inside it.
pub fn bounding_box_is_clamped_to_the_image() -> Outcome {
    let (w, h) = (64u32, 48u32);
    let tri =
        |p: [(f32, f32); 3]| ScreenTriangle::new(p.map(|(x, y)| Vec3::new(x, y, 0.0))).expect("has area");
    let huge = tri([(-100.3, -50.2), (500.7, 20.1), (30.2, 400.9)]);
    let partial = tri([(-5.3, 10.2), (20.6, 12.1), (8.1, 30.7)]);
    let off = tri([(-50.0, -50.0), (-10.0, -50.0), (-30.0, -10.0)]);
    let huge_box = huge.bounding_box(w, h);
    let partial_box = partial.bounding_box(w, h);
    let off_box = off.bounding_box(w, h);
    // The scan of the huge triangle: every pixel on the image, and the same set as testing
    // every pixel centre of the image with `covers`.
    let (mut scanned, mut outside_image) = (0usize, 0usize);
    huge.for_each_covered(w, h, |x, y, _| {
        scanned += 1;
        outside_image += (x >= w || y >= h) as usize;
    });
    let brute =
        (0..h).flat_map(|y| (0..w).map(move |x| (x, y))).filter(|&(x, y)| huge.covers(centre(x, y))).count();
    let want_huge = PixelRect { x0: 0, y0: 0, x1: w - 1, y1: h - 1 };
    let want_partial = PixelRect { x0: 0, y0: 10, x1: 20, y1: 30 };
    Outcome::check(
        huge_box == Some(want_huge)
            && partial_box == Some(want_partial)
            && off_box.is_none()
            && outside_image == 0
            && scanned == brute,
        t!("lesson2-tiling-bounding-box-is-clamped-to-the-image-1"),
        t!(
            "lesson2-tiling-bounding-box-is-clamped-to-the-image-2",
            want_huge = format!("{:?}", want_huge),
            want_partial = format!("{:?}", want_partial)
        ),
        t!(
            "lesson2-tiling-bounding-box-is-clamped-to-the-image-3",
            huge_box = format!("{:?}", huge_box),
            partial_box = format!("{:?}", partial_box),
            off_box = format!("{:?}", off_box),
            outside_image = outside_image,
            scanned = scanned,
            brute = brute
        ),
        t!("lesson2-tiling-bounding-box-is-clamped-to-the-image-4"),
    )
}

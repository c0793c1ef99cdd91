//! The checkpoints of lesson 2: `tutor check lesson2` and `tests/lesson2.rs` run these same
//! functions (those on whole meshes are in [`super::tiling`]). Each builds triangles, runs the library's rasterizer (`ScreenTriangle`,
//! `prepare`, `draw`) and compares real numbers, with a hint naming the likely mistake.

use crate::stages::Reference;
use crate::t;
use glam::{Vec2, Vec3, Vec4};

use super::scene::{centres_on, count, edge_hits, shared_edges, InsideRule, Scene};
use super::shared_edge_scene;
use super::{depth_checks, tiling};
use crate::framebuffer::Framebuffer;
use crate::lesson::{Checkpoint, Outcome};
use crate::raster::{draw, ClipVertex, RasterSettings, ScreenTriangle};
use crate::viewport::image_row_of_pixel;

/// Every checkpoint, in teaching order.
pub fn all() -> Vec<Checkpoint> {
    vec![
        Checkpoint {
            name: "centroid_barycentrics_are_one_third",
            about: "lesson2-checkpoints-centroid_barycentrics_are_one_third-about",
            check: centroid_barycentrics_are_one_third,
        },
        Checkpoint {
            name: "barycentrics_sum_to_one",
            about: "lesson2-checkpoints-barycentrics_sum_to_one-about",
            check: barycentrics_sum_to_one,
        },
        Checkpoint {
            name: "point_is_rebuilt_from_barycentrics",
            about: "lesson2-checkpoints-point_is_rebuilt_from_barycentrics-about",
            check: point_is_rebuilt_from_barycentrics,
        },
        Checkpoint {
            name: "top_left_rule_owns_top_and_left_edges",
            about: "lesson2-checkpoints-top_left_rule_owns_top_and_left_edges-about",
            check: top_left_rule_owns_top_and_left_edges,
        },
        Checkpoint {
            name: "centre_on_an_edge_is_covered_by_exactly_one_triangle",
            about: "lesson2-checkpoints-centre_on_an_edge_is_covered_by_exactly_one_triangle-about",
            check: centre_on_an_edge_is_covered_by_exactly_one_triangle,
        },
        Checkpoint {
            name: "centres_on_vertices_are_covered_once",
            about: "lesson2-checkpoints-centres_on_vertices_are_covered_once-about",
            check: centres_on_vertices_are_covered_once,
        },
        Checkpoint {
            name: "jittered_triangulated_grid_has_no_gaps_and_no_double_hits",
            about: "lesson2-checkpoints-jittered_triangulated_grid_has_no_gaps_and_no_double_hits-about",
            check: tiling::jittered_triangulated_grid_has_no_gaps_and_no_double_hits,
        },
        Checkpoint {
            name: "sliver_triangles_are_not_lost_or_doubled",
            about: "lesson2-checkpoints-sliver_triangles_are_not_lost_or_doubled-about",
            check: tiling::sliver_triangles_are_not_lost_or_doubled,
        },
        Checkpoint {
            name: "degenerate_triangles_cover_nothing",
            about: "lesson2-checkpoints-degenerate_triangles_cover_nothing-about",
            check: tiling::degenerate_triangles_cover_nothing,
        },
        Checkpoint {
            name: "bounding_box_is_clamped_to_the_image",
            about: "lesson2-checkpoints-bounding_box_is_clamped_to_the_image-about",
            check: tiling::bounding_box_is_clamped_to_the_image,
        },
        Checkpoint {
            name: "depth_buffer_starts_at_infinity_and_keeps_the_nearest",
            about: "lesson2-checkpoints-depth_buffer_starts_at_infinity_and_keeps_the_nearest-about",
            check: depth_checks::depth_buffer_starts_at_infinity_and_keeps_the_nearest,
        },
        Checkpoint {
            name: "cyclic_triangles_are_drawn_correctly_in_every_submission_order",
            about: "lesson2-checkpoints-cyclic_triangles_are_drawn_correctly_in_every_submission_order-about",
            check: depth_checks::cyclic_triangles_are_drawn_correctly_in_every_submission_order,
        },
        Checkpoint {
            name: "painters_algorithm_fails_on_the_cyclic_overlap_in_every_order",
            about: "lesson2-checkpoints-painters_algorithm_fails_on_the_cyclic_overlap_in_every_order-about",
            check: depth_checks::painters_algorithm_fails_on_the_cyclic_overlap_in_every_order,
        },
        Checkpoint {
            name: "ndc_z_of_known_view_depths_follows_the_hyperbola",
            about: "lesson2-checkpoints-ndc_z_of_known_view_depths_follows_the_hyperbola-about",
            check: depth_checks::ndc_z_of_known_view_depths_follows_the_hyperbola,
        },
        Checkpoint {
            name: "z_fighting_appears_far_away_and_a_farther_near_plane_removes_it",
            about:
                "lesson2-checkpoints-z_fighting_appears_far_away_and_a_farther_near_plane_removes_it-about",
            check: depth_checks::z_fighting_appears_far_away_and_a_farther_near_plane_removes_it,
        },
        Checkpoint {
            name: "near_plane_clipping_cuts_at_t_and_dividing_first_flips_the_corner",
            about:
                "lesson2-checkpoints-near_plane_clipping_cuts_at_t_and_dividing_first_flips_the_corner-about",
            check: depth_checks::near_plane_clipping_cuts_at_t_and_dividing_first_flips_the_corner,
        },
        Checkpoint {
            name: "back_face_culling_drops_the_clockwise_triangles",
            about: "lesson2-checkpoints-back_face_culling_drops_the_clockwise_triangles-about",
            check: depth_checks::back_face_culling_drops_the_clockwise_triangles,
        },
    ]
}

/// A small deterministic generator (SplitMix64), so every run checks the same triangles.
pub(super) struct Rng(pub(super) u64);

impl Rng {
    pub(super) fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
    /// Uniform in [lo, hi).
    pub(super) fn range(&mut self, lo: f32, hi: f32) -> f32 {
        lo + (hi - lo) * ((self.next() >> 40) as f32 / (1u64 << 24) as f32)
    }
    pub(super) fn coin(&mut self) -> bool {
        self.next() & 1 == 1
    }
}

/// A clip-space vertex that lands on screen point `p` of a `size`×`size` image, with clip w
/// `w` (the divide by w undoes it). With a power-of-two `size` and w = 1 this is exact.
pub(super) fn clip_at(p: Vec2, size: u32, w: f32) -> ClipVertex {
    let ndc = p / (size as f32 / 2.0) - Vec2::ONE;
    ClipVertex { p_clip: Vec4::new(ndc.x * w, ndc.y * w, 0.0, w), ..Default::default() }
}

pub(super) fn clip_tri(t: [Vec2; 3], size: u32) -> [ClipVertex; 3] {
    t.map(|p| clip_at(p, size, 1.0))
}

/// Fragments per pixel of clip-space triangles on a `size`² image, through `prepare`.
pub(super) fn clip_counts(size: u32, tris: &[[ClipVertex; 3]]) -> super::scene::Counts {
    count(&Scene::from_clip("checkpoint", size, size, tris), InsideRule::TopLeft)
}

/// Some triangles of both windings, thin and large, for the barycentric identities.
fn sample_triangles() -> Vec<ScreenTriangle> {
    let tris = [
        [(10.3, 12.7), (250.1, 40.9), (90.6, 200.2)],
        [(90.6, 200.2), (250.1, 40.9), (10.3, 12.7)],
        [(0.5, 0.5), (1000.25, 3.75), (500.5, 2.0)],
        [(-300.0, 800.0), (1200.0, -50.0), (700.0, 1100.0)],
        [(31.5, 7.25), (32.5, 70.75), (30.0, 40.0)],
    ];
    tris.iter()
        .map(|t| {
            ScreenTriangle::new(t.map(|(x, y)| Vec3::new(x, y, 0.0))).expect("sample triangles have area")
        })
        .collect()
}

/// (2.2) The centroid's barycentrics are ⅓ each.
pub fn centroid_barycentrics_are_one_third() -> Outcome {
    let mut worst = (0f32, Vec3::ZERO);
    for tri in sample_triangles() {
        let [a, b, c] = tri.v.map(|p| p.truncate());
        let bary = tri.barycentric((a + b + c) / 3.0);
        let err = (bary - Vec3::splat(1.0 / 3.0)).abs().max_element();
        if err >= worst.0 {
            worst = (err, bary);
        }
    }
    Outcome::close(
        t!(
            "lesson2-checkpoints-centroid-barycentrics-are-one-third-1",
            x = format!("{:.6}", worst.1.x),
            y = format!("{:.6}", worst.1.y),
            z = format!("{:.6}", worst.1.z)
        ),
        worst.0 as f64,
        0.0,
        1e-5,
        t!("lesson2-checkpoints-centroid-barycentrics-are-one-third-2"),
    )
}

/// Random points around each sample triangle (inside and out).
fn sample_points(tri: &ScreenTriangle, rng: &mut Rng, n: usize) -> Vec<Vec2> {
    let min = tri.v[0].min(tri.v[1]).min(tri.v[2]).truncate();
    let max = tri.v[0].max(tri.v[1]).max(tri.v[2]).truncate();
    let (lo, hi) = (min - (max - min) * 0.5, max + (max - min) * 0.5);
    (0..n).map(|_| Vec2::new(rng.range(lo.x, hi.x), rng.range(lo.y, hi.y))).collect()
}

/// (2.2) α + β + γ = 1 everywhere, not only inside.
pub fn barycentrics_sum_to_one() -> Outcome {
    let mut rng = Rng(2);
    let (mut worst, mut n, mut outside) = (0f32, 0, 0);
    for tri in sample_triangles() {
        for p in sample_points(&tri, &mut rng, 400) {
            let bary = tri.barycentric(p);
            let (alpha, beta, gamma) = (bary.x, bary.y, bary.z);
            worst = worst.max((alpha + beta + gamma - 1.0).abs());
            outside += (bary.min_element() < 0.0) as usize;
            n += 1;
        }
    }
    Outcome::close(
        t!("lesson2-checkpoints-barycentrics-sum-to-one-1", n = n, outside = outside),
        worst as f64,
        0.0,
        1e-4,
        t!("lesson2-checkpoints-barycentrics-sum-to-one-2"),
    )
}

/// (2.4) p = α·a + β·b + γ·c, to rounding relative to the triangle's size.
pub fn point_is_rebuilt_from_barycentrics() -> Outcome {
    let mut rng = Rng(4);
    let (mut worst, mut worst_px, mut n) = (0f32, 0f32, 0);
    for tri in sample_triangles() {
        let [a, b, c] = tri.v.map(|p| p.truncate());
        let size = (a.max(b).max(c) - a.min(b).min(c)).max_element();
        for p in sample_points(&tri, &mut rng, 400) {
            let bary = tri.barycentric(p);
            let (alpha, beta, gamma) = (bary.x, bary.y, bary.z);
            // (2.4)
            let rebuilt = alpha * a + beta * b + gamma * c;
            worst_px = worst_px.max(rebuilt.distance(p));
            worst = worst.max(rebuilt.distance(p) / size);
            n += 1;
        }
    }
    Outcome::close(
        t!(
            "lesson2-checkpoints-point-is-rebuilt-from-barycentrics-1",
            n = n,
            worst_px = format!("{:.1e}", worst_px)
        ),
        worst as f64,
        0.0,
        1e-5,
        t!("lesson2-checkpoints-point-is-rebuilt-from-barycentrics-2"),
    )
}

/// Whether the written image (rows top-down) is lit at screen pixel (x, y).
fn lit(img: &image::RgbImage, x: u32, y: u32) -> bool {
    img.get_pixel(x, image_row_of_pixel(y, img.height())).0.iter().any(|&c| c > 0)
}

/// Draws screen triangles on a 16×16 image through clip space and returns the written image.
fn written_image(tris: &[[Vec2; 3]]) -> image::RgbImage {
    let mut fb = Framebuffer::new(16, 16);
    let clip: Vec<[ClipVertex; 3]> = tris.iter().map(|t| clip_tri(*t, 16)).collect();
    draw(&Reference, &mut fb, clip, &RasterSettings::default(), |_| Vec3::ONE);
    fb.to_image()
}

/// (2.3) Centres on a horizontal top edge and a left edge are covered; on a bottom and a
/// right edge they are not — in the image as written (rows top-down), for both windings.
pub fn top_left_rule_owns_top_and_left_edges() -> Outcome {
    let v = |x: f32, y: f32| Vec2::new(x, y);
    // Each case: a triangle, the 6 pixels whose centres lie inside its named edge, and
    // whether they should be covered.
    let along_x = |y: u32| (3..=8).map(move |x| (x, y)).collect::<Vec<_>>();
    let along_y = |x: u32| (3..=8).map(move |y| (x, y)).collect::<Vec<_>>();
    let cases = [
        ("top", [v(2.5, 7.5), v(9.5, 7.5), v(6.0, 1.0)], along_x(7), true),
        ("bottom", [v(2.5, 2.5), v(9.5, 2.5), v(6.0, 9.0)], along_x(2), false),
        ("left", [v(2.5, 2.5), v(2.5, 9.5), v(9.0, 6.0)], along_y(2), true),
        ("right", [v(9.5, 2.5), v(9.5, 9.5), v(3.0, 6.0)], along_y(9), false),
    ];
    let mut report = Vec::new();
    let mut passed = true;
    for (name, tri, pixels, want) in &cases {
        for (winding, t) in [("ccw", *tri), ("cw", [tri[0], tri[2], tri[1]])] {
            let img = written_image(&[t]);
            let hit = pixels.iter().filter(|&&(x, y)| lit(&img, x, y)).count();
            passed &= hit == if *want { pixels.len() } else { 0 };
            if winding == "ccw" || hit != if *want { pixels.len() } else { 0 } {
                report.push(t!(
                    "lesson2-checkpoints-top-left-rule-owns-top-and-left-edges-1",
                    name = t!(&format!("lesson2-label-edge-{name}")),
                    hit = hit,
                    v3 = if winding == "cw" { " (cw)" } else { "" }
                ));
            }
        }
    }
    // The rectangle of centres x 2.5…9.5, y 2.5…7.5 split in two keeps its top row and left
    // column and loses its bottom row and right column.
    let img =
        written_image(&[[v(2.5, 7.5), v(9.5, 7.5), v(2.5, 2.5)], [v(9.5, 7.5), v(9.5, 2.5), v(2.5, 2.5)]]);
    let lit_set: Vec<(u32, u32)> =
        (0..16).flat_map(|y| (0..16).map(move |x| (x, y))).filter(|&(x, y)| lit(&img, x, y)).collect();
    let expected: Vec<(u32, u32)> = (3..=7).flat_map(|y| (2..=8).map(move |x| (x, y))).collect();
    let mut sorted = lit_set.clone();
    sorted.sort_by_key(|&(x, y)| (y, x));
    passed &= sorted == expected;
    let span = |v: Vec<u32>| format!("{}–{}", v.iter().min().unwrap_or(&0), v.iter().max().unwrap_or(&0));
    report.push(t!(
        "lesson2-checkpoints-top-left-rule-owns-top-and-left-edges-2",
        v1 = lit_set.len(),
        v2 = span(lit_set.iter().map(|p| p.0).collect()),
        v3 = span(lit_set.iter().map(|p| p.1).collect())
    ));
    Outcome::check(
        passed,
        t!("lesson2-checkpoints-top-left-rule-owns-top-and-left-edges-3"),
        t!("lesson2-checkpoints-top-left-rule-owns-top-and-left-edges-4"),
        report.join(", "),
        t!("lesson2-checkpoints-top-left-rule-owns-top-and-left-edges-5"),
    )
}

/// (2.3) Figure 3's shared edge: each of its 12 centres is covered exactly once.
pub fn centre_on_an_edge_is_covered_by_exactly_one_triangle() -> Outcome {
    let scene = shared_edge_scene();
    let edges = shared_edges(&scene);
    let on: Vec<(u32, u32)> = edges.iter().flat_map(|e| centres_on(&scene, e)).collect();
    let counts = count(&scene, InsideRule::TopLeft);
    let hits = edge_hits(&counts, &on);
    Outcome::check(
        edges.len() == 1 && hits.centres == 12 && hits.once == 12 && counts.doubled() == 0,
        t!("lesson2-checkpoints-centre-on-an-edge-is-covered-by-exactly-one-triangle-1"),
        t!("lesson2-checkpoints-centre-on-an-edge-is-covered-by-exactly-one-triangle-2"),
        t!(
            "lesson2-checkpoints-centre-on-an-edge-is-covered-by-exactly-one-triangle-3",
            v1 = edges.len(),
            centres = hits.centres,
            once = hits.once,
            doubled = hits.doubled,
            holes = hits.holes,
            v6 = counts.doubled()
        ),
        t!("lesson2-checkpoints-centre-on-an-edge-is-covered-by-exactly-one-triangle-4"),
    )
}

/// (2.3) A centre exactly on a vertex shared by several triangles is covered once.
pub fn centres_on_vertices_are_covered_once() -> Outcome {
    // A fan of 8 triangles around the centre (8.5, 8.5), alternating windings.
    let hub = Vec2::new(8.5, 8.5);
    let rim: Vec<Vec2> =
        (0..8).map(|k| hub + 6.0 * Vec2::from_angle(k as f32 * std::f32::consts::FRAC_PI_4 + 0.3)).collect();
    let fan: Vec<[ClipVertex; 3]> = (0..8)
        .map(|k| {
            let t =
                if k % 2 == 0 { [hub, rim[k], rim[(k + 1) % 8]] } else { [hub, rim[(k + 1) % 8], rim[k]] };
            clip_tri(t, 16)
        })
        .collect();
    let fan_count = clip_counts(16, &fan).at(8, 8);
    // A 4×3 block of squares whose corners are pixel centres (2.5 + 3i, 2.5 + 3j), each split
    // in two along alternating diagonals: 6 interior vertices, and grid lines through centres.
    let corner = |i: u32, j: u32| Vec2::new(2.5 + 3.0 * i as f32, 2.5 + 3.0 * j as f32);
    let mut block = Vec::new();
    for j in 0..3 {
        for i in 0..4 {
            let (p00, p10, p11, p01) =
                (corner(i, j), corner(i + 1, j), corner(i + 1, j + 1), corner(i, j + 1));
            if (i + j) % 2 == 0 {
                block.push(clip_tri([p00, p10, p11], 16));
                block.push(clip_tri([p00, p11, p01], 16));
            } else {
                block.push(clip_tri([p00, p10, p01], 16));
                block.push(clip_tri([p10, p11, p01], 16));
            }
        }
    }
    let counts = clip_counts(16, &block);
    let vertex_counts: Vec<u32> = (1..3)
        .flat_map(|j| (1..4).map(move |i| (i, j)))
        .map(|(i, j)| counts.at(2 + 3 * i, 2 + 3 * j))
        .collect();
    // Every centre strictly inside the block (x 2.5…14.5, y 2.5…11.5) is covered once.
    let inside_ok = (3..11).all(|y| (3..14).all(|x| counts.at(x, y) == 1));
    Outcome::check(
        fan_count == 1 && vertex_counts.iter().all(|&c| c == 1) && inside_ok && counts.doubled() == 0,
        t!("lesson2-checkpoints-centres-on-vertices-are-covered-once-1"),
        t!("lesson2-checkpoints-centres-on-vertices-are-covered-once-2"),
        t!(
            "lesson2-checkpoints-centres-on-vertices-are-covered-once-3",
            fan_count = fan_count,
            vertex_counts = format!("{:?}", vertex_counts),
            v3 = counts.doubled(),
            inside_ok = inside_ok
        ),
        t!("lesson2-checkpoints-centres-on-vertices-are-covered-once-4"),
    )
}

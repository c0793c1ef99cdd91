//! Learner mode for lesson 2: the inside test, the barycentric coordinates and the depth test
//! the learner writes (`learner/lesson2.rs`), the checks with the mistakes they recognise
//! (`mistakes.rs`), and the stage's picture: a fan of triangles whose edges run through pixel
//! centres, drawn with the learner's functions.

use super::mistakes::{bary_hint, depth_hint, fan_hint, inside_hint, DEPTH_CASES};
use crate::framebuffer::{buffer_to_image, Framebuffer};
use crate::lesson::{Outcome, RunContext};
use crate::practice::{close3, v2, v3, Exercise, PracticeCheck, Task};
use crate::raster::{draw, ClipVertex, RasterSettings};
use crate::stages::{Reference, Stages};
use crate::t;
use crate::varyings::Varyings;
use glam::{Vec2, Vec3, Vec4};

const TASKS: &[Task] = &[
    Task { function: "barycentric", what: "lesson2-practice-task-barycentric" },
    Task { function: "inside", what: "lesson2-practice-task-inside" },
    Task { function: "depth_test", what: "lesson2-practice-task-depth_test" },
];

/// The lesson's exercise.
pub fn exercise() -> Exercise {
    Exercise {
        file: "learner/lesson2.rs",
        tasks: TASKS,
        start: "lesson2-practice-start",
        checks,
        picture,
        picture_caption: "lesson2-practice-picture-caption",
    }
}

/// The exercise checks, in teaching order.
pub fn checks() -> Vec<PracticeCheck> {
    vec![
        PracticeCheck {
            name: "barycentrics_at_the_vertices_centroid_and_a_point",
            about: "lesson2-practice-barycentrics_at_the_vertices_centroid_and_a_point-about",
            check: barycentrics_at_the_vertices_centroid_and_a_point,
        },
        PracticeCheck {
            name: "barycentrics_of_a_clockwise_triangle_are_positive_inside",
            about: "lesson2-practice-barycentrics_of_a_clockwise_triangle_are_positive_inside-about",
            check: barycentrics_of_a_clockwise_triangle_are_positive_inside,
        },
        PracticeCheck {
            name: "inside_covers_both_windings",
            about: "lesson2-practice-inside_covers_both_windings-about",
            check: inside_covers_both_windings,
        },
        PracticeCheck {
            name: "shared_edges_are_covered_exactly_once",
            about: "lesson2-practice-shared_edges_are_covered_exactly_once-about",
            check: shared_edges_are_covered_exactly_once,
        },
        PracticeCheck {
            name: "depth_test_keeps_the_nearer_fragment",
            about: "lesson2-practice-depth_test_keeps_the_nearer_fragment-about",
            check: depth_test_keeps_the_nearer_fragment,
        },
    ]
}

const TRIANGLE: [Vec2; 3] = [Vec2::new(1.0, 1.0), Vec2::new(9.0, 2.0), Vec2::new(4.0, 8.0)];

fn compare_bary(tri: [Vec2; 3], points: &[Vec2], stages: &dyn Stages) -> Outcome {
    Outcome::all(points.iter().map(|&p| {
        let expected = Reference.barycentric(tri, p);
        let actual = stages.barycentric(tri, p);
        let passed = close3(actual, expected, 1e-5);
        Outcome::check(
            passed,
            format!("barycentric([{}, {}, {}], p = {})", v2(tri[0]), v2(tri[1]), v2(tri[2]), v2(p)),
            format!("{} ± 1e-5", v3(expected)),
            v3(actual),
            if passed { String::new() } else { bary_hint(tri, p, actual, stages) },
        )
    }))
}

fn barycentrics_at_the_vertices_centroid_and_a_point(stages: &dyn Stages) -> Outcome {
    let centroid = (TRIANGLE[0] + TRIANGLE[1] + TRIANGLE[2]) / 3.0;
    compare_bary(TRIANGLE, &[TRIANGLE[0], TRIANGLE[1], centroid, Vec2::new(5.0, 4.0)], stages)
}

fn barycentrics_of_a_clockwise_triangle_are_positive_inside(stages: &dyn Stages) -> Outcome {
    let cw = [TRIANGLE[0], TRIANGLE[2], TRIANGLE[1]];
    compare_bary(cw, &[Vec2::new(5.0, 4.0), Vec2::new(4.0, 3.0)], stages)
}

fn inside_covers_both_windings(stages: &dyn Stages) -> Outcome {
    let cw = [TRIANGLE[0], TRIANGLE[2], TRIANGLE[1]];
    let centroid = (TRIANGLE[0] + TRIANGLE[1] + TRIANGLE[2]) / 3.0;
    let outside = Vec2::new(8.0, 6.0);
    let cases =
        [(TRIANGLE, centroid, true), (cw, centroid, true), (TRIANGLE, outside, false), (cw, outside, false)];
    let got = cases.map(|(tri, p, _)| stages.inside(tri, p));
    let hint = inside_hint(got);
    Outcome::all(cases.into_iter().zip(got).map(|((tri, p, expected), actual)| {
        Outcome::check(
            actual == expected,
            t!(
                "lesson2-practice-inside-covers-both-windings-1",
                v1 = v2(tri[0]),
                v2 = v2(tri[1]),
                v3 = v2(tri[2]),
                v4 = if tri == cw {
                    t!("lesson2-label-clockwise")
                } else {
                    t!("lesson2-label-counter-clockwise")
                },
                v5 = v2(p)
            ),
            expected.to_string(),
            actual.to_string(),
            hint.clone(),
        )
    }))
}

/// The fan: the square [10.5, 38.5] × [4.5, 32.5] cut into 8 triangles around its centre, every
/// edge horizontal, vertical or diagonal through pixel centres; odd ones listed clockwise.
fn fan() -> Vec<[Vec2; 3]> {
    let c = Vec2::new(24.5, 18.5);
    let ring = [
        Vec2::new(10.5, 4.5),
        Vec2::new(24.5, 4.5),
        Vec2::new(38.5, 4.5),
        Vec2::new(38.5, 18.5),
        Vec2::new(38.5, 32.5),
        Vec2::new(24.5, 32.5),
        Vec2::new(10.5, 32.5),
        Vec2::new(10.5, 18.5),
    ];
    (0..8)
        .map(|k| {
            let (a, b) = (ring[k], ring[(k + 1) % 8]);
            if k % 2 == 0 {
                [c, a, b]
            } else {
                [c, b, a]
            }
        })
        .collect()
}

fn shared_edges_are_covered_exactly_once(stages: &dyn Stages) -> Outcome {
    let (tris, size) = (fan(), (48, 40));
    let (mut twice, mut none, mut on_edges) = (Vec::new(), Vec::new(), 0);
    for j in 0..size.1 {
        for i in 0..size.0 {
            let p = Vec2::new(i as f32 + 0.5, j as f32 + 0.5);
            let in_square = (10.5..=38.5).contains(&p.x) && (4.5..=32.5).contains(&p.y);
            // The reference covers the square's interior and its bottom and left sides.
            let expected = tris.iter().filter(|&&t| Reference.inside(t, p)).count();
            let got = tris.iter().filter(|&&t| stages.inside(t, p)).count();
            let on_edge = tris.iter().any(|&t| Reference.barycentric(t, p).min_element() == 0.0) && in_square;
            on_edges += on_edge as usize;
            if got > expected {
                twice.push((i, j, on_edge));
            } else if got < expected {
                none.push((i, j, on_edge));
            }
        }
    }
    let passed = twice.is_empty() && none.is_empty();
    let show = |v: &[(u32, u32, bool)]| {
        v.iter().take(4).map(|(i, j, _)| format!("({i}, {j})")).collect::<Vec<_>>().join(", ")
            + if v.len() > 4 { ", …" } else { "" }
    };
    let all_on_edges = twice.iter().chain(&none).all(|t| t.2);
    Outcome::check(
        passed,
        t!("lesson2-practice-shared-edges-are-covered-exactly-once-1", on_edges = on_edges),
        t!("lesson2-practice-shared-edges-are-covered-exactly-once-2"),
        t!(
            "lesson2-practice-shared-edges-are-covered-exactly-once-3",
            v1 = twice.len(),
            v2 = show(&twice),
            v3 = none.len(),
            v4 = show(&none)
        ),
        if passed { String::new() } else { fan_hint(&tris, size, stages, all_on_edges) },
    )
}

fn depth_test_keeps_the_nearer_fragment(stages: &dyn Stages) -> Outcome {
    let got: Vec<bool> = DEPTH_CASES.iter().map(|&(z, s, _)| stages.depth_test(z, s)).collect();
    let passed = DEPTH_CASES.iter().zip(&got).all(|(c, g)| c.2 == *g);
    let show = |v: Vec<String>| v.join(", ");
    Outcome::check(
        passed,
        t!("lesson2-practice-depth-test-keeps-the-nearer-fragment-1"),
        show(DEPTH_CASES.iter().map(|c| c.2.to_string()).collect()),
        show(got.iter().map(|g| g.to_string()).collect()),
        if passed { String::new() } else { depth_hint(&got) },
    )
}

/// The picture's image: 64×64 pixels, powers of two, so that the pixel-centre positions of
/// [`fan`] survive NDC → screen exactly; each pixel enlarged to 6×6.
const PICTURE: (u32, u32) = (64, 64);
const ZOOM: u32 = 6;
/// Where the picture puts screen point (0, 0) of the fan's coordinates: whole pixels, so that
/// centres stay centres, and the scene in the middle of the image.
const OFFSET: Vec2 = Vec2::new(8.0, 12.0);

/// Screen points at NDC depth `z` as clip-space vertices with w = 1: `x_ndc = 2x/W − 1`, which
/// the viewport (1.6) turns back into x.
fn clip_triangle(tri: [Vec2; 3], z: f32) -> [ClipVertex; 3] {
    let (w, h) = (PICTURE.0 as f32, PICTURE.1 as f32);
    tri.map(|p| ClipVertex {
        p_clip: Vec4::new(2.0 * (p.x + OFFSET.x) / w - 1.0, 2.0 * (p.y + OFFSET.y) / h - 1.0, z, 1.0),
        varyings: Varyings::default(),
    })
}

/// Per pixel, the triangle (its index in `tris`) that won, drawn through `stages`.
fn winners(stages: &dyn Stages, tris: impl IntoIterator<Item = [ClipVertex; 3]>) -> Framebuffer {
    let mut fb = Framebuffer::new(PICTURE.0, PICTURE.1);
    draw(stages, &mut fb, tris, &RasterSettings::default(), |_| Vec3::ZERO);
    fb
}

/// The fan (z = 0.5), a triangle in front (z = 0.2) and one behind (z = 0.8), drawn by the
/// pipeline with `stages`: coverage by their `inside`, colour by their `barycentric`, the depth
/// test by their `depth_test`. Each pixel enlarged to 6×6.
pub fn picture(stages: &dyn Stages, _ctx: &RunContext) -> anyhow::Result<image::RgbImage> {
    let fan: Vec<[ClipVertex; 3]> = fan().into_iter().map(|t| clip_triangle(t, 0.5)).collect();
    let front = [Vec2::new(30.0, 12.0), Vec2::new(46.0, 20.0), Vec2::new(28.0, 38.0)];
    let behind = [Vec2::new(2.0, 2.0), Vec2::new(20.0, 10.0), Vec2::new(6.0, 26.0)];
    let scene = fan.iter().copied().chain([clip_triangle(front, 0.2), clip_triangle(behind, 0.8)]);
    let mut fb = Framebuffer::new(PICTURE.0, PICTURE.1);
    fb.clear_color(Vec3::splat(0.1));
    draw(stages, &mut fb, scene, &RasterSettings::default(), |frag| {
        let shade = if frag.triangle < fan.len() { 1.0 } else { 0.55 };
        frag.bary_screen.clamp(Vec3::ZERO, Vec3::ONE) * shade
    });
    // A centre two fan triangles both cover: all of the fan is at one depth, so the depth
    // test gives it to the same one of the two (the first drawn, or the last) in either
    // order, and the fan drawn forward and backward disagree on its winner.
    let forward = winners(stages, fan.iter().copied());
    let backward = winners(stages, fan.iter().rev().copied());
    let last = fan.len() as i32 - 1;
    let doubled = |i: usize| forward.id[i] >= 0 && forward.id[i] != last - backward.id[i];
    let small = buffer_to_image(PICTURE.0, PICTURE.1, |x, y| {
        let i = fb.index(x, y);
        if doubled(i) {
            Vec3::new(1.0, 0.0, 1.0)
        } else {
            fb.color[i]
        }
    });
    Ok(image::RgbImage::from_fn(PICTURE.0 * ZOOM, PICTURE.1 * ZOOM, |x, y| {
        *small.get_pixel(x / ZOOM, y / ZOOM)
    }))
}

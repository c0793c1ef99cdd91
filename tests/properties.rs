//! Properties of the shared rasterizer on random inputs (proptest): watertight meshes under the
//! top-left rule, perspective-correct interpolation against the exact ray–plane value, weights
//! that sum to 1, clipping that leaves visible triangles alone, results independent of the
//! vertex order, depth ties kept by the earlier triangle, and results independent of the
//! number of threads the draw runs on.

use glam::{Mat4, Vec2, Vec3, Vec4};
use proptest::prelude::*;
use tutor::raster::{clear_and_draw_threads, ByIndex};
use tutor::raster::{prepare, ClipVertex, Cull, RasterSettings};
use tutor::transform::{perspective, Frustum};
use tutor::{draw, draw_threads, DrawScratch, Framebuffer, Interpolation, Reference, Varyings};

/// `cases` random cases (or `PROPTEST_CASES`, to search harder), from a fresh seed each run.
fn config(cases: u32) -> ProptestConfig {
    let cases = std::env::var("PROPTEST_CASES").ok().and_then(|n| n.parse().ok()).unwrap_or(cases);
    ProptestConfig { cases, failure_persistence: None, ..ProptestConfig::default() }
}

fn vertex(p_clip: Vec4, attr: Vec4) -> ClipVertex {
    ClipVertex { p_clip, varyings: Varyings { attr, ..Default::default() } }
}

/// Fragments per pixel of `triangles` without a depth test, through `prepare` and the scan.
fn counts(triangles: &[[ClipVertex; 3]], width: u32, height: u32) -> Vec<u32> {
    let mut count = vec![0; (width * height) as usize];
    for tri in triangles {
        if let Ok((pieces, _)) = prepare(tri, width, height, Cull::None) {
            for piece in &pieces {
                piece.screen.for_each_covered(width, height, |x, y, _| count[(y * width + x) as usize] += 1);
            }
        }
    }
    count
}

/// A grid of `nx`×`ny` quads over NDC [−1.25, 1.25]², interior vertices jittered by up to a
/// fifth of a cell (so every quad stays convex and either diagonal splits it) or snapped to
/// pixel centres, so that edges run through centres), each quad split on a random diagonal,
/// each triangle of random winding, each vertex given a random w (the same NDC point).
#[derive(Clone, Debug)]
struct Grid {
    width: u32,
    height: u32,
    triangles: Vec<[ClipVertex; 3]>,
}

fn grid(snapping: bool) -> impl Strategy<Value = Grid> {
    (
        1usize..6,
        1usize..6,
        prop::sample::select(vec![8u32, 16, 32, 37]),
        prop::sample::select(vec![8u32, 16, 29]),
    )
        .prop_flat_map(move |(nx, ny, width, height)| {
            let n = (nx + 1) * (ny + 1);
            (
                Just((nx, ny, width, height)),
                prop::collection::vec((-0.2f32..0.2, -0.2f32..0.2, 0.05f32..20.0, -0.9f32..0.9), n),
                prop::collection::vec(any::<(bool, bool, bool)>(), nx * ny),
                any::<bool>().prop_map(move |snap| snap && snapping),
            )
        })
        .prop_map(|((nx, ny, width, height), jitter, splits, snap)| {
            let point = |i: usize, j: usize| {
                let (jx, jy, w, z) = jitter[j * (nx + 1) + i];
                let border = |k: usize, n: usize| k == 0 || k == n;
                let mut p = Vec2::new(
                    -1.25 + 2.5 * (i as f32 + if border(i, nx) { 0.0 } else { jx }) / nx as f32,
                    -1.25 + 2.5 * (j as f32 + if border(j, ny) { 0.0 } else { jy }) / ny as f32,
                );
                // Snapping moves a vertex by up to half a pixel more: only on cells of 4 pixels
                // or more, where the quads stay convex, and on sizes that are powers of two,
                // where a centre's NDC 2(k + ½)/W − 1 is exact in f32.
                let roomy = width as usize >= 4 * nx && height as usize >= 4 * ny;
                let exact = width.is_power_of_two() && height.is_power_of_two();
                let snap = snap && roomy && exact;
                if snap && !border(i, nx) && !border(j, ny) {
                    // Onto a pixel centre: NDC (2(k + ½)/W − 1).
                    let centre = |v: f32, size: u32| {
                        let k = ((v + 1.0) * size as f32 / 2.0 - 0.5).round();
                        2.0 * (k + 0.5) / size as f32 - 1.0
                    };
                    p = Vec2::new(centre(p.x, width), centre(p.y, height));
                }
                // A snapped vertex gets a power-of-two w, so that x·w/w is x again and the vertex
                // lies exactly on the centre: f32 edge functions are exact on shared edges, but
                // within 1e-5 px of a shared vertex two edges' signs may disagree (a fixed-point
                // rasterizer, snapping to 1/256 px, has no such case).
                let w = if snap { w.log2().round().exp2() } else { w };
                Vec4::new(p.x * w, p.y * w, z * w, w)
            };
            let mut triangles = Vec::new();
            for j in 0..ny {
                for i in 0..nx {
                    let (a, b, c, d) = (point(i, j), point(i + 1, j), point(i + 1, j + 1), point(i, j + 1));
                    let (diagonal, flip0, flip1) = splits[j * nx + i];
                    let pair = if diagonal { [[a, b, c], [a, c, d]] } else { [[a, b, d], [b, c, d]] };
                    for (tri, flip) in pair.into_iter().zip([flip0, flip1]) {
                        let tri = if flip { [tri[0], tri[2], tri[1]] } else { tri };
                        triangles.push(tri.map(|p| vertex(p, Vec4::ZERO)));
                    }
                }
            }
            Grid { width, height, triangles }
        })
}

proptest! {
    #![proptest_config(config(96))]

    #[test]
    fn a_random_mesh_on_a_random_grid_covers_every_pixel_exactly_once(g in grid(true)) {
        let count = counts(&g.triangles, g.width, g.height);
        let bad = count.iter().position(|&c| c != 1);
        prop_assert!(bad.is_none(), "pixel {:?} covered {} times", bad.map(|i| (i as u32 % g.width, i as u32 / g.width)), bad.map_or(0, |i| count[i]));
        let mut fb = Framebuffer::new(g.width, g.height);
        let stats = draw(&Reference, &mut fb, g.triangles.iter().copied(), &RasterSettings::default(), |_| Vec3::ONE);
        prop_assert_eq!(stats.fragments, (g.width * g.height) as usize);
    }

    #[test]
    fn a_mesh_cut_by_the_near_plane_is_hit_at_most_once_per_pixel(g in grid(false), tilt in -3.0f32..3.0, lift in -2.0f32..0.5) {
        // Tilt the grid in depth so that part of it lies behind the near plane or the eye:
        // z' = z + (tilt·x + lift)·w, w' = w·(1 + tilt·y) may go negative.
        let tilted: Vec<[ClipVertex; 3]> = g.triangles.iter().map(|t| t.map(|v| {
            let p = v.p_clip;
            vertex(Vec4::new(p.x, p.y, p.z + (tilt * p.x / p.w + lift) * p.w, p.w * (1.0 + tilt * p.y / p.w)), Vec4::ZERO)
        })).collect();
        let count = counts(&tilted, g.width, g.height);
        prop_assert!(count.iter().all(|&c| c <= 1), "a pixel covered twice: {:?}", count);
    }
}

/// A view-space triangle in front of (or partly behind) a 60° camera, near 0.1, far 100.
fn view_triangle(behind: bool) -> impl Strategy<Value = [Vec3; 3]> {
    let z = if behind { -8.0f32..1.0 } else { -8.0f32..-0.3 };
    prop::array::uniform3((-3.0f32..3.0, -3.0f32..3.0, z)).prop_map(|v| v.map(|(x, y, z)| Vec3::new(x, y, z)))
}

/// The camera's projection: 60°, square, near 0.1, far 100.
fn camera() -> Mat4 {
    perspective(&Frustum::from_fov(60.0, 1.0, 0.1, 100.0))
}

proptest! {
    #![proptest_config(config(64))]

    #[test]
    fn an_affine_attribute_interpolated_perspective_correctly_is_the_exact_ray_plane_value(
        p_view in view_triangle(true), a in prop::array::uniform3(-1.0f32..1.0), b in -1.0f32..1.0,
    ) {
        let n = (p_view[1] - p_view[0]).cross(p_view[2] - p_view[0]);
        prop_assume!(n.length() > 0.05);
        let size = 40;
        let clip_from_view = camera();
        let view_from_clip = clip_from_view.inverse();
        let f = |p: Vec3| Vec3::from(a).dot(p) + b;
        let tri = p_view.map(|p| vertex(clip_from_view * p.extend(1.0), Vec4::new(f(p), 0.0, 0.0, 0.0)));
        let mut fb = Framebuffer::new(size, size);
        let settings = RasterSettings { interpolation: Interpolation::PerspectiveCorrect, cull: Cull::None };
        let mut worst = 0.0f32;
        draw(&Reference, &mut fb, [tri], &settings, |frag| {
            // The ray through the pixel centre, from the eye, and where it meets the plane.
            let ndc = Vec2::new(2.0 * (frag.x as f32 + 0.5) / size as f32 - 1.0, 2.0 * (frag.y as f32 + 0.5) / size as f32 - 1.0);
            let d = view_from_clip.project_point3(ndc.extend(1.0));
            let t = n.dot(p_view[0]) / n.dot(d);
            let exact = f(d * t);
            let scale = 1.0 + (d * t).length();
            worst = worst.max((frag.varyings.attr.x - exact).abs() / scale);
            Vec3::ONE
        });
        prop_assert!(worst < 2e-3, "largest error {} (relative)", worst);
    }

    #[test]
    fn the_weights_sum_to_one_to_rounding(p_view in view_triangle(true)) {
        let clip_from_view = camera();
        let tri = p_view.map(|p| vertex(clip_from_view * p.extend(1.0), Vec4::ZERO));
        // (2.2) Screen weights: each edge function is two products of up to L² (L the piece's
        // longest side), so their sum is 1 to a few ε·L²/|A|, A the doubled area.
        if let Ok((pieces, _)) = prepare(&tri, 32, 32, Cull::None) {
            for piece in &pieces {
                let v = piece.screen.points();
                let l2 = (0..3).map(|k| (v[k] - v[(k + 1) % 3]).length_squared()).fold(0.0, f32::max);
                let bound = 4.0 * f32::EPSILON * (1.0 + l2 / piece.screen.area2.abs());
                piece.screen.for_each_covered(32, 32, |x, y, b| {
                    assert!((b.x + b.y + b.z - 1.0).abs() <= bound, "({x}, {y}): {b}, bound {bound}");
                });
            }
        }
        // (3.2) The corrected weights are divided by their sum: 1 to a few ε, whatever the shape.
        let mut fb = Framebuffer::new(32, 32);
        let mut worst = 0.0f32;
        draw(&Reference, &mut fb, [tri], &RasterSettings::default(), |frag| {
            worst = worst.max((frag.bary.x + frag.bary.y + frag.bary.z - 1.0).abs());
            Vec3::ONE
        });
        prop_assert!(worst <= 4.0 * f32::EPSILON, "|α + β + γ − 1| up to {}", worst);
    }
}

/// A clip-space point inside the view volume, or out to a side within the guard band.
fn inside(side: f32) -> impl Strategy<Value = Vec4> {
    (-side..side, -side..side, -0.999f32..0.999, 0.01f32..1e4)
        .prop_map(|(x, y, z, w)| Vec4::new(x * w, y * w, z * w, w))
}

proptest! {
    #![proptest_config(config(256))]

    #[test]
    fn clipping_a_triangle_inside_the_view_volume_or_the_guard_band_changes_nothing(
        p in prop::array::uniform3(inside(30.0)), size in 1u32..200,
    ) {
        let tri = [0, 1, 2].map(|k| vertex(p[k], Vec4::new(k as f32, 1.0, 2.0, 3.0)));
        let Ok((pieces, clipped)) = prepare(&tri, size, size, Cull::None) else { return Ok(()) };
        prop_assert!(!clipped);
        prop_assert_eq!(pieces.len(), 1);
        let piece = &pieces[0];
        for k in 0..3 {
            // The divide and the viewport, exactly as (1.7) and (1.6) write them.
            let p_ndc = p[k].truncate() * (1.0 / p[k].w);
            let p_screen = tutor::screen_from_ndc(p_ndc, size, size);
            prop_assert_eq!(piece.screen.v[k], p_screen);
            prop_assert_eq!(piece.varyings[k], tri[k].varyings);
        }
        prop_assert!(piece.noperspective.is_none());
    }

    #[test]
    fn the_result_does_not_depend_on_the_order_of_the_vertices(
        p in prop::array::uniform3((-3.0f32..3.0, -3.0f32..3.0, -3.0f32..3.0, -1.0f32..3.0)),
    ) {
        let size = 24;
        let tri = [0, 1, 2].map(|k| { let (x, y, z, w) = p[k]; vertex(Vec4::new(x, y, z, w), Vec4::new(k as f32, 0.0, 0.0, 0.0)) });
        let draw_one = |t: [ClipVertex; 3]| {
            let mut fb = Framebuffer::new(size, size);
            let settings = RasterSettings { interpolation: Interpolation::PerspectiveCorrect, cull: Cull::None };
            let mut attr = vec![f32::NAN; (size * size) as usize];
            draw(&Reference, &mut fb, [t], &settings, |f| { attr[(f.y * size + f.x) as usize] = f.varyings.attr.x; Vec3::ONE });
            (fb, attr)
        };
        let (first, first_attr) = draw_one(tri);
        // Unclipped, every rotation gives the same edge functions bit for bit; clipped, the
        // polygon is fanned from another corner, and the pieces' weights differ by rounding.
        // That rounding grows with the pieces' size on screen (ε·L²/area): values are compared
        // only where every w ≥ 0.2, which keeps the pieces within a few image widths; a piece
        // reaching out to the guard band has no more than about 1e-2 to give.
        let clipped = prepare(&tri, size, size, Cull::None).is_ok_and(|(_, clipped)| clipped);
        let (depth_tol, attr_tol) = if clipped { (1e-3, 1e-2) } else { (1e-5, 1e-4) };
        let compare_values = p.iter().all(|v| v.3 >= 0.2);
        // Rotations keep the winding; the reversed order flips it, and both windings are drawn.
        for t in [[tri[1], tri[2], tri[0]], [tri[2], tri[0], tri[1]], [tri[2], tri[1], tri[0]]] {
            let (fb, attr) = draw_one(t);
            prop_assert_eq!(&fb.id, &first.id);
            for i in 0..fb.depth.len() {
                if fb.id[i] >= 0 && compare_values {
                    prop_assert!((fb.depth[i] - first.depth[i]).abs() <= depth_tol, "depth {} vs {}", fb.depth[i], first.depth[i]);
                    prop_assert!((attr[i] - first_attr[i]).abs() <= attr_tol, "attr {} vs {}", attr[i], first_attr[i]);
                }
            }
        }
    }

    #[test]
    fn depth_ties_keep_the_earlier_triangle(p in prop::array::uniform3(inside(1.2)), copies in 2usize..5) {
        let tri = p.map(|q| vertex(q, Vec4::ZERO));
        let mut fb = Framebuffer::new(20, 20);
        draw(&Reference, &mut fb, vec![tri; copies], &RasterSettings::default(), |_| Vec3::ONE);
        prop_assert!(fb.id.iter().all(|&id| id <= 0), "a later copy won a tie: {:?}", fb.id);
    }

    #[test]
    fn the_result_does_not_depend_on_the_number_of_threads(
        g in grid(false),
        threads in 2usize..9,
        copies in 1usize..3,
        naive in any::<bool>(),
    ) {
        // The grid's triangles, some repeated (depth ties), over frames that several tiles cut.
        let triangles: Vec<[ClipVertex; 3]> =
            g.triangles.iter().flat_map(|t| std::iter::repeat_n(*t, copies)).collect();
        let interpolation = if naive { Interpolation::Naive } else { Interpolation::PerspectiveCorrect };
        let settings = RasterSettings { interpolation, cull: Cull::None };
        let (width, height) = (g.width * 3, g.height * 3);
        let draw_on = |n: usize| {
            let mut fb = Framebuffer::new(width, height);
            let stats = draw_threads(&Reference, &mut fb, &mut DrawScratch::default(), triangles.iter().copied(), &settings, n, |f| {
                Vec3::new(f.varyings.attr.x, f.z_ndc, f.bary.y)
            });
            (fb, stats)
        };
        let (one, one_stats) = draw_on(1);
        let (many, many_stats) = draw_on(threads);
        prop_assert_eq!(one_stats, many_stats);
        prop_assert_eq!(&one.id, &many.id);
        let bits = |fb: &Framebuffer| {
            (fb.depth.iter().map(|d| d.to_bits()).collect::<Vec<_>>(),
             fb.color.iter().map(|c| c.to_array().map(f32::to_bits)).collect::<Vec<_>>())
        };
        prop_assert!(bits(&one) == bits(&many), "{} threads changed a depth or a colour", threads);
        // The same triangles fetched by index, prepared on every thread, into a dirty frame.
        let mut indexed = Framebuffer::new(width, height);
        indexed.depth.fill(-1.0);
        indexed.id.fill(5);
        let by_index = ByIndex { count: triangles.len(), triangle: |i: usize| triangles[i] };
        let indexed_stats = clear_and_draw_threads(&Reference, &mut indexed, &mut DrawScratch::default(), by_index, &settings, threads, |f| {
            Vec3::new(f.varyings.attr.x, f.z_ndc, f.bary.y)
        });
        prop_assert_eq!(one_stats, indexed_stats);
        prop_assert_eq!(&one.id, &indexed.id);
        prop_assert!(bits(&one) == bits(&indexed), "{} threads by index changed a depth or a colour", threads);
    }
}

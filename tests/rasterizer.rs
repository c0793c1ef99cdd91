//! The shared rasterizer's own rules, below the lessons: near-plane clipping, the depth test,
//! skipped triangles, culling and the one row flip.

use glam::{Vec3, Vec4};
use tutor::raster::{prepare, Skip};
use tutor::Reference;
use tutor::*;

fn vertex(p: Vec4) -> ClipVertex {
    ClipVertex { p_clip: p, varyings: Varyings::default() }
}

fn ndc_triangle(a: (f32, f32), b: (f32, f32), c: (f32, f32), z: f32) -> [ClipVertex; 3] {
    [a, b, c].map(|(x, y)| vertex(Vec4::new(x, y, z, 1.0)))
}

#[test]
fn a_triangle_crossing_the_near_plane_is_clipped_not_wrapped() {
    // One vertex behind the camera (w < 0): without clipping it would project to the far
    // side of the image. Clipped, the triangle keeps to the side of its visible vertices.
    let near = 0.1;
    let frustum = transform::Frustum::from_fov(90.0, 1.0, near, 10.0);
    let clip_from_view = transform::perspective(&frustum);
    let view = [Vec3::new(-1.0, -0.5, -2.0), Vec3::new(1.0, -0.5, -2.0), Vec3::new(0.0, -0.5, 1.0)];
    let tri = view.map(|p| vertex(clip_from_view * p.extend(1.0)));
    let (pieces, clipped) = prepare(&tri, 64, 64, Cull::None).expect("visible part");
    assert!(clipped);
    assert_eq!(pieces.len(), 2, "a triangle with one vertex behind the near plane becomes a quad");
    let mut fb = Framebuffer::new(64, 64);
    let stats = draw(&Reference, &mut fb, [tri], &RasterSettings::default(), |_| Vec3::ONE);
    assert_eq!(stats.clipped, 1);
    // The floor is below the eye (y = −0.5), so every covered pixel is in the bottom half.
    let covered: Vec<(u32, u32)> =
        (0..64).flat_map(|y| (0..64).map(move |x| (x, y))).filter(|&(x, y)| fb.covered(x, y)).collect();
    assert!(covered.len() > 300, "only {} pixels", covered.len());
    assert!(covered.iter().all(|&(_, y)| y < 32), "a covered pixel above the horizon: wrap-around");
    // The clipped edge lies on the near plane: z_ndc ≥ −1 everywhere.
    assert!(fb.depth.iter().filter(|d| d.is_finite()).all(|&d| d >= -1.0 - 1e-5));
}

#[test]
fn a_triangle_entirely_behind_the_near_plane_is_skipped_and_counted() {
    let tri =
        [Vec4::new(0.0, 0.0, -2.0, 1.0), Vec4::new(1.0, 0.0, -2.0, 1.0), Vec4::new(0.0, 1.0, -2.0, 1.0)]
            .map(vertex);
    assert_eq!(prepare(&tri, 8, 8, Cull::None).err(), Some(Skip::BehindNear));
    let mut fb = Framebuffer::new(8, 8);
    let stats = draw(&Reference, &mut fb, [tri], &RasterSettings::default(), |_| Vec3::ONE);
    assert_eq!((stats.behind_near, fb.covered_count()), (1, 0));
}

#[test]
fn nan_and_degenerate_triangles_are_skipped_and_counted() {
    let nan = ndc_triangle((f32::NAN, 0.0), (1.0, 0.0), (0.0, 1.0), 0.0);
    let flat = ndc_triangle((-1.0, -1.0), (0.0, 0.0), (1.0, 1.0), 0.0);
    let mut fb = Framebuffer::new(8, 8);
    let stats = draw(&Reference, &mut fb, [nan, flat], &RasterSettings::default(), |_| Vec3::ONE);
    assert_eq!((stats.non_finite, stats.degenerate, stats.skipped()), (1, 1, 2));
    assert_eq!(fb.covered_count(), 0);
}

#[test]
fn the_nearer_fragment_wins_and_ties_keep_the_earlier_triangle() {
    let far = ndc_triangle((-1.0, -1.0), (3.0, -1.0), (-1.0, 3.0), 0.5);
    let near = ndc_triangle((-1.0, -1.0), (3.0, -1.0), (-1.0, 3.0), -0.5);
    let tie = ndc_triangle((-1.0, -1.0), (3.0, -1.0), (-1.0, 3.0), -0.5);
    let mut fb = Framebuffer::new(4, 4);
    let ids = [Vec3::X, Vec3::Y, Vec3::Z];
    draw(&Reference, &mut fb, [far, near, tie], &RasterSettings::default(), |f| ids[f.triangle]);
    assert!(fb.id.iter().all(|&i| i == 1), "{:?}", fb.id);
    assert!(fb.depth.iter().all(|&d| (d + 0.5).abs() < 1e-6));
}

#[test]
fn back_face_culling_drops_clockwise_triangles_only() {
    let ccw = ndc_triangle((-1.0, -1.0), (1.0, -1.0), (-1.0, 1.0), 0.0);
    let cw = ndc_triangle((1.0, 1.0), (1.0, -1.0), (-1.0, 1.0), 0.0);
    let settings = RasterSettings { cull: Cull::Back, ..Default::default() };
    let mut fb = Framebuffer::new(8, 8);
    let stats = draw(&Reference, &mut fb, [ccw, cw], &settings, |_| Vec3::ONE);
    // The lower-left half of 8×8: 28 centres strictly inside; the 8 on the hypotenuse belong
    // to it only if it were a top or left edge, and a right edge is neither.
    assert_eq!((stats.culled, fb.covered_count()), (1, 28));
}

#[test]
fn screen_row_zero_is_the_bottom_row_of_the_written_image() {
    // A triangle covering only the bottom screen row's first pixel.
    let tri = ndc_triangle((-1.0, -1.0), (-0.5, -1.0), (-1.0, -0.5), 0.0);
    let mut fb = Framebuffer::new(8, 8);
    draw(&Reference, &mut fb, [tri], &RasterSettings::default(), |_| Vec3::ONE);
    let img = fb.to_image();
    assert_eq!(img.get_pixel(0, 7).0, [255, 255, 255], "screen (0, 0) is image row H − 1");
    assert_eq!(img.get_pixel(0, 0).0, [0, 0, 0]);
    assert_eq!(image_row(0.5, 8), 7);
    assert_eq!(image_row(7.5, 8), 0);
}

#[test]
fn a_triangle_behind_the_eye_is_skipped_even_when_it_passes_the_near_test() {
    // w < 0 with z ≥ −w: the old near-plane-only test let it through, and dividing by the
    // negative w drew it inverted on the far side of the image.
    let tri =
        [Vec4::new(-0.5, -0.5, 2.0, -1.0), Vec4::new(0.5, -0.5, 2.0, -1.0), Vec4::new(0.0, 0.5, 2.0, -1.0)]
            .map(vertex);
    assert_eq!(prepare(&tri, 16, 16, Cull::None).err(), Some(Skip::BehindNear));
    let mut fb = Framebuffer::new(16, 16);
    let stats = draw(&Reference, &mut fb, [tri], &RasterSettings::default(), |_| Vec3::ONE);
    assert_eq!((stats.behind_near, stats.fragments, fb.covered_count()), (1, 0, 0));
}

#[test]
fn a_vertex_at_w_zero_is_a_point_at_infinity_and_the_strip_toward_it_is_drawn() {
    // (0, 1, 0, 0) is the point at infinity straight up: the triangle is the strip above the
    // edge from NDC (−0.5, −0.5) to (0.5, −0.5), screen x 4 … 12 and y ≥ 4 on 16×16: 8
    // columns × 12 rows of centres.
    let tri =
        [Vec4::new(-0.5, -0.5, 0.0, 1.0), Vec4::new(0.5, -0.5, 0.0, 1.0), Vec4::new(0.0, 1.0, 0.0, 0.0)]
            .map(vertex);
    let mut fb = Framebuffer::new(16, 16);
    let stats = draw(&Reference, &mut fb, [tri], &RasterSettings::default(), |_| Vec3::ONE);
    assert_eq!((stats.clipped, stats.skipped()), (1, 0));
    for y in 0..16 {
        for x in 0..16 {
            assert_eq!(fb.covered(x, y), (4..12).contains(&x) && y >= 4, "pixel ({x}, {y})");
        }
    }
    assert!(fb.depth.iter().filter(|d| d.is_finite()).all(|&d| d.abs() <= 1e-6));
}

#[test]
fn a_triangle_beyond_the_far_plane_is_skipped_and_one_crossing_it_is_cut_at_depth_one() {
    let beyond = ndc_triangle((-1.0, -1.0), (3.0, -1.0), (-1.0, 3.0), 1.5);
    let mut fb = Framebuffer::new(8, 8);
    let stats = draw(&Reference, &mut fb, [beyond], &RasterSettings::default(), |_| Vec3::ONE);
    assert_eq!((stats.beyond_far, fb.covered_count()), (1, 0));
    // z_ndc runs from 0 at the left edge to 2 at the right: the far plane cuts it at x = 0.
    let crossing =
        [Vec4::new(-1.0, -1.0, 0.0, 1.0), Vec4::new(1.0, -1.0, 2.0, 1.0), Vec4::new(-1.0, 1.0, 0.0, 1.0)]
            .map(vertex);
    let mut fb = Framebuffer::new(8, 8);
    let stats = draw(&Reference, &mut fb, [crossing], &RasterSettings::default(), |_| Vec3::ONE);
    assert_eq!(stats.clipped, 1);
    // Covered: the centres of the lower-left half strictly inside (i + j ≤ 6) with screen
    // x < 4, where z ≤ 1: columns 0 to 3 hold 7, 6, 5 and 4 of them.
    assert!((0..8).all(|y| (4..8).all(|x| !fb.covered(x, y))), "a pixel beyond the far plane is drawn");
    assert_eq!(fb.covered_count(), 7 + 6 + 5 + 4);
    assert!(fb.depth.iter().filter(|d| d.is_finite()).all(|&d| (0.0..=1.0).contains(&d)));
}

#[test]
fn a_vertex_at_1e30_is_clipped_to_the_guard_band_and_the_triangle_still_fills_the_screen() {
    // Edges from (−1, −1) and (−1, 1) to x = 1e30: on screen, the whole 16×16 image. Divided
    // and scanned unclipped, the edge functions would have no precision left at 8e30 pixels.
    let tri =
        [Vec4::new(-1.0, -1.0, 0.0, 1.0), Vec4::new(1e30, -1.0, 0.0, 1.0), Vec4::new(-1.0, 1.0, 0.0, 1.0)]
            .map(vertex);
    let mut fb = Framebuffer::new(16, 16);
    let stats = draw(&Reference, &mut fb, [tri], &RasterSettings::default(), |_| Vec3::ONE);
    assert_eq!((stats.clipped, fb.covered_count()), (1, 256));
    let (pieces, _) = prepare(&tri, 16, 16, Cull::None).expect("visible");
    let reach = tutor::raster::GUARD_BAND + 16.0;
    assert!(pieces.iter().all(|p| p.screen.v.iter().all(|v| v.x.abs() <= reach * 1.0001)));
}

/// How many of a triangle's pieces cover each pixel centre of a `width`×`height` image.
fn piece_counts(tri: &[ClipVertex; 3], width: u32, height: u32, cull: Cull) -> Vec<u32> {
    let mut count = vec![0; (width * height) as usize];
    if let Ok((pieces, _)) = prepare(tri, width, height, cull) {
        for piece in &pieces {
            piece.screen.for_each_covered(width, height, |x, y, _| count[(y * width + x) as usize] += 1);
        }
    }
    count
}

#[test]
fn the_pieces_of_a_clipped_triangle_meet_at_the_fan_apex_without_overlap() {
    // Two triangles the fuzzer found (tests/fuzz_regressions/clip_draw/crash-0e6aa82a and
    // crash-d95c0740): each is cut into a polygon of five corners, one of them within 4e-4 px of
    // a pixel centre ((8.50036, 6.5) beside (8.5, 6.5); (4.500007, 17.5) beside (4.5, 17.5)).
    // Fanned from that corner, the diagonals, anchored at their far ends 4096 px away, missed it
    // by their rounding and two pieces both covered the centre. The fan now starts at the
    // corner every edge through it is anchored at.
    let cases = [
        (
            [
                Vec4::new(1.4398443e34, 1e-30, 1e-30, 3.4028235e38),
                Vec4::new(1e-30, -1.0, -1.0, -1.0),
                Vec4::new(-1.0, 1.0, 1.0, 1.0),
            ],
            (17, 13, Cull::None),
            (8, 6),
        ),
        (
            [
                Vec4::new(1.504692e-36, -0.0, 0.0, 1e-30),
                Vec4::new(0.0, 1e-30, 1e-30, f32::MIN_POSITIVE),
                Vec4::new(-1.0, -1.0, -1.0, -1.0),
            ],
            (9, 35, Cull::Back),
            (4, 17),
        ),
    ];
    for (p, (w, h, cull), (x, y)) in cases {
        let tri = p.map(vertex);
        let (pieces, clipped) = prepare(&tri, w, h, cull).expect("visible");
        assert!(clipped && pieces.len() == 3, "{} pieces", pieces.len());
        let count = piece_counts(&tri, w, h, cull);
        assert_eq!(count[(y * w + x) as usize], 1, "the centre beside the corner");
        assert!(count.iter().all(|&c| c <= 1), "a pixel covered twice: {count:?}");
        assert!(count.iter().filter(|&&c| c == 1).count() > 10, "the polygon covers pixels");
    }
}

//! The draw's per-pixel capture: `draw_capture` keeps what the shader hands back at each
//! visible pixel in a `PixelMap`, addressed like the framebuffer.

use glam::{Vec3, Vec4};
use tutor::raster::{draw_capture, ClipVertex, PixelMap, RasterSettings};
use tutor::{draw, Framebuffer, Reference, Varyings};

fn vertex(x: f32, y: f32, z: f32) -> ClipVertex {
    ClipVertex { p_clip: Vec4::new(x, y, z, 1.0), varyings: Varyings::default() }
}

/// A big triangle far away (z = 0.5) and a small one in front of it (z = −0.5), on 16×16.
fn scene() -> [[ClipVertex; 3]; 2] {
    [
        [vertex(-1.0, -1.0, 0.5), vertex(1.0, -1.0, 0.5), vertex(-1.0, 1.0, 0.5)],
        [vertex(-0.75, -0.75, -0.5), vertex(0.0, -0.75, -0.5), vertex(-0.75, 0.0, -0.5)],
    ]
}

#[test]
fn the_capture_holds_the_visible_fragments_value() {
    let mut fb = Framebuffer::new(16, 16);
    let settings = RasterSettings::default();
    let (stats, kept) = draw_capture(&Reference, &mut fb, scene(), &settings, |frag| {
        (Vec3::splat(frag.triangle as f32), Some((frag.triangle, frag.z_ndc)))
    });
    let id = |x, y| kept.at(x, y).map(|v| v.0);
    let z = |x, y| kept.at(x, y).map_or(f32::NAN, |v| v.1);
    // Pixel (2, 2), centre (2.5, 2.5) = NDC (−0.6875, −0.6875), lies in both: the nearer wins.
    assert_eq!(id(2, 2), Some(1));
    assert!((z(2, 2) + 0.5).abs() < 1e-6, "z = {}", z(2, 2));
    // Pixel (10, 1) is covered by the big triangle alone, (15, 15) by neither.
    assert_eq!(id(10, 1), Some(0));
    assert!((z(10, 1) - 0.5).abs() < 1e-6, "z = {}", z(10, 1));
    assert_eq!(id(15, 15), None);
    // The big triangle covers the 15·16/2 centres with i + j ≤ 14 (i + j = 15 lies on its
    // hypotenuse, a right edge): one value per shaded pixel.
    assert_eq!(stats.shaded, 120);
    assert_eq!(kept.len(), stats.shaded);
    // Exactly where the framebuffer has a winner, and the same one.
    for y in 0..16 {
        for x in 0..16 {
            let winner = fb.id[fb.index(x, y)];
            assert_eq!(id(x, y).map(|t| t as i32), (winner >= 0).then_some(winner), "pixel ({x}, {y})");
        }
    }
}

#[test]
fn a_capture_draws_the_same_frame_as_draw() {
    let shade = |t: usize, z: f32| Vec3::new(t as f32 * 0.5, z + 0.5, 0.25);
    let mut plain = Framebuffer::new(16, 16);
    let settings = RasterSettings::default();
    let stats = draw(&Reference, &mut plain, scene(), &settings, |f| shade(f.triangle, f.z_ndc));
    let mut captured = Framebuffer::new(16, 16);
    let (captured_stats, _) = draw_capture(&Reference, &mut captured, scene(), &settings, |f| {
        (shade(f.triangle, f.z_ndc), Some(()))
    });
    assert_eq!(stats, captured_stats);
    assert_eq!(plain.color, captured.color);
    assert_eq!(plain.depth, captured.depth);
    assert_eq!(plain.id, captured.id);
}

#[test]
fn a_shader_that_keeps_nothing_leaves_the_pixel_empty() {
    let mut fb = Framebuffer::new(16, 16);
    let (stats, kept) = draw_capture(&Reference, &mut fb, scene(), &RasterSettings::default(), |frag| {
        (Vec3::ONE, (frag.triangle == 1).then_some(frag.x))
    });
    // The small triangle's visible pixels: screen (2, 2), (8, 2), (2, 8) covers the 5·6/2 = 15
    // centres with i, j ≥ 2 and i + j ≤ 8.
    assert_eq!(kept.len(), 15);
    assert!(kept.len() < stats.shaded);
    assert!(kept.iter().all(|(x, _, &v)| v == x));
}

#[test]
fn a_pixel_map_is_addressed_and_walked_like_the_framebuffer() {
    let map = PixelMap::from_fn(3, 2, |x, y| (x != 1).then_some(10 * y + x));
    assert_eq!((map.width(), map.height()), (3, 2));
    assert_eq!(map.at(2, 1), Some(&12));
    assert_eq!(map.at(1, 0), None);
    // Bottom row first, left to right.
    let walked: Vec<(u32, u32, u32)> = map.iter().map(|(x, y, v)| (x, y, *v)).collect();
    assert_eq!(walked, [(0, 0, 0), (2, 0, 2), (0, 1, 10), (2, 1, 12)]);
    assert_eq!(map.values().copied().collect::<Vec<_>>(), [0, 2, 10, 12]);
    let doubled = map.map(|v| v * 2);
    assert_eq!(doubled.at(2, 1), Some(&24));
    assert_eq!(doubled.len(), 4);
    assert!(!doubled.is_empty() && PixelMap::<u8>::new(2, 2).is_empty());
}

#[test]
fn a_pixel_maps_image_has_row_zero_at_the_top() {
    let mut map = PixelMap::new(2, 3);
    map.set(0, 0, Some(1.0f32));
    let img = map.to_image(Vec3::ZERO, |&v| Vec3::splat(v));
    // Screen row 0 (the bottom) is the image's last row, as the framebuffer writes it.
    assert_eq!(img.get_pixel(0, 2).0, [255, 255, 255]);
    assert_eq!(img.get_pixel(0, 0).0, [0, 0, 0]);
    assert_eq!(img.get_pixel(1, 2).0, [0, 0, 0]);
}

#[test]
#[should_panic(expected = "outside the 2×2 map")]
fn a_pixel_outside_the_map_is_refused() {
    PixelMap::<u8>::new(2, 2).at(2, 0);
}

use glam::{Vec2, Vec3, Vec4};
use tutor::*;

#[test]
fn smoke() {
    // Two triangles sharing the diagonal of a 8x8 square, vertices at pixel corners.
    let v = |x: f32, y: f32| ClipVertex { p_clip: Vec4::new(x / 4.0 - 1.0, y / 4.0 - 1.0, 0.0, 1.0), varyings: Varyings::default() };
    let tris = vec![[v(0., 0.), v(8., 0.), v(8., 8.)], [v(0., 0.), v(8., 8.), v(0., 8.)]];
    let mut count = vec![0; 64];
    for t in &tris {
        let (pieces, _) = raster::prepare(t, 8, 8, Cull::None).unwrap();
        pieces[0].screen.for_each_covered(8, 8, |x, y, b| { count[(y * 8 + x) as usize] += 1; assert!((b.x + b.y + b.z - 1.0).abs() < 1e-5); });
    }
    assert!(count.iter().all(|&c| c == 1), "{count:?}");
    let st = ScreenTriangle::new([Vec3::new(0.5, 0.5, 0.), Vec3::new(4.5, 0.5, 0.), Vec3::new(0.5, 4.5, 0.)]).unwrap();
    // bottom edge horizontal with interior above: not a top edge -> not covered; left edge vertical: covered
    assert!(!st.covers(Vec2::new(2.5, 0.5)));
    assert!(st.covers(Vec2::new(0.5, 2.5)));
    let mut fb = Framebuffer::new(8, 8);
    let stats = draw(&mut fb, tris, &RasterSettings::default(), |_| Vec3::ONE);
    assert_eq!(fb.covered_count(), 64);
    assert_eq!(stats.shaded, 64);
}

//! Near-plane clipping (2.11), shown: a triangle with one corner behind the camera, the polygon
//! the rasterizer's own clipper (`raster::clipped_polygon`, the one `prepare` fans into pieces)
//! cuts it into in clip space, and what goes wrong when the corners are divided by w first.
//!
//! The camera is the shared perspective (1.5) with a 90° field of view, aspect 1, near 1, far
//! 10, so x_ndc = x/d and y_ndc = y/d at view depth d = −z_view, and every number can be
//! worked by hand: the near-plane distance z_clip + w is (2f/(f − n))·(d − n) = (20/9)·(d − 1).

use crate::t;
use glam::{Vec2, Vec3, Vec4};

use crate::figure::{panels, with_key, Panel, Swatch, BACKGROUND};

use crate::framebuffer::Framebuffer;
use crate::lesson::{Figure, Number};
use crate::overlay::{Anchor, Overlay, Style};
use crate::raster::{clipped_polygon, draw, prepare, ClipVertex, Cull, DrawStats, RasterSettings};
use crate::stages::Reference;
use crate::transform::{perspective, Frustum};

/// The image the screen panels are drawn on.
pub const SIZE: (u32, u32) = (240, 240);
/// The camera's near and far planes.
pub const NEAR: f32 = 1.0;
/// The far plane.
pub const FAR: f32 = 10.0;

/// The triangle in view space: a and b 4 units in front of the camera, c 1 unit behind it.
pub const VIEW: [Vec3; 3] =
    [Vec3::new(-1.5, -0.8, -4.0), Vec3::new(1.5, -0.8, -4.0), Vec3::new(0.5, 1.6, 1.0)];

/// The camera's clip-from-view matrix (1.5).
pub fn clip_from_view() -> glam::Mat4 {
    perspective(&Frustum::from_fov(90.0, 1.0, NEAR, FAR))
}

/// The triangle in clip space.
pub fn clip_triangle() -> [ClipVertex; 3] {
    let m = clip_from_view();
    VIEW.map(|p| ClipVertex { p_clip: m * p.extend(1.0), ..Default::default() })
}

/// (2.11) The signed distance of a clip-space point to the near plane, z + w (≥ 0 visible).
pub fn near_distance(p_clip: Vec4) -> f32 {
    p_clip.z + p_clip.w
}

/// The triangle drawn correctly: clipped in clip space by the shared rasterizer, then divided.
pub fn draw_clipped() -> (Framebuffer, DrawStats) {
    let mut fb = Framebuffer::new(SIZE.0, SIZE.1);
    fb.clear_color(Vec3::splat(0.09));
    let stats = draw(&Reference, &mut fb, [clip_triangle()], &RasterSettings::default(), |_| rgb(RIGHT));
    (fb, stats)
}

/// The mistake: every corner divided by its w first (c's w is negative), the divided points
/// then drawn as an ordinary triangle (w = 1, z = 0) through the same rasterizer.
pub fn divided_first() -> [Vec2; 3] {
    clip_triangle().map(|v| v.p_clip.truncate().truncate() / v.p_clip.w)
}

/// The triangle of [`divided_first`], drawn.
pub fn draw_divided_first() -> (Framebuffer, DrawStats) {
    let tri =
        divided_first().map(|p| ClipVertex { p_clip: Vec4::new(p.x, p.y, 0.0, 1.0), ..Default::default() });
    let mut fb = Framebuffer::new(SIZE.0, SIZE.1);
    fb.clear_color(Vec3::splat(0.09));
    let stats = draw(&Reference, &mut fb, [tri], &RasterSettings::default(), |_| rgb(WRONG));
    (fb, stats)
}

/// Pixels covered below the line through a and b on screen (y_ndc < a's): the visible part of
/// the triangle lies above it, from a and b up to the near plane.
pub fn covered_below_ab(fb: &Framebuffer) -> usize {
    let y_ab = clip_triangle()[0].p_clip.y / clip_triangle()[0].p_clip.w;
    let row_ab = ((y_ab + 1.0) / 2.0 * SIZE.1 as f32).floor() as u32;
    (0..row_ab)
        .flat_map(|y| (0..SIZE.0).map(move |x| (x, y)))
        .filter(|&(x, y)| fb.id[fb.index(x, y)] >= 0)
        .count()
}

const RIGHT: [u8; 3] = [80, 190, 120];
const WRONG: [u8; 3] = [220, 80, 80];
const NEAR_PLANE: Style = Style::solid([255, 210, 60, 255], 2.0);
const OUTLINE: Style = Style::solid([255, 255, 255, 230], 1.5);
const BEHIND: Style = Style { rgba: [200, 200, 200, 200], width: 1.5, dashed: true };

fn rgb(c: [u8; 3]) -> Vec3 {
    Vec3::from(c.map(|v| v as f32 / 255.0))
}

fn screen(p_ndc: Vec2) -> Vec2 {
    (p_ndc + Vec2::ONE) * Vec2::new(SIZE.0 as f32, SIZE.1 as f32) / 2.0
}

/// The top view (x across, view depth d = −z_view up): the camera, its field of view, the near
/// plane, the triangle and the part of it in front of the near plane.
fn top_view(polygon: &[Vec4]) -> image::RgbaImage {
    let (w, h) = (300u32, 300u32);
    let mut ov = Overlay::blank(w, h, BACKGROUND, 1.0);
    ov.text_size = 12.0;
    // x from −3 to 3, d from −2 to 5.
    let to = |x: f32, d: f32| Vec2::new((x + 3.0) / 6.0 * w as f32, (d + 2.0) / 7.0 * h as f32);
    let cam = to(0.0, 0.0);
    // The field of view: x = ±d for a 90° frustum, out to d = 5.
    ov.segment(cam, to(-5.0, 5.0), Style::solid([140, 140, 160, 255], 1.0));
    ov.segment(cam, to(5.0, 5.0), Style::solid([140, 140, 160, 255], 1.0));
    ov.segment(to(-3.0, NEAR), to(3.0, NEAR), NEAR_PLANE);
    ov.label(to(-3.0, NEAR), &t!("lesson2-clipping-top-view-1"), Anchor::AboveRight);
    let v = VIEW.map(|p| to(p.x, -p.z));
    ov.polygon(&v, BEHIND, None);
    // The clipped polygon: in clip space x = x_view (cot 45° = 1) and w = d.
    let poly: Vec<Vec2> = polygon.iter().map(|p| to(p.x, p.w)).collect();
    ov.polygon(&poly, OUTLINE, Some([RIGHT[0], RIGHT[1], RIGHT[2], 170]));
    ov.point(cam, 4.0, Style::solid([255, 255, 255, 255], 1.0));
    ov.label(cam, &t!("lesson2-label-clipping-eye"), Anchor::BelowRight);
    for (p, name, anchor) in [
        (v[0], "a (d = 4)".to_string(), Anchor::AboveLeft),
        (v[1], "b (d = 4)".to_string(), Anchor::AboveRight),
        (v[2], t!("lesson2-clipping-top-view-2"), Anchor::BelowRight),
    ] {
        ov.point(p, 3.5, Style::solid([255, 255, 255, 255], 1.0));
        ov.label(p, &name, anchor);
    }
    for (p, name, anchor) in [
        (poly_corner(polygon, 0), "p", Anchor::BelowRight),
        (poly_corner(polygon, 1), "q", Anchor::BelowRight),
    ] {
        let s = to(p.x, p.w);
        ov.ring(s, 5.0, NEAR_PLANE);
        ov.label(s, name, anchor);
    }
    ov.into_image()
}

/// The two corners the clipper made on the near plane (w = n, z = −w): p on edge c–a, q on b–c.
fn poly_corner(polygon: &[Vec4], k: usize) -> Vec4 {
    let mut on_near: Vec<Vec4> = polygon.iter().copied().filter(|p| (p.w - NEAR).abs() < 1e-4).collect();
    on_near.sort_by(|a, b| a.x.total_cmp(&b.x));
    on_near.get(k).copied().unwrap_or(Vec4::ZERO)
}

/// Figure: near-plane clipping in clip space, against dividing first.
pub fn figure() -> Figure {
    let tri = clip_triangle();
    let polygon = clipped_polygon(&tri, SIZE.0, SIZE.1);
    let d = tri.map(|v| near_distance(v.p_clip));
    // (2.11) t along a → c and b → c, where z + w = 0.
    let t_ac = d[0] / (d[0] - d[2]);
    let t_bc = d[1] / (d[1] - d[2]);
    let (p, q) = (poly_corner(&polygon, 0), poly_corner(&polygon, 1));
    let (right, right_stats) = draw_clipped();
    let (wrong, wrong_stats) = draw_divided_first();
    let pieces = prepare(&tri, SIZE.0, SIZE.1, Cull::None).map(|(p, _)| p.len()).unwrap_or(0);
    let mut right_ov = Overlay::from_framebuffer(&right, 1);
    right_ov.text_size = 12.0;
    let ndc = |p: Vec4| screen(p.truncate().truncate() / p.w);
    let poly_screen: Vec<Vec2> = polygon.iter().map(|&p| ndc(p)).collect();
    right_ov.polygon(&poly_screen, OUTLINE, None);
    for (pt, name) in [(tri[0].p_clip, "a"), (tri[1].p_clip, "b"), (p, "p"), (q, "q")] {
        right_ov.label(ndc(pt), name, if pt.y < 0.0 { Anchor::BelowRight } else { Anchor::AboveRight });
    }
    let mut wrong_ov = Overlay::from_framebuffer(&wrong, 1);
    wrong_ov.text_size = 12.0;
    let dv = divided_first();
    wrong_ov.polygon(&dv.map(screen), OUTLINE, None);
    wrong_ov.label(screen(dv[0]), "a", Anchor::AboveLeft);
    wrong_ov.label(screen(dv[1]), "b", Anchor::AboveRight);
    let c_wrong = dv[2];
    // c/w lies below the image: named in the top-left corner, away from the triangle.
    let c_text =
        t!("lesson2-clipping-figure-1", x = format!("{:.1}", c_wrong.x), y = format!("{:.1}", c_wrong.y))
            .replace('-', "−");
    wrong_ov.label(Vec2::new(0.0, SIZE.1 as f32), &c_text, Anchor::BelowRight);
    let below = covered_below_ab(&wrong);
    let picture = with_key(
        &panels(
            &[
                Panel::new(top_view(&polygon), t!("lesson2-clipping-figure-2")),
                Panel::new(right_ov.into_image(), t!("lesson2-clipping-figure-3")),
                Panel::new(wrong_ov.into_image(), t!("lesson2-clipping-figure-4", below = below)),
            ],
            3,
        ),
        &[
            (Swatch::Fill(RIGHT), t!("lesson2-clipping-figure-5")),
            (Swatch::Line(BEHIND), t!("lesson2-clipping-figure-6")),
            (Swatch::Line(NEAR_PLANE), t!("lesson2-clipping-figure-7")),
            (Swatch::Fill(WRONG), t!("lesson2-clipping-figure-8")),
        ],
    );
    let f4 = |v: f32| format!("{v:.4}").replace('-', "−");
    Figure::png(
        "lesson2_clipping.png",
        t!("lesson2-clipping-figure-9"),
        t!(
            "lesson2-clipping-figure-10",
            v1 = f4(d[0]),
            v2 = f4(d[2]),
            v3 = f4(d[0]),
            v4 = f4(d[0]),
            v5 = f4(-d[2]),
            v6 = f4(t_ac),
            v7 = f4(p.x),
            v8 = f4(p.y),
            v9 = f4(q.x),
            v10 = f4(q.y),
            pieces = pieces,
            fragments = right_stats.fragments,
            v13 = f4(c_wrong.x),
            v14 = f4(c_wrong.y),
            below = below
        ),
        &["2.11"],
        vec![
            Number::new(
                t!("lesson2-clipping-figure-11"),
                format!("{}, {}, {}", f4(d[0]), f4(d[1]), f4(d[2])),
            ),
            Number::new(
                t!("lesson2-clipping-figure-12"),
                t!("lesson2-clipping-figure-13", v1 = f4(t_ac), v2 = f4(t_bc)),
            ),
            Number::new(t!("lesson2-clipping-figure-14"), polygon.len()),
            Number::new(
                t!("lesson2-clipping-figure-15"),
                format!("{} / {}", right_stats.fragments, wrong_stats.fragments),
            ),
            Number::new(t!("lesson2-clipping-figure-16"), below),
        ],
        picture,
    )
}

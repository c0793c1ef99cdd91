//! The z-buffer, (2.6) and (2.7): three triangles that overlap in a cycle, which no drawing
//! order gets right without a depth buffer (the painter's algorithm), and the rasterizer's
//! depth test, which gets them right in every order; then the buffer itself, step by step:
//! cleared to +∞, each triangle's fragments compared with what is stored and kept only when
//! nearer.

use crate::t;
use glam::{DVec2, Vec2, Vec3, Vec4};

use crate::figure::{colormap, panels, with_colorbar, with_key, Panel, Swatch};
use crate::framebuffer::{buffer_to_image, Framebuffer};
use crate::lesson::{Figure, Number};
use crate::overlay::{Anchor, Overlay, Style};
use crate::raster::{draw, ClipVertex, DrawStats, RasterSettings};
use crate::stages::{Reference, Stage, StageSet, Stages};

/// The image the cyclic triangles are drawn on.
pub const SIZE: (u32, u32) = (300, 300);
/// The flat colours of T0, T1, T2.
pub const COLOURS: [[u8; 3]; 3] = [[225, 95, 85], [95, 185, 105], [85, 140, 225]];
/// The colour of a depth that is still +∞ in the depth-buffer pictures.
pub const CLEARED: [u8; 3] = [46, 52, 72];
/// NDC z of each triangle's base (far) and tip (near).
pub const FAR_Z: f32 = 0.6;
/// NDC z of each triangle's tip.
pub const NEAR_Z: f32 = -0.6;
/// The corners lie on a circle of this radius (NDC).
const RADIUS: f32 = 0.5;
/// Half the width of a triangle's base (NDC).
const HALF_BASE: f32 = 0.3;
/// How far a base lies behind its corner and a tip beyond the next, in side lengths.
const BEHIND: f32 = 0.25;
const BEYOND: f32 = 0.25;

/// Corner k of the equilateral triangle along whose sides the three triangles lie (NDC).
pub fn corner(k: usize) -> Vec2 {
    let a = (90.0 + 120.0 * (k % 3) as f32).to_radians();
    Vec2::new(a.cos(), a.sin()) * RADIUS
}

/// The vertices of triangle k in NDC with their z: a long wedge along the side from corner k to
/// corner k + 1, its base (far, z = +0.6) behind corner k and its tip (near, z = −0.6) beyond
/// corner k + 1. So at corner k + 1 it lies over triangle k + 1, whose base is there: T0 over
/// T1, T1 over T2, T2 over T0 — a cycle.
pub fn wedge(k: usize) -> [Vec3; 3] {
    let (c0, c1) = (corner(k), corner(k + 1));
    let side = c1 - c0;
    let u = side.normalize();
    let n = Vec2::new(-u.y, u.x);
    let base = c0 - side * BEHIND;
    let tip = c1 + side * BEYOND;
    [(base + n * HALF_BASE).extend(FAR_Z), (base - n * HALF_BASE).extend(FAR_Z), tip.extend(NEAR_Z)]
}

/// The three triangles in clip space with w = 1, so that clip = NDC and z is exactly affine.
pub fn cyclic_triangles() -> [[ClipVertex; 3]; 3] {
    [0, 1, 2]
        .map(|k| wedge(k).map(|p| ClipVertex { p_clip: Vec4::new(p.x, p.y, p.z, 1.0), ..Default::default() }))
}

/// The NDC z of triangle k at corner j, worked out along its axis: a share s of the way from
/// its base to its tip, z = 0.6 − 1.2·s, with s = 0.25/1.5 = 1/6 at corner k (z = +0.4) and
/// s = 1.25/1.5 = 5/6 at corner k + 1 (z = −0.4).
pub fn z_at_corner(k: usize, j: usize) -> f32 {
    let t = if j % 3 == k % 3 { 0.0 } else { 1.0 };
    let s = (BEHIND + t) / (BEHIND + 1.0 + BEYOND);
    FAR_Z + (NEAR_Z - FAR_Z) * s
}

/// Triangle k's depth at any point p (NDC), from its plane, in f64: the value a correct depth
/// test stores where k is visible.
pub fn plane_z(k: usize, p: DVec2) -> f64 {
    let v = wedge(k).map(|q| q.as_dvec3());
    let (e1, e2) = (v[1] - v[0], v[2] - v[0]);
    let n = e1.cross(e2);
    v[0].z - (n.x * (p.x - v[0].x) + n.y * (p.y - v[0].y)) / n.z
}

/// The six orders in which the three triangles can be submitted.
pub const ORDERS: [[usize; 3]; 6] = [[0, 1, 2], [0, 2, 1], [1, 0, 2], [1, 2, 0], [2, 0, 1], [2, 1, 0]];

/// The painter's algorithm as a pipeline: no depth test, every fragment replaces what is
/// stored, so the triangle drawn last wins — right only when the order is back to front.
#[derive(Clone, Copy, Debug)]
pub struct Painter;

impl Stages for Painter {
    fn depth_test(&self, _z: f32, _stored_z: f32) -> bool {
        true
    }
    fn reference_stages(&self) -> StageSet {
        StageSet::EMPTY.with(Stage::DepthTest).complement()
    }
}

/// The cyclic triangles drawn in `order` with `stages` on a `SIZE` image: the colour of each
/// pixel is its winner's, and `id` holds the winner's number (0, 1, 2), not its place in `order`.
pub fn draw_order<S: Stages>(stages: &S, order: [usize; 3]) -> (Framebuffer, DrawStats) {
    let tris = cyclic_triangles();
    let mut fb = Framebuffer::new(SIZE.0, SIZE.1);
    fb.clear_color(rgb(crate::figure::BACKGROUND));
    let stats = draw(stages, &mut fb, order.map(|k| tris[k]), &RasterSettings::default(), |frag| {
        rgb(COLOURS[order[frag.triangle]])
    });
    for id in fb.id.iter_mut().filter(|id| **id >= 0) {
        *id = order[*id as usize] as i32;
    }
    (fb, stats)
}

/// A signed number with a real minus sign: "+0.40", "−0.40".
pub fn signed(v: f32) -> String {
    format!("{v:+.2}").replace('-', "−")
}

/// A label for corner k, `distance` output pixels outward from it sideways (away from the
/// figure's centre), and above or below all three triangles, so that it covers neither the
/// overlap at the corner nor a triangle's edge.
fn corner_label(ov: &mut Overlay, k: usize, distance: f32, text: &str) {
    let c = corner_screen(k);
    let out = (c - Vec2::new(SIZE.0 as f32, SIZE.1 as f32) / 2.0).normalize_or_zero();
    let ys = (0..3).flat_map(screen_points).map(|p| p.y);
    let (low, high) = ys.fold((f32::INFINITY, f32::NEG_INFINITY), |(a, b), y| (a.min(y), b.max(y)));
    // Screen y is up: a corner below the centre gets its label under the lowest point.
    let y = if out.y < 0.0 { (low - 14.0).max(12.0) } else { (high + 14.0).min(SIZE.1 as f32 - 12.0) };
    ov.label(Vec2::new(c.x + out.x * distance * 0.5, y), text, Anchor::Centre);
}

fn rgb(c: [u8; 3]) -> Vec3 {
    Vec3::from(c.map(|v| v as f32 / 255.0))
}

/// The pixel that holds corner k, and the triangle that is nearer there (k − 1, mod 3).
pub fn corner_pixel(k: usize) -> ((u32, u32), usize) {
    let c = corner(k);
    let p = (c + Vec2::ONE) * Vec2::new(SIZE.0 as f32, SIZE.1 as f32) / 2.0;
    ((p.x.floor() as u32, p.y.floor() as u32), (k + 2) % 3)
}

/// The corners whose pixel a framebuffer gives to the wrong triangle.
pub fn wrong_corners(fb: &Framebuffer) -> Vec<usize> {
    (0..3)
        .filter(|&k| {
            let ((x, y), nearer) = corner_pixel(k);
            fb.id[fb.index(x, y)] != nearer as i32
        })
        .collect()
}

/// Pixels whose winners differ between two framebuffers.
pub fn differing_pixels(a: &Framebuffer, b: &Framebuffer) -> usize {
    a.id.iter().zip(&b.id).filter(|(x, y)| x != y).count()
}

/// The screen points of triangle k.
fn screen_points(k: usize) -> [Vec2; 3] {
    let s = Vec2::new(SIZE.0 as f32, SIZE.1 as f32) / 2.0;
    wedge(k).map(|p| (p.truncate() + Vec2::ONE) * s)
}

fn corner_screen(k: usize) -> Vec2 {
    (corner(k) + Vec2::ONE) * Vec2::new(SIZE.0 as f32, SIZE.1 as f32) / 2.0
}

/// The frame with the triangles outlined and each named at its middle.
fn outlined(fb: &Framebuffer) -> Overlay {
    let mut ov = Overlay::from_framebuffer(fb, 1);
    ov.text_size = 13.0;
    for k in 0..3 {
        let v = screen_points(k);
        ov.polygon(&v, Style::solid([255, 255, 255, 150], 1.0), None);
        // The name halfway along the axis, between the two overlaps.
        let mid = (corner_screen(k) + corner_screen(k + 1)) / 2.0;
        ov.label(mid, &format!("T{k}"), Anchor::Centre);
    }
    ov
}

/// Labels each corner with the two depths there, outside the big triangle.
fn depth_labels(ov: &mut Overlay) {
    for k in 0..3 {
        let (front, back) = ((k + 2) % 3, k);
        let text = t!(
            "lesson2-zbuffer-depth-labels-1",
            front = front,
            v2 = signed(z_at_corner(front, k)),
            back = back,
            v4 = signed(z_at_corner(back, k))
        );
        corner_label(ov, k, 62.0, &text);
    }
}

const WRONG: Style = Style::solid([255, 60, 60, 255], 3.0);

/// Figure: the painter's algorithm against the depth buffer on the cyclic triangles.
pub fn painter_figure() -> Figure {
    let (zbuf, _) = draw_order(&Reference, ORDERS[0]);
    let painted: Vec<(Framebuffer, Vec<usize>, usize)> = ORDERS
        .iter()
        .map(|&order| {
            let (fb, _) = draw_order(&Painter, order);
            let wrong = wrong_corners(&fb);
            let bad = differing_pixels(&fb, &zbuf);
            (fb, wrong, bad)
        })
        .collect();
    let zbuffer_orders_agree =
        ORDERS.iter().all(|&o| differing_pixels(&draw_order(&Reference, o).0, &zbuf) == 0);
    let painter_panel = |i: usize| {
        let (fb, wrong, bad) = &painted[i];
        let mut ov = outlined(fb);
        for &k in wrong {
            let ((x, y), nearer) = corner_pixel(k);
            ov.ring(Vec2::new(x as f32 + 0.5, y as f32 + 0.5), 16.0, WRONG);
            corner_label(&mut ov, k, 52.0, &t!("lesson2-zbuffer-painter-figure-1", nearer = nearer));
        }
        let o = ORDERS[i];
        let caption = t!("lesson2-zbuffer-painter-figure-2", v1 = o[0], v2 = o[1], v3 = o[2], bad = bad);
        Panel::new(ov.into_image(), caption)
    };
    let mut z_ov = outlined(&zbuf);
    depth_labels(&mut z_ov);
    let picture = panels(
        &[
            painter_panel(0),
            painter_panel(5),
            Panel::new(z_ov.into_image(), t!("lesson2-zbuffer-painter-figure-3")),
        ],
        3,
    );
    let picture = with_key(
        &picture,
        &[
            (Swatch::Fill(COLOURS[0]), "T0".to_string()),
            (Swatch::Fill(COLOURS[1]), "T1".to_string()),
            (Swatch::Fill(COLOURS[2]), "T2".to_string()),
            (Swatch::Line(Style::solid([255, 255, 255, 150], 1.0)), t!("lesson2-zbuffer-painter-figure-4")),
            (Swatch::Ring(WRONG), t!("lesson2-zbuffer-painter-figure-5")),
        ],
    );
    let worst = painted.iter().map(|p| p.2).max().unwrap_or(0);
    let least = painted.iter().map(|p| p.2).min().unwrap_or(0);
    let every_order_fails = painted.iter().all(|p| !p.1.is_empty());
    let corners_wrong: Vec<usize> = painted.iter().map(|p| p.1.len()).collect();
    Figure::png(
        "lesson2_painter.png",
        t!("lesson2-zbuffer-painter-figure-6"),
        t!(
            "lesson2-zbuffer-painter-figure-7",
            v1 = signed(FAR_Z),
            v2 = signed(NEAR_Z),
            v3 = signed((FAR_Z * 2.0 + NEAR_Z) / 3.0),
            v4 = if every_order_fails {
                t!("lesson2-figure-painter-all")
            } else {
                t!("lesson2-figure-painter-not-all")
            },
            v5 = corners_wrong.iter().map(|n| n.to_string()).collect::<Vec<_>>().join(", "),
            least = least,
            worst = worst,
            v8 = if zbuffer_orders_agree {
                t!("lesson2-figure-painter-exactly")
            } else {
                t!("lesson2-figure-painter-not-quite")
            }
        ),
        &["2.6", "2.7"],
        vec![
            Number::new(
                t!("lesson2-zbuffer-painter-figure-8"),
                t!(
                    "lesson2-zbuffer-painter-figure-9",
                    v1 = painted.iter().filter(|p| !p.1.is_empty()).count()
                ),
            ),
            Number::new(
                t!("lesson2-zbuffer-painter-figure-10"),
                painted.iter().map(|p| p.2.to_string()).collect::<Vec<_>>().join(", "),
            ),
            Number::new(
                t!("lesson2-zbuffer-painter-figure-11"),
                if zbuffer_orders_agree { "0".to_string() } else { t!("lesson2-number-painter-some") },
            ),
        ],
        picture,
    )
}

/// The depth buffer as a picture: NDC z over [−1, 1] through the colour map, +∞ in `CLEARED`.
pub fn depth_image(fb: &Framebuffer) -> image::RgbImage {
    buffer_to_image(fb.width, fb.height, |x, y| {
        let z = fb.depth[fb.index(x, y)];
        if z.is_finite() {
            colormap((z + 1.0) / 2.0)
        } else {
            rgb(CLEARED)
        }
    })
}

/// One step of the buffer: what drawing triangle k did to it.
pub struct Step {
    /// The buffer after the step.
    pub fb: Framebuffer,
    /// Fragments of the triangle (its covered pixels).
    pub fragments: usize,
    /// Of those, nearer than what was stored: replaced it.
    pub replaced: usize,
    /// Pixels that were +∞ before the step and are now the triangle's.
    pub onto_cleared: usize,
    /// The pixels whose fragment lost (z ≥ stored).
    pub rejected: Vec<(u32, u32)>,
}

/// Draws T0, T1, T2 one after the other into one buffer (cleared to +∞ once, (2.6)).
pub fn steps() -> Vec<Step> {
    let tris = cyclic_triangles();
    let mut fb = Framebuffer::new(SIZE.0, SIZE.1);
    let mut out = Vec::new();
    for (k, tri) in tris.iter().enumerate() {
        let before = fb.depth.clone();
        // (2.7) each fragment goes through the depth test against what is stored.
        let stats = draw(&Reference, &mut fb, [*tri], &RasterSettings::default(), |_| rgb(COLOURS[k]));
        // Its own coverage, drawn alone, tells the rejected fragments from pixels it never touched.
        let mut alone = Framebuffer::new(SIZE.0, SIZE.1);
        draw(&Reference, &mut alone, [*tri], &RasterSettings::default(), |_| Vec3::ONE);
        let mut rejected = Vec::new();
        let mut onto_cleared = 0;
        for y in 0..SIZE.1 {
            for x in 0..SIZE.0 {
                let i = fb.index(x, y);
                let covered = alone.id[i] >= 0;
                if covered && fb.depth[i] == before[i] {
                    rejected.push((x, y));
                } else if covered && before[i].is_infinite() {
                    onto_cleared += 1;
                }
            }
        }
        out.push(Step {
            fb: fb.clone(),
            fragments: stats.fragments,
            replaced: stats.shaded,
            onto_cleared,
            rejected,
        });
    }
    out
}

const REJECTED: [u8; 4] = [255, 40, 40, 150];

/// Figure: the depth buffer after the clear and after each triangle.
pub fn steps_figure() -> Figure {
    let steps = steps();
    let cleared = Framebuffer::new(SIZE.0, SIZE.1);
    let mut list = Vec::new();
    let mut ov = Overlay::from_image(&depth_image(&cleared), 1);
    ov.label(
        Vec2::new(SIZE.0 as f32, SIZE.1 as f32) / 2.0,
        &t!("lesson2-zbuffer-steps-figure-1"),
        Anchor::Centre,
    );
    list.push(Panel::new(ov.into_image(), t!("lesson2-zbuffer-steps-figure-2")));
    for (k, s) in steps.iter().enumerate() {
        let mut ov = Overlay::from_image(&depth_image(&s.fb), 1);
        ov.text_size = 13.0;
        for &(x, y) in &s.rejected {
            ov.fill_pixel(x, y, REJECTED);
        }
        ov.polygon(&screen_points(k), Style::solid([255, 255, 255, 230], 1.5), None);
        // The corner where this triangle meets an earlier one: what the test compared there.
        // Corner k is under the previous triangle's tip, corner k + 1 under the next one's base.
        for (j, other) in [(k, (k + 2) % 3), (k + 1, (k + 1) % 3)] {
            if other >= k {
                continue;
            }
            let (mine, theirs) = (z_at_corner(k, j), z_at_corner(other, j));
            let verdict = if mine < theirs {
                t!("lesson2-label-zbuffer-replaces")
            } else {
                t!("lesson2-label-zbuffer-rejected")
            };
            let text = t!(
                "lesson2-zbuffer-steps-figure-3",
                k = k,
                v2 = signed(mine),
                v3 = signed(theirs),
                other = other,
                verdict = verdict
            );
            corner_label(&mut ov, j % 3, 70.0, &text);
        }
        let caption =
            t!("lesson2-zbuffer-steps-figure-4", k = k, replaced = s.replaced, v3 = s.rejected.len());
        let img = ov.into_image();
        let img = if k == 2 {
            let rgb = image::DynamicImage::ImageRgba8(img).to_rgb8();
            with_colorbar(&rgb, (-1.0, 1.0), "z_ndc")
        } else {
            img
        };
        list.push(Panel::new(img, caption));
    }
    let picture = with_key(
        &panels(&list, 2),
        &[
            (Swatch::Fill(CLEARED), t!("lesson2-zbuffer-steps-figure-5")),
            (Swatch::Fill(to3(colormap(0.2))), t!("lesson2-zbuffer-steps-figure-6")),
            (Swatch::Fill(to3(colormap(0.8))), t!("lesson2-zbuffer-steps-figure-7")),
            (Swatch::Fill([150, 60, 62]), t!("lesson2-zbuffer-steps-figure-8")),
            (Swatch::Line(Style::solid([255, 255, 255, 230], 1.5)), t!("lesson2-zbuffer-steps-figure-9")),
        ],
    );
    let numbers = steps
        .iter()
        .enumerate()
        .map(|(k, s)| {
            Number::new(
                t!("lesson2-zbuffer-steps-figure-10", k = k),
                format!(
                    "{} = {} + {} + {}",
                    s.fragments,
                    s.onto_cleared,
                    s.replaced - s.onto_cleared,
                    s.rejected.len()
                ),
            )
        })
        .collect();
    Figure::png(
        "lesson2_zbuffer.png",
        t!("lesson2-zbuffer-steps-figure-11"),
        t!("lesson2-zbuffer-steps-figure-12"),
        &["2.6", "2.7"],
        numbers,
        picture,
    )
}

fn to3(c: Vec3) -> [u8; 3] {
    crate::framebuffer::to_rgb8(c)
}

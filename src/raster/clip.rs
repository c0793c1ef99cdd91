//! From clip space to the screen: homogeneous clipping as OpenGL does it, the perspective
//! divide (1.7) and the viewport (1.6), giving the pieces of a triangle ready to scan.
//!
//! What is clipped, and why (README, "Conventions"). A clip-space point is visible when
//! `−w ≤ x, y, z ≤ w`; with `w ≤ 0` no point is. The clipper cuts every triangle, in clip space
//! and before the divide, against
//! - the near plane `z ≥ −w` and the far plane `z ≤ w`, exactly as OpenGL: together they imply
//!   `w ≥ 0`, so nothing behind the eye is ever divided by a negative w and drawn inverted, and
//!   every depth that is drawn lies in [−1, 1];
//! - `w ≥ W_MIN` (the smallest normal f32), so that a vertex at w = 0 exactly is never divided by
//!   zero and every 1/w is finite;
//! - a guard band instead of the side planes: `|x| ≤ g·w`, `|y| ≤ g·w`, with g chosen so that
//!   the band reaches [`GUARD_BAND`] pixels beyond each side of the image. Between the image and
//!   the band nothing is cut (the scan's bounding box clamps to the image, so the pixels are the
//!   same as with side planes, and the triangles of ordinary scenes stay bit for bit as they
//!   are); beyond it, f32 screen coordinates would lose the sub-pixel precision the edge
//!   functions need (at 1e30 they have none), so there it clips.
//!
//! Clipping is Sutherland–Hodgman in f64, so that 1e30 or 3e38 neither overflows nor loses
//! the crossing. A crossing is always computed from the inside end of the edge toward the
//! outside one, so the two triangles that share an edge cut it at the same bits (no gaps), and
//! the new vertex is put exactly on its plane (a near-plane vertex has z = −w: NDC z = −1).

use arrayvec::ArrayVec;
use glam::{DVec4, Mat4, Vec2, Vec3, Vec4};

use super::coverage::ScreenTriangle;
use crate::stages::{Stage, Stages};
use crate::varyings::Varyings;
use crate::viewport::screen_from_ndc;

/// How far beyond each side of the image the guard band reaches, in pixels. Screen coordinates
/// stay within about 4096 + the image's size, where an f32 resolves 1/2000 of a pixel and a
/// piece's f32 edge functions still give barycentrics good to about 1e-3.
pub const GUARD_BAND: f32 = 4096.0;

/// The smallest w a vertex keeps after clipping: the smallest normal f32, so that 1/w and
/// x/w are finite and exact to rounding.
pub const W_MIN: f32 = f32::MIN_POSITIVE;

/// A vertex after the vertex stage: its clip-space position and what it carries.
#[derive(Clone, Copy, Debug, Default)]
pub struct ClipVertex {
    /// Homogeneous clip-space position (x, y, z, w).
    pub p_clip: Vec4,
    /// Attributes to interpolate.
    pub varyings: Varyings,
}

/// Which triangles are dropped by their winding on screen.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Cull {
    /// Draw both windings (the default).
    #[default]
    None,
    /// Drop clockwise triangles (seen from the back, for counter-clockwise models).
    Back,
}

/// One piece of a clipped triangle, on screen.
#[derive(Clone, Copy, Debug)]
pub struct Prepared {
    /// Screen-space triangle (z = NDC z).
    pub screen: ScreenTriangle,
    /// Clip w of its three vertices.
    pub w: Vec3,
    /// 1/w of its three vertices.
    pub inv_w: Vec3,
    /// The attributes of its three vertices, for perspective-correct interpolation: a vertex
    /// made by clipping has them interpolated linearly in clip space.
    pub varyings: [Varyings; 3],
    /// The attributes for screen-space (naive, `noperspective`) interpolation, when a vertex
    /// was made by clipping: there OpenGL interpolates them linearly in screen space along the
    /// cut edge, so the piece shows the same screen-linear values as the whole triangle would.
    /// `None` when they are `varyings`.
    pub noperspective: Option<[Varyings; 3]>,
}

impl Prepared {
    /// The attributes for screen-space interpolation (see [`Prepared::noperspective`]).
    pub fn varyings_noperspective(&self) -> &[Varyings; 3] {
        self.noperspective.as_ref().unwrap_or(&self.varyings)
    }
}

/// Why a triangle produced no pieces.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Skip {
    /// A coordinate was NaN or infinite.
    NonFinite,
    /// Entirely behind the near plane (z < −w), or entirely behind the eye (w < 0).
    BehindNear,
    /// Entirely beyond the far plane (z > w).
    BeyondFar,
    /// Nothing left after clipping: outside the view volume in some other way (far off to a
    /// side, w ≤ 0, or cut away by several planes together).
    Outside,
    /// Zero area on screen.
    Degenerate,
    /// Dropped by back-face culling.
    Culled,
}

/// The clip planes, in the order they cut: near and far first (leaving w ≥ 0), then the
/// guard band (leaving |x|, |y| ≤ g·w), then w ≥ W_MIN (which then only trims the apex).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Plane {
    Near,
    Far,
    Left,
    Right,
    Bottom,
    Top,
    WMin,
}

const PLANES: [Plane; 7] =
    [Plane::Near, Plane::Far, Plane::Left, Plane::Right, Plane::Bottom, Plane::Top, Plane::WMin];

/// A triangle cut by k planes has at most 3 + k corners; rounding on a polygon with almost no
/// area can make a plane cut it twice, so room for two more per plane. A polygon that would
/// need more still has no area to draw, and is dropped.
const MAX_POLYGON: usize = 3 + 2 * PLANES.len();

impl Plane {
    fn bit(self) -> u8 {
        1 << self as u8
    }

    /// The signed distance of `p` to the plane (up to a positive factor): ≥ 0 inside.
    #[inline]
    fn distance(self, p: DVec4, guard: Vec2) -> f64 {
        let (gx, gy) = (guard.x as f64, guard.y as f64);
        match self {
            // (2.11) the signed distance to the near plane, z + w: ≥ 0 on the visible side.
            Plane::Near => p.z + p.w,
            Plane::Far => p.w - p.z,
            Plane::Left => gx * p.w + p.x,
            Plane::Right => gx * p.w - p.x,
            Plane::Bottom => gy * p.w + p.y,
            Plane::Top => gy * p.w - p.y,
            Plane::WMin => p.w - W_MIN as f64,
        }
    }

    /// Moves `p`, computed to lie on the plane, exactly onto it.
    fn snap(self, p: &mut DVec4, guard: Vec2) {
        let (gx, gy) = (guard.x as f64, guard.y as f64);
        match self {
            Plane::Near => p.z = -p.w,
            Plane::Far => p.z = p.w,
            Plane::Left => p.x = -gx * p.w,
            Plane::Right => p.x = gx * p.w,
            Plane::Bottom => p.y = -gy * p.w,
            Plane::Top => p.y = gy * p.w,
            Plane::WMin => p.w = W_MIN as f64,
        }
    }
}

/// The planes `p` is outside of, one bit each.
fn outcode(p: DVec4, guard: Vec2) -> u8 {
    PLANES.iter().filter(|plane| plane.distance(p, guard) < 0.0).fold(0, |c, plane| c | plane.bit())
}

/// Whether `p` is inside every plane: `|x| ≤ g·w`, `|y| ≤ g·w`, `|z| ≤ w` and `w ≥ W_MIN`,
/// all four lanes compared at once (NaN compares false).
#[inline]
fn inside_all(p: Vec4, guard: Vec2) -> bool {
    let lhs = p.abs().with_w(W_MIN);
    let rhs = Vec4::splat(p.w) * Vec4::new(guard.x, guard.y, 1.0, 1.0);
    lhs.cmple(rhs).all()
}

/// A polygon vertex while it is clipped.
#[derive(Clone, Copy, Debug)]
struct Cut {
    p: DVec4,
    varyings: Varyings,
    noperspective: Varyings,
}

/// Where the edge from `a` (inside, at distance `da` ≥ 0) to `b` (outside, `db` < 0) crosses
/// `plane`. Attributes for perspective-correct interpolation are linear in clip space, at the
/// same t as the position; those for screen-space interpolation at the t of the screen
/// positions, `s = t·w_b / w`.
fn crossing(plane: Plane, a: &Cut, da: f64, b: &Cut, db: f64, guard: Vec2) -> Cut {
    // t from a, and 1 − t from b, each to full precision; the crossing is computed from the
    // nearer end, so that a vertex at 1e30 beside one at 1 does not cancel the other away.
    // (2.11) the edge crosses the plane at t = d_a / (d_a − d_b), in clip space, before the divide.
    let (t, t_from_b) = (da / (da - db), -db / (da - db));
    let mut p = if t <= 0.5 { a.p + (b.p - a.p) * t } else { b.p + (a.p - b.p) * t_from_b };
    // s is the weight of b's screen position in the crossing's: w_b·t / w_p (Mesa computes
    // the same from the divided coordinates). Where w_p is 0 it has none; then t.
    let s = t * b.p.w / p.w;
    let s = if s.is_finite() { s } else { t };
    plane.snap(&mut p, guard);
    let (t, t_from_b, s) = (t as f32, t_from_b as f32, s as f32);
    Cut {
        p,
        varyings: a.varyings * t_from_b + b.varyings * t,
        noperspective: a.noperspective * (1.0 - s) + b.noperspective * s,
    }
}

/// Clips a triangle against the planes in `planes` (a mask of [`Plane::bit`]s), one after the
/// other, Sutherland–Hodgman style. The result is convex (to rounding), with up to 3 + 7
/// vertices; empty when nothing is left.
fn clip_polygon(tri: &[ClipVertex; 3], planes: u8, guard: Vec2) -> ArrayVec<Cut, MAX_POLYGON> {
    let mut polygon: ArrayVec<Cut, MAX_POLYGON> = tri
        .iter()
        .map(|v| Cut { p: v.p_clip.as_dvec4(), varyings: v.varyings, noperspective: v.varyings })
        .collect();
    for plane in PLANES.into_iter().filter(|plane| planes & plane.bit() != 0) {
        let mut out = ArrayVec::new();
        for i in 0..polygon.len() {
            let (a, b) = (&polygon[i], &polygon[(i + 1) % polygon.len()]);
            let (da, db) = (plane.distance(a.p, guard), plane.distance(b.p, guard));
            let mut push = |c: Cut| out.try_push(c).is_ok();
            let mut room = true;
            if da >= 0.0 {
                room &= push(*a);
            }
            // Always from the inside end, so a shared edge is cut at the same bits both ways.
            if da >= 0.0 && db < 0.0 {
                room &= push(crossing(plane, a, da, b, db, guard));
            } else if da < 0.0 && db >= 0.0 {
                room &= push(crossing(plane, b, db, a, da, guard));
            }
            if !room {
                return ArrayVec::new();
            }
        }
        polygon = out;
        if polygon.len() < 3 {
            polygon.clear();
            break;
        }
    }
    polygon
}

/// The polygon the clipper cuts `tri` into on a `width`×`height` image, as clip-space corners
/// (x, y, z, w), before the divide; empty when nothing is left. Lesson 2's clipping figure draws
/// it; the draw itself goes through [`prepare`], which fans the same polygon into pieces.
pub fn clipped_polygon(tri: &[ClipVertex; 3], width: u32, height: u32) -> Vec<Vec4> {
    let guard = ScreenMapping::reference(width, height).guard;
    let codes = tri.map(|v| outcode(v.p_clip.as_dvec4(), guard));
    clip_polygon(tri, codes[0] | codes[1] | codes[2], guard).iter().map(|c| c.p.as_vec4()).collect()
}

/// The clipped polygon with the corners dropped that, on screen, repeat their neighbour or
/// turn against the polygon's winding. In exact arithmetic a clipped triangle is convex; in
/// f32 on screen a corner made near w = W_MIN or at the guard band may fold back, and a fan
/// over a folded polygon would cover some pixels twice. Empty when nothing with area is left;
/// with the polygon's winding on screen (±1).
fn convex_on_screen(
    polygon: ArrayVec<Cut, MAX_POLYGON>,
    map: &ScreenMapping,
) -> (ArrayVec<Cut, MAX_POLYGON>, f32) {
    let screen = |c: &Cut| {
        let p = c.p.as_vec4();
        let s = map.screen(p.truncate() * (1.0 / p.w));
        (s.x as f64, s.y as f64)
    };
    let mut corners: ArrayVec<(Cut, (f64, f64)), MAX_POLYGON> =
        polygon.into_iter().map(|c| (c, screen(&c))).collect();
    // The turn at b, as a share of |b − a|·|c − b|: a corner that turns by less than 2^-20 is
    // straight to within f32's rounding, and a piece through it could come out of the f32 edge
    // setup with the other winding.
    let turn = |a: (f64, f64), b: (f64, f64), c: (f64, f64)| {
        let (u, v) = ((b.0 - a.0, b.1 - a.1), (c.0 - b.0, c.1 - b.1));
        let cross = u.0 * v.1 - u.1 * v.0;
        cross / (u.0.hypot(u.1) * v.0.hypot(v.1)).max(f64::MIN_POSITIVE)
    };
    let n = corners.len();
    let area: f64 = (0..n)
        .map(|i| {
            let (a, b) = (corners[i].1, corners[(i + 1) % n].1);
            a.0 * b.1 - a.1 * b.0
        })
        .sum();
    if !(area != 0.0 && area.is_finite()) {
        return (ArrayVec::new(), 0.0);
    }
    let mut i = 0;
    while corners.len() >= 3 && i < corners.len() {
        let n = corners.len();
        let (a, b, c) = (corners[(i + n - 1) % n].1, corners[i].1, corners[(i + 1) % n].1);
        if turn(a, b, c) * area.signum() <= 1.0 / (1u32 << 20) as f64 {
            corners.remove(i);
            // The corner before may now turn the wrong way: look at it again.
            i = i.saturating_sub(1);
        } else {
            i += 1;
        }
    }
    if corners.len() < 3 {
        return (ArrayVec::new(), 0.0);
    }
    // The fan starts at the lexicographically smallest corner on screen. Every edge through
    // that corner, the polygon's two sides and the fan's diagonals, then has it as its anchor
    // (`Edge::new`), so every such edge function is exactly 0 there and the pieces meet at the
    // apex without overlap. From any other corner, a diagonal anchored at its far end misses
    // the apex by its rounding (some 1e-4 px over 4096 px), and two pieces that meet only at
    // the apex could both cover a pixel centre beside it.
    // (The corners are finite, as their area is; −0 and +0 compare equal, as in `Edge::new`.)
    let smaller = |a: &(f64, f64), b: &(f64, f64)| a.partial_cmp(b).unwrap_or(std::cmp::Ordering::Equal);
    let apex =
        (1..corners.len()).fold(0, |m, i| if smaller(&corners[i].1, &corners[m].1).is_lt() { i } else { m });
    corners.rotate_left(apex);
    (corners.into_iter().map(|(c, _)| c).collect(), area.signum() as f32)
}

/// How NDC points reach the screen: the reference's viewport in closed form, or the matrix of
/// a [`Stages::viewport`] that is not the reference's.
#[derive(Clone, Copy, Debug)]
pub struct ScreenMapping {
    /// Image width.
    pub width: u32,
    /// Image height.
    pub height: u32,
    /// `None`: (1.6) in closed form, `(x + 1)·W/2`; `Some(m)`: `m · p_ndc`.
    matrix: Option<Mat4>,
    /// The guard band in NDC: `|x/w| ≤ guard.x`, `|y/w| ≤ guard.y`.
    guard: Vec2,
}

impl ScreenMapping {
    /// The mapping of `stages` on a `width`×`height` image.
    pub fn new<S: Stages + ?Sized>(stages: &S, width: u32, height: u32) -> ScreenMapping {
        let matrix = if stages.reference_stages().contains(Stage::Viewport) {
            None
        } else {
            Some(stages.viewport(width, height))
        };
        ScreenMapping { matrix, ..ScreenMapping::reference(width, height) }
    }

    /// The reference's mapping.
    pub fn reference(width: u32, height: u32) -> ScreenMapping {
        // NDC ±1 is the image's edge, W/2 pixels from its centre: GUARD_BAND more is 2B/W more.
        let band = |size: u32| 1.0 + 2.0 * GUARD_BAND / size.max(1) as f32;
        ScreenMapping { width, height, matrix: None, guard: Vec2::new(band(width), band(height)) }
    }

    /// (1.6) The screen position of an NDC point.
    #[inline]
    pub fn screen(&self, p_ndc: Vec3) -> Vec3 {
        match &self.matrix {
            None => screen_from_ndc(p_ndc, self.width, self.height),
            Some(m) => m.transform_point3(p_ndc),
        }
    }
}

/// The pieces of one triangle on screen: one, or more when clipping cut it (a triangle cut by
/// k planes is a polygon of up to 3 + k corners, a fan of up to 1 + k triangles). A
/// fixed-capacity list on the stack, so preparing a triangle allocates nothing.
pub type Pieces = ArrayVec<Prepared, { MAX_POLYGON - 2 }>;

/// Clip, divide by w, apply the viewport and set up edges: the pieces of one triangle ready to
/// scan on a `width`×`height` image and whether it was cut, or why there are none.
pub fn prepare(tri: &[ClipVertex; 3], width: u32, height: u32, cull: Cull) -> Result<(Pieces, bool), Skip> {
    prepare_mapped(tri, &ScreenMapping::reference(width, height), cull)
}

/// [`prepare`] with a viewport mapping of its own.
pub fn prepare_mapped(
    tri: &[ClipVertex; 3],
    map: &ScreenMapping,
    cull: Cull,
) -> Result<(Pieces, bool), Skip> {
    let mut pieces = Pieces::new();
    let clipped = prepare_each(tri, map, cull, |piece| pieces.push(*piece))?;
    Ok((pieces, clipped))
}

/// [`prepare`], handing each piece to `emit` where it is built: the draw prepares every
/// triangle of every frame, and a piece is some 300 bytes that need not be copied out.
#[inline]
pub(crate) fn prepare_each(
    tri: &[ClipVertex; 3],
    map: &ScreenMapping,
    cull: Cull,
    mut emit: impl FnMut(&Prepared),
) -> Result<bool, Skip> {
    // x − x is 0 for a finite x and NaN for ±∞ and NaN: four lanes in one test, inline
    // (`Vec4::is_finite` is a call per vertex).
    if !tri.iter().all(|v| (v.p_clip - v.p_clip).cmpeq(glam::Vec4::ZERO).all()) {
        return Err(Skip::NonFinite);
    }
    let guard = map.guard;
    if tri.iter().all(|v| inside_all(v.p_clip, guard)) {
        let p_clip = [tri[0].p_clip, tri[1].p_clip, tri[2].p_clip];
        let varyings = [tri[0].varyings, tri[1].varyings, tri[2].varyings];
        return piece(p_clip, varyings, None, (map, cull), 0.0, &mut emit).map(|_| false);
    }
    let codes = tri.map(|v| outcode(v.p_clip.as_dvec4(), guard));
    let all_out = codes[0] & codes[1] & codes[2];
    // Behind the eye (w < 0) nothing is visible, whatever z is: such a triangle is outside the
    // near or the far plane, and is said to be behind the near plane either way.
    if all_out & Plane::Near.bit() != 0 || tri.iter().all(|v| v.p_clip.w < 0.0) {
        return Err(Skip::BehindNear);
    }
    if all_out & Plane::Far.bit() != 0 {
        return Err(Skip::BeyondFar);
    }
    if all_out != 0 {
        return Err(Skip::Outside);
    }
    let polygon = clip_polygon(tri, codes[0] | codes[1] | codes[2], guard);
    if polygon.is_empty() {
        return Err(Skip::Outside);
    }
    let (polygon, winding) = convex_on_screen(polygon, map);
    let mut emitted = false;
    let mut skip = Skip::Degenerate;
    // A fan from the first corner: the pieces share their diagonals, which the top-left rule
    // then covers once.
    for k in 1..polygon.len().max(2) - 1 {
        let corners = [&polygon[0], &polygon[k], &polygon[k + 1]];
        let p_clip = corners.map(|c| c.p.as_vec4());
        let varyings = corners.map(|c| c.varyings);
        let noperspective = Some(corners.map(|c| c.noperspective));
        match piece(p_clip, varyings, noperspective, (map, cull), winding, &mut emit) {
            Ok(kept) => emitted |= kept,
            // A culled piece names the skip; a degenerate one leaves it as it was.
            Err(Skip::Culled) => skip = Skip::Culled,
            Err(_) => {}
        }
    }
    if !emitted {
        return Err(skip);
    }
    Ok(true)
}

/// The divide, the viewport and the edge setup of one piece whose corners are inside every
/// plane, handed to `emit` where it is built (a piece is some 450 bytes, not copied out):
/// whether it was emitted — not when it is wound against `winding`, the sign of its polygon's
/// area on screen (0 for a whole triangle) — or why it has no area on screen or is culled.
#[inline(always)]
fn piece(
    p_clip: [Vec4; 3],
    varyings: [Varyings; 3],
    noperspective: Option<[Varyings; 3]>,
    (map, cull): (&ScreenMapping, Cull),
    winding: f32,
    emit: &mut impl FnMut(&Prepared),
) -> Result<bool, Skip> {
    let w = Vec3::new(p_clip[0].w, p_clip[1].w, p_clip[2].w);
    // (1.7) The perspective divide, then (1.6) the viewport.
    let inv_w = Vec3::new(1.0 / w.x, 1.0 / w.y, 1.0 / w.z);
    let p_screen = [0, 1, 2].map(|i| map.screen(p_clip[i].truncate() * inv_w[i]));
    let screen = ScreenTriangle::new(p_screen).ok_or(Skip::Degenerate)?;
    // (2.10) a clockwise piece on screen (E_ab(c) < 0) faces away: culled.
    if cull == Cull::Back && screen.area2 < 0.0 {
        return Err(Skip::Culled);
    }
    // A piece wound against its polygon is rounding, and would overlap its neighbours.
    if screen.area2 * winding < 0.0 {
        return Ok(false);
    }
    emit(&Prepared { screen, w, inv_w, varyings, noperspective });
    Ok(true)
}

//! From clip space to the screen: near-plane clipping in clip space, the perspective divide
//! (1.7) and the viewport (1.6), giving the pieces of a triangle ready to scan.

use arrayvec::ArrayVec;
use glam::{Mat4, Vec3, Vec4};

use super::coverage::ScreenTriangle;
use crate::stages::{Stage, Stages};
use crate::varyings::Varyings;
use crate::viewport::screen_from_ndc;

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
    /// The attributes of its three vertices.
    pub varyings: [Varyings; 3],
}

/// Why a triangle produced no pieces.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Skip {
    /// A coordinate was NaN or infinite.
    NonFinite,
    /// Entirely behind the near plane.
    BehindNear,
    /// Zero area on screen.
    Degenerate,
    /// Dropped by back-face culling.
    Culled,
}

/// (1.11) Clips a triangle against the near plane `z ≥ −w` (NDC z ≥ −1), Sutherland–Hodgman
/// style, interpolating attributes linearly in clip space where an edge crosses it: the
/// polygon `prepare` cuts into pieces. A triangle cut by one plane keeps at most 4 vertices.
pub fn clip_near(tri: &[ClipVertex; 3]) -> ArrayVec<ClipVertex, 4> {
    // (1.11) the signed distance to the near plane, z + w: ≥ 0 on the visible side.
    let dist = |v: &ClipVertex| v.p_clip.z + v.p_clip.w;
    let mut out = ArrayVec::new();
    for i in 0..3 {
        let (a, b) = (&tri[i], &tri[(i + 1) % 3]);
        let (da, db) = (dist(a), dist(b));
        if da >= 0.0 {
            out.push(*a);
        }
        if (da >= 0.0) != (db >= 0.0) {
            // (1.11) where the edge crosses z = −w: t = d_a / (d_a − d_b), in clip space.
            let t = da / (da - db);
            out.push(ClipVertex {
                p_clip: a.p_clip.lerp(b.p_clip, t),
                varyings: a.varyings * (1.0 - t) + b.varyings * t,
            });
        }
    }
    out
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
}

impl ScreenMapping {
    /// The mapping of `stages` on a `width`×`height` image.
    pub fn new<S: Stages + ?Sized>(stages: &S, width: u32, height: u32) -> ScreenMapping {
        let matrix = if stages.reference_stages().contains(Stage::Viewport) {
            None
        } else {
            Some(stages.viewport(width, height))
        };
        ScreenMapping { width, height, matrix }
    }

    /// The reference's mapping.
    pub fn reference(width: u32, height: u32) -> ScreenMapping {
        ScreenMapping { width, height, matrix: None }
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

/// The pieces of one triangle on screen: one, or two when the near plane cuts off a corner.
/// A fixed-capacity list on the stack, so preparing a triangle allocates nothing.
pub type Pieces = ArrayVec<Prepared, 2>;

/// Clip, divide by w, apply the viewport and set up edges: the pieces of one triangle ready to
/// scan on a `width`×`height` image (one, two with a near-plane cut) and whether it was cut,
/// or why there are none.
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
    if !tri.iter().all(|v| v.p_clip.is_finite()) {
        return Err(Skip::NonFinite);
    }
    let inside = tri.iter().filter(|v| v.p_clip.z + v.p_clip.w >= 0.0).count();
    if inside == 0 {
        return Err(Skip::BehindNear);
    }
    let clipped = inside < 3;
    let cut;
    let polygon: &[ClipVertex] = if clipped {
        cut = clip_near(tri);
        &cut
    } else {
        tri
    };
    let mut emitted = false;
    let mut last_skip = Skip::Degenerate;
    for k in 1..polygon.len() - 1 {
        let piece = [&polygon[0], &polygon[k], &polygon[k + 1]];
        let w = Vec3::new(piece[0].p_clip.w, piece[1].p_clip.w, piece[2].p_clip.w);
        // (1.7) The perspective divide, then (1.6) the viewport.
        let inv_w = Vec3::new(1.0 / w.x, 1.0 / w.y, 1.0 / w.z);
        let p_screen = [0, 1, 2].map(|i| map.screen(piece[i].p_clip.truncate() * inv_w[i]));
        let Some(screen) = ScreenTriangle::new(p_screen) else {
            continue;
        };
        // (2.10) a clockwise piece on screen (E_ab(c) < 0) faces away: culled.
        if cull == Cull::Back && screen.area2 < 0.0 {
            last_skip = Skip::Culled;
            continue;
        }
        let varyings = [piece[0].varyings, piece[1].varyings, piece[2].varyings];
        emit(&Prepared { screen, w, inv_w, varyings });
        emitted = true;
    }
    if !emitted {
        return Err(last_skip);
    }
    Ok(clipped)
}

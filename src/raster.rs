//! Triangles: edge functions at pixel centres, the top-left rule, the bounding box clamped to
//! the image, the depth test, and near-plane clipping in clip space.
//!
//! The pipeline of one triangle is [`prepare`] (clip, divide, viewport, set up edges), then
//! [`ScreenTriangle::for_each_covered`] (the bounding-box scan), then the depth test and the
//! shader in [`draw`].

use arrayvec::ArrayVec;
use glam::{BVec3A, Vec2, Vec3, Vec3A, Vec4};

use crate::framebuffer::Framebuffer;
use crate::varyings::{perspective_weights, Interpolation, Varyings};
use crate::viewport::screen_from_ndc;

/// One edge of a triangle, set up so that its edge function is evaluated the same way (and so
/// to the same bits, negated) by both triangles that share it.
#[derive(Clone, Copy, Debug)]
struct Edge {
    origin: Vec2,
    d: Vec2,
    sign: f32,
    /// Whether a centre exactly on this edge belongs to the triangle (top or left edge).
    owns_boundary: bool,
}

impl Edge {
    /// Edge a → b of a triangle whose doubled signed area has sign `orientation`.
    fn new(a: Vec2, b: Vec2, orientation: f32) -> Edge {
        // Anchor on the lexicographically smaller end so that a → b and b → a give exactly
        // negated values: shared edges then have no gaps and no double hits.
        let (origin, d, sign) = if (a.x, a.y) <= (b.x, b.y) { (a, b - a, 1.0) } else { (b, a - b, -1.0) };
        // (2.3) The top-left rule. Walking the edge counter-clockwise (interior on the left),
        // a left edge goes down, a top edge is horizontal and goes left. Screen y is up and
        // image rows are down, but "top" is the same edge in both and left/right do not flip.
        let ccw = (b - a) * orientation;
        let owns_boundary = ccw.y < 0.0 || (ccw.y == 0.0 && ccw.x < 0.0);
        Edge { origin, d, sign, owns_boundary }
    }

    /// (2.1) The edge function `E(p) = (b − a) × (p − a)`: positive on the left of a → b.
    #[inline]
    fn eval(&self, p: Vec2) -> f32 {
        self.sign * (self.d.x * (p.y - self.origin.y) - self.d.y * (p.x - self.origin.x))
    }
}

/// An inclusive rectangle of pixels, x right and y up.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct PixelRect {
    /// Leftmost column.
    pub x0: u32,
    /// Bottom row (screen y).
    pub y0: u32,
    /// Rightmost column (inclusive).
    pub x1: u32,
    /// Top row (inclusive).
    pub y1: u32,
}

impl PixelRect {
    /// Number of pixels in the rectangle.
    pub fn area(&self) -> usize {
        (self.x1 - self.x0 + 1) as usize * (self.y1 - self.y0 + 1) as usize
    }

    /// The smallest rectangle holding both.
    pub fn union(&self, other: &PixelRect) -> PixelRect {
        PixelRect {
            x0: self.x0.min(other.x0),
            y0: self.y0.min(other.y0),
            x1: self.x1.max(other.x1),
            y1: self.y1.max(other.y1),
        }
    }
}

/// A triangle in screen space (x, y in pixels, y up; z = NDC z), ready to scan.
#[derive(Clone, Copy, Debug)]
pub struct ScreenTriangle {
    /// The vertices as given.
    pub v: [Vec3; 3],
    /// Edges opposite v0, v1, v2: (v1→v2), (v2→v0), (v0→v1).
    edges: [Edge; 3],
    /// Twice the signed area, positive when counter-clockwise on screen (y up).
    pub area2: f32,
}

impl ScreenTriangle {
    /// Sets up the edges; `None` for a degenerate (zero-area) or non-finite triangle.
    pub fn new(v: [Vec3; 3]) -> Option<ScreenTriangle> {
        if !v.iter().all(|p| p.is_finite()) {
            return None;
        }
        let p = v.map(|p| p.truncate());
        let area2 = (p[1] - p[0]).perp_dot(p[2] - p[0]);
        if area2 == 0.0 || !area2.is_finite() {
            return None;
        }
        let o = area2.signum();
        let edges = [Edge::new(p[1], p[2], o), Edge::new(p[2], p[0], o), Edge::new(p[0], p[1], o)];
        // The same area evaluated through the shared edge setup, so that α + β + γ = 1 holds
        // to rounding with the numerators below.
        let area2 = edges[2].eval(p[2]);
        Some(ScreenTriangle { v, edges, area2 })
    }

    /// (2.1) The three edge functions at `p`, each opposite its vertex: (E12, E20, E01).
    #[inline]
    pub fn edge_values(&self, p: Vec2) -> Vec3 {
        Vec3::new(self.edges[0].eval(p), self.edges[1].eval(p), self.edges[2].eval(p))
    }

    /// (2.2) Barycentric coordinates of `p`: the edge functions over the doubled area.
    #[inline]
    pub fn barycentric(&self, p: Vec2) -> Vec3 {
        self.edge_values(p) / self.area2
    }

    /// (2.3) Whether the point `p` is covered: strictly inside every edge, or exactly on an
    /// edge that is a top or left edge.
    #[inline]
    pub fn covers(&self, p: Vec2) -> bool {
        Scan::new(self).inside(Vec3A::from(self.edge_values(p) * self.area2.signum()))
    }

    /// The pixels whose centres can lie in the triangle, clamped to a `width`×`height` image;
    /// `None` when the triangle is entirely off the image.
    pub fn bounding_box(&self, width: u32, height: u32) -> Option<PixelRect> {
        let min = self.v[0].min(self.v[1]).min(self.v[2]);
        let max = self.v[0].max(self.v[1]).max(self.v[2]);
        // Centre i + 0.5 lies in [min, max] for i in [ceil(min − 0.5), floor(max − 0.5)].
        let lo = |m: f32| (m - 0.5).ceil().max(0.0);
        let hi = |m: f32, size: u32| (m - 0.5).floor().min(size as f32 - 1.0);
        let (x0, x1) = (lo(min.x), hi(max.x, width));
        let (y0, y1) = (lo(min.y), hi(max.y, height));
        if x0 > x1 || y0 > y1 {
            return None;
        }
        Some(PixelRect { x0: x0 as u32, y0: y0 as u32, x1: x1 as u32, y1: y1 as u32 })
    }

    /// The bounding-box scan: calls `f(x, y, (α, β, γ))` for every covered pixel centre of a
    /// `width`×`height` image, bottom row first, left to right.
    pub fn for_each_covered(&self, width: u32, height: u32, f: impl FnMut(u32, u32, Vec3)) {
        let Some(rect) = self.bounding_box(width, height) else { return };
        Scan::new(self).for_each_covered(rect, f);
    }
}

/// Boxes at least this wide find where each row's span starts before testing pixels; on
/// narrower ones, testing the few pixels left of the span costs less than finding it.
const SKIP_AHEAD_WIDTH: u32 = 32;

/// The edge functions of (2.1) split into a part constant along a row and a part that varies
/// with x, each already multiplied by the orientation so that interior values are positive.
/// Multiplying by ±1 is exact: the values are bit for bit those of `edge_values` times the
/// orientation, so shared edges stay watertight. The three edges are the three lanes of one
/// SIMD vector, so a pixel's three edge functions are one subtraction, one product and one more
/// subtraction, each the same IEEE operation per lane as the scalar formula.
struct Scan {
    /// Per edge: the slope along x and y (`d.y` and `d.x`, signed) and the anchor's x and y.
    slope_x: Vec3A,
    slope_y: Vec3A,
    origin_x: Vec3A,
    origin_y: Vec3A,
    /// Per edge: whether it is a top or left edge.
    own: BVec3A,
    inv_area: f32,
}

impl Scan {
    fn new(t: &ScreenTriangle) -> Scan {
        let o = t.area2.signum();
        let lanes = |f: fn(Edge, f32) -> f32| Vec3A::from_array(t.edges.map(|e| f(e, o)));
        Scan {
            slope_x: lanes(|e, o| e.sign * o * e.d.y),
            slope_y: lanes(|e, o| e.sign * o * e.d.x),
            origin_x: lanes(|e, _| e.origin.x),
            origin_y: lanes(|e, _| e.origin.y),
            own: BVec3A::from_array(t.edges.map(|e| e.owns_boundary)),
            inv_area: 1.0 / t.area2.abs(),
        }
    }

    /// The part of the edge functions fixed by the row: `d.x · (p.y − a.y)`.
    #[inline]
    fn row(&self, y: u32) -> Vec3A {
        let py = Vec3A::splat(y as f32 + 0.5);
        self.slope_y * (py - self.origin_y)
    }

    /// (2.1) The edge functions at the centre of pixel `x` of a row: `row − d.y · (p.x − a.x)`.
    #[inline]
    fn at(&self, row: Vec3A, x: u32) -> Vec3A {
        let px = Vec3A::splat(x as f32 + 0.5);
        row - self.slope_x * (px - self.origin_x)
    }

    /// A column at or left of the row's first covered pixel, to start the scan there instead
    /// of at the bounding box's left side. Each edge whose function grows with x is negative
    /// left of `px = o + row / k`; the span starts right of the largest such bound. The slack
    /// covers rounding, so the exact test still decides every pixel it could cover.
    #[inline]
    fn first_column(&self, row: Vec3A, x0: u32, x1: u32) -> u32 {
        // All three crossings at once; only the edges with k < 0 bound the span on the left.
        let crossing = self.origin_x + row / self.slope_x;
        let grows = self.slope_x.cmplt(Vec3A::ZERO);
        let bound = Vec3A::select(grows, crossing, Vec3A::NEG_INFINITY).max_element();
        if !bound.is_finite() {
            return x0;
        }
        let slack = 1.0 + bound.abs() * 1e-5;
        // Truncating a value clamped to x0 ≥ 0 is its floor: no call to `floor` on every row.
        ((bound - 0.5 - slack).max(x0 as f32) as u32).min(x1)
    }

    /// (2.3) Inside every edge, or exactly on one that is a top or left edge.
    #[inline]
    fn inside(&self, e: Vec3A) -> bool {
        (e.cmpgt(Vec3A::ZERO) | (self.own & e.cmpge(Vec3A::ZERO))).all()
    }

    /// The scan of [`ScreenTriangle::for_each_covered`] over the pixels of `rect`.
    #[inline]
    fn for_each_covered(&self, rect: PixelRect, mut f: impl FnMut(u32, u32, Vec3)) {
        let skip_ahead = rect.x1 - rect.x0 >= SKIP_AHEAD_WIDTH;
        for y in rect.y0..=rect.y1 {
            let row = self.row(y);
            let start = if skip_ahead { self.first_column(row, rect.x0, rect.x1) } else { rect.x0 };
            let mut entered = false;
            for x in start..=rect.x1 {
                let e = self.at(row, x);
                if self.inside(e) {
                    entered = true;
                    f(x, y, Vec3::from(e * self.inv_area));
                } else if entered {
                    // A triangle is convex: its pixels in a row are contiguous.
                    break;
                }
            }
        }
    }
}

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

/// How [`draw`] treats triangles.
#[derive(Clone, Copy, Debug, Default)]
pub struct RasterSettings {
    /// Naive or perspective-correct.
    pub interpolation: Interpolation,
    /// Back-face culling.
    pub cull: Cull,
}

/// One piece of a clipped triangle, on screen.
#[derive(Clone, Copy, Debug)]
pub struct Prepared {
    /// Screen-space triangle (z = NDC z).
    pub screen: ScreenTriangle,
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

/// Counts of what happened to the triangles of one or more draws.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct DrawStats {
    /// Triangles submitted.
    pub triangles: usize,
    /// Triangles that were cut by the near plane.
    pub clipped: usize,
    /// Skipped for NaN or infinite coordinates.
    pub non_finite: usize,
    /// Skipped as entirely behind the near plane.
    pub behind_near: usize,
    /// Skipped for zero area.
    pub degenerate: usize,
    /// Dropped by back-face culling.
    pub culled: usize,
    /// Covered pixel centres (fragments) before the depth test.
    pub fragments: usize,
    /// Fragments that passed the depth test and were shaded.
    pub shaded: usize,
}

impl DrawStats {
    /// Triangles skipped for any reason.
    pub fn skipped(&self) -> usize {
        self.non_finite + self.behind_near + self.degenerate + self.culled
    }

    fn count(&mut self, skip: Skip) {
        match skip {
            Skip::NonFinite => self.non_finite += 1,
            Skip::BehindNear => self.behind_near += 1,
            Skip::Degenerate => self.degenerate += 1,
            Skip::Culled => self.culled += 1,
        }
    }
}

/// Clips a polygon against the near plane `z ≥ −w` (NDC z ≥ −1), Sutherland–Hodgman style,
/// interpolating attributes linearly in clip space where an edge crosses it. A triangle cut by
/// one plane keeps at most 4 vertices.
fn clip_near(tri: &[ClipVertex; 3]) -> ArrayVec<ClipVertex, 4> {
    let dist = |v: &ClipVertex| v.p_clip.z + v.p_clip.w;
    let mut out = ArrayVec::new();
    for i in 0..3 {
        let (a, b) = (&tri[i], &tri[(i + 1) % 3]);
        let (da, db) = (dist(a), dist(b));
        if da >= 0.0 {
            out.push(*a);
        }
        if (da >= 0.0) != (db >= 0.0) {
            let t = da / (da - db);
            out.push(ClipVertex {
                p_clip: a.p_clip.lerp(b.p_clip, t),
                varyings: a.varyings * (1.0 - t) + b.varyings * t,
            });
        }
    }
    out
}

/// The pieces of one triangle on screen: one, or two when the near plane cuts off a corner.
/// A fixed-capacity list on the stack, so preparing a triangle allocates nothing.
pub type Pieces = ArrayVec<Prepared, 2>;

/// Clip, divide by w, apply the viewport and set up edges: the pieces of one triangle ready to
/// scan on a `width`×`height` image (one, two with a near-plane cut) and whether it was cut,
/// or why there are none.
pub fn prepare(tri: &[ClipVertex; 3], width: u32, height: u32, cull: Cull) -> Result<(Pieces, bool), Skip> {
    let mut pieces = Pieces::new();
    let clipped = prepare_each(tri, width, height, cull, |piece| pieces.push(*piece))?;
    Ok((pieces, clipped))
}

/// [`prepare`], handing each piece to `emit` where it is built: [`draw`] prepares every
/// triangle of every frame, and a piece is some 300 bytes that need not be copied out.
#[inline]
fn prepare_each(
    tri: &[ClipVertex; 3],
    width: u32,
    height: u32,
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
        // (1.7) The perspective divide, then (1.6) the viewport.
        let inv_w = Vec3::new(1.0 / piece[0].p_clip.w, 1.0 / piece[1].p_clip.w, 1.0 / piece[2].p_clip.w);
        let p_screen = [0, 1, 2].map(|i| {
            let p_ndc = piece[i].p_clip.truncate() * inv_w[i];
            screen_from_ndc(p_ndc, width, height)
        });
        let Some(screen) = ScreenTriangle::new(p_screen) else {
            continue;
        };
        if cull == Cull::Back && screen.area2 < 0.0 {
            last_skip = Skip::Culled;
            continue;
        }
        let varyings = [piece[0].varyings, piece[1].varyings, piece[2].varyings];
        emit(&Prepared { screen, inv_w, varyings });
        emitted = true;
    }
    if !emitted {
        return Err(last_skip);
    }
    Ok(clipped)
}

/// What the shader sees at one pixel.
#[derive(Clone, Copy, Debug)]
pub struct Fragment<'a> {
    /// Pixel column.
    pub x: u32,
    /// Pixel row counted from the bottom (screen y).
    pub y: u32,
    /// Interpolated NDC z (the depth that was tested).
    pub z_ndc: f32,
    /// Screen-space barycentrics (α, β, γ) at the pixel centre.
    pub bary_screen: Vec3,
    /// The weights that made `varyings` (perspective-corrected or not, by the mode).
    pub bary: Vec3,
    /// (3.3) View depth `Z = 1/(α/w0 + β/w1 + γ/w2)`.
    pub view_depth: f32,
    /// The interpolated attributes.
    pub varyings: Varyings,
    /// Index of the triangle in the draw.
    pub triangle: usize,
    /// The attributes at the three vertices (of the clipped piece).
    pub vertices: &'a [Varyings; 3],
    /// 1/w at the three vertices.
    pub inv_w: Vec3,
}

impl Fragment<'_> {
    /// The attributes interpolated with `mode`, whatever mode the draw used.
    pub fn interpolate(&self, mode: Interpolation) -> Varyings {
        Varyings::weighted(self.vertices, weights(self.bary_screen, self.inv_w, mode))
    }
}

/// The interpolation weights of `mode`: (3.1) the screen weights or (3.2) the corrected ones.
#[inline]
pub fn weights(bary_screen: Vec3, inv_w: Vec3, mode: Interpolation) -> Vec3 {
    match mode {
        Interpolation::Naive => bary_screen,
        Interpolation::PerspectiveCorrect => perspective_weights(bary_screen, inv_w).0,
    }
}

/// What pass 2 of [`draw`] keeps of a piece: its scan setup, to recompute a pixel's
/// barycentrics to the same bits, its 1/w and attributes, and its triangle's index.
struct Piece {
    scan: Scan,
    inv_w: Vec3,
    varyings: [Varyings; 3],
    triangle: usize,
}

/// The memory [`draw_with`] needs besides the framebuffer, kept from one draw to the next so
/// that drawing frame after frame allocates nothing (a fresh 700×700 winner buffer a frame is
/// 2 MB of new pages).
#[derive(Default)]
pub struct DrawScratch {
    /// The pieces of the current draw.
    pieces: Vec<Piece>,
    /// Per pixel, the index in `pieces` of the piece that won the depth test, or `NO_WINNER`.
    /// Between draws every entry is `NO_WINNER`: pass 2 resets each entry it reads, so a draw
    /// need not clear 2 MB first. (After a shader panics mid-draw, start from a fresh scratch.)
    winner: Vec<u32>,
}

const NO_WINNER: u32 = u32::MAX;

/// Draws triangles into `fb`: coverage, the depth test (smaller NDC z wins, ties keep the
/// earlier triangle), then `shade` once for each pixel's visible fragment. Triangle ids are
/// their index in `triangles`. Non-finite, degenerate and fully clipped triangles are skipped
/// and counted.
///
/// It runs in two passes. Pass 1, visibility: every triangle's covered pixels go through the
/// depth test, and each pixel remembers the triangle piece that won it. Pass 2, shading: each
/// covered pixel is shaded once, with its winner's attributes. The image is the same as
/// shading every fragment that passes the depth test as it arrives, but a pixel that several
/// triangles cover is shaded once, not once per triangle.
pub fn draw<I>(
    fb: &mut Framebuffer,
    triangles: I,
    settings: &RasterSettings,
    shade: impl FnMut(&Fragment) -> Vec3,
) -> DrawStats
where
    I: IntoIterator<Item = [ClipVertex; 3]>,
{
    draw_with(fb, &mut DrawScratch::default(), triangles, settings, shade)
}

/// [`draw`], reusing `scratch`'s memory for the pieces and the per-pixel winners.
pub fn draw_with<I>(
    fb: &mut Framebuffer,
    scratch: &mut DrawScratch,
    triangles: I,
    settings: &RasterSettings,
    mut shade: impl FnMut(&Fragment) -> Vec3,
) -> DrawStats
where
    I: IntoIterator<Item = [ClipVertex; 3]>,
{
    let mut stats = DrawStats::default();
    let (width, height) = (fb.width, fb.height);
    let DrawScratch { pieces, winner } = scratch;
    let triangles = triangles.into_iter();
    pieces.clear();
    // Room for a piece per triangle up front, instead of growing (and copying) as they come.
    pieces.reserve(triangles.size_hint().0);
    winner.resize(fb.depth.len(), NO_WINNER);
    // The pixels pass 1 can touch: the union of the pieces' bounding boxes.
    let mut touched: Option<PixelRect> = None;
    // Pass 1: visibility. (The id is counted by hand: `enumerate` would copy each triangle.)
    for tri in triangles {
        let id = stats.triangles;
        stats.triangles += 1;
        let prepared = prepare_each(&tri, width, height, settings.cull, |piece| {
            let Some(rect) = piece.screen.bounding_box(width, height) else { return };
            touched = Some(touched.map_or(rect, |t| t.union(&rect)));
            let k = pieces.len() as u32;
            let z = Vec3::new(piece.screen.v[0].z, piece.screen.v[1].z, piece.screen.v[2].z);
            let scan = Scan::new(&piece.screen);
            scan.for_each_covered(rect, |x, y, bary_screen| {
                stats.fragments += 1;
                // (3.4) NDC z is affine in screen space: screen weights interpolate it exactly.
                let z_ndc = bary_screen.dot(z);
                let i = fb.index(x, y);
                if z_ndc < fb.depth[i] {
                    fb.depth[i] = z_ndc;
                    fb.id[i] = id as i32;
                    winner[i] = k;
                }
            });
            pieces.push(Piece { scan, inv_w: piece.inv_w, varyings: piece.varyings, triangle: id });
        });
        match prepared {
            Ok(clipped) => stats.clipped += clipped as usize,
            Err(skip) => stats.count(skip),
        }
    }
    // Pass 2: shading, once per covered pixel, in the same order as a scan of the whole image.
    let Some(rect) = touched else { return stats };
    for y in rect.y0..=rect.y1 {
        for x in rect.x0..=rect.x1 {
            let i = fb.index(x, y);
            let k = std::mem::replace(&mut winner[i], NO_WINNER);
            let Some(piece) = pieces.get(k as usize) else { continue };
            let scan = &piece.scan;
            // The same bits as pass 1 computed for this pixel.
            let bary_screen = Vec3::from(scan.at(scan.row(y), x) * scan.inv_area);
            let (corrected, view_depth) = perspective_weights(bary_screen, piece.inv_w);
            let bary = match settings.interpolation {
                Interpolation::Naive => bary_screen,
                Interpolation::PerspectiveCorrect => corrected,
            };
            let fragment = Fragment {
                x,
                y,
                z_ndc: fb.depth[i],
                bary_screen,
                bary,
                view_depth,
                varyings: Varyings::weighted(&piece.varyings, bary),
                triangle: piece.triangle,
                vertices: &piece.varyings,
                inv_w: piece.inv_w,
            };
            fb.color[i] = shade(&fragment);
            stats.shaded += 1;
        }
    }
    stats
}

//! Coverage as lesson 2 writes it: the edge function (2.1), the barycentric coordinates (2.2),
//! the top-left rule (2.3) and the bounding box (2.5), one pixel centre at a time. The
//! vectorized scan of `scan.rs` computes the same numbers (bit for bit, up to the sign of a zero) a row at a time.

use glam::{Vec2, Vec3};

/// One edge of a triangle, set up so that its edge function is evaluated the same way (and so
/// to the same bits, negated) by both triangles that share it.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Edge {
    /// The lexicographically smaller end.
    pub(crate) origin: Vec2,
    /// From `origin` to the other end.
    pub(crate) d: Vec2,
    /// +1 when the edge runs from `origin`, −1 when it runs toward it.
    pub(crate) sign: f32,
    /// Whether a centre exactly on this edge belongs to the triangle (top or left edge).
    pub(crate) owns_boundary: bool,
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

    /// The edge function at `p`: positive on the left of a → b.
    #[inline]
    fn eval(&self, p: Vec2) -> f32 {
        // (2.1) E(p) = (b − a) × (p − a)
        self.sign * (self.d.x * (p.y - self.origin.y) - self.d.y * (p.x - self.origin.x))
    }
}

/// `x.floor() as i64`, to the same integer for every x (saturated beyond ±2⁶³, NaN → 0):
/// `f32::floor` is a call into the C library on x86-64 without SSE4.1, four times a triangle
/// and twice a texel read. A float at or beyond 2²³ is an integer already, and converts exactly.
#[inline]
pub(crate) fn floor(x: f32) -> i64 {
    let t = x as i64;
    t.saturating_sub((x < t as f32) as i64)
}

/// `x.ceil() as i64`, as [`floor`].
#[inline]
pub(crate) fn ceil(x: f32) -> i64 {
    let t = x as i64;
    t.saturating_add((x > t as f32) as i64)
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

    /// Whether pixel (x, y) is in the rectangle.
    pub fn contains(&self, x: u32, y: u32) -> bool {
        (self.x0..=self.x1).contains(&x) && (self.y0..=self.y1).contains(&y)
    }
}

/// The centre of pixel (x, y): `(x + ½, y + ½)`.
#[inline]
pub fn pixel_centre(x: u32, y: u32) -> Vec2 {
    Vec2::new(x as f32 + 0.5, y as f32 + 0.5)
}

/// A triangle in screen space (x, y in pixels, y up; z = NDC z), ready to scan.
#[derive(Clone, Copy, Debug)]
pub struct ScreenTriangle {
    /// The vertices as given.
    pub v: [Vec3; 3],
    /// Edges opposite v0, v1, v2: (v1→v2), (v2→v0), (v0→v1).
    pub(crate) edges: [Edge; 3],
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
        // A doubled area so small that its reciprocal is ∞ is no area either.
        if area2 == 0.0 || !area2.is_finite() || !(1.0 / area2).is_finite() {
            return None;
        }
        let o = area2.signum();
        let edges = [Edge::new(p[1], p[2], o), Edge::new(p[2], p[0], o), Edge::new(p[0], p[1], o)];
        // The same area evaluated through the shared edge setup, so that α + β + γ = 1 holds
        // to rounding with the numerators below.
        let area2 = edges[2].eval(p[2]);
        // On a sliver that second evaluation may round to 0 (or flip): no area after all.
        if area2 * o <= 0.0 || !(1.0 / area2).is_finite() {
            return None;
        }
        Some(ScreenTriangle { v, edges, area2 })
    }

    /// A triangle of screen points at depth 0.
    pub fn flat(tri: [Vec2; 3]) -> Option<ScreenTriangle> {
        ScreenTriangle::new(tri.map(|p| p.extend(0.0)))
    }

    /// The three screen points.
    pub fn points(&self) -> [Vec2; 3] {
        self.v.map(|p| p.truncate())
    }

    /// (2.1) The three edge functions at `p`, each opposite its vertex: (E12, E20, E01).
    #[inline]
    pub fn edge_values(&self, p: Vec2) -> Vec3 {
        Vec3::new(self.edges[0].eval(p), self.edges[1].eval(p), self.edges[2].eval(p))
    }

    /// (2.2) Barycentric coordinates of `p`: the edge functions over the doubled area.
    #[inline]
    pub fn barycentric(&self, p: Vec2) -> Vec3 {
        // (2.2) α = E12(p)/A, β = E20(p)/A, γ = E01(p)/A, with 1/A computed once.
        self.edge_values(p) * (1.0 / self.area2)
    }

    /// Whether a centre exactly on each edge belongs to the triangle: (2.3)'s top or left.
    pub fn top_left(&self) -> [bool; 3] {
        self.edges.map(|e| e.owns_boundary)
    }

    /// (2.3) Whether the point `p` is covered: strictly inside every edge, or exactly on an
    /// edge that is a top or left edge.
    #[inline]
    pub fn covers(&self, p: Vec2) -> bool {
        // The edge functions turned so that the interior is positive for either winding.
        let e = self.edge_values(p) * self.area2.signum();
        let own = self.top_left();
        // (2.3) E > 0, or E = 0 on a top or left edge, for all three edges
        (0..3).all(|k| e[k] > 0.0 || (e[k] == 0.0 && own[k]))
    }

    /// (2.5) The pixels whose centres can lie in the triangle, clamped to a `width`×`height`
    /// image; `None` when the triangle is entirely off the image.
    pub fn bounding_box(&self, width: u32, height: u32) -> Option<PixelRect> {
        let min = self.v[0].min(self.v[1]).min(self.v[2]);
        let max = self.v[0].max(self.v[1]).max(self.v[2]);
        // (2.5) Centre i + 0.5 lies in [min, max] for i in [ceil(min − 0.5), floor(max − 0.5)].
        let lo = |m: f32| ceil(m - 0.5).max(0);
        let hi = |m: f32, size: u32| floor(m - 0.5).min(size as i64 - 1);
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
        super::scan::Scan::new(self).for_each_covered(rect, f);
    }
}

#[cfg(test)]
mod tests {
    use super::{ceil, floor};

    #[test]
    fn integer_floor_and_ceil_are_the_float_ones() {
        let mut values = vec![0.0, -0.0, 0.5, -0.5, 1.0, -1.0, 1e-30, -1e-30, 8388607.5, -8388607.5];
        values.extend([8388608.0, 16777217.0, 1e18, -1e18, 0.999_999_94, -0.999_999_94]);
        // A dense sweep around the pixel-centre offsets of a 7680-wide frame and its guard band.
        let mut x = -20000.0f32;
        while x < 20000.0 {
            values.extend([x, x + 0.5, x.next_up(), x.next_down()]);
            x += 0.37;
        }
        for x in values {
            assert_eq!(floor(x), x.floor() as i64, "floor({x:e})");
            assert_eq!(ceil(x), x.ceil() as i64, "ceil({x:e})");
        }
        // Beyond i64 the integers saturate, as `as i64` does; NaN is 0.
        for x in [1e30, -1e30, f32::INFINITY, f32::NEG_INFINITY, f32::NAN, f32::MAX, f32::MIN] {
            assert_eq!(floor(x), x.floor() as i64, "floor({x:e})");
            assert_eq!(ceil(x), x.ceil() as i64, "ceil({x:e})");
        }
    }
}

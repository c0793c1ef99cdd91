//! The bump shader four fragments at a time: each stage of lesson 6 in four SIMD lanes, one
//! fragment per lane, with the same IEEE operations in the same order as the one-fragment code
//! (`crate::tangent`, `crate::texture::texel_index`, glam's `normalize`), so that every lane
//! holds the bits the one-fragment shader gives. No multiply and add is fused. A frame's
//! fragments are shaded this way only with the reference stages; `tests` compare the lanes with
//! the one-fragment code on random and edge-case inputs.
//!
//! Why: each fragment of the bump shader is one long chain of dependent square roots and
//! divisions (six of them), and the processor overlaps only about two fragments' chains; four
//! lanes carry four chains in the instructions of one.

use glam::{Vec2, Vec3};
use wide::{f32x4, i32x4, CmpGt};

use crate::texture::Texture;

/// Four 3-vectors, one per lane: `x` holds the four x components.
#[derive(Clone, Copy, Debug)]
pub struct Vec3x4 {
    /// The four x components.
    pub x: f32x4,
    /// The four y components.
    pub y: f32x4,
    /// The four z components.
    pub z: f32x4,
}

impl Vec3x4 {
    /// The four vectors `v`, one per lane.
    #[inline]
    pub fn from_vecs(v: [Vec3; 4]) -> Vec3x4 {
        Vec3x4 { x: f32x4::new(v.map(|v| v.x)), y: f32x4::new(v.map(|v| v.y)), z: f32x4::new(v.map(|v| v.z)) }
    }

    /// The four vectors, lane by lane.
    #[inline]
    pub fn to_vecs(self) -> [Vec3; 4] {
        let (x, y, z) = (self.x.to_array(), self.y.to_array(), self.z.to_array());
        [0, 1, 2, 3].map(|k| Vec3::new(x[k], y[k], z[k]))
    }

    /// `(x·x + y·y) + z·z`, as glam's `Vec3::dot`.
    #[inline]
    fn dot(self, o: Vec3x4) -> f32x4 {
        self.x * o.x + self.y * o.y + self.z * o.z
    }

    /// glam's `Vec3::normalize`: the vector times `1 / √(v·v)`.
    #[inline]
    pub fn normalize(self) -> Vec3x4 {
        let recip = f32x4::splat(1.0) / self.dot(self).sqrt();
        Vec3x4 { x: self.x * recip, y: self.y * recip, z: self.z * recip }
    }

    /// Whether all four vectors are finite.
    #[inline]
    pub fn all_finite(self) -> bool {
        (self.x.is_finite() & self.y.is_finite() & self.z.is_finite()).all()
    }
}

/// Four uv pairs, one per lane.
#[derive(Clone, Copy, Debug)]
pub struct Vec2x4 {
    /// The four u.
    pub x: f32x4,
    /// The four v.
    pub y: f32x4,
}

impl Vec2x4 {
    /// The four `uv`, one per lane.
    #[inline]
    pub fn from_vecs(uv: [Vec2; 4]) -> Vec2x4 {
        Vec2x4 { x: f32x4::new(uv.map(|v| v.x)), y: f32x4::new(uv.map(|v| v.y)) }
    }

    /// Whether all four pairs are finite.
    #[inline]
    pub fn all_finite(self) -> bool {
        (self.x.is_finite() & self.y.is_finite()).all()
    }
}

/// (6.1)–(6.4) The course's bumped normal of four fragments with unit normals `n` at `uv`, from
/// the height map `map` with scales `kh`, `kn`: lane k is
/// `Scene::bumped(&Reference, map, n[k], uv[k]).0` to the bit. `None` unless every lane's n and
/// uv are finite and the map has texels (the one-fragment code then shades them).
#[inline]
pub fn bumped(map: &Texture, n: Vec3x4, uv: Vec2x4, kh: f32, kn: f32) -> Option<Vec3x4> {
    if !(n.all_finite() && uv.all_finite()) || map.width == 0 || map.height == 0 {
        return None;
    }
    let (w, h) = (map.width as f32, map.height as f32);
    let h0 = height(map, uv);
    let h_u = height(map, Vec2x4 { x: uv.x + f32x4::splat(1.0 / w), y: uv.y + f32x4::splat(0.0) });
    let h_v = height(map, Vec2x4 { x: uv.x + f32x4::splat(0.0), y: uv.y + f32x4::splat(1.0 / h) });
    // (6.2) dU = kh·kn·(h(u + 1/W, v) − h(u, v)), dV = kh·kn·(h(u, v + 1/H) − h(u, v))
    let scale = f32x4::splat(kh * kn);
    let (d_u, d_v) = (scale * (h_u - h0), scale * (h_v - h0));
    // (6.4) t = (x·y/√(x²+z²), √(x²+z²), z·y/√(x²+z²)), b = n × t; t = +x where x = z = 0.
    let s = (n.x * n.x + n.z * n.z).sqrt();
    let curved = s.cmp_gt(f32x4::splat(0.0));
    let t = Vec3x4 {
        x: curved.blend(n.x * n.y / s, f32x4::splat(1.0)),
        y: curved.blend(s, f32x4::splat(0.0)),
        z: curved.blend(n.z * n.y / s, f32x4::splat(0.0)),
    };
    let b = Vec3x4 { x: n.y * t.z - t.y * n.z, y: n.z * t.x - t.z * n.x, z: n.x * t.y - t.x * n.y };
    // (6.3) n' = normalize(TBN · (−dU, −dV, 1)), the columns summed in glam's order.
    let (l_x, l_y, l_z) = (negated(d_u), negated(d_v), f32x4::splat(1.0));
    let tilted = Vec3x4 {
        x: t.x * l_x + b.x * l_y + n.x * l_z,
        y: t.y * l_x + b.y * l_y + n.y * l_z,
        z: t.z * l_x + b.z * l_y + n.z * l_z,
    };
    Some(tilted.normalize())
}

/// `−x` as Rust's `-` on an `f32`: the sign bit flipped (`wide`'s `-` is `0 − x`, which makes
/// −0 of +0).
#[inline]
fn negated(x: f32x4) -> f32x4 {
    x ^ f32x4::splat(-0.0)
}

/// (6.1) h(u, v) = |(R, G, B)| of the nearest texel of each lane, each channel 0–255: the
/// texel of (5.1), (5.2) for finite uv and a map with texels, as `texel_index` finds it.
#[inline]
fn height(map: &Texture, uv: Vec2x4) -> f32x4 {
    let (w, h) = (map.width as f32, map.height as f32);
    let (zero, one) = (f32x4::splat(0.0), f32x4::splat(1.0));
    // (5.1) u and v clamped to [0, 1] (a −0 made +0, which floors alike).
    let u = uv.x.max(zero).min(one);
    let v = uv.y.max(zero).min(one);
    // (5.2) column ⌊u·W⌋, row ⌊(1 − v)·H⌋, each at most W − 1 and H − 1: the products are
    // in [0, W] and [0, H], where truncating is flooring.
    let col = (u * f32x4::splat(w)).trunc_int().min(i32x4::splat(map.width as i32 - 1));
    let row = ((one - v) * f32x4::splat(h)).trunc_int().min(i32x4::splat(map.height as i32 - 1));
    let (col, row) = (col.to_array(), row.to_array());
    let texel = |k: usize| map.texels[row[k] as usize * map.width as usize + col[k] as usize];
    let t = [texel(0), texel(1), texel(2), texel(3)];
    let (r, g, b) = (f32x4::new(t.map(|t| t.x)), f32x4::new(t.map(|t| t.y)), f32x4::new(t.map(|t| t.z)));
    (r * r + g * g + b * b).sqrt() * f32x4::splat(255.0)
}

#[cfg(test)]
mod tests;

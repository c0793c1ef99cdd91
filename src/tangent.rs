//! Tangent frames for bump and displacement mapping: the course's shortcut built from the
//! normal alone, and the proper frame built from a triangle's uv derivatives, summed per vertex;
//! and the course's height differences that tilt the normal in that frame.

use glam::{Mat3, Vec2, Vec3, Vec4};

use crate::mesh::Mesh;
use crate::stages::{Reference, Stages};
use crate::texture::{TexelRead, Texture};

/// (6.4) The course's frame from the normal n = (x, y, z):
/// `t = (x·y/√(x²+z²), √(x²+z²), z·y/√(x²+z²))`, `b = n × t`, `TBN = [t b n]` (columns),
/// t and b not normalized. Where x = z = 0 the shortcut divides by zero; this returns a
/// frame with t = +x there instead of NaN.
pub fn course_tbn(n: Vec3) -> Mat3 {
    let (x, y, z) = (n.x, n.y, n.z);
    let s = (x * x + z * z).sqrt();
    let t = if s > 0.0 { Vec3::new(x * y / s, s, z * y / s) } else { Vec3::X };
    let b = n.cross(t);
    Mat3::from_cols(t, b, n)
}

/// (6.6) The tangent and bitangent of a triangle from its positions and uvs: the directions in
/// which u and v grow, `[t b] = [e1 e2]·[Δuv1 Δuv2]⁻¹`. `None` when the uvs are degenerate.
pub fn triangle_tangents(p: [Vec3; 3], uv: [Vec2; 3]) -> Option<(Vec3, Vec3)> {
    let (e1, e2) = (p[1] - p[0], p[2] - p[0]);
    let (d1, d2) = (uv[1] - uv[0], uv[2] - uv[0]);
    let det = d1.x * d2.y - d2.x * d1.y;
    if det.abs() < 1e-12 || !det.is_finite() {
        return None;
    }
    let r = 1.0 / det;
    let t = (e1 * d2.y - e2 * d1.y) * r;
    let b = (e2 * d1.x - e1 * d2.x) * r;
    Some((t, b))
}

/// (6.7) An orthonormal frame at a vertex with normal `n` from an accumulated tangent `t` and
/// bitangent `b`: Gram-Schmidt t against n, then `b' = ±(n × t)` keeping b's handedness.
pub fn orthonormal_frame(n: Vec3, t: Vec3, b: Vec3) -> Mat3 {
    let n = n.normalize_or(Vec3::Z);
    let t = (t - n * n.dot(t)).try_normalize().unwrap_or_else(|| n.any_orthonormal_vector());
    let handed = if n.cross(t).dot(b) < 0.0 { -1.0 } else { 1.0 };
    Mat3::from_cols(t, n.cross(t) * handed, n)
}

/// (6.3) The perturbed normal `n = normalize(TBN · ln)` with `ln = (−dU, −dV, 1)`.
#[inline]
pub fn perturbed_normal(tbn: Mat3, d_u: f32, d_v: f32) -> Vec3 {
    (tbn * Vec3::new(-d_u, -d_v, 1.0)).normalize()
}

/// (6.1) The course's height `h(u, v) = |RGB|` of the nearest texel, on the raw 0–255 scale
/// (0 to 255·√3 ≈ 441.7), the same lookup as the GAMES101 bump shader.
#[inline]
pub fn height(map: &Texture, uv: Vec2) -> f32 {
    height_with(&Reference, map, uv)
}

/// [`height`] with the texel lookup of `stages`.
#[inline]
pub fn height_with<S: Stages + ?Sized>(stages: &S, map: &Texture, uv: Vec2) -> f32 {
    height_seen(stages, map, uv, |_, _| {})
}

/// [`height_with`], telling `seen` the texel it read and the height it made of it.
#[inline]
pub fn height_seen<S: Stages + ?Sized>(
    stages: &S,
    map: &Texture,
    uv: Vec2,
    mut seen: impl FnMut(&TexelRead, f32),
) -> f32 {
    let mut h = 0.0;
    map.nearest_seen(stages, uv, |read| {
        // (6.1) h(u, v) = |(R, G, B)|, each channel 0–255.
        h = read.value.truncate().length() * 255.0;
        seen(read, h);
    });
    h
}

/// (6.2) The course's height differences `(dU, dV)` at `uv`: one texel further along u and
/// along v (a step of 1/W and 1/H in uv, not 1), minus the height here, scaled by kh·kn.
#[inline]
pub fn height_differences(map: &Texture, uv: Vec2, kh: f32, kn: f32) -> (f32, f32) {
    height_differences_with(&Reference, map, uv, kh, kn)
}

/// [`height_differences`] with the texel lookup of `stages`.
#[inline]
pub fn height_differences_with<S: Stages + ?Sized>(
    stages: &S,
    map: &Texture,
    uv: Vec2,
    kh: f32,
    kn: f32,
) -> (f32, f32) {
    height_differences_seen(stages, map, uv, (kh, kn), |_, _| {})
}

/// [`height_differences_with`] with the scales `(kh, kn)`, telling `seen` each of its three
/// reads in turn — h(u, v), h(u + 1/W, v), h(u, v + 1/H) — and the height of each.
#[inline]
pub fn height_differences_seen<S: Stages + ?Sized>(
    stages: &S,
    map: &Texture,
    uv: Vec2,
    (kh, kn): (f32, f32),
    mut seen: impl FnMut(&TexelRead, f32),
) -> (f32, f32) {
    let (w, h) = (map.width as f32, map.height as f32);
    let h0 = height_seen(stages, map, uv, &mut seen);
    let h_u = height_seen(stages, map, uv + Vec2::new(1.0 / w, 0.0), &mut seen);
    let h_v = height_seen(stages, map, uv + Vec2::new(0.0, 1.0 / h), &mut seen);
    // (6.2) dU = kh·kn·(h(u + 1/W, v) − h(u, v)), dV = kh·kn·(h(u, v + 1/H) − h(u, v))
    let d_u = kh * kn * (h_u - h0);
    let d_v = kh * kn * (h_v - h0);
    (d_u, d_v)
}

/// Per-vertex tangents of a mesh, in model space.
#[derive(Clone, Debug)]
pub struct VertexTangents {
    /// One per vertex: the unit tangent t (xyz, orthogonal to the vertex normal) and the
    /// handedness w = ±1, so that `b = w·(n × t)`; w = −1 where the uvs are mirrored.
    pub tangents: Vec<Vec4>,
    /// Triangles whose uvs are degenerate (zero uv area), which added nothing.
    pub skipped: usize,
}

/// (6.6), (6.7) Per-vertex tangent frames from the uv layout (Lengyel's method): each
/// triangle's t and b from its uv derivatives, summed at its three vertices, then made
/// orthonormal against the vertex normal. `uvs` are the mesh's (one per vertex). A vertex
/// whose triangles all have degenerate uvs gets some unit t orthogonal to n.
pub fn vertex_tangents(mesh: &Mesh, uvs: &[Vec2]) -> VertexTangents {
    let n = mesh.positions.len();
    let (mut t_sum, mut b_sum) = (vec![Vec3::ZERO; n], vec![Vec3::ZERO; n]);
    let mut skipped = 0;
    for tri in &mesh.triangles {
        let i = tri.map(|k| k as usize);
        let Some((t, b)) = triangle_tangents(i.map(|k| mesh.positions[k]), i.map(|k| uvs[k])) else {
            skipped += 1;
            continue;
        };
        // (6.6) summed over the triangles around each vertex (seams have split vertices).
        for k in i {
            t_sum[k] += t;
            b_sum[k] += b;
        }
    }
    let tangents = (0..n)
        .map(|k| {
            // (6.7) Gram-Schmidt against the vertex normal; b is kept only as a handedness.
            let frame = orthonormal_frame(mesh.normals[k], t_sum[k], b_sum[k]);
            let (t, b, n) = (frame.x_axis, frame.y_axis, frame.z_axis);
            let w = if n.cross(t).dot(b) < 0.0 { -1.0 } else { 1.0 };
            t.extend(w)
        })
        .collect();
    VertexTangents { tangents, skipped }
}

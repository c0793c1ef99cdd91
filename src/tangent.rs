//! Tangent frames for bump and displacement mapping: the course's shortcut built from the
//! normal alone, and the proper frame built from a triangle's uv derivatives.

use glam::{Mat3, Vec2, Vec3};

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

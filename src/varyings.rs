//! Interpolated vertex data: one `Copy` struct with weighted sums, so that both interpolation
//! modes are each a line or two.

use glam::{Vec2, Vec3, Vec4};
use std::ops::{Add, Mul};

/// What a vertex carries to its fragments.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Varyings {
    /// Position in view space (the shading point).
    pub p_view: Vec3,
    /// Normal in view space (re-normalize after interpolating).
    pub normal: Vec3,
    /// Texture coordinates.
    pub uv: Vec2,
    /// Vertex colour.
    pub color: Vec3,
    /// Four free numbers (the scene file's `attr`).
    pub attr: Vec4,
}

impl Add for Varyings {
    type Output = Varyings;
    #[inline]
    fn add(self, o: Varyings) -> Varyings {
        Varyings {
            p_view: self.p_view + o.p_view,
            normal: self.normal + o.normal,
            uv: self.uv + o.uv,
            color: self.color + o.color,
            attr: self.attr + o.attr,
        }
    }
}

impl Mul<f32> for Varyings {
    type Output = Varyings;
    #[inline]
    fn mul(self, k: f32) -> Varyings {
        Varyings {
            p_view: self.p_view * k,
            normal: self.normal * k,
            uv: self.uv * k,
            color: self.color * k,
            attr: self.attr * k,
        }
    }
}

impl Varyings {
    /// `α·v0 + β·v1 + γ·v2`.
    #[inline]
    pub fn weighted(v: &[Varyings; 3], weights: Vec3) -> Varyings {
        v[0] * weights.x + v[1] * weights.y + v[2] * weights.z
    }
}

/// How attributes are interpolated across a triangle.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Interpolation {
    /// (3.1) Screen-space weights: `f = α·f0 + β·f1 + γ·f2`. Wrong under perspective.
    Naive,
    /// (3.2) Divide by w: `f = (α·f0/w0 + β·f1/w1 + γ·f2/w2) / (α/w0 + β/w1 + γ/w2)`.
    #[default]
    PerspectiveCorrect,
}

impl Interpolation {
    /// "naive interpolation" or "perspective-correct interpolation", in the current language.
    pub fn described(self) -> String {
        crate::t!(match self {
            Interpolation::Naive => "interpolation-naive",
            Interpolation::PerspectiveCorrect => "interpolation-perspective-correct",
        })
    }
}

/// (3.2) The perspective-correct weights from screen-space (α, β, γ) and the reciprocal clip
/// w of the three vertices. Returns the weights and the view depth (3.3)
/// `Z = 1 / (α/w0 + β/w1 + γ/w2)`.
#[inline]
pub fn perspective_weights(alpha_beta_gamma: Vec3, inv_w: Vec3) -> (Vec3, f32) {
    let q = alpha_beta_gamma * inv_w;
    // (3.3)
    let z = 1.0 / (q.x + q.y + q.z);
    (q * z, z)
}

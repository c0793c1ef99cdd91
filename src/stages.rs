//! The pipeline's stages as one interface. Every function a lesson teaches — and a learner
//! writes — is a method of [`Stages`] whose default body is the reference version. The
//! rasterizer, the vertex stage, texture lookup, shading and tangent frames call these methods,
//! so one pipeline draws with the reference ([`Reference`]), with a learner's functions or with
//! a test's deliberately wrong ones.
//!
//! ```
//! use glam::Vec3;
//! use tutor::stages::{Reference, Stages};
//!
//! // A pipeline whose depth test is reversed, everything else the reference's.
//! struct Reversed;
//! impl Stages for Reversed {
//!     fn depth_test(&self, z: f32, stored_z: f32) -> bool {
//!         z > stored_z
//!     }
//! }
//! assert!(Reference.depth_test(0.1, 0.5));
//! assert!(!Reversed.depth_test(0.1, 0.5));
//! assert_eq!(Reversed.perspective_weights(Vec3::splat(1.0 / 3.0), Vec3::ONE), Vec3::splat(1.0 / 3.0));
//! ```

use glam::{Mat3, Mat4, Vec2, Vec3};

use crate::raster::ScreenTriangle;
use crate::shading::{shading_vectors, specular_power, Light};
use crate::transform::Frustum;

/// One stage function, in lesson order.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Stage {
    /// Lesson 1 (1.6): NDC → screen.
    Viewport,
    /// Lesson 1 (1.5): view → clip.
    Perspective,
    /// Lesson 2 (2.2): (α, β, γ) of a point.
    Barycentric,
    /// Lesson 2 (2.3): the coverage test with the top-left rule.
    Inside,
    /// Lesson 2 (2.7): whether a fragment replaces the stored one.
    DepthTest,
    /// Lesson 3 (3.2): the perspective-correct weights.
    PerspectiveWeights,
    /// Lesson 4 (4.1): `ka·Ia`.
    Ambient,
    /// Lesson 4 (4.2): `kd·(I/r²)·max(0, n·l)`.
    Diffuse,
    /// Lesson 4 (4.3): `ks·(I/r²)·max(0, n·h)^p`.
    Specular,
    /// Lesson 5 (5.1): the texel that holds (u, v).
    TexelIndex,
    /// Lesson 6 (6.4): the course's tangent frame.
    Tbn,
    /// Lesson 6 (6.3): the bumped normal.
    PerturbedNormal,
    /// Lesson 7 (7.1): the displaced shading point.
    DisplacedPoint,
}

impl Stage {
    /// All of them, in lesson order.
    pub const ALL: [Stage; 13] = [
        Stage::Viewport,
        Stage::Perspective,
        Stage::Barycentric,
        Stage::Inside,
        Stage::DepthTest,
        Stage::PerspectiveWeights,
        Stage::Ambient,
        Stage::Diffuse,
        Stage::Specular,
        Stage::TexelIndex,
        Stage::Tbn,
        Stage::PerturbedNormal,
        Stage::DisplacedPoint,
    ];

    /// The function's name, as the learner writes it: `perspective_weights`.
    pub fn function(self) -> &'static str {
        match self {
            Stage::Viewport => "viewport",
            Stage::Perspective => "perspective",
            Stage::Barycentric => "barycentric",
            Stage::Inside => "inside",
            Stage::DepthTest => "depth_test",
            Stage::PerspectiveWeights => "perspective_weights",
            Stage::Ambient => "ambient",
            Stage::Diffuse => "diffuse",
            Stage::Specular => "specular",
            Stage::TexelIndex => "texel_index",
            Stage::Tbn => "tbn",
            Stage::PerturbedNormal => "perturbed_normal",
            Stage::DisplacedPoint => "displaced_point",
        }
    }

    /// The formula it implements, as the lessons tag it: `3.2`.
    pub fn tag(self) -> Option<&'static str> {
        Some(match self {
            Stage::Viewport => "1.6",
            Stage::Perspective => "1.5",
            Stage::Barycentric => "2.2",
            Stage::Inside => "2.3",
            Stage::DepthTest => "2.7",
            Stage::PerspectiveWeights => "3.2",
            Stage::Ambient => "4.1",
            Stage::Diffuse => "4.2",
            Stage::Specular => "4.3",
            Stage::TexelIndex => "5.1",
            Stage::Tbn => "6.4",
            Stage::PerturbedNormal => "6.3",
            Stage::DisplacedPoint => "7.1",
        })
    }

    /// The lesson that teaches it, 1 to 7.
    pub fn lesson(self) -> u32 {
        match self {
            Stage::Viewport | Stage::Perspective => 1,
            Stage::Barycentric | Stage::Inside | Stage::DepthTest => 2,
            Stage::PerspectiveWeights => 3,
            Stage::Ambient | Stage::Diffuse | Stage::Specular => 4,
            Stage::TexelIndex => 5,
            Stage::Tbn | Stage::PerturbedNormal => 6,
            Stage::DisplacedPoint => 7,
        }
    }

    fn bit(self) -> u16 {
        1 << self as u16
    }
}

/// A set of stages.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default)]
pub struct StageSet(u16);

impl StageSet {
    /// No stage.
    pub const EMPTY: StageSet = StageSet(0);
    /// Every stage.
    pub const ALL: StageSet = StageSet((1 << Stage::ALL.len()) - 1);

    /// The stages of lesson `n` (1 to 7).
    pub fn lesson(n: u32) -> StageSet {
        Stage::ALL.into_iter().filter(|s| s.lesson() == n).collect()
    }

    /// Whether `stage` is in the set.
    #[inline]
    pub fn contains(self, stage: Stage) -> bool {
        self.0 & stage.bit() != 0
    }

    /// The set with `stage` added.
    pub fn with(self, stage: Stage) -> StageSet {
        StageSet(self.0 | stage.bit())
    }

    /// The stages in both.
    pub fn and(self, other: StageSet) -> StageSet {
        StageSet(self.0 & other.0)
    }

    /// The stages not in the set.
    pub fn complement(self) -> StageSet {
        StageSet(!self.0 & StageSet::ALL.0)
    }

    /// Whether the set is empty.
    pub fn is_empty(self) -> bool {
        self.0 == 0
    }

    /// The stages in lesson order.
    pub fn iter(self) -> impl Iterator<Item = Stage> {
        Stage::ALL.into_iter().filter(move |s| self.contains(*s))
    }
}

impl FromIterator<Stage> for StageSet {
    fn from_iter<I: IntoIterator<Item = Stage>>(iter: I) -> StageSet {
        iter.into_iter().fold(StageSet::EMPTY, StageSet::with)
    }
}

/// The functions of the pipeline that the lessons teach, one method each; every default body
/// is the reference version. Implement the ones you want to replace.
///
/// The rasterizer asks [`Stages::reference_stages`] which methods are the defaults: for those
/// it may run vectorized versions that give the same numbers (the coverage scan, the
/// perspective-correct weights — bit for bit, up to the sign of a zero; the closed-form viewport — to rounding), so the
/// reference pipeline stays the fast one.
pub trait Stages {
    /// (1.6) The viewport matrix of a `width`×`height` image: NDC x, y ∈ [−1, 1] onto screen
    /// [0, W] × [0, H], y up; z kept.
    #[inline]
    fn viewport(&self, width: u32, height: u32) -> Mat4 {
        crate::viewport::viewport(width, height)
    }

    /// (1.5) The perspective projection of a vertical field of view in degrees, an aspect W/H
    /// and the near and far distances (positive): near plane → NDC z = −1, far → +1, w = −z.
    #[inline]
    fn perspective(&self, fov_y_degrees: f32, aspect: f32, near: f32, far: f32) -> Mat4 {
        crate::transform::perspective(&Frustum::from_fov(fov_y_degrees, aspect, near, far))
    }

    /// (2.2) The barycentric coordinates (α, β, γ) of `p` in the screen triangle `tri`: the
    /// edge functions over the doubled signed area. NaN for a degenerate triangle.
    #[inline]
    fn barycentric(&self, tri: [Vec2; 3], p: Vec2) -> Vec3 {
        ScreenTriangle::flat(tri).map_or(Vec3::NAN, |t| t.barycentric(p))
    }

    /// (2.3) Whether the pixel centre `p` is covered by `tri`: inside every edge for either
    /// winding, or exactly on an edge that is a top or left edge.
    #[inline]
    fn inside(&self, tri: [Vec2; 3], p: Vec2) -> bool {
        ScreenTriangle::flat(tri).is_some_and(|t| t.covers(p))
    }

    /// (2.7) The depth test: whether a fragment at NDC depth `z` replaces the one stored at
    /// `stored_z` (cleared to +∞). The smaller z is nearer; a tie keeps the stored fragment.
    #[inline]
    fn depth_test(&self, z: f32, stored_z: f32) -> bool {
        // (2.7) nearer than what is stored: z < z_buf
        z < stored_z
    }

    /// (3.2) The perspective-correct weights from the screen weights (α, β, γ) and the clip
    /// w of the three vertices: (α/w0, β/w1, γ/w2) over their sum.
    #[inline]
    fn perspective_weights(&self, bary_screen: Vec3, w: Vec3) -> Vec3 {
        crate::varyings::perspective_weights(bary_screen, w.recip()).0
    }

    /// (4.1) The ambient term `La = ka·Ia`.
    #[inline]
    fn ambient(&self, ka: Vec3, ambient_intensity: Vec3) -> Vec3 {
        // (4.1) La = ka·Ia
        ka * ambient_intensity
    }

    /// (4.2) The diffuse term of one light at `p` with unit normal `n`:
    /// `Ld = kd·(I/r²)·max(0, n·l)`.
    #[inline(always)]
    fn diffuse(&self, kd: Vec3, light: &Light, p: Vec3, n: Vec3) -> Vec3 {
        let to_light = light.position - p;
        let r2 = to_light.length_squared();
        let l = to_light / r2.sqrt();
        // (4.2) Ld = kd·(I/r²)·max(0, n·l)
        kd * (light.intensity / r2) * n.dot(l).max(0.0)
    }

    /// (4.3) The specular term of one light: `Ls = ks·(I/r²)·max(0, n·h)^p` with the half
    /// vector (4.4) `h = normalize(l + v)`, v toward the `eye`, p the `exponent`.
    // Always inlined, like `diffuse`: the shader then computes the vectors both share once.
    #[inline(always)]
    fn specular(&self, ks: Vec3, exponent: f32, light: &Light, p: Vec3, n: Vec3, eye: Vec3) -> Vec3 {
        let sv = shading_vectors(p, light.position, eye);
        // (4.3) Ls = ks·(I/r²)·max(0, n·h)^p
        ks * (light.intensity / sv.r2) * specular_power(n.dot(sv.h).max(0.0), exponent)
    }

    /// (5.1), (5.2) The texel (column, row) of a `width`×`height` texture that holds `uv`,
    /// row 0 at the top: u and v clamped to [0, 1], column ⌊u·W⌋, row ⌊(1 − v)·H⌋, each at
    /// most W − 1 and H − 1.
    #[inline]
    fn texel_index(&self, uv: Vec2, width: u32, height: u32) -> (u32, u32) {
        crate::texture::texel_index(uv, width, height)
    }

    /// (6.4) The course's tangent frame `[t b n]` (columns) from the unit normal n.
    #[inline]
    fn tbn(&self, n: Vec3) -> Mat3 {
        crate::tangent::course_tbn(n)
    }

    /// (6.3) The perturbed normal `normalize(TBN · (−dU, −dV, 1))`.
    #[inline]
    fn perturbed_normal(&self, tbn: Mat3, d_u: f32, d_v: f32) -> Vec3 {
        crate::tangent::perturbed_normal(tbn, d_u, d_v)
    }

    /// (7.1) The displaced shading point `p + kn·n·h`, along the unperturbed normal `n`;
    /// `n_bumped` is what the moved point is lit with.
    #[inline]
    fn displaced_point(&self, p: Vec3, n: Vec3, n_bumped: Vec3, kn: f32, h: f32) -> Vec3 {
        let _ = n_bumped;
        crate::subdivide::displace_point(p, n, kn, h)
    }

    /// The stages whose methods are the default bodies above, so that the rasterizer may run
    /// its vectorized equivalents. Say so only for methods left as they are.
    #[inline]
    fn reference_stages(&self) -> StageSet {
        StageSet::EMPTY
    }
}

/// The reference pipeline: every stage as the lessons teach it, and the fast paths.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Reference;

impl Stages for Reference {
    #[inline]
    fn reference_stages(&self) -> StageSet {
        StageSet::ALL
    }
}

/// The reference stages through their readable bodies only, never the vectorized paths: what
/// any implementation of [`Stages`] gets. Tests compare it with [`Reference`].
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct ReadableReference;

impl Stages for ReadableReference {}

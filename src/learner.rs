//! The learner's side of the pipeline. A learner writes each lesson's functions in
//! `learner/lessonN.rs` as an `impl LessonN for Yours` block; the `learner/` crate (one program
//! per lesson, and one with every lesson that compiles) hands them to the tutor as
//! [`Functions`], and [`Mine`] turns them into [`Stages`] that the real pipeline runs: the
//! learner's stage where they have one, the reference's elsewhere.
//!
//! The lesson traits have no default bodies, so a function missing from the learner's file, or
//! one with another signature, is a compile error in that file.

use std::sync::atomic::{AtomicU8, Ordering};

use glam::{Mat3, Mat4, Vec2, Vec3};

use crate::practice::{attempt, Caught};
use crate::shading::Light;
use crate::stages::{Reference, Stage, StageSet, Stages};

/// What a learner's file needs: the lesson traits, glam's types and the light.
pub mod prelude {
    pub use super::{Lesson1, Lesson2, Lesson3, Lesson4, Lesson5, Lesson6, Lesson7};
    pub use crate::shading::Light;
    pub use glam::{Mat3, Mat4, Vec2, Vec3, Vec4};
}

/// Lesson 1: the viewport and projection matrices.
pub trait Lesson1 {
    /// (1.6) The viewport matrix: NDC x, y ∈ [−1, 1] onto screen [0, W] × [0, H], y up, z kept.
    fn viewport(width: u32, height: u32) -> Mat4;
    /// (1.5) The perspective projection: near plane → NDC z = −1, far → +1, w = −z.
    fn perspective(fov_y_degrees: f32, aspect: f32, near: f32, far: f32) -> Mat4;
}

/// Lesson 2: barycentric coordinates, the inside test and the depth test.
pub trait Lesson2 {
    /// (2.2) (α, β, γ) of `p` in `tri`.
    fn barycentric(tri: [Vec2; 3], p: Vec2) -> Vec3;
    /// (2.3) Whether `p` is covered, with the top-left rule.
    fn inside(tri: [Vec2; 3], p: Vec2) -> bool;
    /// Whether a fragment at `z` replaces the stored one.
    fn depth_test(z: f32, stored_z: f32) -> bool;
}

/// Lesson 3: perspective-correct interpolation.
pub trait Lesson3 {
    /// (3.2) The perspective-correct weights from the screen weights and the clip w's.
    fn perspective_weights(bary_screen: Vec3, w: Vec3) -> Vec3;
}

/// Lesson 4: the Blinn-Phong terms.
pub trait Lesson4 {
    /// (4.1) `ka·Ia`.
    fn ambient(ka: Vec3, ambient_intensity: Vec3) -> Vec3;
    /// (4.2) `kd·(I/r²)·max(0, n·l)`.
    fn diffuse(kd: Vec3, light: &Light, p: Vec3, n: Vec3) -> Vec3;
    /// (4.3) `ks·(I/r²)·max(0, n·h)^p`.
    fn specular(ks: Vec3, exponent: f32, light: &Light, p: Vec3, n: Vec3, eye: Vec3) -> Vec3;
}

/// Lesson 5: the texel lookup.
pub trait Lesson5 {
    /// (5.1), (5.2) The texel (column, row) that holds `uv`, row 0 at the top.
    fn texel_index(uv: Vec2, width: u32, height: u32) -> (u32, u32);
}

/// Lesson 6: the tangent frame and the bumped normal.
pub trait Lesson6 {
    /// (6.4) The course's frame [t b n] from the normal.
    fn tbn(n: Vec3) -> Mat3;
    /// (6.3) `normalize(TBN · (−dU, −dV, 1))`.
    fn perturbed_normal(tbn: Mat3, d_u: f32, d_v: f32) -> Vec3;
}

/// Lesson 7: the displaced shading point.
pub trait Lesson7 {
    /// (7.1) `p + kn·n·h`.
    fn displaced_point(p: Vec3, n: Vec3, n_bumped: Vec3, kn: f32, h: f32) -> Vec3;
}

/// Somebody's stage functions, each `None` where they have none (their lesson did not compile,
/// or a test replaces only some).
#[derive(Clone, Copy, Debug)]
#[allow(clippy::type_complexity)]
pub struct Functions {
    /// Whose they are, for captions: "yours", or a test's name.
    pub label: &'static str,
    /// Lesson 1 (1.6).
    pub viewport: Option<fn(u32, u32) -> Mat4>,
    /// Lesson 1 (1.5).
    pub perspective: Option<fn(f32, f32, f32, f32) -> Mat4>,
    /// Lesson 2 (2.2).
    pub barycentric: Option<fn([Vec2; 3], Vec2) -> Vec3>,
    /// Lesson 2 (2.3).
    pub inside: Option<fn([Vec2; 3], Vec2) -> bool>,
    /// Lesson 2, the depth test.
    pub depth_test: Option<fn(f32, f32) -> bool>,
    /// Lesson 3 (3.2).
    pub perspective_weights: Option<fn(Vec3, Vec3) -> Vec3>,
    /// Lesson 4 (4.1).
    pub ambient: Option<fn(Vec3, Vec3) -> Vec3>,
    /// Lesson 4 (4.2).
    pub diffuse: Option<fn(Vec3, &Light, Vec3, Vec3) -> Vec3>,
    /// Lesson 4 (4.3).
    pub specular: Option<fn(Vec3, f32, &Light, Vec3, Vec3, Vec3) -> Vec3>,
    /// Lesson 5 (5.1).
    pub texel_index: Option<fn(Vec2, u32, u32) -> (u32, u32)>,
    /// Lesson 6 (6.4).
    pub tbn: Option<fn(Vec3) -> Mat3>,
    /// Lesson 6 (6.3).
    pub perturbed_normal: Option<fn(Mat3, f32, f32) -> Vec3>,
    /// Lesson 7 (7.1).
    pub displaced_point: Option<fn(Vec3, Vec3, Vec3, f32, f32) -> Vec3>,
}

impl Functions {
    /// No functions at all: every stage the reference's.
    pub const fn none(label: &'static str) -> Functions {
        Functions {
            label,
            viewport: None,
            perspective: None,
            barycentric: None,
            inside: None,
            depth_test: None,
            perspective_weights: None,
            ambient: None,
            diffuse: None,
            specular: None,
            texel_index: None,
            tbn: None,
            perturbed_normal: None,
            displaced_point: None,
        }
    }

    /// The reference's bodies as functions, for a test to replace one of them.
    pub fn reference(label: &'static str) -> Functions {
        Functions {
            label,
            viewport: Some(|w, h| Reference.viewport(w, h)),
            perspective: Some(|fov, aspect, near, far| Reference.perspective(fov, aspect, near, far)),
            barycentric: Some(|tri, p| Reference.barycentric(tri, p)),
            inside: Some(|tri, p| Reference.inside(tri, p)),
            depth_test: Some(|z, stored| Reference.depth_test(z, stored)),
            perspective_weights: Some(|b, w| Reference.perspective_weights(b, w)),
            ambient: Some(|ka, ia| Reference.ambient(ka, ia)),
            diffuse: Some(|kd, light, p, n| Reference.diffuse(kd, light, p, n)),
            specular: Some(|ks, e, light, p, n, eye| Reference.specular(ks, e, light, p, n, eye)),
            texel_index: Some(|uv, w, h| Reference.texel_index(uv, w, h)),
            tbn: Some(|n| Reference.tbn(n)),
            perturbed_normal: Some(|tbn, d_u, d_v| Reference.perturbed_normal(tbn, d_u, d_v)),
            displaced_point: Some(|p, n, nb, kn, h| Reference.displaced_point(p, n, nb, kn, h)),
        }
    }

    /// With lesson 1's functions of `L`.
    pub fn with_lesson1<L: Lesson1>(self) -> Functions {
        Functions { viewport: Some(L::viewport), perspective: Some(L::perspective), ..self }
    }

    /// With lesson 2's functions of `L`.
    pub fn with_lesson2<L: Lesson2>(self) -> Functions {
        Functions {
            barycentric: Some(L::barycentric),
            inside: Some(L::inside),
            depth_test: Some(L::depth_test),
            ..self
        }
    }

    /// With lesson 3's function of `L`.
    pub fn with_lesson3<L: Lesson3>(self) -> Functions {
        Functions { perspective_weights: Some(L::perspective_weights), ..self }
    }

    /// With lesson 4's functions of `L`.
    pub fn with_lesson4<L: Lesson4>(self) -> Functions {
        Functions {
            ambient: Some(L::ambient),
            diffuse: Some(L::diffuse),
            specular: Some(L::specular),
            ..self
        }
    }

    /// With lesson 5's function of `L`.
    pub fn with_lesson5<L: Lesson5>(self) -> Functions {
        Functions { texel_index: Some(L::texel_index), ..self }
    }

    /// With lesson 6's functions of `L`.
    pub fn with_lesson6<L: Lesson6>(self) -> Functions {
        Functions { tbn: Some(L::tbn), perturbed_normal: Some(L::perturbed_normal), ..self }
    }

    /// With lesson 7's function of `L`.
    pub fn with_lesson7<L: Lesson7>(self) -> Functions {
        Functions { displaced_point: Some(L::displaced_point), ..self }
    }

    /// The stages these functions provide.
    pub fn provided(&self) -> StageSet {
        let has = [
            self.viewport.is_some(),
            self.perspective.is_some(),
            self.barycentric.is_some(),
            self.inside.is_some(),
            self.depth_test.is_some(),
            self.perspective_weights.is_some(),
            self.ambient.is_some(),
            self.diffuse.is_some(),
            self.specular.is_some(),
            self.texel_index.is_some(),
            self.tbn.is_some(),
            self.perturbed_normal.is_some(),
            self.displaced_point.is_some(),
        ];
        Stage::ALL.into_iter().zip(has).filter(|(_, h)| *h).map(|(s, _)| s).collect()
    }
}

/// A learner program's `main`: the tutor's command line with the learner's `functions`.
pub fn main(functions: Functions) -> std::process::ExitCode {
    crate::cli::main(Some(functions))
}

/// The stage whose learner function is running now, plus one (0: none); read by the time
/// limit to name the function that did not return.
static RUNNING: AtomicU8 = AtomicU8::new(0);

/// The learner's function running at this moment, if any.
pub fn running() -> Option<Stage> {
    match RUNNING.load(Ordering::Relaxed) {
        0 => None,
        k => Stage::ALL.get(k as usize - 1).copied(),
    }
}

/// Calls a learner's function, marking it as running.
#[inline]
fn call<T>(stage: Stage, f: impl FnOnce() -> T) -> T {
    let before = RUNNING.swap(stage as u8 + 1, Ordering::Relaxed);
    let value = f();
    RUNNING.store(before, Ordering::Relaxed);
    value
}

/// Somebody's functions as [`Stages`]: theirs for the stages in `theirs`, the reference's
/// for the others.
#[derive(Clone, Copy, Debug)]
pub struct Mine {
    functions: Functions,
    theirs: StageSet,
}

impl Mine {
    /// Their functions for the stages of `theirs` that they provide. A `todo!()` in one of them
    /// panics when the pipeline calls it, as the checks need.
    pub fn new(functions: Functions, theirs: StageSet) -> Mine {
        Mine { functions, theirs: theirs.and(functions.provided()) }
    }

    /// Their functions for lesson `n`'s stages, the reference's for the rest: what lesson
    /// `n`'s checks and picture run.
    pub fn lesson(functions: Functions, n: u32) -> Mine {
        Mine::new(functions, StageSet::lesson(n))
    }

    /// Their functions for every stage they have written: each is called once on a typical
    /// input, and one that is still `todo!()` leaves that stage to the reference. What
    /// `render --mine` and `trace --mine` run.
    pub fn written(functions: Functions) -> Mine {
        let all = Mine::new(functions, StageSet::ALL);
        let written =
            all.theirs.iter().filter(|&s| !matches!(probe(&all, s), Err(Caught::NotWritten { .. })));
        Mine::new(functions, written.collect())
    }

    /// The stages that are theirs.
    pub fn theirs(&self) -> StageSet {
        self.theirs
    }

    /// Whose they are.
    pub fn label(&self) -> &'static str {
        self.functions.label
    }

    #[inline]
    fn pick<F>(&self, stage: Stage, f: Option<F>) -> Option<F> {
        if self.theirs.contains(stage) {
            f
        } else {
            None
        }
    }
}

/// Calls stage `s` of `stages` once on a typical input.
pub fn probe(stages: &dyn Stages, s: Stage) -> Result<(), Caught> {
    let light = Light { position: Vec3::new(1.0, 4.0, 3.0), intensity: Vec3::splat(20.0) };
    let tri = [Vec2::new(1.0, 1.0), Vec2::new(9.0, 2.0), Vec2::new(4.0, 8.0)];
    let (p, n) = (Vec3::new(0.2, 0.1, -0.3), Vec3::new(0.0, 0.6, 0.8));
    attempt(|| match s {
        Stage::Viewport => {
            let _ = stages.viewport(64, 48);
        }
        Stage::Perspective => {
            let _ = stages.perspective(45.0, 4.0 / 3.0, 0.1, 50.0);
        }
        Stage::Barycentric => {
            let _ = stages.barycentric(tri, Vec2::new(4.5, 3.5));
        }
        Stage::Inside => {
            let _ = stages.inside(tri, Vec2::new(4.5, 3.5));
        }
        Stage::DepthTest => {
            let _ = stages.depth_test(0.25, 0.5);
        }
        Stage::PerspectiveWeights => {
            let _ = stages.perspective_weights(Vec3::new(0.2, 0.3, 0.5), Vec3::new(1.0, 2.0, 4.0));
        }
        Stage::Ambient => {
            let _ = stages.ambient(Vec3::splat(0.1), Vec3::splat(10.0));
        }
        Stage::Diffuse => {
            let _ = stages.diffuse(Vec3::splat(0.5), &light, p, n);
        }
        Stage::Specular => {
            let _ = stages.specular(Vec3::splat(0.5), 8.0, &light, p, n, Vec3::Z * 5.0);
        }
        Stage::TexelIndex => {
            let _ = stages.texel_index(Vec2::new(0.3, 0.6), 8, 4);
        }
        Stage::Tbn => {
            let _ = stages.tbn(n);
        }
        Stage::PerturbedNormal => {
            let _ = stages.perturbed_normal(Mat3::IDENTITY, 0.1, -0.2);
        }
        Stage::DisplacedPoint => {
            let _ = stages.displaced_point(p, n, n, 0.1, 2.0);
        }
    })
}

impl Stages for Mine {
    fn viewport(&self, width: u32, height: u32) -> Mat4 {
        match self.pick(Stage::Viewport, self.functions.viewport) {
            Some(f) => call(Stage::Viewport, || f(width, height)),
            None => Reference.viewport(width, height),
        }
    }

    fn perspective(&self, fov_y_degrees: f32, aspect: f32, near: f32, far: f32) -> Mat4 {
        match self.pick(Stage::Perspective, self.functions.perspective) {
            Some(f) => call(Stage::Perspective, || f(fov_y_degrees, aspect, near, far)),
            None => Reference.perspective(fov_y_degrees, aspect, near, far),
        }
    }

    fn barycentric(&self, tri: [Vec2; 3], p: Vec2) -> Vec3 {
        match self.pick(Stage::Barycentric, self.functions.barycentric) {
            Some(f) => call(Stage::Barycentric, || f(tri, p)),
            None => Reference.barycentric(tri, p),
        }
    }

    fn inside(&self, tri: [Vec2; 3], p: Vec2) -> bool {
        match self.pick(Stage::Inside, self.functions.inside) {
            Some(f) => call(Stage::Inside, || f(tri, p)),
            None => Reference.inside(tri, p),
        }
    }

    fn depth_test(&self, z: f32, stored_z: f32) -> bool {
        match self.pick(Stage::DepthTest, self.functions.depth_test) {
            Some(f) => call(Stage::DepthTest, || f(z, stored_z)),
            None => Reference.depth_test(z, stored_z),
        }
    }

    fn perspective_weights(&self, bary_screen: Vec3, w: Vec3) -> Vec3 {
        match self.pick(Stage::PerspectiveWeights, self.functions.perspective_weights) {
            Some(f) => call(Stage::PerspectiveWeights, || f(bary_screen, w)),
            None => Reference.perspective_weights(bary_screen, w),
        }
    }

    fn ambient(&self, ka: Vec3, ambient_intensity: Vec3) -> Vec3 {
        match self.pick(Stage::Ambient, self.functions.ambient) {
            Some(f) => call(Stage::Ambient, || f(ka, ambient_intensity)),
            None => Reference.ambient(ka, ambient_intensity),
        }
    }

    fn diffuse(&self, kd: Vec3, light: &Light, p: Vec3, n: Vec3) -> Vec3 {
        match self.pick(Stage::Diffuse, self.functions.diffuse) {
            Some(f) => call(Stage::Diffuse, || f(kd, light, p, n)),
            None => Reference.diffuse(kd, light, p, n),
        }
    }

    fn specular(&self, ks: Vec3, exponent: f32, light: &Light, p: Vec3, n: Vec3, eye: Vec3) -> Vec3 {
        match self.pick(Stage::Specular, self.functions.specular) {
            Some(f) => call(Stage::Specular, || f(ks, exponent, light, p, n, eye)),
            None => Reference.specular(ks, exponent, light, p, n, eye),
        }
    }

    fn texel_index(&self, uv: Vec2, width: u32, height: u32) -> (u32, u32) {
        match self.pick(Stage::TexelIndex, self.functions.texel_index) {
            Some(f) => call(Stage::TexelIndex, || f(uv, width, height)),
            None => Reference.texel_index(uv, width, height),
        }
    }

    fn tbn(&self, n: Vec3) -> Mat3 {
        match self.pick(Stage::Tbn, self.functions.tbn) {
            Some(f) => call(Stage::Tbn, || f(n)),
            None => Reference.tbn(n),
        }
    }

    fn perturbed_normal(&self, tbn: Mat3, d_u: f32, d_v: f32) -> Vec3 {
        match self.pick(Stage::PerturbedNormal, self.functions.perturbed_normal) {
            Some(f) => call(Stage::PerturbedNormal, || f(tbn, d_u, d_v)),
            None => Reference.perturbed_normal(tbn, d_u, d_v),
        }
    }

    fn displaced_point(&self, p: Vec3, n: Vec3, n_bumped: Vec3, kn: f32, h: f32) -> Vec3 {
        match self.pick(Stage::DisplacedPoint, self.functions.displaced_point) {
            Some(f) => call(Stage::DisplacedPoint, || f(p, n, n_bumped, kn, h)),
            None => Reference.displaced_point(p, n, n_bumped, kn, h),
        }
    }

    fn reference_stages(&self) -> StageSet {
        self.theirs.complement()
    }
}

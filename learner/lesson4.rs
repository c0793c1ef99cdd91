//! Lesson 4: the three Blinn-Phong terms. `tutor explain lesson4` has the formulas.
//! Check with `cargo run -- check lesson4 --mine`.
//!
//! Write your code in place of each `todo!()`; keep the signatures as they are (the tutor calls
//! these functions through the trait `Lesson4`, so a changed signature is a compile error here).

use tutor::learner::prelude::*;

use super::Yours;

impl Lesson4 for Yours {
    /// (4.1) The ambient term La = ka·Ia (colours multiply component by component).
    fn ambient(ka: Vec3, ambient_intensity: Vec3) -> Vec3 {
        todo!("ka times Ia")
    }

    /// (4.2) The diffuse term of one light at point `p` with unit normal `n`:
    /// Ld = kd·(I/r²)·max(0, n·l), l the unit vector from p to `light.position`, r the distance.
    fn diffuse(kd: Vec3, light: &Light, p: Vec3, n: Vec3) -> Vec3 {
        todo!("l, r² and the clamped cosine")
    }

    /// (4.3), (4.4) The specular term of one light: Ls = ks·(I/r²)·max(0, n·h)^p with the half
    /// vector h = normalize(l + v), v the unit vector from p to the `eye`, p = `exponent`.
    fn specular(ks: Vec3, exponent: f32, light: &Light, p: Vec3, n: Vec3, eye: Vec3) -> Vec3 {
        todo!("l, v, h, then the clamped cosine to the power p")
    }
}

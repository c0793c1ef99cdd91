//! Lesson 7: displacement in the shader. `tutor explain lesson7` has the formulas.
//! Check with `cargo run -- check lesson7 --mine`.
//!
//! Write your code in place of each `todo!()`; keep the signatures as they are (the tutor calls
//! these functions through the trait `Lesson7`, so a changed signature is a compile error here).

use tutor::learner::prelude::*;

use super::Yours;

impl Lesson7 for Yours {
    /// (7.1) The displaced shading point p' = p + kn·n·h, moved along the surface normal `n` (the
    /// interpolated, unperturbed one) by the height `h` read at the point's uv. `n_bumped` is the
    /// normal the moved point is lit with.
    fn displaced_point(p: Vec3, n: Vec3, n_bumped: Vec3, kn: f32, h: f32) -> Vec3 {
        todo!("p plus kn·h along n")
    }
}

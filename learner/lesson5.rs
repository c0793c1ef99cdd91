//! Lesson 5: the texture lookup. `tutor explain lesson5` has the formulas.
//! Check with `cargo run -- check lesson5 --mine`.
//!
//! Write your code in place of each `todo!()`; keep the signatures as they are (the tutor calls
//! these functions through the trait `Lesson5`, so a changed signature is a compile error here).

use tutor::learner::prelude::*;

use super::Yours;

impl Lesson5 for Yours {
    /// (5.1), (5.2) The texel (column, row) of a `width`×`height` texture that holds `uv`, with
    /// row 0 at the top of the image. uv outside [0, 1] (interpolation produces it at silhouettes)
    /// must still give a texel inside the texture.
    fn texel_index(uv: Vec2, width: u32, height: u32) -> (u32, u32) {
        todo!("clamp u and v to [0, 1]; column floor(u·W), row floor((1 − v)·H), at most W − 1 and H − 1")
    }
}

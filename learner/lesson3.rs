//! Lesson 3: perspective-correct interpolation. `tutor explain lesson3` has the formulas.
//! Check with `cargo run -- check lesson3 --mine`; see it with `cargo run -- run lesson3 --mine`.
//!
//! Write your code in place of each `todo!()`; keep the signatures as they are (the tutor calls
//! these functions through the trait `Lesson3`, so a changed signature is a compile error here).

use tutor::learner::prelude::*;

use super::Yours;

impl Lesson3 for Yours {
    /// (3.2) The perspective-correct interpolation weights.
    ///
    /// `bary_screen` = (α, β, γ): the pixel centre's barycentric coordinates on screen (they sum
    /// to 1). `w` = (w0, w1, w2): the clip-space w of the triangle's three vertices, their
    /// depths −z_view in front of the camera. Return the weights that interpolate any vertex attribute
    /// (uv, normal, position) as it varies on the 3D triangle, not on the screen:
    /// (α/w0, β/w1, γ/w2), divided by their sum so that they sum to 1.
    fn perspective_weights(bary_screen: Vec3, w: Vec3) -> Vec3 {
        todo!("divide each weight by its vertex's w, then make the three sum to 1")
    }
}

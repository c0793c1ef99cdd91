//! Lesson 1: the viewport and projection matrices. `tutor explain lesson1` has the formulas.
//! Check with `cargo run -- check lesson1 --mine`.
//!
//! Write your code in place of each `todo!()`; keep the signatures as they are (the tutor calls
//! these functions through the trait `Lesson1`, so a changed signature is a compile error here).

use tutor::learner::prelude::*;

use super::Yours;

impl Lesson1 for Yours {
    /// (1.6) The viewport matrix of a `width`×`height` image: NDC x, y ∈ [−1, 1] onto screen
    /// [0, W] × [0, H], y up (the row flip happens later, when the PNG is written); z unchanged.
    ///
    /// glam builds matrices from columns: `Mat4::from_cols_array_2d(&[col0, col1, col2, col3])`.
    fn viewport(width: u32, height: u32) -> Mat4 {
        todo!("scale x by W/2 and y by H/2, then translate by (W/2, H/2, 0)")
    }

    /// (1.3)–(1.5) The perspective projection: a vertical field of view `fov_y_degrees` (degrees),
    /// `aspect` = W/H, and the near and far distances (positive numbers; the planes are at
    /// z = −near and z = −far, the camera looks down −z).
    ///
    /// The near plane must land on NDC z = −1, the far plane on +1, and w must be −z.
    fn perspective(fov_y_degrees: f32, aspect: f32, near: f32, far: f32) -> Mat4 {
        todo!("t = near·tan(fov/2), r = t·aspect; return ortho(box) · persp→ortho")
    }
}

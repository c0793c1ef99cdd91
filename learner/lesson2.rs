//! Lesson 2: the inside test and barycentric coordinates, and the depth test that uses them.
//! `tutor explain lesson2` has the formulas. Check with `cargo run -- check lesson2 --mine`.
//!
//! Write your code in place of each `todo!()`; keep the signatures as they are (the tutor calls
//! these functions through the trait `Lesson2`, so a changed signature is a compile error here).

use tutor::learner::prelude::*;

use super::Yours;

impl Lesson2 for Yours {
    /// (2.1), (2.2) The barycentric coordinates (α, β, γ) of `p` in the triangle `tri` = [a, b, c]
    /// (screen pixels, y up): each edge function divided by the doubled signed area, α from the
    /// edge opposite a. They sum to 1 and are all positive inside, for either winding.
    fn barycentric(tri: [Vec2; 3], p: Vec2) -> Vec3 {
        todo!("E(a, b, p) = (b − a) × (p − a); α = E(b, c, p)/A, β = E(c, a, p)/A, γ = E(a, b, p)/A")
    }

    /// (2.3) Whether the pixel centre `p` is covered by `tri`: inside all three edges for either
    /// winding; exactly on an edge only when that edge is a top or a left edge.
    fn inside(tri: [Vec2; 3], p: Vec2) -> bool {
        todo!(
            "signs of the three edge functions, flipped for clockwise triangles, and the top-left rule for ties"
        )
    }

    /// The depth test: whether a fragment at NDC depth `z` replaces the one stored at `stored_z`
    /// (the buffer starts at +∞). Smaller z is nearer; a tie keeps the stored fragment.
    fn depth_test(z: f32, stored_z: f32) -> bool {
        todo!("one comparison")
    }
}

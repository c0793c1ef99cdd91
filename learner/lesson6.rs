//! Lesson 6: bump mapping with the TBN matrix. `tutor explain lesson6` has the formulas.
//! Check with `cargo run -- check lesson6 --mine`.
//!
//! Write your code in place of each `todo!()`; keep the signatures as they are (the tutor calls
//! these functions through the trait `Lesson6`, so a changed signature is a compile error here).

use tutor::learner::prelude::*;

use super::Yours;

impl Lesson6 for Yours {
    /// (6.4) The course's tangent frame at the unit normal `n` = (x, y, z):
    /// t = (x·y/√(x²+z²), √(x²+z²), z·y/√(x²+z²)), b = n × t, TBN = [t b n] with t, b, n as its
    /// columns. Where x = z = 0 the formula divides by zero: use t = (1, 0, 0) there.
    fn tbn(n: Vec3) -> Mat3 {
        todo!("t from the formula (or +x at the poles), b = n × t, Mat3::from_cols(t, b, n)")
    }

    /// (6.3) The perturbed normal n' = normalize(TBN · ln) with ln = (−dU, −dV, 1).
    fn perturbed_normal(tbn: Mat3, d_u: f32, d_v: f32) -> Vec3 {
        todo!("TBN times (−dU, −dV, 1), normalized")
    }
}

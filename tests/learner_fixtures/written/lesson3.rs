//! A learner's lesson 3, written (for the tests of `--mine`).

use tutor::learner::prelude::*;

use super::Yours;

impl Lesson3 for Yours {
    fn perspective_weights(bary_screen: Vec3, w: Vec3) -> Vec3 {
        let q = bary_screen / w;
        q / (q.x + q.y + q.z)
    }
}

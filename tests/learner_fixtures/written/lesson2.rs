//! A learner's lesson 2, written (for the tests of `--mine`).

use tutor::learner::prelude::*;

use super::Yours;

fn edge(a: Vec2, b: Vec2, p: Vec2) -> f32 {
    (b - a).perp_dot(p - a)
}

impl Lesson2 for Yours {
    fn barycentric(tri: [Vec2; 3], p: Vec2) -> Vec3 {
        let [a, b, c] = tri;
        let area = edge(a, b, c);
        Vec3::new(edge(b, c, p), edge(c, a, p), edge(a, b, p)) / area
    }

    fn inside(tri: [Vec2; 3], p: Vec2) -> bool {
        let [a, b, c] = tri;
        let o = edge(a, b, c).signum();
        let owns = |from: Vec2, to: Vec2| {
            let d = (to - from) * o;
            d.y < 0.0 || (d.y == 0.0 && d.x < 0.0)
        };
        [(b, c), (c, a), (a, b)].iter().all(|&(from, to)| {
            let e = edge(from, to, p) * o;
            e > 0.0 || (e == 0.0 && owns(from, to))
        })
    }

    fn depth_test(z: f32, stored_z: f32) -> bool {
        z < stored_z
    }
}

//! Your versions of each lesson's functions — the one place in the repository where you write
//! code. Each file holds one lesson's functions, shipped as `todo!()` with a comment on what
//! to do. Replace a `todo!()` with your code, then:
//!
//! - `cargo run -- check lesson3 --mine` checks your functions with the lesson's numbers;
//! - `cargo run -- run lesson3 --mine` draws the lesson's picture with them, beside the
//!   reference and their difference;
//! - `cargo run -- hint lesson3` says what to do next, or what is wrong;
//! - `cargo run -- watch lesson3` re-checks every time you save.
//!
//! The reference versions live in `lessons/lessonN_*/practice.rs`: look there only when you
//! are stuck.

use crate::practice::Implementation;

pub mod lesson1;
pub mod lesson2;
pub mod lesson3;
pub mod lesson4;
pub mod lesson5;
pub mod lesson6;
pub mod lesson7;

/// Your functions, as the tutor calls them.
pub fn implementation() -> Implementation {
    Implementation {
        label: "yours",
        viewport: lesson1::viewport,
        perspective: lesson1::perspective,
        inside: lesson2::inside,
        barycentric: lesson2::barycentric,
        depth_test: lesson2::depth_test,
        perspective_weights: lesson3::perspective_weights,
        ambient: lesson4::ambient,
        diffuse: lesson4::diffuse,
        specular: lesson4::specular,
        texel_index: lesson5::texel_index,
        tbn: lesson6::tbn,
        perturbed_normal: lesson6::perturbed_normal,
        displaced_point: lesson7::displaced_point,
    }
}

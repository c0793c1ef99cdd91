//! Lesson 1's checks and pictures with your functions from `learner/lesson1.rs`. The tutor
//! builds and starts this program (`tutor check lesson1 --mine`); you never need to open it.

#![allow(unused_variables)]

/// Your functions: `learner/lesson1.rs` implements `Lesson1` for it.
pub struct Yours;

include!(concat!(env!("OUT_DIR"), "/lesson1.rs"));

fn main() -> std::process::ExitCode {
    tutor::learner::main(tutor::learner::Functions::none("yours").with_lesson1::<Yours>())
}

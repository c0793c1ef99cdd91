//! Lesson 2's checks and pictures with your functions from `learner/lesson2.rs`. The tutor
//! builds and starts this program (`tutor check lesson2 --mine`); you never need to open it.

#![allow(unused_variables)]

/// Your functions: `learner/lesson2.rs` implements `Lesson2` for it.
pub struct Yours;

include!(concat!(env!("OUT_DIR"), "/lesson2.rs"));

fn main() -> std::process::ExitCode {
    tutor::learner::main(tutor::learner::Functions::none("yours").with_lesson2::<Yours>())
}

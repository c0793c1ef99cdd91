//! Lesson 4's checks and pictures with your functions from `learner/lesson4.rs`. The tutor
//! builds and starts this program (`tutor check lesson4 --mine`); you never need to open it.

#![allow(unused_variables)]

/// Your functions: `learner/lesson4.rs` implements `Lesson4` for it.
pub struct Yours;

include!(concat!(env!("OUT_DIR"), "/lesson4.rs"));

fn main() -> std::process::ExitCode {
    tutor::learner::main(tutor::learner::Functions::none("yours").with_lesson4::<Yours>())
}

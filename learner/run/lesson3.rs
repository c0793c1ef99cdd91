//! Lesson 3's checks and pictures with your functions from `learner/lesson3.rs`. The tutor
//! builds and starts this program (`tutor check lesson3 --mine`); you never need to open it.

#![allow(unused_variables)]

/// Your functions: `learner/lesson3.rs` implements `Lesson3` for it.
pub struct Yours;

include!(concat!(env!("OUT_DIR"), "/lesson3.rs"));

fn main() -> std::process::ExitCode {
    tutor::learner::main(tutor::learner::Functions::none("yours").with_lesson3::<Yours>())
}

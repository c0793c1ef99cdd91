//! Lesson 6's checks and pictures with your functions from `learner/lesson6.rs`. The tutor
//! builds and starts this program (`tutor check lesson6 --mine`); you never need to open it.

#![allow(unused_variables)]

/// Your functions: `learner/lesson6.rs` implements `Lesson6` for it.
pub struct Yours;

include!(concat!(env!("OUT_DIR"), "/lesson6.rs"));

fn main() -> std::process::ExitCode {
    tutor::learner::main(tutor::learner::Functions::none("yours").with_lesson6::<Yours>())
}

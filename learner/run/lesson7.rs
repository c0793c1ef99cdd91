//! Lesson 7's checks and pictures with your functions from `learner/lesson7.rs`. The tutor
//! builds and starts this program (`tutor check lesson7 --mine`); you never need to open it.

#![allow(unused_variables)]

/// Your functions: `learner/lesson7.rs` implements `Lesson7` for it.
pub struct Yours;

include!(concat!(env!("OUT_DIR"), "/lesson7.rs"));

fn main() -> std::process::ExitCode {
    tutor::learner::main(tutor::learner::Functions::none("yours").with_lesson7::<Yours>())
}

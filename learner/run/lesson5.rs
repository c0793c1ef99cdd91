//! Lesson 5's checks and pictures with your functions from `learner/lesson5.rs`. The tutor
//! builds and starts this program (`tutor check lesson5 --mine`); you never need to open it.

#![allow(unused_variables)]

/// Your functions: `learner/lesson5.rs` implements `Lesson5` for it.
pub struct Yours;

include!(concat!(env!("OUT_DIR"), "/lesson5.rs"));

fn main() -> std::process::ExitCode {
    tutor::learner::main(tutor::learner::Functions::none("yours").with_lesson5::<Yours>())
}

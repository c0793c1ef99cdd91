//! The whole pipeline with your functions from every lesson the tutor names (those that
//! compile), the reference's for the rest: `tutor render --mine` and `tutor trace --mine` build
//! and start this program; you never need to open it.

#![allow(unused_variables, unused_mut)]

/// Your functions: each `learner/lessonN.rs` implements `LessonN` for it.
pub struct Yours;

#[cfg(feature = "lesson1")]
include!(concat!(env!("OUT_DIR"), "/lesson1.rs"));
#[cfg(feature = "lesson2")]
include!(concat!(env!("OUT_DIR"), "/lesson2.rs"));
#[cfg(feature = "lesson3")]
include!(concat!(env!("OUT_DIR"), "/lesson3.rs"));
#[cfg(feature = "lesson4")]
include!(concat!(env!("OUT_DIR"), "/lesson4.rs"));
#[cfg(feature = "lesson5")]
include!(concat!(env!("OUT_DIR"), "/lesson5.rs"));
#[cfg(feature = "lesson6")]
include!(concat!(env!("OUT_DIR"), "/lesson6.rs"));
#[cfg(feature = "lesson7")]
include!(concat!(env!("OUT_DIR"), "/lesson7.rs"));

fn main() -> std::process::ExitCode {
    let mut f = tutor::learner::Functions::none("yours");
    #[cfg(feature = "lesson1")]
    {
        f = f.with_lesson1::<Yours>();
    }
    #[cfg(feature = "lesson2")]
    {
        f = f.with_lesson2::<Yours>();
    }
    #[cfg(feature = "lesson3")]
    {
        f = f.with_lesson3::<Yours>();
    }
    #[cfg(feature = "lesson4")]
    {
        f = f.with_lesson4::<Yours>();
    }
    #[cfg(feature = "lesson5")]
    {
        f = f.with_lesson5::<Yours>();
    }
    #[cfg(feature = "lesson6")]
    {
        f = f.with_lesson6::<Yours>();
    }
    #[cfg(feature = "lesson7")]
    {
        f = f.with_lesson7::<Yours>();
    }
    tutor::learner::main(f)
}

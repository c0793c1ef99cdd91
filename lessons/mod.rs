//! The lessons, in order. Each is one module (a file or a folder) behind the [`Lesson`] trait,
//! and this registry is the one list of them.

use crate::lesson::Lesson;

pub mod lesson1_transforms;
pub mod lesson2_coverage;
pub mod lesson3_interpolation;
pub mod lesson4_blinn_phong;
pub mod lesson5_texture;
pub mod lesson6_bump;
pub mod lesson7_displacement;
pub mod lesson8_antialiasing;
pub mod shown;

/// Every lesson, in teaching order.
pub fn all() -> Vec<&'static dyn Lesson> {
    vec![
        &lesson1_transforms::Transforms,
        &lesson2_coverage::Coverage,
        &lesson3_interpolation::InterpolationLesson,
        &lesson4_blinn_phong::BlinnPhong,
        &lesson5_texture::TextureMapping,
        &lesson6_bump::BumpMapping,
        &lesson7_displacement::Displacement,
        &lesson8_antialiasing::Antialiasing,
    ]
}

/// Finds a lesson by id (`lesson3`), number (`3`) or name (`interpolation`).
pub fn find(key: &str) -> Option<&'static dyn Lesson> {
    let key = key.trim().to_ascii_lowercase();
    all().into_iter().find(|l| l.id() == key || l.name() == key || l.number().to_string() == key)
}

/// The message for an unknown lesson: the list of lessons and what to type.
pub fn unknown_lesson_message(key: &str) -> String {
    let list: Vec<String> =
        all().iter().map(|l| format!("  {}  {:<14} {}", l.id(), l.name(), l.title())).collect();
    crate::t!("unknown-lesson", key = key, lessons = list.join("\n"))
}

//! Placeholder: being written.

use crate::lesson::{Checkpoint, Explanation, Lesson, LessonRun, RunContext};

/// The lesson.
pub struct TextureMapping;

impl Lesson for TextureMapping {
    fn id(&self) -> &'static str {
        "lesson5"
    }
    fn name(&self) -> &'static str {
        "texture"
    }
    fn title(&self) -> &'static str {
        "Texture mapping"
    }
    fn explanation(&self) -> Explanation {
        Explanation { summary: "", steps: &[], formulas: &[], look_for: &[] }
    }
    fn run(&self, _ctx: &RunContext) -> anyhow::Result<LessonRun> {
        Ok(LessonRun::default())
    }
    fn checkpoints(&self) -> Vec<Checkpoint> {
        Vec::new()
    }
}

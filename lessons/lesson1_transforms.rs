//! Placeholder: being written.

use crate::lesson::{Checkpoint, Explanation, Lesson, LessonRun, RunContext};

/// The lesson.
pub struct Transforms;

impl Lesson for Transforms {
    fn id(&self) -> &'static str {
        "lesson1"
    }
    fn name(&self) -> &'static str {
        "transforms"
    }
    fn title(&self) -> &'static str {
        "MVP transforms and the viewport matrix"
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

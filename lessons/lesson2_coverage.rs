//! Placeholder: being written.

use crate::lesson::{Checkpoint, Explanation, Lesson, LessonRun, RunContext};

/// The lesson.
pub struct Coverage;

impl Lesson for Coverage {
    fn id(&self) -> &'static str {
        "lesson2"
    }
    fn name(&self) -> &'static str {
        "coverage"
    }
    fn title(&self) -> &'static str {
        "The inside test and barycentric coordinates"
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

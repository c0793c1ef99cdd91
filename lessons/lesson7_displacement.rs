//! Placeholder: being written.

use crate::lesson::{Checkpoint, Explanation, Lesson, LessonRun, RunContext};

/// The lesson.
pub struct Displacement;

impl Lesson for Displacement {
    fn id(&self) -> &'static str {
        "lesson7"
    }
    fn name(&self) -> &'static str {
        "displacement"
    }
    fn title(&self) -> &'static str {
        "Displacement mapping"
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

//! Placeholder: being written.

use crate::lesson::{Checkpoint, Explanation, Lesson, LessonRun, RunContext};

/// The lesson.
pub struct InterpolationLesson;

impl Lesson for InterpolationLesson {
    fn id(&self) -> &'static str {
        "lesson3"
    }
    fn name(&self) -> &'static str {
        "interpolation"
    }
    fn title(&self) -> &'static str {
        "Naive versus perspective-correct interpolation"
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

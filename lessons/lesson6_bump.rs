//! Placeholder: being written.

use crate::lesson::{Checkpoint, Explanation, Lesson, LessonRun, RunContext};

/// The lesson.
pub struct BumpMapping;

impl Lesson for BumpMapping {
    fn id(&self) -> &'static str {
        "lesson6"
    }
    fn name(&self) -> &'static str {
        "bump"
    }
    fn title(&self) -> &'static str {
        "Bump mapping with the TBN matrix"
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

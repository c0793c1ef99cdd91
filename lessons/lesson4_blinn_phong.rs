//! Placeholder: being written.

use crate::lesson::{Checkpoint, Explanation, Lesson, LessonRun, RunContext};

/// The lesson.
pub struct BlinnPhong;

impl Lesson for BlinnPhong {
    fn id(&self) -> &'static str {
        "lesson4"
    }
    fn name(&self) -> &'static str {
        "blinn-phong"
    }
    fn title(&self) -> &'static str {
        "The Blinn-Phong terms"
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

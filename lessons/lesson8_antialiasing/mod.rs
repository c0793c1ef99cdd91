//! Lesson 8: antialiasing, the course's Assignment 2. One sample per pixel turns edges into
//! staircases; several samples per pixel, each with its own depth test, averaged, smooth them.
//! The sampler lives in `src/antialias.rs`, tagged (8.1)–(8.4); this lesson explains it, shows
//! it on Assignment 2's two triangles and checks it.
//!
//! - `scene.rs`: the two triangles, the camera and the shaders.
//! - `figures.rs`: jaggies and SSAA, the sample patterns, SSAA against MSAA, the black edge.
//! - `naive.rs`: the per-pixel depth buffer, the mistake behind the black edge.
//! - `checks.rs`: the checkpoints.

mod checks;
mod figures;
pub mod naive;
pub mod scene;

use crate::lesson::{Checkpoint, Explanation, Formula, Input, Lesson, LessonRun, Number, RunContext};
use crate::t;

/// The render size when `--size` is not given: Assignment 2's 700×700, a fifth of it.
pub const DEFAULT_SIZE: (u32, u32) = (140, 140);

/// The lesson.
pub struct Antialiasing;

/// The numbered formulas; their meanings are in the catalogue (`lesson8-formula-…-meaning`).
fn formulas() -> Vec<Formula> {
    let f = |tag, text, tex| Formula::in_catalogue("lesson8", tag, text, tex);
    vec![
        f(
            "8.1",
            "sample s of pixel (i, j) at (i + s_x, j + s_y);  n×n grid: s = ((a + ½)/n, (b + ½)/n), a, b = 0 … n − 1",
            r"p_s = (i + s_x,\ j + s_y),\quad s = \left(\frac{a + 1/2}{n},\ \frac{b + 1/2}{n}\right),\quad 0 \leq a, b \leq n - 1",
        ),
        f(
            "8.2",
            "c(i, j) = (1/N)·Σ_s c_s   (uncovered samples keep the background)",
            r"c(i, j) = \frac{1}{N} \sum_{s=1}^{N} c_s",
        ),
        f(
            "8.3",
            "MSAA: c_s = shade(t) for every sample s that triangle t won, shade run once per pixel and triangle",
            r"c_s = \operatorname{shade}(t_s),\quad \text{one run of shade per pixel and triangle } t",
        ),
        f(
            "8.4",
            "depth test per sample: z_s < depth_s(i, j); buffers of N·W·H depths and colours",
            r"d_s(i, j) > z_s,\quad s = 1, 2, \ldots, N:\ N \cdot W \cdot H \text{ depths and colours}",
        ),
    ]
}

impl Lesson for Antialiasing {
    fn id(&self) -> &'static str {
        "lesson8"
    }
    fn name(&self) -> &'static str {
        "antialiasing"
    }
    fn title(&self) -> String {
        t!("lesson8-title")
    }
    fn inputs(&self) -> &'static [Input] {
        &[]
    }
    fn explanation(&self) -> crate::lesson::Explanation {
        Explanation::in_catalogue("lesson8", formulas())
    }

    fn run(&self, ctx: &RunContext) -> anyhow::Result<LessonRun> {
        let size = ctx.size_or(DEFAULT_SIZE);
        anyhow::ensure!(size.0 >= 16 && size.1 >= 16, t!("lesson8-run-run-1"));
        let mut run = LessonRun::default();
        run.numbers.push(Number::new("scene", t!("lesson8-run-run-2")));
        run.numbers.push(Number::new("image", t!("lesson8-run-run-3", v1 = size.0, v2 = size.1)));
        for figure in
            [figures::jaggies(size), figures::patterns(size), figures::msaa(size), figures::black_edges(size)]
        {
            run.numbers.extend(figure.numbers.iter().cloned());
            run.figures.push(figure);
        }
        Ok(run)
    }

    fn checkpoints(&self) -> Vec<Checkpoint> {
        checks::all()
    }

    fn has_own_exercise(&self) -> bool {
        false
    }

    fn exercise(&self) -> crate::practice::Exercise {
        // Antialiasing runs lesson 2's inside test at more points: the learner's coverage
        // functions are the ones to write.
        super::lesson2_coverage::practice::exercise()
    }
}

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

use crate::lesson::{
    Checkpoint, Input, Lesson, LessonRun, Number, RunContext, StaticExplanation as Explanation,
    StaticFormula as Formula,
};

/// The render size when `--size` is not given: Assignment 2's 700×700, a fifth of it.
pub const DEFAULT_SIZE: (u32, u32) = (140, 140);

/// The lesson.
pub struct Antialiasing;

const FORMULAS: &[Formula] = &[
    Formula {
        tag: "8.1",
        text: "sample s of pixel (i, j) at (i + s_x, j + s_y);  n×n grid: s = ((a + ½)/n, (b + ½)/n), a, b = 0 … n − 1",
        tex: r"p_s = (i + s_x,\ j + s_y),\quad s = \left(\frac{a + 1/2}{n},\ \frac{b + 1/2}{n}\right),\quad 0 \leq a, b \leq n - 1",
        meaning: "Where a pixel is sampled: one sample at the centre (½, ½), or N = n² on a grid, or a rotated \
                  grid whose samples each have a row and a column of their own. Each sample is covered or not by \
                  the same edge functions as lesson 2's centre.",
    },
    Formula {
        tag: "8.2",
        text: "c(i, j) = (1/N)·Σ_s c_s   (uncovered samples keep the background)",
        tex: r"c(i, j) = \frac{1}{N} \sum_{s=1}^{N} c_s",
        meaning: "The resolve: the pixel shows the mean of its samples, a box filter over the pixel. An edge pixel \
                  k of whose N samples a triangle covers gets k/N of its colour.",
    },
    Formula {
        tag: "8.3",
        text: "MSAA: c_s = shade(t) for every sample s that triangle t won, shade run once per pixel and triangle",
        tex: r"c_s = \operatorname{shade}(t_s),\quad \text{one run of shade per pixel and triangle } t",
        meaning: "Multisampling keeps coverage and depth per sample but runs the shader once per pixel for each \
                  triangle that covers any of its samples: about N times cheaper than SSAA inside triangles, the \
                  same on edges, but detail inside a triangle (textures, highlights) is sampled once per pixel.",
    },
    Formula {
        tag: "8.4",
        text: "depth test per sample: z_s < depth_s(i, j); buffers of N·W·H depths and colours",
        tex: r"d_s(i, j) > z_s,\quad s = 1, 2, \ldots, N:\ N \cdot W \cdot H \text{ depths and colours}",
        meaning: "Each sample has its own depth and colour: the triangle behind wins the samples the one in front \
                  does not cover. One depth per pixel instead leaves those samples black.",
    },
];

const EXPLANATION: Explanation = Explanation {
    summary: "Antialiasing smooths the staircase a single sample per pixel makes of every edge. Lesson 2 tests \
              coverage at one point, the pixel centre, so a pixel is either inside a triangle or not, and an edge \
              becomes jaggies. Supersampling (SSAA) tests N points of each pixel (8.1), each with its own depth \
              test and colour (8.4), and shows their mean (8.2): an edge pixel gets k/N of the triangle's colour. \
              Multisampling (MSAA) keeps coverage and depth per sample but shades once per pixel and triangle \
              (8.3), which costs about one shade a pixel instead of N. A depth buffer of one value per pixel, \
              the usual first attempt at the course's Assignment 2, leaves a black seam along edges that cross \
              another triangle.",
    steps: &[
        "Choose a pattern of N sample positions inside the pixel: a 2×2 grid as the course's Assignment 2, a \
         rotated grid, or 4×4 (8.1).",
        "Keep a colour and a depth for every sample: N·W·H of each, the depths cleared to +∞ (8.4).",
        "For each triangle and pixel, run lesson 2's inside test at each sample; at a covered sample interpolate \
         z there and run the depth test against that sample's depth (8.4).",
        "SSAA: shade every sample that passes. MSAA: shade once per pixel and triangle and give the colour to the \
         samples it won (8.3).",
        "Resolve: each pixel's colour is the mean of its N samples, the background where a sample is uncovered (8.2).",
    ],
    formulas: FORMULAS,
    look_for: &[
        "Figure 1: with one sample a pixel is green, blue or black, and the edges are staircases; with 4 and 16 \
         samples the edge pixels take in-between colours.",
        "Figure 2: every dot is a sample, filled with the triangle that won it; each pixel's colour is the mean of \
         its dots. The rotated grid puts its 4 samples in 4 different rows and columns.",
        "Figure 3: SSAA and MSAA give the same edges; inside the triangles MSAA's stripes stay jagged, and the heat \
         map shows 1 shader run per pixel inside, 2 on the edges.",
        "Figure 4: with one depth per pixel the green edge over the blue triangle is lined with dark pixels; with a \
         depth per sample it blends into the blue.",
    ],
};

impl Lesson for Antialiasing {
    fn id(&self) -> &'static str {
        "lesson8"
    }
    fn name(&self) -> &'static str {
        "antialiasing"
    }
    fn title(&self) -> String {
        "Antialiasing: supersampling and multisampling".into()
    }
    fn inputs(&self) -> &'static [Input] {
        &[]
    }
    fn explanation(&self) -> crate::lesson::Explanation {
        EXPLANATION.into()
    }

    fn run(&self, ctx: &RunContext) -> anyhow::Result<LessonRun> {
        let size = ctx.size_or(DEFAULT_SIZE);
        anyhow::ensure!(
            size.0 >= 16 && size.1 >= 16,
            "lesson 8 draws close-ups of the scene and needs at least 16×16 pixels; try --size 140x140"
        );
        let mut run = LessonRun::default();
        run.numbers.push(Number::new(
            "scene",
            "the course's Assignment 2: a green triangle at z = −2 in front of a blue one at z = −5",
        ));
        run.numbers.push(Number::new("image", format!("{}×{} pixels", size.0, size.1)));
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

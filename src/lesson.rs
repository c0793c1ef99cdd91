//! What a lesson is: a value behind one small trait (id, name, title, explanation, run,
//! checkpoints), with the run's figures and numbers as plain data that the report writer and
//! the terminal both show.

use std::path::PathBuf;

use crate::error::{Result, TutorError};
use crate::mesh::Mesh;
use crate::texture::Texture;

/// A numbered formula: the tag (`3.2`), a plain-text form for the terminal, LaTeX for the page.
#[derive(Clone, Copy, Debug)]
pub struct Formula {
    /// The tag, e.g. "3.2"; the code that implements it has `// (3.2)` above it.
    pub tag: &'static str,
    /// The formula in plain Unicode.
    pub text: &'static str,
    /// The same formula in LaTeX (rendered as MathML on the page).
    pub tex: &'static str,
    /// What it says, in one sentence.
    pub meaning: &'static str,
}

/// The lesson's text: what `tutor explain` prints and the page opens with.
#[derive(Clone, Copy, Debug)]
pub struct Explanation {
    /// A paragraph on the stage.
    pub summary: &'static str,
    /// The steps of the stage, in order.
    pub steps: &'static [&'static str],
    /// The numbered formulas.
    pub formulas: &'static [Formula],
    /// What to look at in the pictures.
    pub look_for: &'static [&'static str],
}

/// A key number of a run or a figure.
#[derive(Clone, Debug, PartialEq)]
pub struct Number {
    /// What it is.
    pub name: String,
    /// Its value, formatted.
    pub value: String,
}

impl Number {
    /// A named value.
    pub fn new(name: impl Into<String>, value: impl std::fmt::Display) -> Number {
        Number { name: name.into(), value: value.to_string() }
    }
}

/// The picture of a figure.
#[derive(Clone, Debug)]
pub enum Picture {
    /// A still image, written as PNG.
    Png(image::RgbaImage),
    /// An animation, already encoded as GIF.
    Gif(Vec<u8>),
}

/// One image of a lesson with its caption and numbers.
#[derive(Clone, Debug)]
pub struct Figure {
    /// File name inside the output folder, e.g. `lesson3_checker.png`.
    pub file: String,
    /// A short title.
    pub title: String,
    /// What it shows and what to look at.
    pub caption: String,
    /// Tags of the formulas it shows.
    pub tags: Vec<&'static str>,
    /// Its key numbers.
    pub numbers: Vec<Number>,
    /// The picture.
    pub picture: Picture,
}

impl Figure {
    /// A still figure.
    pub fn png(
        file: impl Into<String>,
        title: impl Into<String>,
        caption: impl Into<String>,
        tags: &[&'static str],
        numbers: Vec<Number>,
        picture: image::RgbaImage,
    ) -> Figure {
        Figure {
            file: file.into(),
            title: title.into(),
            caption: caption.into(),
            tags: tags.to_vec(),
            numbers,
            picture: Picture::Png(picture),
        }
    }
}

/// A block of preformatted text (a matrix, a table) in the output.
#[derive(Clone, Debug)]
pub struct TextBlock {
    /// Its heading.
    pub title: String,
    /// Monospaced content.
    pub body: String,
}

/// What a run of a lesson produced.
#[derive(Clone, Debug, Default)]
pub struct LessonRun {
    /// The images, in the order to show them.
    pub figures: Vec<Figure>,
    /// The lesson's key numbers.
    pub numbers: Vec<Number>,
    /// Matrices and tables.
    pub blocks: Vec<TextBlock>,
    /// What to look at in these pictures, when it is not the lesson's own list (the
    /// learner's run has other pictures).
    pub look_for: Vec<String>,
}

/// The inputs of a run: the user's files and sizes, or the lesson's defaults.
#[derive(Clone, Debug)]
pub struct RunContext {
    /// `--model`.
    pub model: Option<PathBuf>,
    /// `--texture`.
    pub texture: Option<PathBuf>,
    /// `--height-map` (lessons 6 and 7).
    pub height_map: Option<PathBuf>,
    /// `--scene` (lesson 2).
    pub scene: Option<PathBuf>,
    /// `--size`.
    pub size: Option<(u32, u32)>,
    /// The folder of the tutor's own assets.
    pub assets: PathBuf,
}

impl Default for RunContext {
    fn default() -> Self {
        RunContext {
            model: None,
            texture: None,
            height_map: None,
            scene: None,
            size: None,
            assets: assets_dir(),
        }
    }
}

impl RunContext {
    /// `--size`, or `default`.
    pub fn size_or(&self, default: (u32, u32)) -> (u32, u32) {
        self.size.unwrap_or(default)
    }

    /// Loads `--model`, or the asset `default` (e.g. "sphere.obj").
    pub fn load_model(&self, default: &str) -> Result<Mesh> {
        match &self.model {
            Some(path) => Mesh::load(path),
            None => crate::assets::mesh_in(&self.assets, default),
        }
    }

    /// Loads `--height-map`, or the asset `default`.
    pub fn load_height_map(&self, default: &str) -> Result<Texture> {
        match &self.height_map {
            Some(path) => Texture::load(path),
            None => crate::assets::texture_in(&self.assets, default),
        }
    }

    /// Loads `--texture`, or the asset `default`.
    pub fn load_texture(&self, default: &str) -> Result<Texture> {
        match &self.texture {
            Some(path) => Texture::load(path),
            None => crate::assets::texture_in(&self.assets, default),
        }
    }
}

/// The tutor's own assets: `$TUTOR_ASSETS`, or `assets/` in the source tree. A file that is
/// not there is read from the copy built into the binary ([`crate::assets`]).
pub fn assets_dir() -> PathBuf {
    std::env::var_os("TUTOR_ASSETS")
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("assets"))
}

/// The result of one checkpoint.
#[derive(Clone, Debug, PartialEq)]
pub struct Outcome {
    /// Whether it passed.
    pub passed: bool,
    /// The input it was checked on.
    pub input: String,
    /// The expected value.
    pub expected: String,
    /// What was computed.
    pub actual: String,
    /// On failure: the likely mistake and what to look at.
    pub hint: String,
}

impl Outcome {
    /// Passes when `passed`; the strings describe the check.
    pub fn check(
        passed: bool,
        input: impl Into<String>,
        expected: impl Into<String>,
        actual: impl Into<String>,
        hint: impl Into<String>,
    ) -> Outcome {
        Outcome {
            passed,
            input: input.into(),
            expected: expected.into(),
            actual: actual.into(),
            hint: hint.into(),
        }
    }

    /// Passes when |actual − expected| ≤ tol (and both are finite).
    pub fn close(
        input: impl Into<String>,
        actual: f64,
        expected: f64,
        tol: f64,
        hint: impl Into<String>,
    ) -> Outcome {
        let passed = actual.is_finite() && (actual - expected).abs() <= tol;
        Outcome::check(passed, input, format!("{expected:.6} ± {tol:e}"), format!("{actual:.6}"), hint)
    }

    /// The first failing outcome of several, or the last one when all pass.
    pub fn all(outcomes: impl IntoIterator<Item = Outcome>) -> Outcome {
        let mut last = Outcome::check(true, "", "", "", "");
        for o in outcomes {
            if !o.passed {
                return o;
            }
            last = o;
        }
        last
    }
}

/// One checkpoint: a named check with real numbers, run by `tutor check` and by `tests/`.
#[derive(Clone, Copy, Debug)]
pub struct Checkpoint {
    /// A sentence in snake case, the same as the test's name.
    pub name: &'static str,
    /// What it pins down, in one line.
    pub about: &'static str,
    /// The check itself.
    pub check: fn() -> Outcome,
}

/// A stage of the pipeline, taught.
pub trait Lesson: Sync {
    /// "lesson3".
    fn id(&self) -> &'static str;
    /// The short name, e.g. "interpolation".
    fn name(&self) -> &'static str;
    /// The title.
    fn title(&self) -> &'static str;
    /// The text: summary, steps, formulas, what to look at.
    fn explanation(&self) -> Explanation;
    /// Renders the lesson's figures and numbers.
    fn run(&self, ctx: &RunContext) -> anyhow::Result<LessonRun>;
    /// The checkpoints.
    fn checkpoints(&self) -> Vec<Checkpoint>;
    /// The functions a learner writes for this stage, their checks and the stage's picture.
    fn exercise(&self) -> crate::practice::Exercise;

    /// The lesson's number (from its id).
    fn number(&self) -> u32 {
        self.id().trim_start_matches("lesson").parse().unwrap_or(0)
    }

    /// Finds a checkpoint by name.
    fn checkpoint(&self, name: &str) -> Option<Checkpoint> {
        self.checkpoints().into_iter().find(|c| c.name == name)
    }
}

/// Checks `--size` against the limits: 1 to 8192 on a side.
pub fn check_size(size: (u32, u32)) -> Result<(u32, u32)> {
    const MAX: u32 = 8192;
    if size.0 == 0 || size.1 == 0 || size.0 > MAX || size.1 > MAX {
        return Err(TutorError::Invalid(format!(
            "size {}x{} is out of range: each side must be 1 to {MAX} pixels, e.g. --size 640x480",
            size.0, size.1
        )));
    }
    Ok(size)
}

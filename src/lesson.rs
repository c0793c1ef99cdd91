//! What a lesson is: a value behind one small trait (id, name, title, explanation, run,
//! checkpoints), with the run's figures and numbers as plain data that the report writer and
//! the terminal both show.

use std::path::PathBuf;

use crate::error::{Result, TutorError};
use crate::mesh::Mesh;
use crate::texture::Texture;

/// A numbered formula: the tag (`3.2`), a plain-text form for the terminal, LaTeX for the page,
/// and what it means in the chosen language.
#[derive(Clone, Debug)]
pub struct Formula {
    /// The tag, e.g. "3.2"; the code that implements it has `// (3.2)` above it.
    pub tag: &'static str,
    /// The formula in plain Unicode (the same in every language).
    pub text: &'static str,
    /// The same formula in LaTeX (rendered as MathML on the page).
    pub tex: &'static str,
    /// What it says, in one sentence.
    pub meaning: String,
}

impl Formula {
    /// The formula `tag` of `lesson` ("lesson3"), its meaning the catalogue's message
    /// `lesson3-formula-3_2-meaning` (the tag with `.` as `_`).
    pub fn in_catalogue(lesson: &str, tag: &'static str, text: &'static str, tex: &'static str) -> Formula {
        let key = format!("{lesson}-formula-{}-meaning", tag.replace('.', "_"));
        Formula { tag, text, tex, meaning: crate::i18n::text(&key, &[]) }
    }
}

/// The lesson's text: what `tutor explain` prints and the page opens with, in the chosen
/// language.
#[derive(Clone, Debug)]
pub struct Explanation {
    /// A paragraph on the stage.
    pub summary: String,
    /// The steps of the stage, in order.
    pub steps: Vec<String>,
    /// The numbered formulas.
    pub formulas: Vec<Formula>,
    /// What to look at in the pictures.
    pub look_for: Vec<String>,
}

impl Explanation {
    /// The explanation of `lesson` ("lesson3") from the catalogue: `lesson3-summary`, the steps
    /// `lesson3-step-1`, `-2`, … and what to look at `lesson3-look-1`, … (as many as English
    /// has), with `formulas`.
    pub fn in_catalogue(lesson: &str, formulas: Vec<Formula>) -> Explanation {
        Explanation {
            summary: crate::i18n::text(&format!("{lesson}-summary"), &[]),
            steps: crate::i18n::numbered(&format!("{lesson}-step")),
            formulas,
            look_for: crate::i18n::numbered(&format!("{lesson}-look")),
        }
    }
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
    /// Tags of the formulas it shows, the one it illustrates most first: the page places the
    /// figure right after the first of them that is one of the lesson's formulas.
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

/// A file a run can be given instead of the lesson's own: the flags of `tutor run`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Input {
    /// `--model`.
    Model,
    /// `--texture`.
    Texture,
    /// `--height-map`.
    HeightMap,
    /// `--scene`.
    Scene,
}

impl Input {
    /// Every input, in the order `tutor run --help` lists them.
    pub const ALL: [Input; 4] = [Input::Model, Input::Texture, Input::HeightMap, Input::Scene];

    /// The flag that gives it.
    pub fn flag(self) -> &'static str {
        match self {
            Input::Model => "--model",
            Input::Texture => "--texture",
            Input::HeightMap => "--height-map",
            Input::Scene => "--scene",
        }
    }

    /// Where it sits in a run's context.
    fn slot(self, ctx: &mut RunContext) -> &mut Option<PathBuf> {
        match self {
            Input::Model => &mut ctx.model,
            Input::Texture => &mut ctx.texture,
            Input::HeightMap => &mut ctx.height_map,
            Input::Scene => &mut ctx.scene,
        }
    }
}

impl RunContext {
    /// The inputs given here that `lesson` does not read (it would run without them).
    pub fn unread_by(&self, lesson: &dyn Lesson) -> Vec<Input> {
        let mut ctx = self.clone();
        Input::ALL
            .into_iter()
            .filter(|i| i.slot(&mut ctx).is_some() && !lesson.inputs().contains(i))
            .collect()
    }

    /// This context without the inputs `lesson` does not read.
    pub fn for_lesson(&self, lesson: &dyn Lesson) -> RunContext {
        let mut ctx = self.clone();
        for i in self.unread_by(lesson) {
            *i.slot(&mut ctx) = None;
        }
        ctx
    }
}

/// "a, b and c" (the words from the catalogue: `list-and`).
fn and_list(items: &[String]) -> String {
    match items {
        [] => String::new(),
        [one] => one.clone(),
        [rest @ .., last] => crate::t!("list-and", rest = rest.join(", "), last = last),
    }
}

/// The one-line error for `input` given to `lesson` alone, which does not read it: what it
/// reads instead and which lessons use the flag.
pub fn unread_message(lesson: &dyn Lesson, input: Input) -> String {
    let reads: Vec<String> =
        lesson.inputs().iter().map(|i| i.flag().to_string()).chain(["--size".to_string()]).collect();
    let users: Vec<String> = crate::lessons::all()
        .iter()
        .filter(|l| l.inputs().contains(&input))
        .map(|l| l.number().to_string())
        .collect();
    crate::t!(
        "error-unread-input",
        lesson = lesson.id(),
        flag = input.flag(),
        reads = and_list(&reads),
        users = and_list(&users)
    )
}

/// The note `tutor run all` prints for a lesson that runs without `input`.
pub fn unread_note(lesson: &dyn Lesson, input: Input) -> String {
    crate::t!("note-unread-input", lesson = lesson.id(), flag = input.flag())
}

/// The first sentence of `text`, cut at its first colon: "Bump mapping makes a smooth surface
/// look rough without moving it."
pub fn first_clause(text: &str) -> String {
    let end = text.find(". ").map_or(text.len(), |e| e + 1);
    let sentence = text[..end].trim();
    match sentence.find(": ") {
        Some(colon) => format!("{}.", &sentence[..colon]),
        None => sentence.to_string(),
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
    /// What it pins down, in one line: a message id of the catalogue
    /// (`lesson3-check-<name>-about`), or, in a lesson whose texts are not yet there, the
    /// English itself; [`Checkpoint::about_text`] gives the text.
    pub about: &'static str,
    /// The check itself.
    pub check: fn() -> Outcome,
}

impl Checkpoint {
    /// What it pins down, in the chosen language.
    pub fn about_text(&self) -> String {
        crate::i18n::localized(self.about)
    }
}

/// A stage of the pipeline, taught.
pub trait Lesson: Sync {
    /// "lesson3".
    fn id(&self) -> &'static str;
    /// The short name, e.g. "interpolation".
    fn name(&self) -> &'static str;
    /// The title, in the chosen language.
    fn title(&self) -> String;
    /// The text: summary, steps, formulas, what to look at.
    fn explanation(&self) -> Explanation;
    /// Renders the lesson's figures and numbers.
    fn run(&self, ctx: &RunContext) -> anyhow::Result<LessonRun>;
    /// The checkpoints.
    fn checkpoints(&self) -> Vec<Checkpoint>;
    /// The functions a learner writes for this stage, their checks and the stage's picture.
    fn exercise(&self) -> crate::practice::Exercise;

    /// Whether the learner writes this lesson's stage in a file of its own
    /// (`learner/lessonN.rs`); a lesson that reuses another lesson's exercise says `false`, and
    /// `--mine` commands skip it with a note.
    fn has_own_exercise(&self) -> bool {
        true
    }

    /// The inputs its run reads; `tutor run` refuses the others for this lesson alone rather
    /// than ignore them (and, for `all`, says which lessons run without them).
    fn inputs(&self) -> &'static [Input] {
        &Input::ALL
    }

    /// The lesson in one line, for the course's contents: by default its summary's first
    /// sentence, up to a colon.
    fn in_one_line(&self) -> String {
        first_clause(&self.explanation().summary)
    }

    /// The lesson's number (from its id).
    fn number(&self) -> u32 {
        self.id().trim_start_matches("lesson").parse().unwrap_or(0)
    }

    /// Finds a checkpoint by name.
    fn checkpoint(&self, name: &str) -> Option<Checkpoint> {
        self.checkpoints().into_iter().find(|c| c.name == name)
    }
}

/// Checks `--size` against the limits: 1 to 8192 on a side, and the pixel budget
/// ([`crate::budget::MAX_PIXELS`]).
pub fn check_size(size: (u32, u32)) -> Result<(u32, u32)> {
    check_sides(size)?;
    crate::budget::check_pixels(size.0, size.1, &crate::t!("budget-smaller-size"))?;
    Ok(size)
}

/// Checks that each side of `--size` is 1 to 8192 pixels.
pub fn check_sides(size: (u32, u32)) -> Result<()> {
    const MAX: u32 = 8192;
    if size.0 == 0 || size.1 == 0 || size.0 > MAX || size.1 > MAX {
        return Err(TutorError::Invalid(crate::t!("error-size-range", w = size.0, h = size.1, max = MAX)));
    }
    Ok(())
}

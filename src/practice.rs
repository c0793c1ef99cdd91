//! Learner mode. Each lesson names the functions that make its stage; the learner writes their
//! own versions in `learner/`, and the lesson's exercise checks and picture run on any
//! [`Stages`]: the [`crate::stages::Reference`], or the learner's ([`crate::learner::Mine`]).
//! A `todo!()` or a panic in the learner's code is caught and reported as a message, never as
//! a panic trace.

use std::cell::RefCell;
use std::fmt::Write as _;
use std::panic::{self, AssertUnwindSafe};
use std::path::{Path, PathBuf};
use std::sync::Once;
use std::time::Duration;

use glam::{Mat3, Mat4, Vec2, Vec3};

use crate::compare::{diff_image, diff_stats};
use crate::figure::{panels, with_colorbar, Panel};
use crate::lesson::{Figure, Lesson, Number, Outcome, RunContext};
use crate::stages::{Reference, Stages};

/// One function the learner writes.
#[derive(Clone, Copy, Debug)]
pub struct Task {
    /// Its name in `learner/lessonN.rs`.
    pub function: &'static str,
    /// What it computes, with the formula's tag: a message id of the catalogue or the English.
    pub what: &'static str,
}

/// One exercise check: a named check of the learner's functions with real numbers.
#[derive(Clone, Copy)]
pub struct PracticeCheck {
    /// A sentence in snake case, the same as its test's name.
    pub name: &'static str,
    /// What it pins down, in one line: a message id of the catalogue or the English.
    pub about: &'static str,
    /// The check, run on the stages given.
    pub check: fn(&dyn Stages) -> Outcome,
}

impl PracticeCheck {
    /// What it checks, in the chosen language (`about` is a message id or the English).
    pub fn about_text(&self) -> String {
        crate::i18n::localized(self.about)
    }
}

/// A lesson's exercise: the functions to write, the checks, and the stage's picture.
#[derive(Clone, Copy)]
pub struct Exercise {
    /// The learner's file, relative to the repository, e.g. `learner/lesson3.rs`.
    pub file: &'static str,
    /// The functions in it.
    pub tasks: &'static [Task],
    /// How to start, for `tutor hint` before anything is written (a message id or the English).
    pub start: &'static str,
    /// The checks, in teaching order.
    pub checks: fn() -> Vec<PracticeCheck>,
    /// The stage's picture drawn through the pipeline with the stages given.
    pub picture: fn(&dyn Stages, &RunContext) -> anyhow::Result<image::RgbImage>,
    /// What the picture shows.
    pub picture_caption: &'static str,
}

/// Where a caught panic came from.
#[derive(Clone, Debug, PartialEq)]
pub enum Caught {
    /// A `todo!()` not yet replaced: the file and line.
    NotWritten {
        /// As messages name it, e.g. `learner/lesson3.rs`.
        file: String,
        /// Where it is.
        path: PathBuf,
        /// The line of the `todo!()`.
        line: u32,
    },
    /// Any other panic.
    Panicked {
        /// Its message.
        message: String,
        /// `file:line`.
        location: String,
    },
    /// Not run: an earlier check's call into the learner's code never returned.
    NotRun {
        /// Why, in a few words.
        because: String,
    },
    /// It did not return within the time limit.
    TimedOut {
        /// The learner's function that was running, if one was.
        function: Option<&'static str>,
        /// The limit.
        limit: Duration,
    },
}

impl Caught {
    /// The one-line message: `not written yet: open learner/lesson3.rs (perspective_weights, line 31)`.
    pub fn message(&self) -> String {
        match self {
            Caught::NotWritten { file, path, line } => {
                let function = function_at(path, *line)
                    .map(|f| crate::t!("caught-function-line", function = f, line = line))
                    .unwrap_or_else(|| crate::t!("caught-line", line = line));
                crate::t!("caught-not-written", file = file, function = function)
            }
            Caught::Panicked { message, location } => {
                crate::t!("caught-panicked", location = location, message = message)
            }
            Caught::NotRun { because } => crate::t!("caught-not-run", because = because),
            Caught::TimedOut { function, limit } => {
                let secs = format_seconds(*limit);
                match function {
                    Some(f) => crate::t!("caught-timed-out", function = f, seconds = secs),
                    None => crate::t!("caught-check-timed-out", seconds = secs),
                }
            }
        }
    }
}

thread_local! {
    /// `Some` while [`attempt`] runs on this thread: the panic caught, if any.
    static CAPTURE: RefCell<Option<Option<Caught>>> = const { RefCell::new(None) };
}

static HOOK: Once = Once::new();

/// Installs (once) a panic hook that records panics on threads inside [`attempt`] and passes
/// every other panic to the hook that was there before.
fn install_hook() {
    HOOK.call_once(|| {
        let previous = panic::take_hook();
        panic::set_hook(Box::new(move |info| {
            let capturing = CAPTURE.with(|c| c.borrow().is_some());
            if !capturing {
                return previous(info);
            }
            let payload = info.payload();
            let message = payload
                .downcast_ref::<&str>()
                .map(|s| s.to_string())
                .or_else(|| payload.downcast_ref::<String>().cloned())
                .unwrap_or_else(|| "(no message)".to_string());
            let (file, line) = info.location().map(|l| (l.file().to_string(), l.line())).unwrap_or_default();
            let caught = match learner_relative(&file) {
                Some(shown) if message.starts_with("not yet implemented") => {
                    Caught::NotWritten { file: shown, path: PathBuf::from(&file), line }
                }
                _ => Caught::Panicked { message, location: format!("{}:{line}", tidy_path(&file)) },
            };
            CAPTURE.with(|c| *c.borrow_mut() = Some(Some(caught)));
        }));
    });
}

/// Runs `f`, catching a panic (a `todo!()` or any other) without printing it. It nests: a hint
/// may try another of the learner's functions inside a check that is itself attempted.
pub fn attempt<T>(f: impl FnOnce() -> T) -> Result<T, Caught> {
    install_hook();
    let outer = CAPTURE.with(|c| c.replace(Some(None)));
    let result = panic::catch_unwind(AssertUnwindSafe(f));
    let caught = CAPTURE.with(|c| c.replace(outer)).flatten();
    result.map_err(|_| {
        caught.unwrap_or(Caught::Panicked { message: "(unknown panic)".into(), location: "?".into() })
    })
}

/// How messages name a learner's file, from the path the compiler recorded: `learner/lesson3.rs`
/// (or the file's full path when `TUTOR_LEARNER_DIR` points elsewhere); `None` for any other file.
fn learner_relative(file: &str) -> Option<String> {
    let path = Path::new(file);
    let dir = crate::runner::learner_dir();
    let dir = dir.canonicalize().unwrap_or(dir);
    if let Ok(rest) = path.strip_prefix(&dir) {
        return Some(if std::env::var_os(crate::runner::LEARNER_DIR_VAR).is_some() {
            path.display().to_string()
        } else {
            format!("learner/{}", rest.display())
        });
    }
    let file = file.replace('\\', "/");
    file.find("learner/").map(|k| file[k..].to_string())
}

fn tidy_path(file: &str) -> String {
    learner_relative(file).unwrap_or_else(|| file.replace("src/../", ""))
}

/// "10 s", "2.5 s".
pub fn format_seconds(d: Duration) -> String {
    let s = d.as_secs_f64();
    if s.fract() == 0.0 {
        format!("{s:.0} s")
    } else {
        format!("{s} s")
    }
}

/// Runs `job` on a thread of its own and waits at most `limit` for it: its value, a caught
/// panic, or [`Caught::TimedOut`] naming the learner's function that was running. A job past
/// its limit is left running; the process ends it when it exits.
pub fn within<T: Send + 'static>(
    limit: Duration,
    job: impl FnOnce() -> T + Send + 'static,
) -> Result<T, Caught> {
    let (tx, rx) = std::sync::mpsc::channel();
    let spawned = std::thread::Builder::new().name("your code".into()).spawn(move || {
        let _ = tx.send(attempt(job));
    });
    if spawned.is_err() {
        return Err(Caught::Panicked { message: "could not start a thread".into(), location: "?".into() });
    }
    match rx.recv_timeout(limit) {
        Ok(result) => result,
        Err(_) => Err(Caught::TimedOut { function: crate::learner::running().map(|s| s.function()), limit }),
    }
}

/// The repository the tutor was built from (where `learner/` is).
pub fn repository() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// The name of the function whose body holds `line` in the source file `path`.
pub fn function_at(path: &Path, line: u32) -> Option<String> {
    let source = std::fs::read_to_string(path).ok()?;
    source.lines().take(line as usize).filter_map(fn_name).last()
}

fn fn_name(line: &str) -> Option<String> {
    let rest = line.trim_start().strip_prefix("pub ").unwrap_or(line.trim_start()).strip_prefix("fn ")?;
    let end = rest.find(|c: char| !(c.is_alphanumeric() || c == '_'))?;
    Some(rest[..end].to_string())
}

/// The result of one exercise check.
#[derive(Clone, Debug, PartialEq)]
pub enum Verdict {
    /// It ran; the outcome says whether it passed.
    Ran(Outcome),
    /// The code under test stopped: not written yet, or it panicked.
    Stopped(Caught),
}

impl Verdict {
    /// Whether it passed.
    pub fn passed(&self) -> bool {
        matches!(self, Verdict::Ran(o) if o.passed)
    }

    /// Whether a function it needs is still `todo!()`.
    pub fn not_written(&self) -> bool {
        matches!(self, Verdict::Stopped(Caught::NotWritten { .. }))
    }

    /// Whether the learner's code did not return (here or in an earlier check).
    pub fn timed_out(&self) -> bool {
        matches!(self, Verdict::Stopped(Caught::TimedOut { .. } | Caught::NotRun { .. }))
    }
}

/// Runs one check on `stages`.
pub fn run_check(check: &PracticeCheck, stages: &dyn Stages) -> Verdict {
    match attempt(|| (check.check)(stages)) {
        Ok(outcome) => Verdict::Ran(outcome),
        Err(caught) => Verdict::Stopped(caught),
    }
}

/// Where a lesson stands for the learner's code.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum State {
    /// Every function is still `todo!()`, or it has not been checked.
    NotStarted,
    /// Some check fails or stops.
    Failing,
    /// Every check passes.
    Passing,
    /// The lesson's file does not compile.
    NotCompiling,
}

impl State {
    /// As `tutor list` shows it, in the current language.
    pub fn word(self) -> String {
        crate::t!(match self {
            State::NotStarted => "state-not-started",
            State::Failing => "state-failing",
            State::Passing => "state-passing",
            State::NotCompiling => "state-not-compiling",
        })
    }
}

/// The checks of one lesson run on one implementation.
pub struct Report {
    /// The checks with their verdicts, in order.
    pub results: Vec<(PracticeCheck, Verdict)>,
}

impl Report {
    /// Runs every check of `exercise` on `stages`.
    pub fn run(exercise: &Exercise, stages: &dyn Stages) -> Report {
        Report { results: (exercise.checks)().into_iter().map(|c| (c, run_check(&c, stages))).collect() }
    }

    /// Runs every check of `exercise` on `mine`, each on a thread of its own within `limit`.
    pub fn run_within(exercise: &Exercise, mine: crate::learner::Mine, limit: Duration) -> Report {
        // After a call that never returns, the next checks would only wait as long again.
        let mut stuck: Option<String> = None;
        let results = (exercise.checks)()
            .into_iter()
            .map(|c| {
                if let Some(because) = &stuck {
                    return (c, Verdict::Stopped(Caught::NotRun { because: because.clone() }));
                }
                let verdict = match within(limit, move || (c.check)(&mine)) {
                    Ok(outcome) => Verdict::Ran(outcome),
                    Err(caught) => {
                        if let Caught::TimedOut { function, .. } = &caught {
                            let who = function.map_or("your code".to_string(), |f| format!("`{f}`"));
                            stuck = Some(format!("{who} did not return in {}", c.name));
                        }
                        Verdict::Stopped(caught)
                    }
                };
                (c, verdict)
            })
            .collect();
        Report { results }
    }

    /// Checks passed.
    pub fn passed(&self) -> usize {
        self.results.iter().filter(|(_, v)| v.passed()).count()
    }

    /// The lesson's state.
    pub fn state(&self) -> State {
        if self.results.iter().all(|(_, v)| v.passed()) {
            State::Passing
        } else if self.results.iter().all(|(_, v)| v.not_written()) {
            State::NotStarted
        } else {
            State::Failing
        }
    }

    /// The first check that did not pass.
    pub fn first_failure(&self) -> Option<&(PracticeCheck, Verdict)> {
        self.results.iter().find(|(_, v)| !v.passed())
    }

    /// The report as `tutor check --mine` prints it.
    pub fn text(&self) -> String {
        let mut s = String::new();
        // "input:", "expected:", … padded to 10 columns (a Chinese character is two).
        let label = |key: &str| crate::i18n::pad(&crate::t!(key), 10);
        let (pass, fail) = (crate::t!("check-pass"), crate::t!("check-fail"));
        for (c, v) in &self.results {
            match v {
                Verdict::Ran(o) if o.passed => {
                    let _ = writeln!(s, "  {pass}  {}  ({}: {})", c.name, o.actual, c.about_text());
                }
                Verdict::Ran(o) => {
                    let _ = writeln!(s, "  {fail}  {}  — {}", c.name, c.about_text());
                    let _ = writeln!(s, "        {}{}", label("check-input"), o.input);
                    let _ = writeln!(s, "        {}{}", label("check-expected"), o.expected);
                    let _ = writeln!(s, "        {}{}", label("check-actual"), o.actual);
                    let _ = writeln!(s, "        {}{}", label("check-hint"), o.hint);
                }
                Verdict::Stopped(caught @ Caught::NotWritten { .. }) => {
                    let _ = writeln!(s, "  TODO  {}  — {}", c.name, caught.message());
                }
                Verdict::Stopped(caught) => {
                    let _ = writeln!(s, "  {fail}  {}  — {}", c.name, c.about_text());
                    let _ = writeln!(s, "        {}", caught.message());
                    let hint = match caught {
                        Caught::TimedOut { .. } | Caught::NotRun { .. } => crate::t!("practice-hint-endless"),
                        _ => crate::t!("practice-hint-panic"),
                    };
                    let _ = writeln!(s, "        {}{hint}", label("check-hint"));
                }
            }
        }
        s
    }
}

/// The lesson's picture drawn through the pipeline with `mine`, on a thread of its own within
/// `limit`: the image, an error of the inputs, or what stopped their code.
pub fn picture_within(
    lesson: &dyn Lesson,
    mine: crate::learner::Mine,
    ctx: &RunContext,
    limit: Duration,
) -> anyhow::Result<Result<image::RgbImage, Caught>> {
    let (picture, ctx) = (lesson.exercise().picture, ctx.clone());
    match within(limit, move || picture(&mine, &ctx).map_err(|e| e.to_string())) {
        Ok(Ok(img)) => Ok(Ok(img)),
        Ok(Err(e)) => Err(anyhow::anyhow!(e)),
        Err(caught) => Ok(Err(caught)),
    }
}

/// The lesson's picture drawn with somebody's stages (called `label`) — `theirs`, or what
/// stopped it — beside the reference's and their difference, as one figure.
pub fn comparison_figure(
    lesson: &dyn Lesson,
    theirs: Result<image::RgbImage, Caught>,
    label: &str,
    ctx: &RunContext,
) -> anyhow::Result<(Figure, Result<(), Caught>)> {
    let exercise = lesson.exercise();
    let reference = (exercise.picture)(&Reference, ctx)?;
    let mine = theirs;
    let file = format!("{}_yours_vs_reference.png", lesson.id());
    let title = crate::t!("practice-figure-title");
    let (panel, diff, numbers, stopped) = match mine {
        Ok(img) => {
            let stats = diff_stats(&img, &reference, 8);
            let differing = img.pixels().zip(reference.pixels()).filter(|(p, q)| p != q).count();
            let numbers = vec![
                Number::new(crate::t!("practice-number-psnr"), format_psnr(stats.psnr)),
                Number::new(crate::t!("practice-number-within"), format!("{:.4}", stats.share_within_all)),
                Number::new(crate::t!("practice-number-differ"), differing),
            ];
            let diff = with_colorbar(&diff_image(&img, &reference), (0.0, 32.0), &crate::t!("practice-bar"));
            (Panel::rgb(&img, caption_of(label, &exercise)), diff, numbers, Ok(()))
        }
        Err(caught) => {
            let blank = image::RgbImage::from_pixel(
                reference.width(),
                reference.height(),
                image::Rgb(crate::figure::BACKGROUND),
            );
            let msg = caught.message();
            let diff = with_colorbar(&blank, (0.0, 32.0), &crate::t!("practice-bar"));
            (Panel::rgb(&blank, msg), diff, Vec::new(), Err(caught))
        }
    };
    let picture = panels(
        &[
            panel,
            Panel::rgb(&reference, crate::t!("practice-panel-reference")),
            Panel::new(diff, crate::t!("practice-panel-difference")),
        ],
        3,
    );
    let caption = crate::t!(
        "practice-figure-caption",
        what = crate::i18n::localized(exercise.picture_caption),
        file = exercise.file
    );
    Ok((Figure::png(file, title, caption, &[], numbers, picture), stopped))
}

/// "yours (learner/lesson3.rs)", or a test's label.
fn caption_of(label: &str, exercise: &Exercise) -> String {
    if label == "yours" {
        crate::t!("practice-panel-yours", file = exercise.file)
    } else {
        label.to_string()
    }
}

fn format_psnr(psnr: f64) -> String {
    if psnr.is_infinite() {
        "∞ (identical)".into()
    } else {
        format!("{psnr:.2} dB")
    }
}

/// What a hint search found: the first suspect whose value matches the learner's `actual` and
/// differs from `expected` — a mistake that gives the right value for this input says nothing
/// about it.
pub fn suspect<'a, T>(
    actual: &T,
    expected: &T,
    suspects: &[(T, &'a str)],
    same: impl Fn(&T, &T) -> bool,
) -> Option<&'a str> {
    suspects.iter().find(|(value, _)| same(actual, value) && !same(expected, value)).map(|(_, hint)| *hint)
}

/// Whether two vectors agree to `tol` on every component (and are finite).
pub fn close3(a: Vec3, b: Vec3, tol: f32) -> bool {
    a.is_finite() && b.is_finite() && (a - b).abs().max_element() <= tol
}

/// Whether two 3×3 matrices agree to `tol` on every entry.
pub fn close_mat3(a: &Mat3, b: &Mat3, tol: f32) -> bool {
    a.to_cols_array().iter().zip(b.to_cols_array()).all(|(x, y)| x.is_finite() && (x - y).abs() <= tol)
}

/// Formats a vector for a message.
pub fn v3(v: Vec3) -> String {
    format!("({:.6}, {:.6}, {:.6})", v.x, v.y, v.z)
}

/// Formats a 2-vector for a message.
pub fn v2(v: Vec2) -> String {
    format!("({:.6}, {:.6})", v.x, v.y)
}

/// Formats a 4×4 matrix on one line, row by row.
pub fn mat4_rows(m: &Mat4) -> String {
    let r = m.transpose().to_cols_array_2d();
    let row = |r: [f32; 4]| format!("[{:.4} {:.4} {:.4} {:.4}]", r[0], r[1], r[2], r[3]);
    format!("{} {} {} {}", row(r[0]), row(r[1]), row(r[2]), row(r[3]))
}

/// Formats a 3×3 matrix on one line, column by column.
pub fn mat3_cols(m: &Mat3) -> String {
    let c = m.to_cols_array_2d();
    let col = |c: [f32; 3]| format!("({:.4}, {:.4}, {:.4})", c[0], c[1], c[2]);
    format!("columns {} {} {}", col(c[0]), col(c[1]), col(c[2]))
}

/// The progress file: each lesson's state for the learner's code, as the last check left it.
pub mod progress {
    use std::collections::BTreeMap;
    use std::path::PathBuf;

    use super::State;

    /// One lesson's entry.
    #[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
    pub struct Entry {
        /// Where it stands.
        pub state: State,
        /// Checks passed.
        pub passed: usize,
        /// Checks in all.
        pub total: usize,
    }

    /// `$TUTOR_STATE`, or `.tutor/progress.json` in the repository.
    pub fn path() -> PathBuf {
        std::env::var_os("TUTOR_STATE")
            .map(PathBuf::from)
            .unwrap_or_else(|| super::repository().join(".tutor").join("progress.json"))
    }

    /// Every lesson's entry; an unreadable or missing file reads as empty (every lesson not
    /// started), since the next check rewrites it.
    pub fn load() -> BTreeMap<String, Entry> {
        std::fs::read(path()).ok().and_then(|b| serde_json::from_slice(&b).ok()).unwrap_or_default()
    }

    /// Records `lesson`'s entry.
    pub fn record(lesson: &str, entry: Entry) -> std::io::Result<()> {
        let mut all = load();
        all.insert(lesson.to_string(), entry);
        let p = path();
        if let Some(dir) = p.parent() {
            std::fs::create_dir_all(dir)?;
        }
        let json = serde_json::to_string_pretty(&all).expect("the progress map serializes");
        crate::report::write_atomic(&p, json.as_bytes()).map_err(|e| match e {
            crate::TutorError::Write { cause, .. } => cause,
            other => std::io::Error::other(other.to_string()),
        })
    }
}

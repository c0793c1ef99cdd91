//! The learner's commands: `tutor check --mine`, `tutor run --mine`, `tutor hint` and the
//! state column of `tutor list`, on top of [`crate::practice`]. The checks, hints and pictures
//! run inside a learner program (see [`crate::runner`]) with the learner's [`Functions`].

use std::fmt::Write as _;
use std::time::Duration;

use crate::learner::{Functions, Mine};
use crate::lesson::{Lesson, LessonRun, Number, RunContext, TextBlock};
use crate::practice::{self, progress, Caught, Report, State, Verdict};
use crate::runner::CompileFailure;
use crate::t;

/// Runs the exercise checks of `lesson` on the learner's functions, each within `limit`, and
/// records the state.
pub fn check_mine(lesson: &dyn Lesson, functions: Functions, limit: Duration) -> Report {
    let report = Report::run_within(&lesson.exercise(), Mine::lesson(functions, lesson.number()), limit);
    record(lesson, &report);
    report
}

/// Records that `lesson`'s file does not compile.
pub fn record_not_compiling(lesson: &dyn Lesson) {
    record_state(lesson, State::NotCompiling);
}

/// Records that `lesson`'s check crashed or was stopped: failing, nothing passed.
pub fn record_failing(lesson: &dyn Lesson) {
    record_state(lesson, State::Failing);
}

fn record_state(lesson: &dyn Lesson, state: State) {
    let total = (lesson.exercise().checks)().len();
    let entry = progress::Entry { state, passed: 0, total };
    if let Err(e) = progress::record(lesson.id(), entry) {
        eprintln!("{}", t!("learn-progress-not-recorded", path = progress::path().display(), why = e));
    }
}

/// What `tutor check --mine` and `tutor hint` say of a lesson whose file does not compile.
pub fn not_compiling_text(lesson: &dyn Lesson, failure: &CompileFailure) -> String {
    let file = crate::runner::learner_file(lesson.number());
    let mut s =
        format!("{}  {} — {}\n", lesson.id(), lesson.title(), t!("learn-your-functions", file = file));
    let _ = writeln!(s, "  {}  {}", t!("learn-not-compiling"), failure.summary);
    let total = (lesson.exercise().checks)().len();
    let _ = write!(s, "  {}", t!("learn-not-compiling-total", total = total, file = file));
    s
}

/// Records `report` in the progress file. A file that cannot be written is not worth failing
/// a check for; it is said once on stderr.
fn record(lesson: &dyn Lesson, report: &Report) {
    let entry =
        progress::Entry { state: report.state(), passed: report.passed(), total: report.results.len() };
    if let Err(e) = progress::record(lesson.id(), entry) {
        eprintln!("{}", t!("learn-progress-not-recorded-advice", path = progress::path().display(), why = e));
    }
}

/// The text `tutor check LESSON --mine` prints for one lesson.
pub fn check_text(lesson: &dyn Lesson, report: &Report) -> String {
    let file = crate::runner::learner_file(lesson.number());
    let mut s =
        format!("{}  {} — {}\n", lesson.id(), lesson.title(), t!("learn-your-functions", file = file));
    s.push_str(&report.text());
    let _ = write!(s, "  {}", t!("learn-passed", passed = report.passed(), total = report.results.len()));
    let next = match report.state() {
        State::Passing => t!("learn-all-pass"),
        State::NotStarted => t!("learn-not-written", file = file, id = lesson.id()),
        State::Failing | State::NotCompiling => t!("learn-first-failure", id = lesson.id()),
    };
    let _ = write!(s, " {next}");
    s
}

/// What `tutor hint LESSON` prints: how to start, what the first failure means, or that all
/// is well.
pub fn hint_text(lesson: &dyn Lesson, functions: Functions, limit: Duration) -> String {
    let ex = lesson.exercise();
    let report = check_mine(lesson, functions, limit);
    let mut s =
        format!("{}  {} — {}\n\n", lesson.id(), lesson.title(), crate::runner::learner_file(lesson.number()));
    let tasks = |s: &mut String| {
        let _ = writeln!(s, "{}", t!("hint-tasks"));
        for t in ex.tasks {
            let _ = writeln!(s, "  {}: {}", t.function, crate::i18n::localized(t.what));
        }
    };
    match report.first_failure() {
        None => {
            let _ = writeln!(s, "{}", t!("hint-all-pass", total = report.results.len(), id = lesson.id()));
        }
        Some((_, Verdict::Stopped(caught @ Caught::NotWritten { .. }))) => {
            let _ = writeln!(s, "{}\n", caught.message());
            tasks(&mut s);
            let _ = writeln!(
                s,
                "\n{}",
                t!("hint-start", text = crate::report::wrap(&crate::i18n::localized(ex.start), 92))
            );
        }
        Some((check, Verdict::Stopped(caught @ Caught::TimedOut { .. }))) => {
            let _ = writeln!(s, "{}", t!("hint-stopped", check = check.name, why = caught.message()));
            let _ = writeln!(s, "{}", t!("hint-stuck", about = check.about_text()));
        }
        Some((check, Verdict::Stopped(caught))) => {
            let _ = writeln!(s, "{}", t!("hint-stopped", check = check.name, why = caught.message()));
            let _ = writeln!(s, "{}", t!("hint-panic", about = check.about_text()));
        }
        Some((check, Verdict::Ran(o))) => {
            let _ = writeln!(s, "{}", t!("hint-fails", check = check.name, about = check.about_text()));
            let label = |key: &str| crate::i18n::pad(&t!(key), 10);
            let _ = writeln!(s, "  {}{}", label("check-input"), o.input);
            let _ = writeln!(s, "  {}{}", label("check-expected"), o.expected);
            let _ = writeln!(s, "  {}{}", label("check-actual"), o.actual);
            let _ = writeln!(s, "\n{}", t!("hint-hint", text = crate::report::wrap(&o.hint, 92)));
        }
    }
    let _ = write!(s, "\n{}", t!("hint-total", passed = report.passed(), total = report.results.len()));
    s
}

/// What to look at in the learner's run (`mine-look-1`… in the catalogue).
pub fn mine_look_for() -> Vec<String> {
    (1..=3).map(|k| crate::t!(&format!("mine-look-{k}"))).collect()
}

/// `tutor run LESSON --mine`: the picture with the learner's functions beside the reference's
/// and their difference, and the checks.
pub fn run_mine(
    lesson: &dyn Lesson,
    functions: Functions,
    ctx: &RunContext,
    limit: Duration,
) -> anyhow::Result<LessonRun> {
    let report = check_mine(lesson, functions, limit);
    let theirs = match report.results.iter().find(|(_, v)| v.timed_out()) {
        // Drawing would wait as long again.
        Some((c, _)) => Err(Caught::NotRun { because: t!("practice-did-not-return", check = c.name) }),
        None => practice::picture_within(lesson, Mine::lesson(functions, lesson.number()), ctx, limit)?,
    };
    let (figure, stopped) = practice::comparison_figure(lesson, theirs, functions.label, ctx)?;
    let mut numbers = vec![
        Number::new(t!("practice-number-file"), crate::runner::learner_file(lesson.number())),
        Number::new(t!("practice-number-passed"), format!("{}/{}", report.passed(), report.results.len())),
        Number::new(t!("practice-number-state"), report.state().word()),
    ];
    if let Err(caught) = &stopped {
        numbers.push(Number::new(t!("practice-number-picture"), caught.message()));
    }
    numbers.extend(figure.numbers.iter().cloned());
    Ok(LessonRun {
        figures: vec![figure],
        numbers,
        blocks: vec![TextBlock { title: t!("practice-block-checks"), body: report.text() }],
        look_for: mine_look_for(),
    })
}

/// Writes the picture with the learner's functions beside the reference's and their difference
/// into `dir` (what `tutor check --mine` leaves for a lesson that has been started); returns
/// the file written.
pub fn write_comparison(
    lesson: &dyn Lesson,
    functions: Functions,
    dir: &std::path::Path,
    limit: Duration,
) -> anyhow::Result<std::path::PathBuf> {
    let ctx = RunContext::default();
    let theirs = practice::picture_within(lesson, Mine::lesson(functions, lesson.number()), &ctx, limit)?;
    let (figure, _) = practice::comparison_figure(lesson, theirs, functions.label, &ctx)?;
    let path = dir.join(&figure.file);
    let bytes = match &figure.picture {
        crate::lesson::Picture::Png(img) => crate::report::png_bytes(img),
        crate::lesson::Picture::Gif(bytes) => bytes.clone(),
    };
    // All or nothing: a failure creates no folder and leaves an older picture as it was.
    let mut set = crate::output_set::OutputSet::new();
    set.add(&path, bytes);
    set.commit()?;
    Ok(path)
}

/// The state column of `tutor list`, from the progress file.
pub fn state_word(lesson: &dyn Lesson) -> String {
    match progress::load().get(lesson.id()) {
        Some(e) if e.state == State::Failing => {
            crate::t!("state-failing-count", passed = e.passed, total = e.total)
        }
        Some(e) => e.state.word(),
        None => State::NotStarted.word(),
    }
}

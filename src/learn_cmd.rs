//! The learner's commands: `tutor check --mine`, `tutor run --mine`, `tutor hint` and the
//! state column of `tutor list`, on top of [`crate::practice`].

use std::fmt::Write as _;

use crate::lesson::{Lesson, LessonRun, Number, RunContext, TextBlock};
use crate::practice::{self, progress, Caught, Implementation, Report, State, Verdict};

/// Runs the exercise checks of `lesson` on the learner's functions and records the state.
pub fn check_mine(lesson: &dyn Lesson) -> Report {
    let report = Report::run(&lesson.exercise(), &Implementation::mine());
    record(lesson, &report);
    report
}

/// Records `report` in the progress file. A file that cannot be written is not worth failing
/// a check for; it is said once on stderr.
fn record(lesson: &dyn Lesson, report: &Report) {
    let entry =
        progress::Entry { state: report.state(), passed: report.passed(), total: report.results.len() };
    if let Err(e) = progress::record(lesson.id(), entry) {
        eprintln!(
            "note: could not record progress in {} ({e}); set TUTOR_STATE to a file that can be written, or `tutor list` will not show this check",
            progress::path().display()
        );
    }
}

/// The text `tutor check LESSON --mine` prints for one lesson.
pub fn check_text(lesson: &dyn Lesson, report: &Report) -> String {
    let ex = lesson.exercise();
    let mut s = format!("{}  {} — your functions in {}\n", lesson.id(), lesson.title(), ex.file);
    s.push_str(&report.text());
    let _ = write!(s, "  {}/{} passed", report.passed(), report.results.len());
    match report.state() {
        State::Passing => s.push_str(" — every check passes. Well done."),
        State::NotStarted => {
            let _ = write!(
                s,
                " — not written yet: open {} (`tutor hint {}` says how to start)",
                ex.file,
                lesson.id()
            );
        }
        State::Failing => {
            let _ = write!(s, " — `tutor hint {}` explains the first failure", lesson.id());
        }
    }
    s
}

/// What `tutor hint LESSON` prints: how to start, what the first failure means, or that all
/// is well.
pub fn hint_text(lesson: &dyn Lesson) -> String {
    let ex = lesson.exercise();
    let report = check_mine(lesson);
    let mut s = format!("{}  {} — {}\n\n", lesson.id(), lesson.title(), ex.file);
    let tasks = |s: &mut String| {
        s.push_str("The functions to write:\n");
        for t in ex.tasks {
            let _ = writeln!(s, "  {}: {}", t.function, t.what);
        }
    };
    match report.first_failure() {
        None => {
            let _ = writeln!(
                s,
                "All {} checks pass with your functions. `tutor run {} --mine` draws the lesson's picture with them \
                 beside the reference's.",
                report.results.len(),
                lesson.id()
            );
        }
        Some((_, Verdict::Stopped(caught @ Caught::NotWritten { .. }))) => {
            let _ = writeln!(s, "{}\n", caught.message());
            tasks(&mut s);
            let _ = writeln!(s, "\nHow to start: {}", crate::report::wrap(ex.start, 92));
        }
        Some((check, Verdict::Stopped(caught))) => {
            let _ = writeln!(s, "{} stopped: {}", check.name, caught.message());
            let _ = writeln!(
                s,
                "A panic is a bug in your function: an index out of range, an unwrap of None, a division of \
                 integers by zero. The line above says where. What the check does: {}",
                check.about
            );
        }
        Some((check, Verdict::Ran(o))) => {
            let _ = writeln!(s, "{} fails: {}", check.name, check.about);
            let _ = writeln!(s, "  input:    {}", o.input);
            let _ = writeln!(s, "  expected: {}", o.expected);
            let _ = writeln!(s, "  actual:   {}", o.actual);
            let _ = writeln!(s, "\nHint: {}", crate::report::wrap(&o.hint, 92));
        }
    }
    let _ = write!(s, "\n{}/{} checks pass.", report.passed(), report.results.len());
    s
}

/// What to look at in the learner's run.
pub const MINE_LOOK_FOR: [&str; 3] = [
    "The picture: yours on the left, the reference in the middle, their difference on the right — black where they agree to the last bit, pale yellow where a channel is 32/255 or more off.",
    "Where the difference lights up says which inputs your function gets wrong: everywhere (a formula), at the edges (a rule for ties or clamping), in one half (a sign, a flip).",
    "The checks below give the input, the expected and your value for each failure, and a hint that names the likely mistake; `tutor hint` repeats the first one.",
];

/// `tutor run LESSON --mine`: the picture with the learner's functions beside the reference's
/// and their difference, and the checks.
pub fn run_mine(lesson: &dyn Lesson, ctx: &RunContext) -> anyhow::Result<LessonRun> {
    let ex = lesson.exercise();
    let report = check_mine(lesson);
    let (figure, stopped) = practice::comparison_figure(lesson, &Implementation::mine(), ctx)?;
    let mut numbers = vec![
        Number::new("your file", ex.file),
        Number::new("checks passed", format!("{}/{}", report.passed(), report.results.len())),
        Number::new("state", report.state().word()),
    ];
    if let Err(caught) = &stopped {
        numbers.push(Number::new("picture", caught.message()));
    }
    numbers.extend(figure.numbers.iter().cloned());
    Ok(LessonRun {
        figures: vec![figure],
        numbers,
        blocks: vec![TextBlock { title: "Checks of your functions".into(), body: report.text() }],
        look_for: MINE_LOOK_FOR.map(String::from).to_vec(),
    })
}

/// Writes the picture with the learner's functions beside the reference's and their difference
/// into `dir` (what `tutor check --mine` leaves for a lesson that has been started); returns
/// the file written.
pub fn write_comparison(lesson: &dyn Lesson, dir: &std::path::Path) -> anyhow::Result<std::path::PathBuf> {
    let (figure, _) = practice::comparison_figure(lesson, &Implementation::mine(), &RunContext::default())?;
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
        Some(e) if e.state == State::Failing => format!("failing {}/{}", e.passed, e.total),
        Some(e) => e.state.word().to_string(),
        None => State::NotStarted.word().to_string(),
    }
}

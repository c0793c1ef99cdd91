//! The `--mine` commands in the tutor: build the learner's program for the lesson (or the whole
//! pipeline) and hand it the command, within a time limit. A lesson whose file does not compile
//! is reported with the compiler's first error and recorded, and the other lessons go on.

use std::ffi::OsString;
use std::path::PathBuf;
use std::time::Duration;

use crate::learn_cmd;
use crate::lesson::{Lesson, RunContext};
use crate::practice::format_seconds;
use crate::runner::{self, Ended, NOT_COMPILING_VAR};

/// A lesson command to pass on.
pub enum LessonCommand {
    /// `tutor check LESSON --mine`.
    Check,
    /// `tutor hint LESSON`.
    Hint,
    /// `tutor run LESSON --mine` with its flags; `many` when the lesson was `all`.
    Run {
        /// `--out`.
        out: Option<PathBuf>,
        /// Whether several lessons run (each gets a folder inside `out`).
        many: bool,
        /// The other flags.
        ctx: RunContext,
    },
}

impl LessonCommand {
    /// The learner program's arguments for `lesson`.
    fn args(&self, lesson: &dyn Lesson, limit: Duration) -> Vec<OsString> {
        let id = lesson.id();
        let mut args: Vec<OsString> = match self {
            LessonCommand::Check => vec!["check".into(), id.into(), "--mine".into()],
            LessonCommand::Hint => vec!["hint".into(), id.into()],
            LessonCommand::Run { out, many, ctx } => {
                let mut a: Vec<OsString> = vec!["run".into(), id.into(), "--mine".into()];
                let dir = match out {
                    Some(d) if *many => d.join(format!("{id}-mine")),
                    Some(d) => d.clone(),
                    None => PathBuf::from("out").join(format!("{id}-mine")),
                };
                a.extend(["--out".into(), dir.into_os_string()]);
                // With `all`, a lesson gets only the inputs it reads (the tutor has said so).
                let ctx = if *many { ctx.for_lesson(lesson) } else { ctx.clone() };
                let paths = [
                    ("--model", &ctx.model),
                    ("--texture", &ctx.texture),
                    ("--height-map", &ctx.height_map),
                    ("--scene", &ctx.scene),
                ];
                for (flag, path) in paths {
                    if let Some(p) = path {
                        a.extend([flag.into(), p.clone().into_os_string()]);
                    }
                }
                if let Some((w, h)) = ctx.size {
                    a.extend(["--size".into(), format!("{w}x{h}").into()]);
                }
                a
            }
        };
        args.extend(["--time-limit".into(), limit.as_secs_f64().to_string().into()]);
        args
    }

    /// Whether a lesson that does not compile is recorded as such (a check is; a run and a
    /// hint only read).
    fn records(&self) -> bool {
        matches!(self, LessonCommand::Check)
    }
}

/// Says on stderr what is being built, so a first build's wait is explained.
fn building(what: &str) {
    eprintln!("{}", crate::t!("building-your-code", what = what));
}

/// Runs `command` for each of `lessons` in that lesson's learner program; returns whether every
/// one passed.
pub fn lessons(
    lessons: &[&'static dyn Lesson],
    command: &LessonCommand,
    limit: Duration,
) -> anyhow::Result<bool> {
    for l in lessons.iter().filter(|l| !l.has_own_exercise()) {
        println!(
            "{}  {}: no exercise of its own yet; it runs lesson 2's inside test at every sample, so `tutor check lesson2 --mine` checks yours\n",
            l.id(),
            l.title()
        );
    }
    let lessons: Vec<&'static dyn Lesson> =
        lessons.iter().copied().filter(|l| l.has_own_exercise()).collect();
    if lessons.is_empty() {
        return Ok(true);
    }
    let lessons = &lessons[..];
    let numbers: Vec<u32> = lessons.iter().map(|l| l.number()).collect();
    let files: Vec<String> = numbers.iter().map(|&n| runner::learner_file(n)).collect();
    building(&files.join(", "));
    let build = runner::build_lessons(&numbers)?;
    let mut all_pass = true;
    for &l in lessons {
        let n = l.number();
        let Some(program) = build.programs.get(&format!("learner-lesson{n}")) else {
            all_pass = false;
            let failure = build.failed.get(&n).cloned().unwrap_or_default();
            if command.records() {
                learn_cmd::record_not_compiling(l);
            }
            for error in &failure.errors {
                eprintln!("{error}\n");
            }
            println!("{}\n", learn_cmd::not_compiling_text(l, &failure));
            continue;
        };
        if let LessonCommand::Run { ctx, many: true, .. } = command {
            for input in ctx.unread_by(l) {
                println!("{}", crate::lesson::unread_note(l, input));
            }
        }
        // The learner program speaks the tutor's language, however it was chosen.
        let lang = [(crate::i18n::LANG_VAR, crate::i18n::current().code().to_string())];
        let ended = runner::run(program, &command.args(l, limit), limit, &lang)?;
        if !matches!(ended, Ended::Exited(_)) {
            let file = runner::learner_file(n);
            println!("{}  {} — your functions in {file}", l.id(), l.title());
            if command.records() {
                learn_cmd::record_failing(l);
            }
        }
        all_pass &= ended_well(ended, &crate::t!("delegate-lesson-check", lesson = l.id()), limit);
    }
    Ok(all_pass)
}

/// Runs the tutor's own command line (a render, a trace) in the program with every lesson of
/// the learner's that compiles.
pub fn whole(limit: Duration) -> anyhow::Result<bool> {
    building(&crate::t!(
        "building-every-lesson",
        folder = runner::learner_file(0).trim_end_matches("lesson0.rs")
    ));
    let (program, failed) = runner::build_whole()?;
    for (n, failure) in &failed {
        eprintln!(
            "note: {} does not compile ({}); its stages are the reference's",
            runner::learner_file(*n),
            failure.summary
        );
    }
    let list: Vec<String> = failed.keys().map(|n| n.to_string()).collect();
    let args: Vec<OsString> = std::env::args_os().skip(1).collect();
    let env = [
        (NOT_COMPILING_VAR, list.join(",")),
        (crate::i18n::LANG_VAR, crate::i18n::current().code().to_string()),
    ];
    let ended = runner::run(&program, &args, limit, &env)?;
    Ok(ended_well(ended, &crate::t!("delegate-render"), limit))
}

/// Whether the learner program ended with success; says why when it crashed or was stopped.
fn ended_well(ended: Ended, what: &str, limit: Duration) -> bool {
    match ended {
        Ended::Exited(0) => true,
        Ended::Exited(_) => false,
        Ended::Crashed(signal) => {
            println!("  {}", crate::t!("delegate-crashed", what = what, why = runner::crash_message(signal)));
            false
        }
        Ended::Stopped => {
            println!("  {}", crate::t!("delegate-stopped", what = what, limit = format_seconds(limit)));
            false
        }
    }
}

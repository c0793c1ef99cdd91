//! The `tutor` command line: list, run, explain and check lessons, render and rasterize. The
//! same command line runs in the tutor and in the learner's programs (`learner/`), which hand
//! it their functions: in the tutor, a command with `--mine` builds the learner's program and
//! passes the command on to it (see [`crate::delegate`]); in a learner program it runs here.

use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::time::Duration;

use anyhow::Context;
use clap::{CommandFactory, FromArgMatches, Parser, Subcommand};

use crate::learner::Functions;
use crate::lesson::Outcome;
use crate::lesson::{self, Lesson, RunContext};
use crate::practice::{Report, State, Verdict};
use crate::render_cmd;
use crate::stages::Reference;
use crate::t;
use crate::{delegate, learn_cmd, lessons, report};

/// A tutor for the software rasterization pipeline (GAMES101 Assignment 3, tinyrenderer).
#[derive(Parser)]
#[command(name = "tutor", version, about, long_about = None)]
struct Cli {
    #[command(subcommand)]
    command: Command,
    /// With --mine: how long your code may run (each check, a render, a trace) before it is
    /// stopped, in seconds.
    #[arg(long, global = true, value_name = "SECS", default_value_t = 10.0, value_parser = parse_limit)]
    time_limit: f64,
    /// The language to speak: en or zh [default: TUTOR_LANG, else the locale's (LC_ALL,
    /// LC_MESSAGES, LANG), else en].
    #[arg(long, global = true, value_name = "LANG")]
    lang: Option<String>,
}

/// The command line as clap builds it from this file, in English (`crate::i18n::help` puts it
/// in another language).
pub fn command() -> clap::Command {
    Cli::command()
}

/// Chooses the language from the command line and the environment, then parses the command
/// line with its help and errors in that language; exits as clap does on `--help` or an error.
fn parse() -> Cli {
    let args: Vec<std::ffi::OsString> = std::env::args_os().collect();
    let lang = crate::i18n::from_args_and_env(&args).unwrap_or_else(|message| {
        eprintln!("error: {message}");
        std::process::exit(2)
    });
    crate::i18n::set_current(lang);
    let parsed = crate::i18n::help::localize(Cli::command(), lang)
        .try_get_matches_from(&args)
        .and_then(|matches| Cli::from_arg_matches(&matches));
    parsed.unwrap_or_else(|e| match crate::i18n::help::error_text(&e, lang) {
        Some(text) => {
            eprintln!("{text}");
            std::process::exit(2)
        }
        None => e.exit(),
    })
}

#[derive(Subcommand)]
enum Command {
    /// List the lessons with their titles and where your own functions stand.
    List,
    /// Run a lesson (or `all`): print it and write its images and index.html.
    Run {
        /// A lesson by id, number or name (`lesson3`, `3`, `interpolation`), or `all`.
        lesson: String,
        /// Output folder [default: out/<lesson>]; with `all`, each lesson gets DIR/<lesson> and
        /// DIR/index.html lists them [default DIR: out].
        #[arg(long, value_name = "DIR")]
        out: Option<PathBuf>,
        /// Your own model (OBJ) instead of the lesson's.
        #[arg(long, value_name = "OBJ")]
        model: Option<PathBuf>,
        /// Your own texture (PNG, JPEG) instead of the lesson's.
        #[arg(long, value_name = "IMG")]
        texture: Option<PathBuf>,
        /// Your own height map (lessons 6 and 7) instead of the lesson's.
        #[arg(long, value_name = "IMG")]
        height_map: Option<PathBuf>,
        /// Your own clip-space triangles (lesson 2; the format: the README's section "Your own
        /// triangles: the clip-space scene format").
        #[arg(long, value_name = "FILE")]
        scene: Option<PathBuf>,
        /// Image size of the renders, e.g. 640x480 (each side 1 to 8192).
        #[arg(long, value_name = "WxH", value_parser = render_cmd::parse_size)]
        size: Option<(u32, u32)>,
        /// Draw the lesson's picture with your functions from learner/, beside the reference's
        /// [default output: out/<lesson>-mine].
        #[arg(long)]
        mine: bool,
    },
    /// Print a lesson's explanation: summary, formulas, steps and what to look at.
    Explain {
        /// A lesson by id, number or name.
        lesson: String,
    },
    /// Run a lesson's checkpoints (or `all`), each pass or fail with expected and actual values.
    Check {
        /// A lesson by id, number or name, or `all`.
        lesson: String,
        /// Check your own functions in learner/ instead of the tutor's.
        #[arg(long)]
        mine: bool,
    },
    /// What to do next in a lesson's exercise: how to start, or what your first failing check
    /// means.
    Hint {
        /// A lesson by id, number or name.
        lesson: String,
    },
    /// Render one whole frame of the GAMES101 Assignment 3 scene with one shader.
    Render(render_cmd::RenderArgs),
    /// One pixel's story: every stage of the frame `render` draws with the same flags, at
    /// pixel X (column) Y (row, 0 at the top), with its formula tag and numbers.
    Trace(crate::trace_cmd::TraceArgs),
    /// Rasterize your own clip-space triangles (JSON; the format: the README's section "Your own
    /// triangles: the clip-space scene format") into .npy buffers and annotated images.
    Raster {
        /// The scene file.
        scene: PathBuf,
        /// Output folder.
        #[arg(long, value_name = "DIR")]
        out: PathBuf,
        /// Threads to draw with [default: $TUTOR_THREADS, else every core]; the files are the
        /// same for every number.
        #[arg(long, value_name = "N", value_parser = clap::value_parser!(u16).range(1..))]
        threads: Option<u16>,
    },
    /// Compare two images: PSNR, the share of pixels within a tolerance, the largest difference,
    /// and a heat map of where they differ.
    Diff(crate::diff_cmd::DiffArgs),
    /// Check your own versions of a lesson's functions (in learner/) every time you save one.
    Watch(crate::watch::WatchArgs),
}

/// Prints a line to stdout; when stdout is closed (`tutor list | head`), stops quietly
/// instead of panicking on the broken pipe.
macro_rules! say {
    ($($arg:tt)*) => {{
        use std::io::Write as _;
        if writeln!(std::io::stdout(), $($arg)*).is_err() {
            std::process::exit(0);
        }
    }};
}

fn parse_limit(s: &str) -> Result<f64, String> {
    match s.trim().parse::<f64>() {
        Ok(v) if v > 0.0 && v <= 3600.0 => Ok(v),
        _ => Err(t!("error-time-limit", value = s)),
    }
}

fn lesson(key: &str) -> anyhow::Result<&'static dyn Lesson> {
    lessons::find(key).ok_or_else(|| anyhow::anyhow!(lessons::unknown_lesson_message(key)))
}

fn selection(key: &str) -> anyhow::Result<Vec<&'static dyn Lesson>> {
    if key == "all" {
        Ok(lessons::all())
    } else {
        Ok(vec![lesson(key)?])
    }
}

/// Refuses an input that the one lesson chosen does not read, rather than ignore it.
fn refuse_unread(chosen: &[&'static dyn Lesson], ctx: &RunContext) -> anyhow::Result<()> {
    if let [l] = chosen {
        if let Some(&input) = ctx.unread_by(*l).first() {
            anyhow::bail!(lesson::unread_message(*l, input));
        }
    }
    Ok(())
}

/// The folder `tutor run all` writes the lessons' folders and the contents into.
fn course_dir(out: &Option<PathBuf>) -> PathBuf {
    out.clone().unwrap_or_else(|| PathBuf::from("out"))
}

/// Whether `dir`'s parent holds the course's contents, so the page links back to it.
fn in_course(dir: &Path) -> bool {
    let contents = dir.parent().map(|p| p.join("index.html"));
    let page = contents.and_then(|c| std::fs::read_to_string(c).ok()).unwrap_or_default();
    report::page::meta(&page, report::page::PAGE_META).as_deref() == Some(report::CONTENTS_ID)
}

/// Writes the course's contents for `tutor run all` and says where it is.
fn contents(dir: &Path) -> anyhow::Result<()> {
    let page = report::write_contents(dir)?;
    say!("{}", t!("run-contents", page = page.display()));
    Ok(())
}

fn run(
    key: &str,
    out: Option<PathBuf>,
    ctx: RunContext,
    mine: Option<(Functions, Duration)>,
) -> anyhow::Result<()> {
    let chosen = selection(key)?;
    refuse_unread(&chosen, &ctx)?;
    let many = chosen.len() > 1;
    let pages: Vec<(PathBuf, String)> = chosen
        .iter()
        .map(|l| {
            let name = if mine.is_some() { format!("{}-mine", l.id()) } else { l.id().to_string() };
            let dir = match &out {
                Some(d) if many => d.join(&name),
                Some(d) => d.clone(),
                None => PathBuf::from("out").join(&name),
            };
            (dir, name)
        })
        .collect();
    // Every page's folder is claimed before anything is written: one lesson's page never
    // overwrites another's, nor the contents.
    for (dir, id) in &pages {
        report::claim(&dir.join("index.html"), id)?;
    }
    if many {
        report::claim(&course_dir(&out).join("index.html"), report::CONTENTS_ID)?;
    }
    run_each(&chosen, pages, &ctx, mine, many)?;
    if many {
        contents(&course_dir(&out))?;
    }
    Ok(())
}

/// Runs every lesson before anything is written, then writes all their files at once (all or
/// nothing): a lesson that fails leaves the output folders as they were.
fn run_each(
    chosen: &[&'static dyn Lesson],
    pages: Vec<(PathBuf, String)>,
    ctx: &RunContext,
    mine: Option<(Functions, Duration)>,
    many: bool,
) -> anyhow::Result<()> {
    let mut outputs = crate::output_set::OutputSet::new();
    let mut finished = Vec::new();
    for (&l, (dir, id)) in chosen.iter().zip(pages) {
        if mine.is_some() {
            say!("{}", report::explanation_text_with(l, &learn_cmd::mine_look_for()));
        } else {
            say!("{}", report::explanation_text(l));
        }
        for input in ctx.unread_by(l) {
            say!("{}\n", lesson::unread_note(l, input));
        }
        let ctx = ctx.for_lesson(l);
        let started = std::time::Instant::now();
        let result = match mine {
            Some((functions, limit)) => learn_cmd::run_mine(l, functions, &ctx, limit),
            None => l.run(&ctx),
        }
        .with_context(|| t!("error-lesson-could-not-run", lesson = l.id()))?;
        let info = report::PageInfo { id, in_course: many || in_course(&dir) };
        let files = report::lesson_files(&dir, l, &result, &info);
        let written: Vec<PathBuf> = files.iter().map(|(p, _)| p.clone()).collect();
        files.into_iter().for_each(|(path, bytes)| outputs.add(path, bytes));
        finished.push((l, result, written, dir, started.elapsed()));
    }
    outputs.commit()?;
    for (l, result, written, dir, elapsed) in finished {
        say!("{}", report::run_text(&result, &written));
        let seconds = format!("{:.2}", elapsed.as_secs_f64());
        say!(
            "{}\n",
            t!("run-done", lesson = l.id(), seconds = seconds, page = dir.join("index.html").display())
        );
    }
    Ok(())
}

fn check(key: &str, mine: Option<(Functions, Duration)>) -> anyhow::Result<bool> {
    if let Some((functions, limit)) = mine {
        let mut all_pass = true;
        for l in selection(key)? {
            let report = learn_cmd::check_mine(l, functions, limit);
            all_pass &= report.state() == State::Passing;
            say!("{}", learn_cmd::check_text(l, &report));
            let stuck = report.results.iter().any(|(_, v)| v.timed_out());
            if stuck {
                say!("  {}", t!("check-picture-stuck"));
            } else if report.state() != State::NotStarted {
                let dir = PathBuf::from("out").join(format!("{}-mine", l.id()));
                match learn_cmd::write_comparison(l, functions, &dir, limit) {
                    Ok(path) => say!("  {}", t!("check-picture", path = path.display())),
                    Err(e) => say!("  {}", t!("check-picture-not-written", why = one_line(&e))),
                }
            }
            say!("");
        }
        return Ok(all_pass);
    }
    let (mut passed, mut failed) = (0, 0);
    for l in selection(key)? {
        say!("{}  {}", l.id(), l.title());
        let reference = Report::run(&l.exercise(), &Reference);
        let exercise = reference.results.iter().map(|(c, v)| {
            let o = match v {
                Verdict::Ran(o) => o.clone(),
                Verdict::Stopped(caught) => Outcome::check(false, "", "", caught.message(), ""),
            };
            (c.name, c.about_text(), o)
        });
        for (name, about, o) in
            l.checkpoints().into_iter().map(|c| (c.name, c.about_text(), (c.check)())).chain(exercise)
        {
            if o.passed {
                passed += 1;
                say!("  {}  {}  ({}: {})", t!("check-pass"), name, o.actual, about);
            } else {
                failed += 1;
                say!("  {}  {}  — {}", t!("check-fail"), name, about);
                let label = |key: &str| crate::i18n::pad(&t!(key), 10);
                say!("        {}{}", label("check-input"), o.input);
                say!("        {}{}", label("check-expected"), o.expected);
                say!("        {}{}", label("check-actual"), o.actual);
                say!("        {}{}", label("check-hint"), o.hint);
            }
        }
    }
    say!("{}", t!("check-total", passed = passed, failed = failed));
    Ok(failed == 0)
}

/// The error and its causes on one line, leaving out a cause its message already quotes.
fn one_line(e: &anyhow::Error) -> String {
    let mut line = String::new();
    for cause in e.chain() {
        let text = cause.to_string();
        if !line.contains(&text) {
            if !line.is_empty() {
                line.push_str(": ");
            }
            line.push_str(&text);
        }
    }
    line
}

/// Runs the command line: in the tutor with `yours` = `None`, in a learner program with the
/// learner's functions.
pub fn main(yours: Option<Functions>) -> ExitCode {
    let cli = parse();
    let limit = Duration::from_secs_f64(cli.time_limit);
    let mine = |asked: bool| yours.filter(|_| asked).map(|f| (f, limit));
    let result = match cli.command {
        Command::List => {
            let titles: Vec<String> = lessons::all().iter().map(|l| l.title().to_string()).collect();
            let width = titles.iter().map(|t| crate::i18n::columns_of(t)).max().unwrap_or(0);
            let pad = crate::i18n::pad;
            let head = [t!("list-lesson"), t!("list-name"), t!("list-title"), t!("list-yours")];
            say!("{}  {} {}  {}", pad(&head[0], 7), pad(&head[1], 14), pad(&head[2], width), head[3]);
            for (l, title) in lessons::all().into_iter().zip(&titles) {
                say!("{}  {} {}  {}", l.id(), pad(l.name(), 14), pad(title, width), learn_cmd::state_word(l));
            }
            say!("\n{}", t!("list-footer"));
            Ok(true)
        }
        Command::Check { lesson: key, mine: true } if yours.is_none() => {
            selection(&key).and_then(|ls| delegate::lessons(&ls, &delegate::LessonCommand::Check, limit))
        }
        Command::Hint { lesson: key } if yours.is_none() => {
            lesson(&key).and_then(|l| delegate::lessons(&[l], &delegate::LessonCommand::Hint, limit))
        }
        Command::Render(args) if args.mine && yours.is_none() => delegate::whole(limit),
        Command::Trace(args) if args.mine && yours.is_none() => delegate::whole(limit),
        Command::Run { lesson, out, model, texture, height_map, scene, size, mine: asked } => {
            let ctx = RunContext { model, texture, height_map, scene, size, ..RunContext::default() };
            if asked && yours.is_none() {
                let many = lesson == "all";
                selection(&lesson).and_then(|ls| {
                    refuse_unread(&ls, &ctx)?;
                    let course = course_dir(&out);
                    if many {
                        report::write_contents(&course)?;
                    }
                    let passed =
                        delegate::lessons(&ls, &delegate::LessonCommand::Run { out, many, ctx }, limit);
                    if many {
                        contents(&course)?;
                    }
                    passed
                })
            } else {
                run(&lesson, out, ctx, mine(asked)).map(|_| true)
            }
        }
        Command::Hint { lesson: key } => lesson(&key).map(|l| {
            let functions = yours.expect("a learner program runs hints");
            say!("{}", learn_cmd::hint_text(l, functions, limit));
            true
        }),
        Command::Explain { lesson: key } => lesson(&key).map(|l| {
            say!("{}", report::explanation_text(l));
            true
        }),
        Command::Check { lesson, mine: asked } => check(&lesson, mine(asked)),
        Command::Render(args) => {
            render_cmd::run(&args, mine(args.mine).map(|(f, _)| f), limit).map(|summary| {
                for line in &summary.lines {
                    say!("{line}");
                }
                say!("{}", t!("render-wrote", path = summary.out.display()));
                true
            })
        }
        Command::Trace(args) => {
            crate::trace_cmd::run(&args, mine(args.mine).map(|(f, _)| f), limit).map(|output| {
                say!("{}", output.text);
                true
            })
        }
        Command::Raster { scene, out, threads } => {
            crate::raster_cmd::run_threads(&scene, &out, crate::render_cmd::threads(threads)).map(|written| {
                for p in written {
                    say!("{}", t!("raster-wrote", path = p.display()));
                }
                true
            })
        }
        Command::Diff(args) => crate::diff_cmd::run(&args).map(|report| {
            report.lines.iter().for_each(|line| say!("{line}"));
            true
        }),
        Command::Watch(args) => crate::watch::run(&args, limit),
    };
    match result {
        Ok(true) => ExitCode::SUCCESS,
        Ok(false) => ExitCode::FAILURE,
        Err(e) => {
            eprintln!("{}{}", crate::i18n::lead(t!("error-prefix")), one_line(&e));
            ExitCode::FAILURE
        }
    }
}

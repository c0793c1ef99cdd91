//! `tutor watch LESSON`: checks your own versions of a lesson's functions every time you save
//! one, like rustlings' watch mode.
//!
//! The check runs as a child process (this tutor's `check LESSON --mine`, which builds only
//! your code), so a compile error in your code is shown like any other output, a hang ends at
//! the time limit, and the watch goes on. Saves are debounced: an editor's burst of writes
//! makes one check.

use std::path::Path;
use std::process::Command;
use std::sync::mpsc::{channel, Receiver};
use std::time::Duration;

use anyhow::{anyhow, bail};
use notify::event::ModifyKind;
use notify::{Event, EventKind, RecommendedWatcher, RecursiveMode, Watcher};

use crate::lessons;

/// How long the folder must be quiet after a change before the check runs.
pub const DEBOUNCE: Duration = Duration::from_millis(300);

/// Overrides the check's command line: words split on whitespace, no shell; `{lesson}` in a
/// word becomes the lesson's id.
pub const COMMAND_VAR: &str = "TUTOR_WATCH_COMMAND";

pub use crate::runner::{learner_dir, LEARNER_DIR_VAR};

/// The arguments of `tutor watch`.
#[derive(Clone, Debug, clap::Args)]
#[command(
    after_help = "The check is this tutor's `check LESSON --mine`, which builds your code in learner/ and runs the \
lesson's checks on it; it runs at the start and after every save of a .rs file under learner/ (editors' temporary \
files are ignored). \
TUTOR_LEARNER_DIR watches another folder; TUTOR_WATCH_COMMAND runs another command \
(split on whitespace, no shell; {lesson} becomes the lesson's id)."
)]
pub struct WatchArgs {
    /// A lesson by id, number or name (`lesson3`, `3`, `interpolation`).
    pub lesson: String,
    /// Run the check once and exit: status 0 if it passed, 1 if not.
    #[arg(long, conflicts_with = "max_runs")]
    pub once: bool,
    /// Stop after N checks, the first one included, with the last one's status.
    #[arg(long, value_name = "N", value_parser = clap::value_parser!(u32).range(1..))]
    pub max_runs: Option<u32>,
}

/// The folder with the tutor's sources, where the check runs.
fn tutor_dir() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

/// The check's command line: `override_` (see [`COMMAND_VAR`]) if given, else this tutor's
/// `check LESSON --mine`.
///
/// ```
/// let argv = tutor::watch::check_command("lesson3", Some("echo checked {lesson}")).unwrap();
/// assert_eq!(argv, ["echo", "checked", "lesson3"]);
/// let argv = tutor::watch::check_command("lesson3", None).unwrap();
/// assert!(argv.ends_with(&["check".to_string(), "lesson3".into(), "--mine".into()]));
/// ```
pub fn check_command(lesson_id: &str, override_: Option<&str>) -> anyhow::Result<Vec<String>> {
    if let Some(line) = override_ {
        let argv: Vec<String> = line.split_whitespace().map(|w| w.replace("{lesson}", lesson_id)).collect();
        if argv.is_empty() {
            bail!(crate::t!("watch-command-empty", var = COMMAND_VAR));
        }
        return Ok(argv);
    }
    let tutor = std::env::current_exe().map_err(|e| anyhow!(crate::t!("watch-no-exe", cause = e)))?;
    Ok(vec![tutor.display().to_string(), "check".into(), lesson_id.into(), "--mine".into()])
}

/// Whether a change to `path` should run the check: a `.rs` file, not an editor's backup, swap
/// or lock file (`lesson1.rs~`, `.lesson1.rs.swp`, vim's `4913`, emacs' `.#lesson1.rs`).
pub fn is_trigger(path: &Path) -> bool {
    let Some(name) = path.file_name().and_then(|n| n.to_str()) else { return false };
    name.ends_with(".rs") && !name.starts_with('.') && !name.starts_with('#')
}

/// Prints a line, ignoring a closed stdout.
fn say(line: &str) {
    use std::io::Write as _;
    let mut out = std::io::stdout();
    let _ = writeln!(out, "{line}");
    let _ = out.flush();
}

/// Runs the check with its output going straight to the terminal; returns whether it passed.
fn run_check(argv: &[String], lesson_id: &str) -> anyhow::Result<bool> {
    let status = Command::new(&argv[0]).args(&argv[1..]).current_dir(tutor_dir()).status().map_err(|e| {
        let fix = if std::env::var_os(COMMAND_VAR).is_some() {
            crate::t!("watch-fix-var", var = COMMAND_VAR)
        } else {
            crate::t!("watch-fix-path")
        };
        anyhow!(crate::t!("watch-cannot-start", command = argv.join(" "), cause = e, fix = fix))
    })?;
    if status.success() {
        say(&crate::t!("watch-passed", lesson = lesson_id));
    } else {
        let how = match status.code() {
            Some(code) => crate::t!("watch-exit-status", code = code),
            None => crate::t!("watch-by-signal"),
        };
        say(&crate::t!("watch-failed", lesson = lesson_id, how = how));
    }
    Ok(status.success())
}

/// Starts watching `dir` (and its subfolders), sending its events to the returned channel.
fn watch(dir: &Path) -> anyhow::Result<(RecommendedWatcher, Receiver<notify::Result<Event>>)> {
    if !dir.is_dir() {
        let key = if dir.exists() { "watch-not-a-folder" } else { "watch-no-folder" };
        bail!(crate::t!(key, dir = dir.display(), var = LEARNER_DIR_VAR));
    }
    let (tx, rx) = channel();
    let mut watcher = notify::recommended_watcher(tx)
        .map_err(|e| anyhow!(crate::t!("watch-cannot-watch", dir = dir.display(), cause = e)))?;
    watcher
        .watch(dir, RecursiveMode::Recursive)
        .map_err(|e| anyhow!(crate::t!("watch-cannot-watch-dir", dir = dir.display(), cause = e)))?;
    Ok((watcher, rx))
}

/// Whether an event is a save: a file created, written, renamed or removed. Reads and opens
/// are not — the check itself reads the learner's files, and must not trigger the next one.
fn is_save(kind: &EventKind) -> bool {
    matches!(
        kind,
        EventKind::Create(_)
            | EventKind::Remove(_)
            | EventKind::Modify(ModifyKind::Data(_) | ModifyKind::Name(_) | ModifyKind::Any)
    )
}

/// The saved files of one event that should run the check, relative to `dir`.
fn saved(event: notify::Result<Event>, dir: &Path) -> Vec<String> {
    match event {
        Ok(e) if e.need_rescan() => vec!["something (events were missed)".to_string()],
        Ok(e) if is_save(&e.kind) => e
            .paths
            .iter()
            .filter(|p| is_trigger(p))
            .map(|p| p.strip_prefix(dir).unwrap_or(p).display().to_string())
            .collect(),
        Ok(_) => Vec::new(),
        Err(e) => {
            say(&crate::t!("watch-error", cause = e));
            Vec::new()
        }
    }
}

/// Waits for a save that should run the check, then until the folder has been quiet for
/// [`DEBOUNCE`] (an editor's burst of writes makes one check); returns what changed.
fn next_change(rx: &Receiver<notify::Result<Event>>, dir: &Path) -> anyhow::Result<String> {
    let stopped = || anyhow!(crate::t!("watch-stopped", dir = dir.display()));
    let mut changed = Vec::new();
    while changed.is_empty() {
        changed = saved(rx.recv().map_err(|_| stopped())?, dir);
    }
    loop {
        match rx.recv_timeout(DEBOUNCE) {
            Ok(event) => changed.extend(saved(event, dir)),
            Err(std::sync::mpsc::RecvTimeoutError::Timeout) => break,
            Err(std::sync::mpsc::RecvTimeoutError::Disconnected) => return Err(stopped()),
        }
    }
    changed.sort();
    changed.dedup();
    Ok(changed.join(", "))
}

/// Runs the check now and after every save under the learner folder; returns whether the last
/// check passed (with `--once` or `--max-runs`; otherwise it runs until Ctrl-C).
pub fn run(args: &WatchArgs, limit: Duration) -> anyhow::Result<bool> {
    let lesson =
        lessons::find(&args.lesson).ok_or_else(|| anyhow!(lessons::unknown_lesson_message(&args.lesson)))?;
    let id = lesson.id();
    let overridden = std::env::var(COMMAND_VAR).ok();
    let mut argv = check_command(id, overridden.as_deref())?;
    if overridden.is_none() {
        argv.extend(["--time-limit".to_string(), limit.as_secs_f64().to_string()]);
    }
    let max_runs = if args.once { Some(1) } else { args.max_runs };
    let dir = learner_dir();
    let shown = if std::env::var_os(LEARNER_DIR_VAR).is_some() {
        format!("{}/", dir.display())
    } else {
        "learner/".to_string()
    };
    // Watch before the first check, so that a save during it is not missed.
    let watching = if max_runs == Some(1) { None } else { Some(watch(&dir)?) };
    say(&crate::t!("watch-start", lesson = id, title = lesson.title(), command = argv.join(" ")));
    let mut runs = 0;
    loop {
        let passed = run_check(&argv, id)?;
        runs += 1;
        let Some((_watcher, rx)) = watching.as_ref().filter(|_| max_runs.is_none_or(|m| runs < m)) else {
            return Ok(passed);
        };
        say(&crate::t!("watch-watching", dir = shown));
        let changed = next_change(rx, &dir)?;
        say(&format!("\n{}", crate::t!("watch-changed", changed = changed, lesson = id)));
    }
}

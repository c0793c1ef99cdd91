//! Building and starting the learner's code. The learner's files are their own crate,
//! `learner/` (`tutor-learner`): one program per lesson (`learner-lessonN`) and one with every
//! lesson that compiles (`learner-all`). The tutor builds the one it needs with cargo — a save
//! recompiles one small file and relinks — and starts it as a child process that runs the same
//! command line with the learner's functions. A compile error in one lesson's file stops only
//! that lesson; a hang or a crash in the learner's code ends only the child.

use std::collections::BTreeMap;
use std::ffi::OsString;
use std::io::{BufRead, BufReader};
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

use anyhow::{anyhow, bail, Context};

/// Overrides the folder with the learner's files (default: `learner/` in the tutor's folder).
pub const LEARNER_DIR_VAR: &str = "TUTOR_LEARNER_DIR";

/// Set in a learner program's environment: the lessons whose files did not compile, e.g. `5,6`.
pub const NOT_COMPILING_VAR: &str = "TUTOR_NOT_COMPILING";

/// The tutor's own folder, where `Cargo.toml` and `learner/` are.
pub fn tutor_dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// The folder with the learner's files: `$TUTOR_LEARNER_DIR`, else `learner/`.
pub fn learner_dir() -> PathBuf {
    std::env::var_os(LEARNER_DIR_VAR).map(PathBuf::from).unwrap_or_else(|| tutor_dir().join("learner"))
}

/// The learner's file of lesson `n`, as messages name it: `learner/lesson3.rs`, or its full path
/// when `TUTOR_LEARNER_DIR` points elsewhere.
pub fn learner_file(n: u32) -> String {
    if std::env::var_os(LEARNER_DIR_VAR).is_some() {
        learner_dir().join(format!("lesson{n}.rs")).display().to_string()
    } else {
        format!("learner/lesson{n}.rs")
    }
}

/// Why a lesson's file does not compile: the compiler's messages about it.
#[derive(Clone, Debug, Default)]
pub struct CompileFailure {
    /// Each error as the compiler renders it (with the file, line and a caret).
    pub errors: Vec<String>,
    /// The first error in one line: `learner/lesson3.rs:14: mismatched types`.
    pub summary: String,
}

/// What one build produced.
#[derive(Debug, Default)]
pub struct Build {
    /// The programs built, by name (`learner-lesson3`), with their paths.
    pub programs: BTreeMap<String, PathBuf>,
    /// The lessons whose programs did not compile.
    pub failed: BTreeMap<u32, CompileFailure>,
}

/// The lesson of a program name: `learner-lesson3` → 3.
fn lesson_of(program: &str) -> Option<u32> {
    program.strip_prefix("learner-lesson")?.parse().ok()
}

/// Runs `cargo build` of the learner's `programs` with `features`, showing cargo's progress on
/// stderr, and reads which were built and which failed, with the compiler's messages.
fn cargo_build(programs: &[String], features: &[u32]) -> anyhow::Result<Build> {
    let cargo = std::env::var_os("CARGO").unwrap_or_else(|| OsString::from("cargo"));
    let manifest = tutor_dir().join("Cargo.toml");
    if !manifest.is_file() || !tutor_dir().join("learner").join("Cargo.toml").is_file() {
        bail!(crate::t!("runner-no-tutor-folder", folder = tutor_dir().display()));
    }
    let mut cmd = Command::new(&cargo);
    cmd.arg("build").arg("--quiet").arg("--manifest-path").arg(&manifest).args(["-p", "tutor-learner"]);
    cmd.args(["--keep-going", "--message-format=json"]);
    if !cfg!(debug_assertions) {
        cmd.arg("--release");
    }
    for p in programs {
        cmd.args(["--bin", p]);
    }
    if !features.is_empty() {
        let list: Vec<String> = features.iter().map(|n| format!("lesson{n}")).collect();
        cmd.args(["--features", &list.join(",")]);
    }
    if let Some(dir) = std::env::var_os(LEARNER_DIR_VAR) {
        let dir = PathBuf::from(dir);
        cmd.env(LEARNER_DIR_VAR, dir.canonicalize().unwrap_or(dir));
    }
    cmd.stdout(Stdio::piped()).stderr(Stdio::piped());
    let mut child = cmd
        .spawn()
        .with_context(|| format!("cannot start {}; is cargo on your PATH?", cargo.to_string_lossy()))?;
    // cargo's own lines (a lock wait, a manifest error) go to stderr as they come.
    let stderr = child.stderr.take().expect("stderr is piped");
    let relay = std::thread::spawn(move || {
        let mut other = String::new();
        for line in BufReader::new(stderr).lines().map_while(Result::ok) {
            if line.starts_with("error: could not compile") || line.starts_with("warning: build failed") {
                continue;
            }
            eprintln!("{line}");
            other.push_str(&line);
            other.push('\n');
        }
        other
    });
    let mut build = Build::default();
    let stdout = child.stdout.take().expect("stdout is piped");
    for line in BufReader::new(stdout).lines().map_while(Result::ok) {
        let Ok(message) = serde_json::from_str::<serde_json::Value>(&line) else { continue };
        let name = message["target"]["name"].as_str().unwrap_or_default().to_string();
        match message["reason"].as_str() {
            Some("compiler-artifact") => {
                if let Some(exe) = message["executable"].as_str() {
                    build.programs.insert(name, PathBuf::from(exe));
                }
            }
            Some("compiler-message") => {
                let m = &message["message"];
                let rendered = m["rendered"].as_str().unwrap_or_default().trim_end().to_string();
                let level = m["level"].as_str().unwrap_or_default();
                if level == "warning" {
                    eprintln!("{rendered}\n");
                    continue;
                }
                if level != "error" {
                    continue;
                }
                let lesson = lesson_of(&name).unwrap_or(0);
                let failure = build.failed.entry(lesson).or_default();
                if failure.summary.is_empty() {
                    failure.summary = summary(m);
                }
                failure.errors.push(rendered);
            }
            _ => {}
        }
    }
    let status = child.wait().with_context(|| crate::t!("runner-cargo-unfinished"))?;
    let other = relay.join().unwrap_or_default();
    // A program that was asked for, neither built nor failed with a message: say what cargo said.
    for p in programs {
        if !build.programs.contains_key(p) {
            let n = lesson_of(p).unwrap_or(0);
            if !build.failed.contains_key(&n) && !status.success() {
                let why = other
                    .lines()
                    .find(|l| l.starts_with("error"))
                    .map(str::to_string)
                    .unwrap_or_else(|| crate::t!("runner-build-failed"));
                build
                    .failed
                    .insert(n, CompileFailure { errors: vec![other.trim_end().to_string()], summary: why });
            }
        }
    }
    Ok(build)
}

/// One line for an error: `learner/lesson3.rs:14: mismatched types`.
fn summary(message: &serde_json::Value) -> String {
    let text = message["message"].as_str().unwrap_or("error");
    let spans = message["spans"].as_array().cloned().unwrap_or_default();
    let span = spans.iter().find(|s| s["is_primary"].as_bool() == Some(true)).or(spans.first());
    match span {
        Some(s) => {
            let file = s["file_name"].as_str().unwrap_or("?");
            let dir = learner_dir();
            let dir = dir.canonicalize().unwrap_or(dir);
            let shown = match Path::new(file).strip_prefix(&dir) {
                Ok(_) if std::env::var_os(LEARNER_DIR_VAR).is_some() => file.to_string(),
                Ok(rest) => format!("learner/{}", rest.display()),
                Err(_) => Path::new(file)
                    .strip_prefix(tutor_dir())
                    .map(|p| p.display().to_string())
                    .unwrap_or_else(|_| file.to_string()),
            };
            format!("{shown}:{}: {text}", s["line_start"].as_u64().unwrap_or(0))
        }
        None => text.to_string(),
    }
}

/// Builds the programs of `lessons` (one cargo call; those that fail do not stop the others).
pub fn build_lessons(lessons: &[u32]) -> anyhow::Result<Build> {
    let programs: Vec<String> = lessons.iter().map(|n| format!("learner-lesson{n}")).collect();
    cargo_build(&programs, &[])
}

/// Builds every lesson's program, then `learner-all` with the lessons that compiled; returns
/// its path and the lessons that did not compile.
pub fn build_whole() -> anyhow::Result<(PathBuf, BTreeMap<u32, CompileFailure>)> {
    let lessons = build_lessons(&(1..=7).collect::<Vec<_>>())?;
    let compiling: Vec<u32> = (1..=7).filter(|n| !lessons.failed.contains_key(n)).collect();
    let all = cargo_build(&["learner-all".to_string()], &compiling)?;
    let exe = all.programs.get("learner-all").cloned().ok_or_else(|| {
        let why = all.failed.values().next().map(|f| f.summary.clone()).unwrap_or_default();
        anyhow!(crate::t!("runner-not-built", lessons = format!("{compiling:?}"), why = why))
    })?;
    Ok((exe, lessons.failed))
}

/// How a learner program ended.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Ended {
    /// It exited with this status.
    Exited(i32),
    /// It crashed (a stack overflow, an abort), killed by this signal.
    Crashed(Option<i32>),
    /// It ran past the time limit and was stopped.
    Stopped,
}

/// Starts `program` with `args` and waits for it, its output going straight to the terminal.
/// `limit` is its own time limit for each job; past a generous multiple of it, it is stopped.
pub fn run(
    program: &Path,
    args: &[OsString],
    limit: Duration,
    env: &[(&str, String)],
) -> anyhow::Result<Ended> {
    let mut cmd = Command::new(program);
    cmd.args(args);
    for (k, v) in env {
        cmd.env(k, v);
    }
    let mut child = cmd.spawn().with_context(|| format!("cannot start {}", program.display()))?;
    let deadline = Instant::now() + limit * 20 + Duration::from_secs(30);
    loop {
        if let Some(status) = child.try_wait()? {
            return Ok(match status.code() {
                Some(code) => Ended::Exited(code),
                None => Ended::Crashed(signal(&status)),
            });
        }
        if Instant::now() > deadline {
            let _ = child.kill();
            let _ = child.wait();
            return Ok(Ended::Stopped);
        }
        std::thread::sleep(Duration::from_millis(20));
    }
}

#[cfg(unix)]
fn signal(status: &std::process::ExitStatus) -> Option<i32> {
    use std::os::unix::process::ExitStatusExt;
    status.signal()
}

#[cfg(not(unix))]
fn signal(_: &std::process::ExitStatus) -> Option<i32> {
    None
}

/// What a crash most likely was, for the message.
pub fn crash_message(signal: Option<i32>) -> String {
    match signal {
        Some(6) => crate::t!("runner-signal-6"),
        Some(11) => crate::t!("runner-signal-11"),
        Some(9) => crate::t!("runner-signal-9"),
        Some(s) => crate::t!("runner-signal", signal = s),
        None => crate::t!("runner-no-status"),
    }
}

//! `tutor watch LESSON`: the check runs at the start and again after a save, a failing check is
//! shown and the watch goes on, editors' temporary files are ignored, and bad input gets a clear
//! error. The check is a harmless stand-in (`TUTOR_WATCH_COMMAND`) and the folder a scratch one
//! (`TUTOR_LEARNER_DIR`). Every wait has a generous deadline; nothing is timed.

use std::io::{BufRead, BufReader, Read};
use std::path::{Path, PathBuf};
use std::process::{Child, Command, ExitStatus, Output, Stdio};
use std::sync::mpsc::{channel, Receiver, RecvTimeoutError};
use std::thread::JoinHandle;
use std::time::{Duration, Instant};

use tutor::watch::{check_command, is_trigger};

/// How long any one wait may take before the test fails (a loaded 2-core machine is slow).
const DEADLINE: Duration = Duration::from_secs(90);

fn scratch(name: &str) -> PathBuf {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("watch").join(name);
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

fn tutor(args: &[&str], learner_dir: &Path, command: &str) -> Command {
    let mut c = Command::new(env!("CARGO_BIN_EXE_tutor"));
    c.args(args).env("TUTOR_LEARNER_DIR", learner_dir).env("TUTOR_WATCH_COMMAND", command);
    c
}

fn run(args: &[&str], learner_dir: &Path, command: &str) -> Output {
    tutor(args, learner_dir, command).output().expect("tutor runs")
}

/// A running `tutor watch`, its stdout read line by line.
struct Watch {
    child: Child,
    lines: Receiver<String>,
    seen: Vec<String>,
    stderr: Option<JoinHandle<String>>,
}

impl Watch {
    fn start(args: &[&str], learner_dir: &Path, command: &str) -> Watch {
        let mut child = tutor(args, learner_dir, command)
            .stdout(Stdio::piped())
            .stderr(Stdio::piped())
            .spawn()
            .expect("tutor starts");
        let (tx, lines) = channel();
        let out = child.stdout.take().unwrap();
        std::thread::spawn(move || {
            for line in BufReader::new(out).lines().map_while(Result::ok) {
                if tx.send(line).is_err() {
                    break;
                }
            }
        });
        let mut err = child.stderr.take().unwrap();
        let stderr = Some(std::thread::spawn(move || {
            let mut s = String::new();
            let _ = err.read_to_string(&mut s);
            s
        }));
        Watch { child, lines, seen: Vec::new(), stderr }
    }

    fn output(&self) -> String {
        self.seen.join("\n")
    }

    /// Reads lines until one contains `needle`.
    fn wait_for(&mut self, needle: &str) {
        let end = Instant::now() + DEADLINE;
        while !self.seen.iter().any(|l| l.contains(needle)) {
            match self.lines.recv_timeout(end.saturating_duration_since(Instant::now())) {
                Ok(line) => self.seen.push(line),
                Err(RecvTimeoutError::Timeout) => {
                    panic!("no line with {needle:?} in time; so far:\n{}", self.output())
                }
                Err(RecvTimeoutError::Disconnected) => {
                    panic!("tutor ended before printing {needle:?}; it printed:\n{}", self.output())
                }
            }
        }
    }

    /// Waits for tutor to end by itself; returns its status, stdout and stderr.
    fn finish(mut self) -> (ExitStatus, String, String) {
        let end = Instant::now() + DEADLINE;
        loop {
            match self.lines.recv_timeout(end.saturating_duration_since(Instant::now())) {
                Ok(line) => self.seen.push(line),
                Err(RecvTimeoutError::Disconnected) => break,
                Err(RecvTimeoutError::Timeout) => {
                    panic!("tutor did not stop in time; it printed:\n{}", self.output())
                }
            }
        }
        let status = self.child.wait().unwrap();
        let stderr = self.stderr.take().unwrap().join().unwrap();
        (status, self.output(), stderr)
    }
}

impl Drop for Watch {
    fn drop(&mut self) {
        // A failed test must not leave the watch running.
        let _ = self.child.kill();
        let _ = self.child.wait();
    }
}

#[test]
fn the_check_runs_at_the_start_and_again_after_a_save() {
    let dir = scratch("save");
    std::fs::write(dir.join("lesson1.rs"), "// mine\n").unwrap();
    let mut w = Watch::start(&["watch", "lesson1", "--max-runs", "2"], &dir, "echo checked {lesson}");
    w.wait_for("watching");
    // An editor's swap, backup and probe files first: they must not be what runs the check.
    for temp in [".lesson1.rs.swp", "lesson1.rs~", "4913", ".#lesson1.rs"] {
        std::fs::write(dir.join(temp), "x").unwrap();
    }
    std::fs::write(dir.join("lesson1.rs"), "// mine, edited\n").unwrap();
    let (status, out, err) = w.finish();
    assert!(status.success(), "{out}\n{err}");
    assert_eq!(out.lines().filter(|l| *l == "checked lesson1").count(), 2, "{out}");
    assert!(out.contains("── watching "), "{out}");
    assert!(out.contains("(Ctrl-C to stop) ──"), "{out}");
    assert!(out.contains("── lesson1.rs changed: checking lesson1 ──"), "only the .rs file counts:\n{out}");
    assert_eq!(out.matches("the check passed").count(), 2, "{out}");
}

#[test]
fn a_check_that_reads_the_learners_files_does_not_run_itself_again() {
    // The real check reads learner/ (the compiler does, and so do its messages); a read is not
    // a save. Were it one, the second check would run on its own and print the old text.
    let dir = scratch("reads");
    let file = dir.join("lesson1.rs");
    std::fs::write(&file, "// mine\n").unwrap();
    let command = format!("cat {}", file.display());
    let mut w = Watch::start(&["watch", "lesson1", "--max-runs", "2"], &dir, &command);
    w.wait_for("watching");
    // Give a wrongly triggered second check time to happen before the real save.
    std::thread::sleep(Duration::from_secs(2));
    std::fs::write(&file, "// mine, edited\n").unwrap();
    let (status, out, err) = w.finish();
    assert!(status.success(), "{out}\n{err}");
    assert_eq!(out.lines().filter(|l| *l == "// mine").count(), 1, "{out}");
    assert_eq!(
        out.lines().filter(|l| *l == "// mine, edited").count(),
        1,
        "the second check ran after the save:\n{out}"
    );
}

#[test]
fn a_failing_check_is_shown_and_the_watch_goes_on() {
    let dir = scratch("failing");
    std::fs::create_dir_all(dir.join("sub")).unwrap();
    // A check that fails with a message on stderr, as a compile error would.
    let mut w = Watch::start(&["watch", "7", "--max-runs", "2"], &dir, "cat no-such-file-{lesson}.rs");
    w.wait_for("the check failed");
    w.wait_for("watching");
    std::fs::write(dir.join("sub").join("helper.rs"), "fn f() {}\n").unwrap();
    let (status, out, err) = w.finish();
    assert!(!status.success(), "the last check failed, so the watch does too");
    assert_eq!(out.matches("lesson7: the check failed (exit status 1)").count(), 2, "{out}");
    assert!(out.contains("sub/helper.rs changed: checking lesson7"), "{out}");
    assert_eq!(err.matches("no-such-file-lesson7.rs").count(), 2, "the check's own stderr is shown: {err}");
}

#[test]
fn once_runs_the_check_a_single_time_with_its_status_and_needs_no_folder() {
    let nowhere = scratch("once").join("not-created");
    let o = run(&["watch", "interpolation", "--once"], &nowhere, "echo checked {lesson}");
    let out = String::from_utf8_lossy(&o.stdout);
    assert!(o.status.success(), "{out}{}", String::from_utf8_lossy(&o.stderr));
    assert_eq!(out.lines().filter(|l| *l == "checked lesson3").count(), 1, "{out}");
    assert!(!out.contains("watching"), "{out}");
    let o = run(&["watch", "3", "--once"], &nowhere, "false");
    assert!(!o.status.success());
    assert!(String::from_utf8_lossy(&o.stdout).contains("lesson3: the check failed"));
}

#[test]
fn an_unknown_lesson_is_refused_with_the_list_before_anything_runs() {
    let dir = scratch("unknown");
    let o = run(&["watch", "lesson9"], &dir, "echo checked");
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(!o.status.success());
    assert!(err.starts_with("error: no lesson 'lesson9'"), "{err}");
    assert!(err.contains("lesson1") && err.contains("lesson7"), "the message lists the lessons: {err}");
    assert!(o.stdout.is_empty(), "nothing ran: {}", String::from_utf8_lossy(&o.stdout));
}

#[test]
fn a_missing_folder_or_command_gets_one_line_saying_what_to_set() {
    let nowhere = scratch("missing").join("not-created");
    let o = run(&["watch", "lesson1"], &nowhere, "echo checked");
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(!o.status.success() && o.stdout.is_empty(), "{err}");
    assert!(
        err.starts_with("error: cannot watch ") && err.contains("not-created: it does not exist"),
        "{err}"
    );
    assert!(err.contains("TUTOR_LEARNER_DIR"), "{err}");
    assert_eq!(err.trim_end().lines().count(), 1, "{err}");

    let o = run(&["watch", "lesson1", "--once"], &nowhere, "no-such-program-tutor {lesson}");
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(!o.status.success(), "{err}");
    assert!(err.starts_with("error: cannot start `no-such-program-tutor lesson1`"), "{err}");
    assert!(err.contains("check TUTOR_WATCH_COMMAND"), "{err}");
    assert_eq!(err.trim_end().lines().count(), 1, "{err}");

    let o = run(&["watch", "lesson1", "--once"], &nowhere, "   ");
    assert!(String::from_utf8_lossy(&o.stderr).contains("TUTOR_WATCH_COMMAND is set but empty"));
}

#[test]
fn only_rust_files_run_the_check_not_editors_temporary_files() {
    for p in ["lesson1.rs", "learner/lesson7.rs", "sub/dir/helper.rs"] {
        assert!(is_trigger(Path::new(p)), "{p}");
    }
    for p in [
        ".lesson1.rs.swp",
        ".lesson1.rs.swx",
        "lesson1.rs~",
        "4913",
        ".#lesson1.rs",
        "#lesson1.rs#",
        "lesson1.rs.tmp",
        "notes.txt",
        "learner",
    ] {
        assert!(!is_trigger(Path::new(p)), "{p}");
    }
}

#[test]
fn the_default_check_is_this_tutors_check_mine() {
    let argv = check_command("lesson3", None).unwrap();
    let me = std::env::current_exe().unwrap().display().to_string();
    assert_eq!(argv, [me.as_str(), "check", "lesson3", "--mine"]);
    assert_eq!(
        check_command("lesson2", Some("cargo  test --test {lesson}")).unwrap(),
        ["cargo", "test", "--test", "lesson2"]
    );
}

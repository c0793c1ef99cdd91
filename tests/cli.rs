//! The command line as a learner meets it: the lesson list, running and checking lessons, and
//! bad input answered with a one-line error and a non-zero exit, never a panic.

use std::path::PathBuf;
use std::process::{Command, Output};

fn tutor(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_tutor")).args(args).output().expect("tutor runs")
}

fn stdout(o: &Output) -> String {
    String::from_utf8_lossy(&o.stdout).into_owned()
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

fn scratch(name: &str) -> PathBuf {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("cli").join(name);
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// A failed command: non-zero exit, an `error:` line on stderr naming `needle`, no panic.
fn assert_clean_failure(o: &Output, needle: &str) {
    let err = stderr(o);
    assert!(!o.status.success(), "expected failure, got success; stdout: {}", stdout(o));
    assert!(!err.contains("panicked"), "panicked: {err}");
    assert!(err.starts_with("error: "), "stderr does not start with 'error: ': {err}");
    assert!(err.contains(needle), "stderr does not mention {needle:?}: {err}");
}

#[test]
fn list_shows_the_lessons_in_order() {
    let o = tutor(&["list"]);
    assert!(o.status.success());
    let out = stdout(&o);
    // A header line, then one line per lesson.
    let ids: Vec<&str> = out.lines().skip(1).filter_map(|l| l.split_whitespace().next()).collect();
    assert_eq!(&ids[..3], &["lesson1", "lesson2", "lesson3"], "{out}");
    assert!(out.lines().next().unwrap().ends_with("yours (learner/)"), "{out}");
}

#[test]
fn a_lesson_answers_to_its_id_number_and_name() {
    for key in ["lesson3", "3", "interpolation"] {
        let o = tutor(&["explain", key]);
        assert!(o.status.success(), "{key}: {}", stderr(&o));
        assert!(stdout(&o).starts_with("Lesson 3:"), "{key}: {}", stdout(&o));
    }
}

#[test]
fn an_unknown_lesson_lists_the_lessons_and_fails() {
    let o = tutor(&["run", "lesson9"]);
    assert_clean_failure(&o, "no lesson 'lesson9'");
    assert!(stderr(&o).contains("lesson1"), "the message lists the lessons");
}

#[test]
fn sizes_of_zero_or_over_8192_are_refused_with_the_limit() {
    for size in ["0x100", "100x0", "9000x10", "abc"] {
        let o = tutor(&["run", "lesson1", "--size", size]);
        assert!(!o.status.success(), "--size {size} was accepted");
        let err = stderr(&o);
        assert!(!err.contains("panicked"), "{err}");
        assert!(err.contains("8192") || err.contains("WxH"), "--size {size}: {err}");
    }
}

#[test]
fn a_missing_model_is_named() {
    let dir = scratch("missing_model");
    let out = dir.join("out");
    let o = tutor(&["run", "lesson3", "--model", "no/such/cow.obj", "--out", out.to_str().unwrap()]);
    assert_clean_failure(&o, "no/such/cow.obj");
    assert!(!out.join("index.html").exists(), "no output on failure");
}

#[test]
fn a_malformed_obj_names_its_line() {
    let dir = scratch("malformed_obj");
    let obj = dir.join("bad.obj");
    std::fs::write(&obj, "v 0 0 0\nv 1 0 0\nv 0 nan 0\nf 1 2 3\n").unwrap();
    let o = tutor(&[
        "run",
        "lesson3",
        "--model",
        obj.to_str().unwrap(),
        "--out",
        dir.join("o").to_str().unwrap(),
    ]);
    assert_clean_failure(&o, "bad.obj:3");
    std::fs::write(&obj, "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 7\n").unwrap();
    let o = tutor(&[
        "run",
        "lesson3",
        "--model",
        obj.to_str().unwrap(),
        "--out",
        dir.join("o").to_str().unwrap(),
    ]);
    assert_clean_failure(&o, "bad.obj:4");
}

#[test]
fn an_unwritable_output_folder_is_reported_and_nothing_else_is_harmed() {
    let dir = scratch("unwritable");
    let file = dir.join("a_file");
    std::fs::write(&file, "keep me").unwrap();
    let o = tutor(&["run", "lesson1", "--out", file.join("sub").to_str().unwrap()]);
    assert_clean_failure(&o, "cannot write");
    assert_eq!(std::fs::read_to_string(&file).unwrap(), "keep me");
}

#[test]
fn check_all_passes() {
    let o = tutor(&["check", "all"]);
    let out = stdout(&o);
    assert!(o.status.success(), "{out}");
    assert!(out.contains(" passed, 0 failed"), "{out}");
    assert!(!out.contains("FAIL"), "{out}");
}

#[test]
fn run_writes_the_images_and_a_self_contained_page() {
    let dir = scratch("run_lesson3");
    let o = tutor(&["run", "lesson3", "--out", dir.to_str().unwrap()]);
    assert!(o.status.success(), "{}", stderr(&o));
    let page = std::fs::read_to_string(dir.join("index.html")).unwrap();
    assert!(page.contains("<math"), "formulas are MathML");
    // The MathML namespace is a name, not a fetch; nothing is loaded from elsewhere.
    for attr in ["src=\"http", "href=\"http", "@import", "url(http"] {
        assert!(!page.contains(attr), "the page loads something from the network: {attr}");
    }
    let images: Vec<String> = std::fs::read_dir(&dir)
        .unwrap()
        .filter_map(|e| e.ok()?.file_name().into_string().ok())
        .filter(|n| n.ends_with(".png") || n.ends_with(".gif"))
        .collect();
    assert!(images.len() >= 4, "only {images:?}");
    for name in &images {
        assert!(page.contains(&format!("src=\"{name}\"")), "{name} is not on the page");
    }
    assert!(stdout(&o).contains("index.html"), "the terminal names the page");
}

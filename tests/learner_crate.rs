//! The learner's code as its own crate, end to end through the `tutor` command: the shipped
//! stubs say "not written yet", a lesson that does not compile stops only itself, an endless
//! loop ends at the time limit, and `render --mine` draws the reference image until a stage is
//! written — and a wrong stage changes it.
//!
//! Each test writes a learner folder of its own under the target directory and points
//! `TUTOR_LEARNER_DIR` at it; the tutor builds `learner/` (the crate) with those files.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};
use std::sync::Mutex;

/// One learner build at a time: each test's folder is a different build of the same crate.
static BUILD: Mutex<()> = Mutex::new(());

fn repo() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// A learner folder named `name`: lessons 1–3 written correctly (the fixtures), 4–7 the
/// shipped stubs, then `changes` (lesson number, file text) on top.
fn learner_folder(name: &str, changes: &[(u32, String)]) -> PathBuf {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("learner-crate").join(name);
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    for n in 1..=7 {
        let from = if n <= 3 {
            repo().join(format!("tests/learner_fixtures/written/lesson{n}.rs"))
        } else {
            repo().join(format!("learner/lesson{n}.rs"))
        };
        std::fs::copy(&from, dir.join(format!("lesson{n}.rs"))).unwrap();
    }
    for (n, text) in changes {
        std::fs::write(dir.join(format!("lesson{n}.rs")), text).unwrap();
    }
    dir
}

/// The shipped stub of lesson `n`, or `None` when the learner has started it (then the tests
/// of the stub do not apply to this clone).
fn shipped_stub(n: u32) -> Option<String> {
    let text = std::fs::read_to_string(repo().join(format!("learner/lesson{n}.rs"))).unwrap();
    let tasks = tutor::lessons::find(&n.to_string()).unwrap().exercise().tasks.len();
    (text.matches("todo!(").count() == tasks).then_some(text)
}

fn tutor(args: &[&str], learner: &Path) -> Output {
    let state = learner.join("progress.json");
    Command::new(env!("CARGO_BIN_EXE_tutor"))
        .args(args)
        .current_dir(learner)
        .env("TUTOR_LEARNER_DIR", learner)
        .env("TUTOR_STATE", state)
        .output()
        .unwrap()
}

fn text(out: &Output) -> (String, String) {
    (String::from_utf8_lossy(&out.stdout).into_owned(), String::from_utf8_lossy(&out.stderr).into_owned())
}

/// Lesson 3 with `body` as the body of `perspective_weights`.
fn lesson3_with(body: &str) -> String {
    format!(
        "use tutor::learner::prelude::*;\nuse super::Yours;\nimpl Lesson3 for Yours {{\n    fn perspective_weights(bary_screen: Vec3, w: Vec3) -> Vec3 {{\n        {body}\n    }}\n}}\n"
    )
}

#[test]
fn shipped_stubs_say_not_written_yet_with_the_file_and_function_and_no_trace() {
    let _one = BUILD.lock().unwrap_or_else(|e| e.into_inner());
    let stubs: Vec<(u32, String)> = (1..=7).filter_map(|n| shipped_stub(n).map(|s| (n, s))).collect();
    if stubs.is_empty() {
        return; // every lesson has been started in this clone
    }
    let dir = learner_folder("stubs", &stubs);
    for (n, _) in &stubs {
        let out = tutor(&["check", &n.to_string(), "--mine"], &dir);
        let (stdout, stderr) = text(&out);
        assert!(!out.status.success(), "lesson {n}: a stub passes");
        let file = dir.join(format!("lesson{n}.rs")).display().to_string();
        assert!(stdout.contains(&format!("not written yet: open {file} (")), "lesson {n}:\n{stdout}");
        assert!(!stdout.contains("panicked") && !stderr.contains("panicked"), "lesson {n}:\n{stderr}");
        let saved: serde_json::Value =
            serde_json::from_slice(&std::fs::read(dir.join("progress.json")).unwrap()).unwrap();
        assert_eq!(saved[format!("lesson{n}")]["state"], "not_started");
    }
    let (hint, _) = text(&tutor(&["hint", &stubs[0].0.to_string()], &dir));
    assert!(hint.contains("How to start:"), "{hint}");
}

#[test]
fn a_syntax_error_in_one_lesson_leaves_the_others_working() {
    let _one = BUILD.lock().unwrap_or_else(|e| e.into_inner());
    let broken = std::fs::read_to_string(repo().join("tests/learner_fixtures/written/lesson1.rs"))
        .unwrap()
        .replace("let (w, h) = (width as f32, height as f32);", "let (w, h) = (width as f32, height as f32;");
    let dir = learner_folder("syntax-error", &[(1, broken)]);
    // Lesson 3 still checks, and passes.
    let out = tutor(&["check", "3", "--mine"], &dir);
    let (stdout, stderr) = text(&out);
    assert!(out.status.success(), "lesson 3 fails with lesson 1 broken:\n{stdout}\n{stderr}");
    assert!(stdout.contains("4/4 passed"), "{stdout}");
    // Lesson 1 says it does not compile, naming the learner's own file and line.
    let out = tutor(&["check", "1", "--mine"], &dir);
    let (stdout, stderr) = text(&out);
    assert!(!out.status.success());
    let file = dir.join("lesson1.rs").display().to_string();
    assert!(stdout.contains("DOES NOT COMPILE") && stdout.contains(&format!("{file}:")), "{stdout}");
    assert!(stderr.contains(&file), "the compiler's message does not name {file}:\n{stderr}");
    let (list, _) = text(&tutor(&["list"], &dir));
    assert!(list.lines().any(|l| l.starts_with("lesson1") && l.ends_with("does not compile")), "{list}");
    assert!(list.lines().any(|l| l.starts_with("lesson3") && l.ends_with("passing")), "{list}");
    // The whole pipeline runs with lessons 2 and 3 and says lesson 1 is the reference's.
    let png = dir.join("frame.png");
    let out = tutor(
        &["render", "--shader", "normal", "--mine", "--size", "96x72", "-o", png.to_str().unwrap()],
        &dir,
    );
    let (stdout, stderr) = text(&out);
    assert!(out.status.success(), "{stdout}\n{stderr}");
    assert!(stdout.contains("yours: barycentric (2.2)") && stdout.contains("do not compile"), "{stdout}");
    assert!(stdout.contains("the reference's: viewport (1.6), perspective (1.5)"), "{stdout}");
}

#[test]
fn a_wrong_signature_is_reported_in_the_learners_file() {
    let _one = BUILD.lock().unwrap_or_else(|e| e.into_inner());
    let wrong = lesson3_with("1.0").replace("w: Vec3) -> Vec3", "w: Vec3) -> f32");
    let dir = learner_folder("signature", &[(3, wrong)]);
    let out = tutor(&["check", "3", "--mine"], &dir);
    let (stdout, stderr) = text(&out);
    let file = dir.join("lesson3.rs").display().to_string();
    assert!(
        stdout.contains(&format!("{file}:4: method `perspective_weights` has an incompatible type")),
        "{stdout}"
    );
    assert!(stderr.contains(&format!("{file}:4:")), "{stderr}");
}

#[test]
fn an_endless_loop_ends_at_the_time_limit_and_names_the_function() {
    let _one = BUILD.lock().unwrap_or_else(|e| e.into_inner());
    let looping = lesson3_with(
        "let mut k = 1u32;\n        while k != 0 { k = k.wrapping_mul(3) | 1; }\n        bary_screen",
    );
    let dir = learner_folder("endless", &[(3, looping)]);
    let out = tutor(&["check", "3", "--mine", "--time-limit", "1"], &dir);
    let (stdout, _) = text(&out);
    assert!(!out.status.success());
    assert!(stdout.contains("your `perspective_weights` did not return within 1 s"), "{stdout}");
    assert!(stdout.contains("not run: `perspective_weights` did not return"), "{stdout}");
    let png = dir.join("frame.png");
    let out = tutor(
        &[
            "render",
            "--shader",
            "phong",
            "--mine",
            "--time-limit",
            "1",
            "--size",
            "64x48",
            "-o",
            png.to_str().unwrap(),
        ],
        &dir,
    );
    let (_, stderr) = text(&out);
    assert!(!out.status.success());
    assert!(stderr.contains("your `perspective_weights` did not return within 1 s"), "{stderr}");
    assert!(!png.exists(), "a frame was written");
}

#[test]
fn render_mine_is_the_reference_image_until_a_stage_is_written_and_a_wrong_stage_changes_it() {
    let _one = BUILD.lock().unwrap_or_else(|e| e.into_inner());
    let reference = std::env::temp_dir().join(format!("tutor-reference-{}.png", std::process::id()));
    let frame = ["--shader", "texture", "--size", "120x90", "--angle", "60", "--interp", "correct"];
    let out = Command::new(env!("CARGO_BIN_EXE_tutor"))
        .arg("render")
        .args(frame)
        .arg("-o")
        .arg(&reference)
        .output()
        .unwrap();
    assert!(out.status.success());
    let render_mine = |dir: &Path| {
        let png = dir.join("frame.png");
        let mut args = vec!["render"];
        args.extend(frame);
        args.extend(["--mine", "-o", png.to_str().unwrap()]);
        let out = tutor(&args, dir);
        let (stdout, stderr) = text(&out);
        assert!(out.status.success(), "{stdout}\n{stderr}");
        (stdout, image::open(&png).unwrap().to_rgb8())
    };
    let stubs: Vec<(u32, String)> = (1..=7).filter_map(|n| shipped_stub(n).map(|s| (n, s))).collect();
    if stubs.len() == 7 {
        let dir = learner_folder("render-none", &stubs);
        let (said, _) = render_mine(&dir);
        assert!(said.contains("none of yours yet") && said.contains("this is the reference image"), "{said}");
        let same = std::fs::read(&reference).unwrap() == std::fs::read(dir.join("frame.png")).unwrap();
        assert!(same, "render --mine with nothing written is not the reference image, byte for byte");
    }
    // Lesson 3 written wrong (not divided by the sum), the rest stubs: a different image.
    let mut wrong: Vec<(u32, String)> = stubs.iter().filter(|(n, _)| *n != 3).cloned().collect();
    wrong.push((3, lesson3_with("bary_screen / w")));
    let (said, img) = render_mine(&learner_folder("render-wrong", &wrong));
    assert!(said.contains("yours:") && said.contains("perspective_weights (3.2)"), "{said}");
    let good = image::open(&reference).unwrap().to_rgb8();
    let differing = img.pixels().zip(good.pixels()).filter(|(a, b)| a != b).count();
    assert!(differing > 500, "a wrong perspective_weights changed only {differing} pixels");
    let _ = std::fs::remove_file(&reference);
}

#[test]
fn a_stack_overflow_ends_only_that_lessons_check() {
    let _one = BUILD.lock().unwrap_or_else(|e| e.into_inner());
    let recursing = lesson3_with("fn deeper(b: Vec3, k: u64) -> Vec3 { if k == u64::MAX { b } else { deeper(b * 1.5, k + 1) * 0.5 } }\n        deeper(bary_screen / w, 0)");
    let dir = learner_folder("overflow", &[(3, recursing)]);
    let out = tutor(&["check", "all", "--mine"], &dir);
    let (stdout, _) = text(&out);
    assert!(!out.status.success());
    assert!(stdout.contains("lesson3's check did not finish: it aborted"), "{stdout}");
    // Lessons 1 and 2 before it and lessons 4–7 after it were still checked.
    assert_eq!(stdout.matches("5/5 passed").count(), 2, "{stdout}");
    assert!(stdout.contains("lesson7  "), "{stdout}");
    let (list, _) = text(&tutor(&["list"], &dir));
    assert!(list.lines().any(|l| l.starts_with("lesson3") && l.ends_with("failing 0/4")), "{list}");
}

#[test]
fn trace_mine_names_the_first_stage_that_differs_and_its_colour_is_the_render_mine_pixel() {
    let _one = BUILD.lock().unwrap_or_else(|e| e.into_inner());
    let dir = learner_folder("trace", &[(3, lesson3_with("bary_screen / w"))]);
    let frame = ["--shader", "texture", "--size", "160x120", "--angle", "60"];
    let run = |extra: &[&str]| {
        let mut args = extra.to_vec();
        args.extend(frame);
        args.push("--mine");
        let out = tutor(&args, &dir);
        let (stdout, stderr) = text(&out);
        assert!(out.status.success(), "{args:?}:\n{stdout}\n{stderr}");
        stdout
    };
    let png = dir.join("frame.png");
    run(&["render", "-o", png.to_str().unwrap()]);
    let img = image::open(&png).unwrap().to_rgb8();
    // The centre of the sphere is covered; the corner is not.
    let said = run(&["trace", "80", "60"]);
    assert!(said.contains("first difference: perspective weights (3.2) — yours ("), "{said}");
    let json: serde_json::Value = serde_json::from_str(&run(&["trace", "80", "60", "--json"])).unwrap();
    assert_eq!(json["first_difference"]["function"], "perspective_weights");
    assert_eq!(json["yours"]["covered"], true);
    let colour: Vec<u64> =
        json["yours"]["colour"].as_array().unwrap().iter().map(|c| c.as_u64().unwrap()).collect();
    let pixel = img.get_pixel(80, 60).0.map(u64::from);
    assert_eq!(colour, pixel, "trace --mine's colour is not the pixel render --mine wrote");
    let corner: serde_json::Value = serde_json::from_str(&run(&["trace", "0", "0", "--json"])).unwrap();
    assert_eq!(corner["yours"]["covered"], false);
    assert!(corner["first_difference"].is_null(), "{corner}");
}

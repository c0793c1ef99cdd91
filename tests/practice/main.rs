//! Learner mode: every lesson's exercise checks pass with the reference functions, catch
//! deliberately wrong implementations — written here, independently of the hints' own
//! suspects — with the hint that names the mistake and no other mistake's hint, draw the
//! mistake where it shows, and report the shipped `todo!()` stubs as "not written yet" without
//! a panic trace. The wrong implementations of lesson N are in `lessonN.rs`, each lesson's with
//! a matrix test: every one gets its own hint and none of the others' phrases.

use std::path::PathBuf;
use std::process::Command;

use glam::Vec3;
use tutor::learner::{Functions, Mine};
use tutor::lesson::RunContext;
use tutor::practice::{attempt, comparison_figure, picture_within, Caught, Report, State, Verdict};
use tutor::{lessons, Lesson};

mod lesson1;
mod lesson2;
mod lesson3;
mod lesson4;
mod lesson5;
mod lesson6;
mod lesson7;

fn lesson(id: &str) -> &'static dyn Lesson {
    lessons::find(id).unwrap()
}

/// The checks of lesson `id` with `functions` for that lesson's stages.
fn report(id: &str, functions: Functions) -> Report {
    let l = lesson(id);
    Report::run(&l.exercise(), &Mine::lesson(functions, l.number()))
}

/// The first failing check's name and hint for `imp`, or why there is none.
fn first_hint(id: &str, imp: Functions) -> Result<(&'static str, String), String> {
    let r = report(id, imp);
    let Some((check, verdict)) = r.first_failure() else {
        return Err(format!("{id}: {} passes every check", imp.label));
    };
    match verdict {
        Verdict::Ran(o) => Ok((check.name, o.hint.clone())),
        Verdict::Stopped(c) => Err(format!("{id}: {} stopped in {}: {}", imp.label, check.name, c.message())),
    }
}

/// `imp` fails at least one check of `id`, and the first failing check's hint contains `phrase`.
fn assert_caught(id: &str, imp: Functions, phrase: &str) {
    let (check, hint) = first_hint(id, imp).unwrap_or_else(|e| panic!("{e}"));
    assert!(
        hint.contains(phrase),
        "{id}: {} fails {check} with the hint\n  {hint}\nwhich does not name the mistake ('{phrase}')",
        imp.label
    );
}

/// Every wrong implementation of lesson `id` fails, and its first failing check's hint contains
/// its own phrase and no other one's: each hint fires for its mistake and stays silent for the
/// others. All the problems are reported at once.
fn assert_each_named(id: &str, mistakes: &[(Functions, &str)]) {
    let mut problems = Vec::new();
    for (imp, phrase) in mistakes {
        match first_hint(id, *imp) {
            Err(e) => problems.push(e),
            Ok((check, hint)) => {
                // Shown with --nocapture, to read the hints a lesson gives.
                println!("{id} {}: {check}\n    {hint}", imp.label);
                if !hint.contains(phrase) {
                    problems.push(format!("{}: {check} hints\n    {hint}\n  without '{phrase}'", imp.label));
                }
                for (other, other_phrase) in mistakes {
                    if other_phrase != phrase && hint.contains(other_phrase) {
                        problems.push(format!(
                            "{}: {check} hints\n    {hint}\n  which has '{other_phrase}', the phrase of {}",
                            imp.label, other.label
                        ));
                    }
                }
            }
        }
    }
    assert!(
        problems.is_empty(),
        "{id}, {} of {} mistakes:\n  {}",
        problems.len(),
        mistakes.len(),
        problems.join("\n  ")
    );
}

/// The reference's functions, to replace one of them with a mistake.
fn wrong(label: &'static str) -> Functions {
    Functions::reference(label)
}

#[test]
fn the_reference_passes_every_exercise_check() {
    for l in lessons::all() {
        let r = Report::run(&l.exercise(), &tutor::Reference);
        assert!(r.results.len() >= 3, "{}: only {} exercise checks", l.id(), r.results.len());
        if let Some((c, v)) = r.first_failure() {
            panic!("{}: the reference fails {}: {v:?}", l.id(), c.name);
        }
        assert_eq!(r.state(), State::Passing);
    }
}

// The stubs, panics and pictures --------------------------------------------------------

fn panics(_: Vec3, _: Vec3) -> Vec3 {
    let v: Vec<f32> = Vec::new();
    Vec3::splat(v[3])
}

#[test]
fn a_panic_in_the_code_under_test_is_caught_with_its_place() {
    let imp = Functions { perspective_weights: Some(panics), ..wrong("panics") };
    let r = report("lesson3", imp);
    let Some((_, Verdict::Stopped(Caught::Panicked { message, location }))) = r.first_failure() else {
        panic!("expected a caught panic, got {:?}", r.first_failure().map(|f| &f.1))
    };
    assert!(message.contains("index out of bounds"), "{message}");
    assert!(location.starts_with("tests/practice/main.rs:"), "{location}");
    assert_eq!(r.state(), State::Failing);
    // Panics outside attempt() still reach the usual hook (and this test's harness).
    assert!(std::panic::catch_unwind(|| panics(Vec3::ZERO, Vec3::ZERO)).is_err());
    assert_eq!(attempt(|| 7), Ok(7));
}

#[test]
fn a_panic_caught_inside_a_caught_call_leaves_the_outer_call_caught() {
    // A hint may try another of the learner's functions inside a check that is itself attempted.
    let outer = attempt(|| {
        let inner = attempt(|| -> u8 { panic!("inner") });
        assert!(matches!(inner, Err(Caught::Panicked { ref message, .. }) if message == "inner"));
        panic!("outer")
    });
    let Err(Caught::Panicked { message, .. }) = outer else {
        panic!("expected the outer panic, got {outer:?}")
    };
    assert_eq!(message, "outer");
}

/// The comparison figure of a wrong implementation shows the mistake; of the reference, none.
#[test]
fn the_comparison_figure_shows_where_a_mistake_differs() {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("practice");
    std::fs::create_dir_all(&dir).unwrap();
    let ctx = RunContext { size: Some((160, 120)), ..RunContext::default() };
    let cases: [(&str, Functions); 7] = [
        ("lesson1", Functions { viewport: Some(lesson1::viewport_upside_down), ..wrong("upside-down") }),
        ("lesson2", Functions { inside: Some(lesson2::inside_counter_clockwise_only), ..wrong("ccw only") }),
        (
            "lesson3",
            Functions { perspective_weights: Some(lesson3::weights_w_forced_to_one), ..wrong("w = 1") },
        ),
        ("lesson4", Functions { diffuse: Some(lesson4::diffuse_over_r), ..wrong("I/r") }),
        ("lesson5", Functions { texel_index: Some(lesson5::index_v_not_flipped), ..wrong("v") }),
        ("lesson6", Functions { tbn: Some(lesson6::tbn_as_rows), ..wrong("rows") }),
        (
            "lesson7",
            Functions { displaced_point: Some(lesson7::displaced_along_the_bumped_normal), ..wrong("n'") },
        ),
    ];
    for (id, imp) in cases {
        let l = lesson(id);
        let limit = std::time::Duration::from_secs(60);
        let theirs = picture_within(l, Mine::lesson(imp, l.number()), &ctx, limit).unwrap();
        let (fig, stopped) = comparison_figure(l, theirs, imp.label, &ctx).unwrap();
        assert!(stopped.is_ok());
        if let tutor::lesson::Picture::Png(img) = &fig.picture {
            img.save(dir.join(format!("{id}_{}.png", imp.label.replace(['/', ' ', '\''], "_")))).unwrap();
        }
        let differing = fig.numbers.iter().find(|n| n.name == "pixels that differ at all").unwrap();
        let count: usize = differing.value.parse().unwrap();
        assert!(count >= 20, "{id}: {} differs from the reference in only {count} pixels", imp.label);
        let reference =
            picture_within(l, Mine::lesson(Functions::reference("reference"), l.number()), &ctx, limit);
        let (same, _) = comparison_figure(l, reference.unwrap(), "reference", &ctx).unwrap();
        let psnr = same.numbers.iter().find(|n| n.name == "PSNR yours vs reference").unwrap();
        assert!(psnr.value.starts_with('∞'), "{id}: the reference against itself gives {}", psnr.value);
    }
}

fn tutor(args: &[&str], state: &std::path::Path) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_tutor")).args(args).env("TUTOR_STATE", state).output().unwrap()
}

#[test]
fn list_shows_each_lessons_state_from_the_progress_file() {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("practice-list");
    std::fs::create_dir_all(&dir).unwrap();
    let state = dir.join("progress.json");
    std::fs::write(
        &state,
        r#"{"lesson2": {"state": "failing", "passed": 2, "total": 5},
            "lesson3": {"state": "passing", "passed": 4, "total": 4}}"#,
    )
    .unwrap();
    let out = tutor(&["list"], &state);
    let stdout = String::from_utf8_lossy(&out.stdout);
    let line = |id: &str| stdout.lines().find(|l| l.starts_with(id)).unwrap().to_string();
    assert!(line("lesson1").ends_with("not started"), "{stdout}");
    assert!(line("lesson2").ends_with("failing 2/5"), "{stdout}");
    assert!(line("lesson3").ends_with("passing"), "{stdout}");
    // A damaged file reads as no progress, not as an error.
    std::fs::write(&state, "{not json").unwrap();
    let out = tutor(&["list"], &state);
    assert!(out.status.success());
    assert!(String::from_utf8_lossy(&out.stdout).lines().nth(3).unwrap().ends_with("not started"));
}

//! The labels drawn in Chinese never collide either: every lesson, run with `--lang zh`'s
//! catalogue on the default inputs, at small odd sizes and on the torus, places every label so
//! that no two overlap, none covers the marker it names and none leaves its image — the same
//! rule `tests/labels.rs` holds the English ones to — and every figure's title is Chinese. This
//! is a test binary of its own because the language is chosen once per process.

use tutor::i18n::{self, Lang};
use tutor::lesson::RunContext;
use tutor::placement::recording;

/// The label problems of `id` run in Chinese with `ctx`, one line each, and its figures' titles.
fn problems_in_chinese(id: &str, ctx: RunContext, what: &str) -> (Vec<String>, Vec<String>) {
    i18n::set_current(Lang::from_code("zh").expect("the catalogue has Chinese"));
    assert_eq!(i18n::current().code(), "zh", "the language was chosen before this test");
    let lesson = tutor::lessons::find(id).expect("the lesson exists");
    let (run, sheets) = recording(|| lesson.run(&ctx.for_lesson(lesson)));
    let run = run.unwrap_or_else(|e| panic!("{what}: {id} does not run in Chinese: {e:#}"));
    assert!(!sheets.is_empty(), "{what}: {id}: no overlay was recorded");
    let problems = sheets
        .iter()
        .flat_map(|s| {
            s.problems().into_iter().map(move |p| {
                format!("{what}: {id}: overlay {}×{} made at {}: {p}", s.size.0, s.size.1, s.made_at)
            })
        })
        .collect();
    (problems, run.figures.iter().map(|f| f.title.clone()).collect())
}

fn assert_chinese_labels_fit(id: &str, ctx: RunContext, what: &str) {
    let (problems, titles) = problems_in_chinese(id, ctx, what);
    assert!(problems.is_empty(), "{} label problems:\n{}", problems.len(), problems.join("\n"));
    // The figures really are in Chinese: every title has a CJK character.
    for t in &titles {
        assert!(t.chars().any(i18n::is_wide), "{what}: {id}: a title is not in Chinese: {t}");
    }
}

fn torus_at_160x120() -> RunContext {
    RunContext {
        model: Some(RunContext::default().assets.join("torus.obj")),
        size: Some((160, 120)),
        ..RunContext::default()
    }
}

/// The default inputs, 97x61, 333x250 and the torus at 160x120 (a lesson that reads no model
/// draws its own scene at that size).
fn every_context(id: &str) {
    assert_chinese_labels_fit(id, RunContext::default(), "default inputs");
    for size in [(97, 61), (333, 250)] {
        let what = format!("{}x{}", size.0, size.1);
        assert_chinese_labels_fit(id, RunContext { size: Some(size), ..RunContext::default() }, &what);
    }
    assert_chinese_labels_fit(id, torus_at_160x120(), "torus.obj 160x120");
}

#[test]
fn lesson1_chinese_labels_do_not_collide() {
    every_context("lesson1");
}

#[test]
fn lesson2_chinese_labels_do_not_collide() {
    every_context("lesson2");
}

#[test]
fn lesson3_chinese_labels_do_not_collide() {
    every_context("lesson3");
}

#[test]
fn lesson4_chinese_labels_do_not_collide() {
    every_context("lesson4");
}

#[test]
fn lesson5_chinese_labels_do_not_collide() {
    every_context("lesson5");
}

#[test]
fn lesson6_chinese_labels_do_not_collide() {
    every_context("lesson6");
}

#[test]
fn lesson7_chinese_labels_do_not_collide() {
    every_context("lesson7");
}

#[test]
fn lesson8_chinese_labels_do_not_collide() {
    every_context("lesson8");
}

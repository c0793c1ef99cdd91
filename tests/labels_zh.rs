//! Labels never collide in Chinese either: lesson 1, whose labels are in the catalogue, run in
//! Chinese (its own process: the language is chosen once per process) at the default size and
//! at odd, small ones, places its labels so that no two overlap, none covers the marker it
//! names and none leaves its image. `tests/labels.rs` holds every lesson to the same in English.

use tutor::i18n::{self, Lang};
use tutor::lesson::RunContext;
use tutor::lessons;
use tutor::placement::recording;

/// Runs `lesson` in Chinese with `ctx` and returns one line per label problem.
fn problems_in_chinese(lesson: &str, ctx: RunContext, what: &str) -> Vec<String> {
    i18n::set_current(Lang::from_code("zh").expect("the catalogue has Chinese"));
    assert_eq!(i18n::current().code(), "zh", "another test chose the language first");
    let lesson = lessons::find(lesson).expect("the lesson exists");
    let (run, sheets) = recording(|| lesson.run(&ctx.for_lesson(lesson)));
    let run = run.unwrap_or_else(|e| panic!("{what}: {} does not run: {e:#}", lesson.id()));
    assert!(!run.figures.is_empty() && !sheets.is_empty(), "{what}: no figure or no overlay recorded");
    // The run really is in Chinese: every figure's title has a Chinese character.
    for f in &run.figures {
        assert!(f.title.chars().any(i18n::is_wide), "{what}: {} has the title {:?}", f.file, f.title);
    }
    sheets
        .iter()
        .flat_map(|s| {
            s.problems().into_iter().map(move |p| format!("{what}: overlay {}×{}: {p}", s.size.0, s.size.1))
        })
        .collect()
}

#[test]
fn lesson1_labels_do_not_collide_in_chinese() {
    let mut found = Vec::new();
    for (size, what) in [(None, "default size"), (Some((97, 61)), "97x61"), (Some((333, 250)), "333x250")] {
        found.extend(problems_in_chinese("lesson1", RunContext { size, ..RunContext::default() }, what));
    }
    assert!(found.is_empty(), "{} label problems:\n{}", found.len(), found.join("\n"));
}

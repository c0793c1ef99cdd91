//! Lesson 2 in Chinese (`--lang zh`): every text it prints or draws comes from the catalogue
//! (no message id shows through), its labels are placed without collisions, and its
//! checkpoints give the same verdicts as in English. A test binary of its own, because the
//! language is chosen once per process.

use tutor::i18n::{self, Lang};
use tutor::lesson::{Lesson, RunContext};
use tutor::lessons::lesson2_coverage::Coverage;
use tutor::placement::recording;

fn chinese() {
    let zh = Lang::from_code("zh").expect("the catalogue has zh");
    i18n::set_current(zh);
    assert_eq!(i18n::current(), zh, "another test chose the language first");
}

fn has_cjk(text: &str) -> bool {
    text.chars().any(i18n::is_wide)
}

/// A message id that no catalogue had would show as itself: `lesson2-…`.
fn leaked_id(text: &str) -> bool {
    text.contains("lesson2-")
}

#[test]
fn lesson2_speaks_chinese_everywhere_and_its_labels_do_not_collide() {
    chinese();
    let lesson = Coverage;
    assert_eq!(lesson.title(), "内部测试与重心坐标");
    let ex = lesson.explanation();
    assert_eq!((ex.steps.len(), ex.formulas.len(), ex.look_for.len()), (10, 11, 12));
    for text in [&ex.summary]
        .into_iter()
        .chain(&ex.steps)
        .chain(&ex.look_for)
        .chain(ex.formulas.iter().map(|f| &f.meaning))
    {
        assert!(has_cjk(text) && !leaked_id(text), "not Chinese: {text}");
    }

    let (run, sheets) = recording(|| lesson.run(&RunContext::default()));
    let run = run.expect("lesson 2 runs in Chinese");
    assert_eq!(run.figures.len(), 11, "the eleven figures");
    let mut problems = Vec::new();
    for f in &run.figures {
        for text in [&f.title, &f.caption] {
            if !has_cjk(text) || leaked_id(text) {
                problems.push(format!("{}: not Chinese: {text}", f.file));
            }
        }
        for n in &f.numbers {
            if leaked_id(&n.name) || leaked_id(&n.value) {
                problems.push(format!("{}: key number {} = {}", f.file, n.name, n.value));
            }
        }
    }
    let labels: usize = sheets.iter().map(|s| s.labels.len()).sum();
    assert!(labels > 50, "only {labels} labels were recorded");
    for sheet in &sheets {
        for l in &sheet.labels {
            if leaked_id(&l.text) {
                problems.push(format!("label {:?} at {}", l.text, l.at));
            }
        }
        problems
            .extend(sheet.problems().into_iter().map(|p| format!("{}×{}: {p}", sheet.size.0, sheet.size.1)));
    }
    assert!(problems.is_empty(), "{} problems:\n{}", problems.len(), problems.join("\n"));
}

#[test]
fn lesson2_checkpoints_pass_in_chinese_with_chinese_texts() {
    chinese();
    let mut problems = Vec::new();
    for c in Coverage.checkpoints() {
        let about = c.about_text();
        let o = (c.check)();
        if !o.passed {
            problems.push(format!("{} fails: {} / {}", c.name, o.actual, o.hint));
        }
        if !has_cjk(&about) || leaked_id(&about) {
            problems.push(format!("{}: about: {about}", c.name));
        }
        for text in [&o.input, &o.expected, &o.actual, &o.hint] {
            if leaked_id(text) {
                problems.push(format!("{}: {text}", c.name));
            }
        }
        if !has_cjk(&o.input) {
            problems.push(format!("{}: input not in Chinese: {}", c.name, o.input));
        }
    }
    assert!(problems.is_empty(), "{}", problems.join("\n"));
}

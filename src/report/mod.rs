//! Writing a lesson's output: its images and a self-contained `index.html` that puts the
//! explanation, the numbered formulas (MathML) and every image with its caption together
//! (`page.rs`, with `math.rs` for the formulas), the course's contents beside the lessons'
//! folders (`contents.rs`), and the same text for the terminal. Files are written all or
//! nothing (`output_set.rs`), so a failed run leaves no partial output.

pub mod contents;
pub mod math;
pub mod page;

pub use contents::{claim, write_contents, CONTENTS_ID};
pub use page::{lesson_page, lesson_page_with, PageInfo};

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use crate::error::{Result, TutorError};
use crate::lesson::{Lesson, LessonRun, Picture};
use crate::t;

/// Writes `bytes` to `path` through a temporary file in the same folder.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<()> {
    let tmp = path.with_extension("tmp-tutor");
    let werr = |cause| TutorError::Write { path: path.to_path_buf(), cause };
    std::fs::write(&tmp, bytes).map_err(|e| {
        let _ = std::fs::remove_file(&tmp);
        werr(e)
    })?;
    std::fs::rename(&tmp, path).map_err(|e| {
        let _ = std::fs::remove_file(&tmp);
        werr(e)
    })
}

/// Encodes an RGBA image as PNG.
pub fn png_bytes(img: &image::RgbaImage) -> Vec<u8> {
    let mut bytes = Vec::new();
    img.write_to(&mut std::io::Cursor::new(&mut bytes), image::ImageFormat::Png)
        .expect("PNG encoding into memory does not fail");
    bytes
}

/// Encodes an RGB image as PNG.
pub fn png_bytes_rgb(img: &image::RgbImage) -> Vec<u8> {
    let mut bytes = Vec::new();
    img.write_to(&mut std::io::Cursor::new(&mut bytes), image::ImageFormat::Png)
        .expect("PNG encoding into memory does not fail");
    bytes
}

/// Creates `dir` (and parents) and checks that it can be written, before any output exists.
pub fn prepare_dir(dir: &Path) -> Result<()> {
    let werr = |cause| TutorError::Write { path: dir.to_path_buf(), cause };
    std::fs::create_dir_all(dir).map_err(werr)?;
    let probe = dir.join(".tutor-write-check");
    std::fs::write(&probe, b"").map_err(werr)?;
    let _ = std::fs::remove_file(probe);
    Ok(())
}

/// Every figure of a lesson run and its `index.html` (the page `info`), encoded, with their
/// paths in `dir`.
pub fn lesson_files(
    dir: &Path,
    lesson: &dyn Lesson,
    run: &LessonRun,
    info: &PageInfo,
) -> Vec<(PathBuf, Vec<u8>)> {
    let mut files: Vec<(PathBuf, Vec<u8>)> = run
        .figures
        .iter()
        .map(|figure| {
            let bytes = match &figure.picture {
                Picture::Png(img) => png_bytes(img),
                Picture::Gif(bytes) => bytes.clone(),
            };
            (dir.join(&figure.file), bytes)
        })
        .collect();
    files.push((dir.join("index.html"), lesson_page_with(lesson, run, info).into_bytes()));
    files
}

/// Writes every figure and `index.html` (the page `lesson.id()`) into `dir`, all or nothing;
/// returns the paths written.
pub fn write_lesson(dir: &Path, lesson: &dyn Lesson, run: &LessonRun) -> Result<Vec<PathBuf>> {
    write_lesson_as(dir, lesson, run, &PageInfo { id: lesson.id().to_string(), in_course: false })
}

/// [`write_lesson`] for the page `info`. Fails, before writing anything, when
/// `dir/index.html` is another page of the tutor's (see [`contents::claim`]).
pub fn write_lesson_as(
    dir: &Path,
    lesson: &dyn Lesson,
    run: &LessonRun,
    info: &PageInfo,
) -> Result<Vec<PathBuf>> {
    contents::claim(&dir.join("index.html"), &info.id)?;
    let mut set = crate::output_set::OutputSet::new();
    for (path, bytes) in lesson_files(dir, lesson, run, info) {
        set.add(path, bytes);
    }
    set.commit()
}

/// Escapes text for HTML.
pub fn escape(s: &str) -> String {
    s.replace('&', "&amp;").replace('<', "&lt;").replace('>', "&gt;").replace('"', "&quot;")
}

/// The run's own list of what to look at, or else the lesson's.
fn look_for(lesson: &dyn Lesson, own: &[String]) -> Vec<String> {
    if own.is_empty() {
        lesson.explanation().look_for
    } else {
        own.to_vec()
    }
}

/// The lesson's text for the terminal (`tutor explain`, and the top of `tutor run`).
pub fn explanation_text(lesson: &dyn Lesson) -> String {
    explanation_text_with(lesson, &[])
}

/// [`explanation_text`] with the run's own list of what to look at (when not empty).
pub fn explanation_text_with(lesson: &dyn Lesson, own_look_for: &[String]) -> String {
    let ex = lesson.explanation();
    let mut s = format!(
        "{}\n\n{}\n\n{}\n",
        t!("page-lesson-title", number = lesson.number(), title = lesson.title()),
        wrap(&ex.summary, 92),
        t!("explain-formulas")
    );
    for f in &ex.formulas {
        let _ = writeln!(s, "  ({}) {}\n        {}", f.tag, f.text, f.meaning);
    }
    let _ = writeln!(s, "\n{}", t!("explain-steps"));
    for (k, step) in ex.steps.iter().enumerate() {
        let _ = writeln!(s, "  {}. {}", k + 1, step);
    }
    let _ = writeln!(s, "\n{}", t!("page-look"));
    for l in look_for(lesson, own_look_for) {
        let _ = writeln!(s, "  - {l}");
    }
    let exercise = lesson.exercise();
    let _ = writeln!(s, "\n{}", t!("explain-yourself", file = exercise.file, id = lesson.id()));
    for t in exercise.tasks {
        let _ = writeln!(s, "  - {}: {}", t.function, crate::i18n::localized(t.what));
    }
    s
}

/// What `tutor run` prints after rendering: key numbers, figures with their tags, paths.
pub fn run_text(run: &LessonRun, written: &[PathBuf]) -> String {
    let mut s = String::new();
    if !run.numbers.is_empty() {
        let _ = writeln!(s, "{}", t!("run-key-numbers"));
        let width = run.numbers.iter().map(|n| crate::i18n::columns_of(&n.name)).max().unwrap_or(0);
        for n in &run.numbers {
            let _ = writeln!(s, "  {}  {}", crate::i18n::pad(&n.name, width), n.value);
        }
    }
    for b in &run.blocks {
        let _ = writeln!(s, "\n{}\n{}", b.title, indent(&b.body));
    }
    let _ = writeln!(s, "\n{}", t!("run-pictures"));
    for (k, fig) in run.figures.iter().enumerate() {
        let tags: Vec<String> = fig.tags.iter().map(|t| format!("({t})")).collect();
        let _ = writeln!(s, "  {}. {} {}\n     {}", k + 1, fig.title, tags.join(" "), fig.file);
    }
    let _ = writeln!(s, "\n{}", t!("run-wrote"));
    for p in written {
        let _ = writeln!(s, "  {}", p.display());
    }
    s
}

fn indent(body: &str) -> String {
    body.lines().map(|l| format!("  {l}")).collect::<Vec<_>>().join("\n")
}

/// Wraps a paragraph at `width` terminal columns: at spaces, and between Chinese characters
/// (a Chinese character takes two columns).
pub fn wrap(text: &str, width: usize) -> String {
    crate::text::break_lines(text, width as f32, |t| crate::i18n::columns_of(t) as f32).join("\n")
}

//! Writing a lesson's output: its images and a self-contained `index.html` that puts the
//! explanation, the numbered formulas (MathML) and every image with its caption together.
//! Files are written to a temporary name and renamed, so a failed run leaves no partial file.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use crate::error::{Result, TutorError};
use crate::lesson::{Explanation, Figure, Lesson, LessonRun, Picture};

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

/// Writes every figure and `index.html` into `dir`; returns the paths written.
pub fn write_lesson(dir: &Path, lesson: &dyn Lesson, run: &LessonRun) -> Result<Vec<PathBuf>> {
    prepare_dir(dir)?;
    let mut written = Vec::new();
    for figure in &run.figures {
        let path = dir.join(&figure.file);
        let bytes = match &figure.picture {
            Picture::Png(img) => png_bytes(img),
            Picture::Gif(bytes) => bytes.clone(),
        };
        write_atomic(&path, &bytes)?;
        written.push(path);
    }
    let page = dir.join("index.html");
    write_atomic(&page, lesson_page(lesson, run).as_bytes())?;
    written.push(page);
    Ok(written)
}

/// Escapes text for HTML.
pub fn escape(s: &str) -> String {
    s.replace('&', "&amp;").replace('<', "&lt;").replace('>', "&gt;").replace('"', "&quot;")
}

/// A formula as MathML, falling back to its plain text when the LaTeX does not convert.
pub fn mathml(tex: &str, text: &str) -> String {
    latex2mathml::latex_to_mathml(tex, latex2mathml::DisplayStyle::Block)
        .unwrap_or_else(|_| format!("<code>{}</code>", escape(text)))
}

const STYLE: &str = "body{font-family:system-ui,sans-serif;max-width:1100px;margin:2em auto;padding:0 1em;\
background:#fbfbfa;color:#222;line-height:1.5}h1{margin-bottom:.2em}.formula{display:flex;align-items:center;\
gap:1.5em;margin:.4em 0}.tag{font-weight:bold;min-width:3.5em;color:#555}.meaning{color:#444}figure{margin:2em 0;\
border-top:1px solid #ddd;padding-top:1em}figure img{max-width:100%;image-rendering:pixelated;border:1px solid #ccc}\
figcaption{margin-top:.5em}table{border-collapse:collapse}td,th{padding:.15em .8em;border-bottom:1px solid #e4e4e4;\
text-align:left}pre{background:#f0f0ee;padding:.8em;overflow-x:auto}.tags{color:#666;font-size:.9em}";

/// The HTML page of a lesson run.
pub fn lesson_page(lesson: &dyn Lesson, run: &LessonRun) -> String {
    let ex: Explanation = lesson.explanation();
    let mut h = String::new();
    let _ = write!(
        h,
        "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>{id}: {title}</title>\
         <style>{STYLE}</style></head><body>\n<h1>Lesson {n}: {title}</h1>\n<p>{summary}</p>\n",
        id = lesson.id(),
        n = lesson.number(),
        title = escape(lesson.title()),
        summary = escape(ex.summary)
    );
    h.push_str("<h2>Formulas</h2>\n");
    for f in ex.formulas {
        let _ = writeln!(
            h,
            "<div class=\"formula\" id=\"eq{tag}\"><span class=\"tag\">({tag})</span>{m}<span class=\"meaning\">{meaning}</span></div>",
            tag = f.tag,
            m = mathml(f.tex, f.text),
            meaning = escape(f.meaning)
        );
    }
    h.push_str("<h2>Steps</h2>\n<ol>\n");
    for s in ex.steps {
        let _ = writeln!(h, "<li>{}</li>", escape(s));
    }
    h.push_str("</ol>\n<h2>What to look at</h2>\n<ul>\n");
    for s in look_for(lesson, &run.look_for) {
        let _ = writeln!(h, "<li>{}</li>", escape(&s));
    }
    h.push_str("</ul>\n");
    let exercise = lesson.exercise();
    let _ = writeln!(
        h,
        "<h2>Write it yourself</h2>\n<p>In <code>{}</code>; <code>tutor check {} --mine</code> checks it, <code>tutor run {} --mine</code> draws it.</p>\n<ul>",
        escape(exercise.file),
        lesson.id(),
        lesson.id()
    );
    for t in exercise.tasks {
        let _ = writeln!(h, "<li><code>{}</code>: {}</li>", escape(t.function), escape(t.what));
    }
    h.push_str("</ul>\n");
    if !run.numbers.is_empty() {
        h.push_str("<h2>Key numbers</h2>\n<table>\n");
        for n in &run.numbers {
            let _ = writeln!(h, "<tr><td>{}</td><td>{}</td></tr>", escape(&n.name), escape(&n.value));
        }
        h.push_str("</table>\n");
    }
    for b in &run.blocks {
        let _ = writeln!(h, "<h3>{}</h3>\n<pre>{}</pre>", escape(&b.title), escape(&b.body));
    }
    h.push_str("<h2>Pictures</h2>\n");
    for (k, fig) in run.figures.iter().enumerate() {
        h.push_str(&figure_html(k + 1, fig));
    }
    h.push_str("</body></html>\n");
    h
}

fn figure_html(k: usize, fig: &Figure) -> String {
    let mut h = String::new();
    let _ = write!(
        h,
        "<figure id=\"fig{k}\"><h3>Figure {k}. {title}</h3><img src=\"{file}\" alt=\"{title}\">\
         <figcaption>{caption}",
        file = escape(&fig.file),
        title = escape(&fig.title),
        caption = escape(&fig.caption)
    );
    if !fig.tags.is_empty() {
        let tags: Vec<String> = fig.tags.iter().map(|t| format!("<a href=\"#eq{t}\">({t})</a>")).collect();
        let _ = write!(h, "<div class=\"tags\">Shows {}</div>", tags.join(", "));
    }
    if !fig.numbers.is_empty() {
        h.push_str("<table>");
        for n in &fig.numbers {
            let _ = write!(h, "<tr><td>{}</td><td>{}</td></tr>", escape(&n.name), escape(&n.value));
        }
        h.push_str("</table>");
    }
    h.push_str("</figcaption></figure>\n");
    h
}

/// The run's own list of what to look at, or else the lesson's.
fn look_for(lesson: &dyn Lesson, own: &[String]) -> Vec<String> {
    if own.is_empty() {
        lesson.explanation().look_for.iter().map(|s| s.to_string()).collect()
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
    let mut s =
        format!("Lesson {}: {}\n\n{}\n\nFormulas\n", lesson.number(), lesson.title(), wrap(ex.summary, 92));
    for f in ex.formulas {
        let _ = writeln!(s, "  ({}) {}\n        {}", f.tag, f.text, f.meaning);
    }
    s.push_str("\nSteps\n");
    for (k, step) in ex.steps.iter().enumerate() {
        let _ = writeln!(s, "  {}. {}", k + 1, step);
    }
    s.push_str("\nWhat to look at\n");
    for l in look_for(lesson, own_look_for) {
        let _ = writeln!(s, "  - {l}");
    }
    let exercise = lesson.exercise();
    let _ = writeln!(
        s,
        "\nWrite it yourself: {} (`tutor check {} --mine` checks it)",
        exercise.file,
        lesson.id()
    );
    for t in exercise.tasks {
        let _ = writeln!(s, "  - {}: {}", t.function, t.what);
    }
    s
}

/// What `tutor run` prints after rendering: key numbers, figures with their tags, paths.
pub fn run_text(run: &LessonRun, written: &[PathBuf]) -> String {
    let mut s = String::new();
    if !run.numbers.is_empty() {
        s.push_str("Key numbers\n");
        let width = run.numbers.iter().map(|n| n.name.chars().count()).max().unwrap_or(0);
        for n in &run.numbers {
            let _ = writeln!(s, "  {:<width$}  {}", n.name, n.value);
        }
    }
    for b in &run.blocks {
        let _ = writeln!(s, "\n{}\n{}", b.title, indent(&b.body));
    }
    s.push_str("\nPictures\n");
    for (k, fig) in run.figures.iter().enumerate() {
        let tags: Vec<String> = fig.tags.iter().map(|t| format!("({t})")).collect();
        let _ = writeln!(s, "  {}. {} {}\n     {}", k + 1, fig.title, tags.join(" "), fig.file);
    }
    s.push_str("\nWrote\n");
    for p in written {
        let _ = writeln!(s, "  {}", p.display());
    }
    s
}

fn indent(body: &str) -> String {
    body.lines().map(|l| format!("  {l}")).collect::<Vec<_>>().join("\n")
}

/// Wraps a paragraph at `width` columns.
pub fn wrap(text: &str, width: usize) -> String {
    let mut out = String::new();
    let mut line = 0;
    for word in text.split_whitespace() {
        if line > 0 && line + 1 + word.chars().count() > width {
            out.push('\n');
            line = 0;
        } else if line > 0 {
            out.push(' ');
            line += 1;
        }
        out.push_str(word);
        line += word.chars().count();
    }
    out
}

//! A lesson's HTML page. Each figure sits after the formula it shows (its first tag), with its
//! own "what to look at" beside it, and each matrix block after the formula its title names;
//! the steps come first as the stage's outline. Everything the terminal prints is on the
//! page: a formula appears as MathML and as the terminal's plain text. Figure numbers are the
//! run's (the terminal's list and the lessons' texts use them), and the table of contents
//! lists the figures in that order with where each one is.

use std::fmt::Write as _;

use super::{escape, math};
use crate::lesson::{Explanation, Figure, Formula, Lesson, LessonRun, TextBlock};

/// The stylesheet every page carries inline (a page is one self-contained file).
pub const STYLE: &str = include_str!("page.css");

/// Which page this is: its id (`lesson3`, `lesson3-mine`), recorded in the page so that no
/// other lesson's run overwrites it, and whether it belongs to a course folder whose
/// `../index.html` lists every lesson.
#[derive(Clone, Debug)]
pub struct PageInfo {
    /// The page's id: the lesson's id, with `-mine` for the learner's run.
    pub id: String,
    /// Whether to link `../index.html`, the course's contents.
    pub in_course: bool,
}

/// The `<meta>` name that records a page's id.
pub const PAGE_META: &str = "tutor-page";
/// The `<meta>` name that records a page's first picture (the contents page's thumbnail).
pub const PICTURE_META: &str = "tutor-picture";

/// A meta value written by [`head`], read back from a page: `meta(page, PAGE_META)`.
pub fn meta(page: &str, name: &str) -> Option<String> {
    let prefix = format!("<meta name=\"{name}\" content=\"");
    let start = page.find(&prefix)? + prefix.len();
    let len = page[start..].find('"')?;
    Some(
        page[start..start + len]
            .replace("&quot;", "\"")
            .replace("&lt;", "<")
            .replace("&gt;", ">")
            .replace("&amp;", "&"),
    )
}

/// The page's head and the opening of its body.
pub fn head(title: &str, metas: &[(&str, &str)]) -> String {
    let mut h = String::from("<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">");
    h.push_str("<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">");
    for (name, content) in metas {
        let _ = write!(h, "<meta name=\"{name}\" content=\"{}\">", escape(content));
    }
    let _ = write!(h, "<title>{}</title><style>{STYLE}</style></head><body><main>\n", escape(title));
    h
}

/// `text` escaped, with each `(N.M)` that is one of `tags` linked to its formula.
fn linked(text: &str, tags: &[&str]) -> String {
    let mut h = escape(text);
    for t in tags {
        h = h.replace(&format!("({t})"), &format!("<a href=\"#eq{t}\">({t})</a>"));
    }
    h
}

/// The formula a figure is placed after: its first tag that is one of the lesson's.
fn slot_of_figure(fig: &Figure, formulas: &[Formula]) -> Option<usize> {
    fig.tags.iter().find_map(|t| formulas.iter().position(|f| f.tag == *t))
}

/// The formula a block is placed after: the last `(N.M)` in its title that is one of the
/// lesson's.
fn slot_of_block(block: &TextBlock, formulas: &[Formula]) -> Option<usize> {
    formulas
        .iter()
        .enumerate()
        .filter_map(|(k, f)| block.title.rfind(&format!("({})", f.tag)).map(|at| (at, k)))
        .max()
        .map(|(_, k)| k)
}

/// The run's "what to look at", split into the items about one figure (they start with
/// `Figure N:` or the figure's file name), shown beside it without that prefix, and the rest.
fn split_look_for(items: &[String], figures: &[Figure]) -> (Vec<Vec<String>>, Vec<String>) {
    let mut per_figure = vec![Vec::new(); figures.len()];
    let mut general = Vec::new();
    'items: for item in items {
        for (k, fig) in figures.iter().enumerate() {
            for prefix in [format!("Figure {}:", k + 1), format!("{}:", fig.file)] {
                if let Some(rest) = item.strip_prefix(&prefix) {
                    per_figure[k].push(rest.trim().to_string());
                    continue 'items;
                }
            }
        }
        general.push(item.clone());
    }
    (per_figure, general)
}

/// The HTML page of a lesson run, as `tutor run` writes it into `out/<lesson>/index.html`.
pub fn lesson_page(lesson: &dyn Lesson, run: &LessonRun) -> String {
    lesson_page_with(lesson, run, &PageInfo { id: lesson.id().to_string(), in_course: false })
}

/// [`lesson_page`] for the page `info`.
pub fn lesson_page_with(lesson: &dyn Lesson, run: &LessonRun, info: &PageInfo) -> String {
    let ex: Explanation = lesson.explanation();
    let tags: Vec<&str> = ex.formulas.iter().map(|f| f.tag).collect();
    let look = super::look_for(lesson, &run.look_for);
    let (look_at_figure, look_general) = split_look_for(&look, &run.figures);
    let fig_slots: Vec<Option<usize>> = run.figures.iter().map(|f| slot_of_figure(f, ex.formulas)).collect();
    let block_slots: Vec<Option<usize>> = run.blocks.iter().map(|b| slot_of_block(b, ex.formulas)).collect();
    let title = format!("Lesson {}: {}", lesson.number(), lesson.title());
    let picture = run.figures.first().map(|f| f.file.as_str()).unwrap_or("");
    let mut h = head(&title, &[(PAGE_META, &info.id), (PICTURE_META, picture)]);
    if info.in_course {
        h.push_str("<p class=\"crumbs\"><a href=\"../index.html\">← All lessons</a></p>\n");
    }
    let _ =
        writeln!(h, "<h1>{}</h1>\n<p class=\"summary\">{}</p>", escape(&title), linked(ex.summary, &tags));

    let has_numbers = !run.numbers.is_empty();
    let loose_blocks = block_slots.iter().any(Option::is_none);
    let loose_figures = fig_slots.iter().any(Option::is_none);
    h.push_str("<nav class=\"toc\"><h2>On this page</h2><ol>\n<li><a href=\"#steps\">The stage, step by step</a></li>\n");
    h.push_str("<li><a href=\"#formulas\">Formulas and pictures</a><ol>\n");
    for (k, fig) in run.figures.iter().enumerate() {
        let place = match fig_slots[k] {
            Some(s) => format!("after ({})", ex.formulas[s].tag),
            None => "under More pictures".to_string(),
        };
        let _ = writeln!(
            h,
            "<li><a href=\"#fig{n}\">Figure {n}. {}</a> <span class=\"where\">{place}</span></li>",
            escape(&fig.title),
            n = k + 1
        );
    }
    h.push_str("</ol></li>\n");
    if !look_general.is_empty() {
        h.push_str("<li><a href=\"#look\">What to look at</a></li>\n");
    }
    h.push_str("<li><a href=\"#yourself\">Write it yourself</a></li>\n");
    if has_numbers {
        h.push_str("<li><a href=\"#numbers\">Key numbers</a></li>\n");
    }
    if loose_blocks {
        h.push_str("<li><a href=\"#blocks\">Matrices and tables</a></li>\n");
    }
    if loose_figures {
        h.push_str("<li><a href=\"#more\">More pictures</a></li>\n");
    }
    h.push_str("</ol></nav>\n");

    h.push_str("<h2 id=\"steps\">The stage, step by step</h2>\n<ol class=\"steps\">\n");
    for s in ex.steps {
        let _ = writeln!(h, "<li>{}</li>", linked(s, &tags));
    }
    h.push_str("</ol>\n<h2 id=\"formulas\">Formulas and pictures</h2>\n");
    for (slot, f) in ex.formulas.iter().enumerate() {
        h.push_str(&formula_html(f, &tags));
        for (k, fig) in run.figures.iter().enumerate().filter(|(k, _)| fig_slots[*k] == Some(slot)) {
            h.push_str(&figure_html(k + 1, fig, &look_at_figure[k], &tags));
        }
        for (block, _) in run.blocks.iter().zip(&block_slots).filter(|(_, s)| **s == Some(slot)) {
            h.push_str(&block_html(block, &tags));
        }
    }
    if !look_general.is_empty() {
        h.push_str("<h2 id=\"look\">What to look at</h2>\n<ul class=\"looks\">\n");
        for s in &look_general {
            let _ = writeln!(h, "<li>{}</li>", linked(s, &tags));
        }
        h.push_str("</ul>\n");
    }
    let exercise = lesson.exercise();
    let _ = writeln!(
        h,
        "<h2 id=\"yourself\">Write it yourself</h2>\n<p>In <code>{}</code>; <code>tutor check {id} --mine</code> checks it, <code>tutor run {id} --mine</code> draws it.</p>\n<ul>",
        escape(exercise.file),
        id = lesson.id()
    );
    for t in exercise.tasks {
        let _ = writeln!(h, "<li><code>{}</code>: {}</li>", escape(t.function), linked(t.what, &tags));
    }
    h.push_str("</ul>\n");
    if has_numbers {
        h.push_str("<h2 id=\"numbers\">Key numbers</h2>\n");
        h.push_str(&numbers_table(run.numbers.iter().map(|n| (&n.name, &n.value))));
    }
    if loose_blocks {
        h.push_str("<h2 id=\"blocks\">Matrices and tables</h2>\n");
        for (block, _) in run.blocks.iter().zip(&block_slots).filter(|(_, s)| s.is_none()) {
            h.push_str(&block_html(block, &tags));
        }
    }
    if loose_figures {
        h.push_str("<h2 id=\"more\">More pictures</h2>\n");
        for (k, fig) in run.figures.iter().enumerate().filter(|(k, _)| fig_slots[*k].is_none()) {
            h.push_str(&figure_html(k + 1, fig, &look_at_figure[k], &tags));
        }
    }
    h.push_str("</main></body></html>\n");
    h
}

/// A numbered formula: its tag, the MathML, what it means, and the terminal's plain text.
fn formula_html(f: &Formula, tags: &[&str]) -> String {
    format!(
        "<section class=\"formula\" id=\"eq{tag}\"><div class=\"eq\"><span class=\"tag\"><a href=\"#eq{tag}\">({tag})</a></span>{math}</div>\n\
         <p class=\"meaning\">{meaning}</p>\n<p class=\"plain\"><span class=\"label\">as text</span><code>{text}</code></p></section>\n",
        tag = f.tag,
        math = math::formula_html(f.tex, f.text),
        meaning = linked(f.meaning, tags),
        text = escape(f.text)
    )
}

/// Images up to this wide are shown at twice their size, pixels kept sharp.
const ZOOM_BELOW: u32 = 400;

fn figure_html(k: usize, fig: &Figure, look: &[String], tags: &[&str]) -> String {
    let (w, h) = match &fig.picture {
        crate::lesson::Picture::Png(img) => (img.width(), img.height()),
        crate::lesson::Picture::Gif(bytes) => gif_size(bytes),
    };
    let shows: Vec<String> = fig.tags.iter().map(|t| format!("<a href=\"#eq{t}\">({t})</a>")).collect();
    let mut s = format!("<figure id=\"fig{k}\"><h3>Figure {k}. {}", escape(&fig.title));
    if !shows.is_empty() {
        let _ = write!(s, "<span class=\"shows\">shows {}</span>", shows.join(" "));
    }
    let file = escape(&fig.file);
    let zoom = w > 0 && w <= ZOOM_BELOW;
    let (class, sw, sh) = if zoom { (" class=\"zoom\"", 2 * w, 2 * h) } else { ("", w, h) };
    let _ = write!(
        s,
        "</h3><div class=\"pic\"><a href=\"{file}\"><img src=\"{file}\" alt=\"{}\" width=\"{sw}\" height=\"{sh}\"{class}></a></div><figcaption>",
        escape(&fig.title)
    );
    let _ = write!(s, "<p>{}</p>", linked(&fig.caption, tags));
    for l in look {
        let _ = write!(s, "<p class=\"look\"><b>Look:</b> {}</p>", linked(l, tags));
    }
    if !fig.numbers.is_empty() {
        s.push_str(&numbers_table(fig.numbers.iter().map(|n| (&n.name, &n.value))));
    }
    let scale = if zoom { ", shown at twice its size" } else { "" };
    let _ = write!(s, "<p class=\"full\"><a href=\"{file}\">{file}</a>, {w} × {h} pixels{scale}</p>");
    s.push_str("</figcaption></figure>\n");
    s
}

/// The logical screen size of a GIF (bytes 6–9, little-endian).
fn gif_size(bytes: &[u8]) -> (u32, u32) {
    match bytes.get(6..10) {
        Some(b) => (u16::from_le_bytes([b[0], b[1]]) as u32, u16::from_le_bytes([b[2], b[3]]) as u32),
        None => (0, 0),
    }
}

fn block_html(block: &TextBlock, tags: &[&str]) -> String {
    format!(
        "<div class=\"block\"><h4>{}</h4><pre>{}</pre></div>\n",
        linked(&block.title, tags),
        escape(&block.body)
    )
}

fn numbers_table<'a>(rows: impl Iterator<Item = (&'a String, &'a String)>) -> String {
    let mut h = String::from("<table class=\"numbers\">");
    for (name, value) in rows {
        let _ = write!(h, "<tr><td>{}</td><td>{}</td></tr>", escape(name), escape(value));
    }
    h.push_str("</table>\n");
    h
}

//! A lesson's HTML page. Each figure sits after the formula it shows (its first tag), with its
//! own "what to look at" beside it, and each matrix block after the formula its title names;
//! the steps come first as the stage's outline. Everything the terminal prints is on the
//! page: a formula appears as MathML and as the terminal's plain text. Figure numbers are the
//! run's (the terminal's list and the lessons' texts use them), and the table of contents
//! lists the figures in that order with where each one is.

use std::fmt::Write as _;

use super::{escape, math};
use crate::lesson::{Explanation, Figure, Formula, Lesson, LessonRun, TextBlock};
use crate::t;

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
    let lang = escape(&crate::i18n::current().html_tag());
    let mut h = format!("<!DOCTYPE html>\n<html lang=\"{lang}\"><head><meta charset=\"utf-8\">");
    h.push_str("<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">");
    for (name, content) in metas {
        let _ = write!(h, "<meta name=\"{name}\" content=\"{}\">", escape(content));
    }
    let _ = write!(h, "<title>{}</title><style>{STYLE}</style></head><body><main>\n", escape(title));
    h
}

/// `text` escaped, with each `(N.M)` that is one of `tags` linked to its formula.
pub fn linked(text: &str, tags: &[&str]) -> String {
    let mut h = escape(text);
    for t in tags {
        h = h.replace(&format!("({t})"), &format!("<a href=\"#eq{t}\">({t})</a>"));
    }
    h
}

/// Where a figure goes on the page.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Place {
    /// No tags: a picture of the whole stage (the learner's comparison), near the top.
    Overview,
    /// After the lesson's formula with this index: the first of its tags that is one.
    After(usize),
    /// Its tags are all another lesson's: under "More pictures", at the end.
    More,
}

fn place_of(fig: &Figure, formulas: &[Formula]) -> Place {
    if fig.tags.is_empty() {
        return Place::Overview;
    }
    fig.tags.iter().find_map(|t| formulas.iter().position(|f| f.tag == *t)).map_or(Place::More, Place::After)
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
            for prefix in [t!("page-look-figure", number = k + 1), format!("{}:", fig.file)] {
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
    let places: Vec<Place> = run.figures.iter().map(|f| place_of(f, &ex.formulas)).collect();
    let block_slots: Vec<Option<usize>> = run.blocks.iter().map(|b| slot_of_block(b, &ex.formulas)).collect();
    let figures_at = |place: Place| {
        let mut h = String::new();
        for (k, fig) in run.figures.iter().enumerate().filter(|(k, _)| places[*k] == place) {
            h.push_str(&figure_html(k + 1, fig, &look_at_figure[k], &tags));
        }
        h
    };
    let title = t!("page-lesson-title", number = lesson.number(), title = lesson.title());
    let picture = run.figures.first().map(|f| f.file.as_str()).unwrap_or("");
    let mut h = head(&title, &[(PAGE_META, &info.id), (PICTURE_META, picture)]);
    if info.in_course {
        let _ =
            writeln!(h, "<p class=\"crumbs\"><a href=\"../index.html\">{}</a></p>", t!("page-all-lessons"));
    }
    let _ =
        writeln!(h, "<h1>{}</h1>\n<p class=\"summary\">{}</p>", escape(&title), linked(&ex.summary, &tags));
    let sections = Sections {
        overview: places.contains(&Place::Overview),
        look: !look_general.is_empty(),
        numbers: !run.numbers.is_empty(),
        blocks: block_slots.iter().any(Option::is_none),
        more: places.contains(&Place::More),
    };
    h.push_str(&toc(&sections, &run.figures, &places, &ex.formulas));
    let look_list = || {
        let items: String = look_general.iter().map(|s| format!("<li>{}</li>\n", linked(s, &tags))).collect();
        format!("<h2 id=\"look\">{}</h2>\n<ul class=\"looks\">\n{items}</ul>\n", t!("page-look"))
    };
    if sections.overview {
        let _ =
            writeln!(h, "<h2 id=\"overview\">{}</h2>\n{}", t!("page-overview"), figures_at(Place::Overview));
        // What to look at is about these pictures, then.
        if sections.look {
            h.push_str(&look_list());
        }
    }
    let _ = writeln!(h, "<h2 id=\"steps\">{}</h2>\n<ol class=\"steps\">", t!("page-steps"));
    for s in &ex.steps {
        let _ = writeln!(h, "<li>{}</li>", linked(s, &tags));
    }
    let _ = writeln!(h, "</ol>\n<h2 id=\"formulas\">{}</h2>", t!("page-formulas"));
    for (slot, f) in ex.formulas.iter().enumerate() {
        h.push_str(&formula_section(f, &tags));
        h.push_str(&figures_at(Place::After(slot)));
        for (block, _) in run.blocks.iter().zip(&block_slots).filter(|(_, s)| **s == Some(slot)) {
            h.push_str(&block_html(block, &tags));
        }
    }
    if sections.look && !sections.overview {
        h.push_str(&look_list());
    }
    let exercise = lesson.exercise();
    let _ = writeln!(
        h,
        "<h2 id=\"yourself\">{}</h2>\n<p>{}</p>\n<ul>",
        t!("page-yourself"),
        t!("page-yourself-where", file = escape(exercise.file), id = lesson.id())
    );
    for t in exercise.tasks {
        let _ = writeln!(
            h,
            "<li><code>{}</code>: {}</li>",
            escape(t.function),
            linked(&crate::i18n::localized(t.what), &tags)
        );
    }
    h.push_str("</ul>\n");
    if sections.numbers {
        let _ = writeln!(h, "<h2 id=\"numbers\">{}</h2>", t!("page-numbers"));
        h.push_str(&numbers_table(run.numbers.iter().map(|n| (&n.name, &n.value))));
    }
    if sections.blocks {
        let _ = writeln!(h, "<h2 id=\"blocks\">{}</h2>", t!("page-blocks"));
        for (block, _) in run.blocks.iter().zip(&block_slots).filter(|(_, s)| s.is_none()) {
            h.push_str(&block_html(block, &tags));
        }
    }
    if sections.more {
        let _ = writeln!(h, "<h2 id=\"more\">{}</h2>\n{}", t!("page-more"), figures_at(Place::More));
    }
    h.push_str("</main></body></html>\n");
    h
}

/// The optional sections a page has.
struct Sections {
    overview: bool,
    look: bool,
    numbers: bool,
    blocks: bool,
    more: bool,
}

/// The table of contents: the sections, and every figure in its own order with where it is.
fn toc(sections: &Sections, figures: &[Figure], places: &[Place], formulas: &[Formula]) -> String {
    let mut h = format!("<nav class=\"toc\"><h2>{}</h2><ol>\n", t!("page-toc"));
    let item = |id: &str, title: &str| format!("<li><a href=\"#{id}\">{title}</a></li>\n");
    if sections.overview {
        h.push_str(&item("overview", &t!("page-overview")));
        if sections.look {
            h.push_str(&item("look", &t!("page-look")));
        }
    }
    h.push_str(&item("steps", &t!("page-steps")));
    h.push_str(&item("formulas", &t!("page-formulas")));
    let _ = writeln!(h, "<li>{}<ol>", t!("page-toc-figures"));
    for (k, fig) in figures.iter().enumerate() {
        let place = match places[k] {
            Place::After(s) => t!("page-toc-after", tag = formulas[s].tag),
            Place::Overview => t!("page-toc-top"),
            Place::More => t!("page-toc-more"),
        };
        let _ = writeln!(
            h,
            "<li><a href=\"#fig{n}\">{} {}</a> <span class=\"where\">{place}</span></li>",
            t!("page-figure", number = k + 1),
            escape(&fig.title),
            n = k + 1
        );
    }
    h.push_str("</ol></li>\n");
    if sections.look && !sections.overview {
        h.push_str(&item("look", &t!("page-look")));
    }
    h.push_str(&item("yourself", &t!("page-yourself")));
    for (on, id, title) in [
        (sections.numbers, "numbers", "page-numbers"),
        (sections.blocks, "blocks", "page-blocks"),
        (sections.more, "more", "page-more"),
    ] {
        if on {
            h.push_str(&item(id, &t!(title)));
        }
    }
    h.push_str("</ol></nav>\n");
    h
}

/// A numbered formula: its tag, the MathML, what it means, and the terminal's plain text
/// (also the formulas of the live pages, `cargo xtask web`).
pub fn formula_section(f: &Formula, tags: &[&str]) -> String {
    format!(
        "<section class=\"formula\" id=\"eq{tag}\"><div class=\"eq\"><span class=\"tag\"><a href=\"#eq{tag}\">({tag})</a></span>{math}</div>\n\
         <p class=\"meaning\">{meaning}</p>\n<p class=\"plain\"><span class=\"label\">{as_text}</span><code>{text}</code></p></section>\n",
        as_text = t!("page-as-text"),
        tag = f.tag,
        math = math::formula_html(f.tex, f.text),
        meaning = linked(&f.meaning, tags),
        text = escape(f.text)
    )
}

fn figure_html(k: usize, fig: &Figure, look: &[String], tags: &[&str]) -> String {
    let (w, h) = match &fig.picture {
        crate::lesson::Picture::Png(img) => (img.width(), img.height()),
        crate::lesson::Picture::Gif(bytes) => gif_size(bytes),
    };
    let shows: Vec<String> = fig.tags.iter().map(|t| format!("<a href=\"#eq{t}\">({t})</a>")).collect();
    let mut s = format!("<figure id=\"fig{k}\"><h3>{} {}", t!("page-figure", number = k), escape(&fig.title));
    if !shows.is_empty() {
        let _ = write!(s, "<span class=\"shows\">{} {}</span>", t!("page-shows"), shows.join(" "));
    }
    // Shown at its own size or, in a narrower window, scaled down smoothly; never enlarged
    // (a figure's labels are drawn at the size they read best).
    let file = escape(&fig.file);
    let _ = write!(
        s,
        "</h3><div class=\"pic\"><a href=\"{file}\"><img src=\"{file}\" alt=\"{}\" width=\"{w}\" height=\"{h}\"></a></div><figcaption>",
        escape(&fig.title)
    );
    let _ = write!(s, "<p>{}</p>", linked(&fig.caption, tags));
    for l in look {
        let _ = write!(s, "<p class=\"look\"><b>{}</b> {}</p>", t!("page-look-label"), linked(l, tags));
    }
    if !fig.numbers.is_empty() {
        s.push_str(&numbers_table(fig.numbers.iter().map(|n| (&n.name, &n.value))));
    }
    let _ = write!(
        s,
        "<p class=\"full\"><a href=\"{file}\">{file}</a>, {}</p>",
        t!("page-pixels", width = w, height = h)
    );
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

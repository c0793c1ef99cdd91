//! The pages of the live site. Each lesson's text — summary, formulas (MathML, as `tutor run`'s
//! page has them), steps, what to look at, the exercise — comes from the lesson's own
//! `explanation()` and `exercise()`; around it go the live figures, which `tutor.js` draws
//! with the WebAssembly core.

use std::fmt::Write as _;

use tutor::lesson::Lesson;
use tutor::lessons;
use tutor::report::escape;
use tutor::report::page::{formula_section, linked, STYLE};

/// The page's stylesheet and script, the same for every page.
const CSS: &str = include_str!("../../web/site/tutor.css");
const JS: &str = include_str!("../../web/site/tutor.js");

/// A lesson's live figure: what it starts with and what it shows.
struct Live {
    /// The figure: `frame` (the picture alone), `scan` (lesson 2's pixel-by-pixel scan) or
    /// `error` (lesson 3's naive-vs-correct error map beside the picture).
    figure: &'static str,
    /// The shader it starts with.
    shader: &'static str,
    /// The model it starts with: "sphere" (`tutor render`'s scene) or "cube".
    model: &'static str,
    /// "correct" or "naive".
    interp: &'static str,
    /// What to do and to look at.
    caption: &'static str,
    /// The formulas it shows.
    tags: &'static [&'static str],
}

fn live(id: &str) -> Live {
    let (figure, shader, interp, caption, tags): (_, _, _, _, &'static [&'static str]) = match id {
        "lesson1" => ("frame", "normal", "correct", "Drag to turn the sphere (or use the arrow keys, as A/D in the course's framework): the model matrix (1.1) rotates it about y, the perspective divide and the viewport (1.6), (1.7) put it on the screen. Click a pixel to see its vertex stage and every step after it.", &["1.1", "1.6", "1.7"]),
        "lesson2" => ("scan", "normal", "correct", "The frame is drawn at 128×128 so that its pixels show. Click a pixel to pick the triangle that covers it, then step: the scan visits its bounding box (2.5) row by row from the bottom, and each pixel centre is tested with the three edge functions (2.1) and the top-left rule (2.3).", &["2.1", "2.3", "2.5"]),
        "lesson3" => ("error", "texture", "naive", "The cube's bricks in naive (3.1) or perspective-correct (3.2) interpolation; the map beside shows where the two differ. Each face is two triangles: the naive rows kink at their shared diagonal, and the error grows where a face turns away from the eye and w varies most across it. On the finely tessellated sphere (switch the model) the two nearly agree.", &["3.1", "3.2", "3.3"]),
        "lesson4" => ("frame", "phong", "correct", "Drag the light (switch the drag to 'light') and watch the highlight (4.3) follow the half vector (4.4); the exponent slider narrows or widens it.", &["4.1", "4.2", "4.3", "4.4"]),
        "lesson5" => ("frame", "texture", "correct", "The brick texture looked up at the interpolated uv (5.1), (5.2). Toggle naive interpolation to see the mortar lines bend; click a pixel for the texel it read.", &["5.1", "5.2"]),
        "lesson6" => ("frame", "bump", "correct", "The bumped normal as colour: kh and kn scale the height differences (6.2) that tilt the normal in the course's frame (6.3), (6.4).", &["6.2", "6.3", "6.4"]),
        "lesson8" => ("frame", "normal", "correct", "One sample per pixel, at its centre, is (8.1) with n = 1: drag to turn the sphere and watch the staircase along its silhouette, the jaggies that averaging N samples (8.2) smooths. The still figures of tutor run lesson8 compare 2×2 and 4×4 SSAA with MSAA.", &["8.1", "8.2"]),
        _ => ("frame", "displacement", "correct", "The point moved along the normal by kn·h (7.1) and shaded with the bumped normal; change kn and drag the light.", &["7.1"]),
    };
    let model = if figure == "error" { "cube" } else { "sphere" };
    Live { figure, shader, model, interp, caption, tags }
}

/// The page file of a lesson: `lesson3.html`.
fn page_name(lesson: &dyn Lesson) -> String {
    format!("{}.html", lesson.id())
}

/// Every page: `tutor.css`, `tutor.js`, `index.html` and one per lesson, as (file name, text).
pub fn pages() -> Vec<(String, String)> {
    let all = lessons::all();
    let mut files =
        vec![("tutor.css".to_string(), CSS.to_string()), ("tutor.js".to_string(), JS.to_string())];
    files.push(("index.html".into(), index(&all)));
    for lesson in &all {
        files.push((page_name(*lesson), lesson_page(*lesson, &all)));
    }
    files
}

/// `tutor-wasm.js`: the module as base64, for `tutor.js` to decode and instantiate.
pub fn wasm_script(base64: &str) -> String {
    format!("// The tutor's core, WebAssembly as base64 (written by `cargo xtask web`).\nwindow.TUTOR_WASM = \"{base64}\";\n")
}

fn head(title: &str) -> String {
    format!(
        "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\
         <meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\
         <title>{}</title><style>{STYLE}</style><link rel=\"stylesheet\" href=\"tutor.css\"></head><body>\n",
        escape(title)
    )
}

fn nav(all: &[&'static dyn Lesson], current: Option<&str>) -> String {
    let mut h = String::from("<nav><a href=\"index.html\">tutor</a>");
    for l in all {
        let here = if current == Some(l.id()) { " aria-current=\"page\"" } else { "" };
        let _ = write!(
            h,
            "<a href=\"{}\"{here} title=\"{}\">{}</a>",
            page_name(*l),
            escape(&l.title()),
            l.number()
        );
    }
    h.push_str("</nav>\n");
    h
}

/// Every formula of every lesson, tag → its page and plain text, for the trace's links.
fn formulas_json(all: &[&'static dyn Lesson]) -> String {
    let entries: Vec<String> = all
        .iter()
        .flat_map(|l| {
            l.explanation().formulas.into_iter().map(move |f| {
                format!("\"{}\":{{\"page\":\"{}\",\"text\":{}}}", f.tag, page_name(*l), json_string(f.text))
            })
        })
        .collect();
    format!("{{{}}}", entries.join(","))
}

/// `s` as a JSON string that is safe inside a `<script>` element (no `</script>` in it).
fn json_string(s: &str) -> String {
    serde_json::to_string(s).expect("a string serializes").replace('<', "\\u003c")
}

fn scripts(all: &[&'static dyn Lesson]) -> String {
    format!(
        "<script>window.TUTOR_FORMULAS = {};</script>\n<script src=\"tutor-wasm.js\"></script>\n\
         <script src=\"tutor.js\"></script>\n</body></html>\n",
        formulas_json(all)
    )
}

fn index(all: &[&'static dyn Lesson]) -> String {
    let mut h = head("tutor: the rasterization pipeline, live");
    h.push_str(&nav(all, None));
    h.push_str(
        "<main><h1>The rasterization pipeline, live</h1>\n<p>Seven lessons on one software \
         rasterizer — the same Rust code as <code>tutor render</code>, built for WebAssembly and \
         running in this page. Turn the model, switch the interpolation, drag the light and \
         click a pixel to follow it through every stage.</p>\n",
    );
    h.push_str(&live_html("index", &live("lesson4"), "frame", "lesson4.html"));
    h.push_str("<ol class=\"course\">\n");
    for l in all {
        let _ = writeln!(
            h,
            "<li><a href=\"{}\">Lesson {}: {}</a><p>{}</p></li>",
            page_name(*l),
            l.number(),
            escape(&l.title()),
            escape(&tutor::lesson::first_clause(&l.explanation().summary))
        );
    }
    h.push_str("</ol></main>\n");
    h.push_str(&scripts(all));
    h
}

/// The live figure's placeholder; `tutor.js` fills it in. Its tags link to the formulas on
/// `page` ("" for this one).
fn live_html(id: &str, live: &Live, figure: &str, page: &str) -> String {
    let tags: Vec<String> = live.tags.iter().map(|t| format!("<a href=\"{page}#eq{t}\">({t})</a>")).collect();
    format!(
        "<figure class=\"live\" id=\"live-{id}\" data-figure=\"{figure}\" data-shader=\"{}\" \
         data-interp=\"{}\" data-model=\"{}\"><div class=\"live-body\"><p class=\"loading\">Loading the rasterizer…</p></div>\
         <figcaption>{}<div class=\"tags\">Shows {}</div></figcaption></figure>\n",
        live.shader,
        live.interp,
        live.model,
        // On the lesson's own page the caption's tags link to its formulas, as `tutor run`'s do.
        if page.is_empty() { linked(live.caption, live.tags) } else { escape(live.caption) },
        tags.join(", ")
    )
}

fn lesson_page(lesson: &dyn Lesson, all: &[&'static dyn Lesson]) -> String {
    let ex = lesson.explanation();
    let tags: Vec<&str> = ex.formulas.iter().map(|f| f.tag).collect();
    let mut h = head(&format!("{}: {}", lesson.id(), lesson.title()));
    h.push_str(&nav(all, Some(lesson.id())));
    let _ = writeln!(
        h,
        "<main><h1>Lesson {}: {}</h1>\n<p class=\"summary\">{}</p>",
        lesson.number(),
        escape(&lesson.title()),
        linked(&ex.summary, &tags)
    );
    let l = live(lesson.id());
    h.push_str(&live_html(lesson.id(), &l, l.figure, ""));
    // The steps and the formulas as `tutor run`'s page has them (`report::page`).
    h.push_str("<h2 id=\"steps\">The stage, step by step</h2>\n<ol class=\"steps\">\n");
    for s in &ex.steps {
        let _ = writeln!(h, "<li>{}</li>", linked(s, &tags));
    }
    h.push_str("</ol>\n<h2 id=\"formulas\">Formulas</h2>\n");
    for f in &ex.formulas {
        h.push_str(&formula_section(f, &tags));
    }
    // The lesson's list is about the still figures of `tutor run`, which this page does not have.
    let _ = writeln!(
        h,
        "<h2>What to look at in the figures of <code>tutor run {}</code></h2>\n<ul>",
        lesson.id()
    );
    for s in &ex.look_for {
        let _ = writeln!(h, "<li>{}</li>", linked(s, &tags));
    }
    let exercise = lesson.exercise();
    let _ = writeln!(
        h,
        "</ul>\n<h2>Write it yourself</h2>\n<p>In <code>{}</code>; <code>tutor check {id} --mine</code> \
         checks it, <code>tutor run {id} --mine</code> draws it.</p>\n<ul>",
        escape(exercise.file),
        id = lesson.id()
    );
    for t in exercise.tasks {
        let _ = writeln!(h, "<li><code>{}</code>: {}</li>", escape(t.function), linked(t.what, &tags));
    }
    h.push_str("</ul></main>\n");
    h.push_str(&scripts(all));
    h
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_lesson_has_a_page_with_its_formulas_and_a_live_figure() {
        let pages = pages();
        for lesson in lessons::all() {
            let (_, page) = pages.iter().find(|(name, _)| *name == page_name(lesson)).unwrap();
            for f in lesson.explanation().formulas {
                assert!(page.contains(&format!("id=\"eq{}\"", f.tag)), "{} lacks ({})", lesson.id(), f.tag);
            }
            assert!(page.contains("class=\"live\""), "{} has no live figure", lesson.id());
            assert!(page.contains("<math"), "{} has no MathML", lesson.id());
        }
    }

    #[test]
    fn the_live_figures_show_formulas_of_their_own_lesson() {
        for lesson in lessons::all() {
            let tags: Vec<&str> = lesson.explanation().formulas.iter().map(|f| f.tag).collect();
            for t in live(lesson.id()).tags {
                assert!(tags.contains(t), "{}'s figure names ({t}), which is not on its page", lesson.id());
            }
        }
    }

    #[test]
    fn formula_text_is_escaped_for_a_script_element() {
        assert_eq!(json_string("a\"b</script>"), "\"a\\\"b\\u003c/script>\"");
    }
}

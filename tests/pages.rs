//! The lesson pages and the course's contents as a reader meets them: each figure after the
//! formula it shows, with its own "what to look at"; formulas as MathML with true minus signs
//! and the terminal's text; `tutor run all` writing DIR/index.html that links every lesson;
//! no page overwriting another's; and flags a lesson would not read refused.

use std::path::PathBuf;
use std::process::{Command, Output};

use tutor::lesson::{Explanation, Figure, Formula, Lesson, LessonRun, Number, RunContext, TextBlock};
use tutor::report::{self, PageInfo};
use tutor::{lessons, Checkpoint};

fn scratch(name: &str) -> PathBuf {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("pages").join(name);
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

fn tutor(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_tutor")).args(args).output().expect("tutor runs")
}

/// A lesson with three formulas, for pages whose layout the test knows.
struct Sample;

fn formulas() -> Vec<Formula> {
    let f = |tag, text, tex, meaning: &str| Formula { tag, text, tex, meaning: meaning.into() };
    vec![
        f("9.1", "a = b − c", "a = b - c", "The first."),
        f("9.2", "d = e·f", r"d = e\,f", "The second."),
        f("9.3", "g = h / i", r"g = \frac{h}{i}", "The third."),
    ]
}

impl Lesson for Sample {
    fn id(&self) -> &'static str {
        "lesson9"
    }
    fn name(&self) -> &'static str {
        "sample"
    }
    fn title(&self) -> String {
        "A sample".into()
    }
    fn explanation(&self) -> Explanation {
        Explanation {
            summary: "A sample lesson: three formulas.".into(),
            steps: vec!["Apply (9.1), then (9.3).".into()],
            formulas: formulas(),
            look_for: vec![
                "Figure 2: the thing to see in figure 2.".into(),
                "sample_c.png: the thing to see in figure 3.".into(),
                "Something about the whole run.".into(),
            ],
        }
    }
    fn run(&self, _: &RunContext) -> anyhow::Result<LessonRun> {
        let picture = |w: u32| image::RgbaImage::from_pixel(w, 40, image::Rgba([200, 60, 60, 255]));
        let figure = |file: &str, tags: &[&'static str], w: u32| {
            Figure::png(
                file,
                format!("Picture {file}"),
                format!("Caption of {file}."),
                tags,
                vec![],
                picture(w),
            )
        };
        Ok(LessonRun {
            figures: vec![
                figure("sample_a.png", &["9.3", "9.1"], 900),
                figure("sample_b.png", &["9.1"], 120),
                figure("sample_c.png", &["9.2"], 600),
                figure("sample_d.png", &["3.2"], 600),
                figure("sample_e.png", &[], 600),
            ],
            numbers: vec![Number::new("answer", 42)],
            blocks: vec![
                TextBlock { title: "The product (9.1) and its check (9.2)".into(), body: "[ 1 0 ]".into() },
                TextBlock { title: "A table of its own".into(), body: "x y".into() },
            ],
            look_for: vec![],
        })
    }
    fn checkpoints(&self) -> Vec<Checkpoint> {
        vec![]
    }
    fn exercise(&self) -> tutor::practice::Exercise {
        lessons::find("lesson5").unwrap().exercise()
    }
}

fn sample_page() -> String {
    report::lesson_page(&Sample, &Sample.run(&RunContext::default()).unwrap())
}

/// Where `needle` first is on `page`, failing with the needle when it is not there.
fn at(page: &str, needle: &str) -> usize {
    page.find(needle).unwrap_or_else(|| panic!("{needle:?} is not on the page"))
}

#[test]
fn a_figure_sits_after_the_formula_of_its_first_tag_and_one_without_tags_at_the_top() {
    let page = sample_page();
    let (eq1, eq2, eq3) = (at(&page, "id=\"eq9.1\""), at(&page, "id=\"eq9.2\""), at(&page, "id=\"eq9.3\""));
    // Figure 1's first tag is 9.3: after the last formula, though it also shows 9.1.
    assert!(at(&page, "<figure id=\"fig1\"") > eq3);
    assert!((eq1..eq2).contains(&at(&page, "<figure id=\"fig2\"")));
    assert!((eq2..eq3).contains(&at(&page, "<figure id=\"fig3\"")));
    // A tag of another lesson places nothing: figure 4 is under "More pictures", last.
    assert!(at(&page, "<figure id=\"fig4\"") > at(&page, "id=\"more\""));
    assert!(at(&page, "id=\"more\"") > at(&page, "<figure id=\"fig1\""));
    // Without tags it pictures the whole stage (the learner's comparison): at the top, with
    // the list of what to look at, before the steps.
    let top = at(&page, "id=\"overview\"");
    assert!(
        top < at(&page, "<figure id=\"fig5\"") && at(&page, "<figure id=\"fig5\"") < at(&page, "id=\"look\"")
    );
    assert!(at(&page, "id=\"look\"") < at(&page, "id=\"steps\""));
    assert!(page.contains("Figure 5. Picture sample_e.png</a> <span class=\"where\">at the top</span>"));
    // The contents lists the figures in their own order, saying where each is.
    assert!(page.contains("Figure 1. Picture sample_a.png</a> <span class=\"where\">after (9.3)</span>"));
    assert!(
        page.contains("Figure 4. Picture sample_d.png</a> <span class=\"where\">under More pictures</span>")
    );
}

#[test]
fn what_to_look_at_in_a_figure_is_shown_beside_it_and_the_rest_in_the_list() {
    let page = sample_page();
    let fig2 = at(&page, "<figure id=\"fig2\"");
    let fig2_end = fig2 + page[fig2..].find("</figure>").unwrap();
    assert!((fig2..fig2_end).contains(&at(&page, "<b>Look:</b> the thing to see in figure 2.")));
    let fig3 = at(&page, "<figure id=\"fig3\"");
    assert!(
        page[fig3..].starts_with("<figure id=\"fig3\"")
            && page[fig3..].contains("the thing to see in figure 3.")
    );
    let list = at(&page, "id=\"look\"");
    let list = &page[list..list + page[list..].find("</ul>").unwrap()];
    assert!(list.contains("<li>Something about the whole run.</li>"), "{list}");
    assert!(!list.contains("the thing to see in figure 2"), "shown once, beside its figure: {list}");
}

#[test]
fn a_block_sits_after_the_formula_its_title_names_last() {
    let page = sample_page();
    let block = at(&page, "<h4>The product");
    assert!((at(&page, "id=\"eq9.2\"")..at(&page, "id=\"eq9.3\"")).contains(&block));
    assert!(at(&page, "<h4>A table of its own") > at(&page, "id=\"blocks\""));
}

#[test]
fn images_are_shown_at_most_at_their_own_size_and_scale_down_smoothly() {
    let page = sample_page();
    for (file, w) in [("sample_a.png", 900), ("sample_b.png", 120)] {
        let img = format!("<img src=\"{file}\" alt=\"Picture {file}\" width=\"{w}\" height=\"40\">");
        assert!(page.contains(&img), "{img}");
        assert!(
            page.contains(&format!("<a href=\"{file}\">{file}</a>, {w} × 40 pixels")),
            "the full size is a click away"
        );
    }
    // Scaled down to the window, never up, never with sharp (pixelated) resampling.
    let css = report::page::STYLE;
    assert!(!css.contains("pixelated"), "{css}");
    assert!(css.contains(".pic img{display:block;max-width:100%;height:auto;"), "{css}");
}

#[test]
fn formulas_are_mathml_in_a_math_font_with_true_minus_signs() {
    let page = sample_page();
    assert!(page.contains("<mo>\u{2212}</mo>"), "b − c has U+2212");
    // The Debian packages fonts-lmodern and fonts-stix bring the second and third; the fourth
    // comes with fonts-dejavu-extra; `math` is the browser's own.
    let fonts = "\"STIX Two Math\",\"Latin Modern Math\",\"STIX Math\",\"DejaVu Math TeX Gyre\",math;";
    assert!(report::page::STYLE.contains(&format!("math{{font-family:{fonts}")));
    assert!(page.contains("<code>a = b − c</code>"), "the terminal's text is on the page too");
}

/// `html` without its tags (entities stay as they are).
fn without_tags(html: &str) -> String {
    let mut text = String::new();
    let mut in_tag = false;
    for c in html.chars() {
        match c {
            '<' => in_tag = true,
            '>' => in_tag = false,
            c if !in_tag => text.push(c),
            _ => {}
        }
    }
    text
}

/// The text of every `<math>` element on `page`.
fn math_texts(page: &str) -> Vec<String> {
    page.split("<math")
        .skip(1)
        .map(|m| without_tags(&format!("<math{}", &m[..m.find("</math>").unwrap()])))
        .collect()
}

#[test]
fn every_lessons_formulas_convert_and_say_what_the_terminal_says() {
    for l in lessons::all() {
        let page = report::lesson_page(l, &LessonRun::default());
        for f in l.explanation().formulas {
            assert!(report::math::converts(f.tex), "{} ({}) does not convert: {}", l.id(), f.tag, f.tex);
            assert!(
                page.contains(&format!("<code>{}</code>", report::escape(f.text))),
                "{} ({}): text",
                l.id(),
                f.tag
            );
            assert!(
                without_tags(&page).contains(&report::escape(&f.meaning)),
                "{} ({}): meaning",
                l.id(),
                f.tag
            );
        }
        let texts = math_texts(&page);
        assert!(texts.len() >= l.explanation().formulas.len(), "{}: {} math elements", l.id(), texts.len());
        for t in texts {
            assert!(!t.contains('-'), "{}: an ASCII minus in {t}", l.id());
            assert!(!t.contains("PARSE ERROR"), "{}: {t}", l.id());
        }
        assert!(!page.contains("<merror"), "{}", l.id());
    }
}

#[test]
fn a_page_is_never_overwritten_by_another_lessons() {
    let dir = scratch("claim");
    let run = Sample.run(&RunContext::default()).unwrap();
    let info = |id: &str| PageInfo { id: id.into(), in_course: false };
    report::write_lesson_as(&dir, &Sample, &run, &info("lesson9")).unwrap();
    let before = std::fs::read_to_string(dir.join("index.html")).unwrap();
    // The same page again is fine; another id is refused before anything is written.
    report::write_lesson_as(&dir, &Sample, &run, &info("lesson9")).unwrap();
    std::fs::remove_file(dir.join("sample_a.png")).unwrap();
    let e = report::write_lesson_as(&dir, &Sample, &run, &info("lesson9-mine")).unwrap_err().to_string();
    assert!(e.contains("is lesson9's page") && e.contains("--out"), "{e}");
    assert_eq!(std::fs::read_to_string(dir.join("index.html")).unwrap(), before);
    assert!(!dir.join("sample_a.png").exists(), "nothing written");
    let e = report::write_contents(&dir).unwrap_err().to_string();
    assert!(e.contains("is lesson9's page") && e.contains("course's contents"), "{e}");
}

#[test]
fn a_lesson_run_into_the_course_folder_is_refused_and_changes_nothing() {
    let dir = scratch("into_contents");
    let contents = report::write_contents(&dir).unwrap();
    let before = std::fs::read_to_string(&contents).unwrap();
    let o = tutor(&["run", "lesson2", "--out", dir.to_str().unwrap()]);
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(!o.status.success());
    assert!(
        err.starts_with("error: ") && err.contains("the course's contents") && err.contains("lesson2"),
        "{err}"
    );
    assert_eq!(std::fs::read_to_string(&contents).unwrap(), before);
    assert_eq!(std::fs::read_dir(&dir).unwrap().count(), 1, "only the contents is there");
}

#[test]
fn run_all_writes_the_contents_linking_every_lesson_and_notes_unused_flags() {
    let dir = scratch("run_all");
    let texture = tutor::lesson::assets_dir().join("checker.png");
    let o = tutor(&["run", "all", "--out", dir.to_str().unwrap(), "--texture", texture.to_str().unwrap()]);
    let out = String::from_utf8_lossy(&o.stdout);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let contents = std::fs::read_to_string(dir.join("index.html")).unwrap();
    for l in lessons::all() {
        let page = std::fs::read_to_string(dir.join(l.id()).join("index.html")).unwrap();
        assert!(page.contains(&format!("<meta name=\"tutor-page\" content=\"{}\">", l.id())));
        assert!(page.contains("<a href=\"../index.html\">"), "{} links the contents", l.id());
        assert!(contents.contains(&format!("<a href=\"{}/index.html\">", l.id())), "{}", l.id());
        assert!(contents.contains(&report::escape(&l.title())), "{}", l.id());
        let line = l.in_one_line();
        assert!(
            line.len() > 20 && line.ends_with('.') && contents.contains(&report::escape(&line)),
            "{line}"
        );
        // Its first picture is the thumbnail, and is there.
        let picture = report::page::meta(&page, "tutor-picture").unwrap();
        assert!(
            contents.contains(&format!("src=\"{}/{picture}\"", l.id()))
                && dir.join(l.id()).join(&picture).is_file()
        );
    }
    // Lesson 2 draws its own triangles: it runs without --texture, and says so.
    assert!(out.contains("note: lesson2 does not use --texture"), "{out}");
    assert!(!out.contains("note: lesson5"), "{out}");
    assert!(out.contains(&format!("{}", dir.join("index.html").display())), "{out}");
}

#[test]
fn lesson2_draws_its_depth_figures_with_the_model_and_fails_on_a_missing_one() {
    let dir = scratch("lesson2_model");
    let out = dir.join("o");
    let o = tutor(&["run", "2", "--model", "no/such/cow.obj", "--out", out.to_str().unwrap()]);
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(!o.status.success());
    assert!(err.contains("cow.obj"), "{err}");
    assert!(!out.exists(), "no output");
}

#[test]
fn help_points_at_the_readmes_section_on_the_scene_format() {
    let readme =
        std::fs::read_to_string(PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("README.md")).unwrap();
    let section = "Your own triangles: the clip-space scene format";
    assert!(readme.contains(&format!("## {section}")));
    for cmd in ["run", "raster"] {
        let help = String::from_utf8_lossy(&tutor(&[cmd, "--help"]).stdout).into_owned();
        assert!(help.contains(section), "tutor {cmd} --help: {help}");
        assert!(!help.contains("CONVENTIONS.md"), "tutor {cmd} --help: {help}");
    }
}

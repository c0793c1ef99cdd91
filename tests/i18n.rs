//! The tutor in more than one language: the catalogue is complete in every language with the
//! same placeholders, the Chinese follows the glossary, the label fonts draw every character
//! the catalogue uses, the language is chosen by --lang, TUTOR_LANG, then the locale, and
//! `--lang zh` answers in Chinese.

use std::collections::{BTreeMap, BTreeSet};
use std::path::PathBuf;
use std::process::{Command, Output};

use tutor::i18n::{self, Entry, Lang};

fn zh() -> Lang {
    Lang::from_code("zh").expect("the catalogue has Chinese")
}

fn by_id(lang: Lang) -> BTreeMap<String, Entry> {
    i18n::entries(lang).into_iter().map(|e| (e.id.clone(), e)).collect()
}

#[test]
fn the_catalogue_files_parse_without_errors() {
    assert_eq!(i18n::syntax_errors(), Vec::<String>::new());
    assert!(i18n::entries(Lang::ENGLISH).len() > 100, "the English catalogue is nearly empty");
}

#[test]
fn every_message_exists_in_every_language() {
    let english: BTreeSet<String> = by_id(Lang::ENGLISH).into_keys().collect();
    for lang in Lang::all() {
        let theirs: BTreeSet<String> = by_id(lang).into_keys().collect();
        let only_english: Vec<_> = english.difference(&theirs).collect();
        let only_theirs: Vec<_> = theirs.difference(&english).collect();
        assert!(only_english.is_empty(), "{} lacks: {only_english:?}", lang.code());
        assert!(only_theirs.is_empty(), "only {} has: {only_theirs:?}", lang.code());
    }
}

#[test]
fn a_message_has_the_same_placeholders_in_every_language() {
    let english = by_id(Lang::ENGLISH);
    for lang in Lang::all() {
        for (id, e) in by_id(lang) {
            let Some(en) = english.get(&id) else { continue };
            assert_eq!(e.placeholders, en.placeholders, "{id}: {} and en differ", lang.code());
        }
    }
}

#[test]
fn every_message_has_one_id_in_its_language() {
    for lang in Lang::all() {
        let mut seen = BTreeSet::new();
        for e in i18n::entries(lang) {
            assert!(seen.insert(e.id.clone()), "{}/{}: {} twice", lang.code(), e.file, e.id);
        }
    }
}

#[test]
fn every_help_text_has_a_message_and_the_english_one_says_what_the_doc_comment_says() {
    let mut cmd = tutor::cli::command();
    let texts = i18n::help::keys_and_texts(&mut cmd);
    assert!(texts.len() > 40, "only {} help texts found", texts.len());
    let english = by_id(Lang::ENGLISH);
    for (key, doc) in &texts {
        let en = english.get(key).unwrap_or_else(|| panic!("no message {key} (its text: {doc})"));
        assert_eq!(
            i18n::text_in(Lang::ENGLISH, key, &[]),
            *doc,
            "{key} ({}) differs from the doc comment",
            en.file
        );
    }
}

#[test]
fn a_missing_message_falls_back_to_english_then_to_its_key() {
    assert_eq!(i18n::text_in(zh(), "no-such-message", &[]), "no-such-message");
    let read = i18n::text_in(zh(), "error-read", &[("path", "a.obj".into()), ("cause", "gone".into())]);
    assert_eq!(read, "无法读取 a.obj：gone");
    let en =
        i18n::text_in(Lang::ENGLISH, "error-read", &[("path", "a.obj".into()), ("cause", "gone".into())]);
    assert_eq!(en, "cannot read a.obj: gone");
    assert_eq!(zh().html_tag(), "zh-CN");
    assert_eq!(Lang::ENGLISH.html_tag(), "en");
}

// --- The glossary ---

/// (Chinese term, English forms) from the table of i18n/glossary.md.
fn glossary() -> Vec<(String, Vec<String>)> {
    let text = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/i18n/glossary.md")).unwrap();
    text.lines()
        .filter(|l| l.starts_with("| ") && !l.starts_with("| 中文") && !l.starts_with("| ---"))
        .map(|l| {
            let cells: Vec<&str> = l.trim_matches('|').split('|').map(str::trim).collect();
            let term = cells[0].split('（').next().unwrap().trim().to_string();
            let forms = cells[2].split(" / ").map(|f| f.trim().to_lowercase()).collect();
            (term, forms)
        })
        .collect()
}

/// `text` without its code spans (`interpolation` is a lesson's name, not the term).
fn without_code(text: &str) -> String {
    text.split('`').step_by(2).collect::<Vec<_>>().join(" ")
}

/// Whether `form` occurs in `text` (lowercase) as a phrase: not inside a longer word.
fn has_phrase(text: &str, form: &str) -> bool {
    let word = |c: Option<char>| c.is_some_and(|c| c.is_alphanumeric());
    text.match_indices(form)
        .any(|(at, _)| !word(text[..at].chars().next_back()) && !word(text[at + form.len()..].chars().next()))
}

#[test]
fn the_glossary_has_the_courses_terms() {
    let terms: Vec<String> = glossary().into_iter().map(|(t, _)| t).collect();
    for t in [
        "视口变换",
        "投影变换",
        "重心坐标",
        "透视校正插值",
        "深度缓冲",
        "法线",
        "切线空间",
        "凹凸贴图",
        "位移贴图",
        "纹理映射",
        "双线性插值",
        "光栅化",
        "左上规则",
        "半程向量",
        "环境光",
        "漫反射",
        "高光",
        "超采样",
        "反走样",
    ] {
        assert!(terms.iter().any(|x| x == t), "the glossary has no row for {t}");
    }
}

#[test]
fn chinese_messages_use_the_glossary_term_where_english_uses_the_english_one() {
    let english = by_id(Lang::ENGLISH);
    let chinese = by_id(zh());
    let mut wrong = Vec::new();
    for (term, forms) in glossary() {
        for (id, en) in &english {
            let text = without_code(&en.text.to_lowercase());
            if let Some(form) = forms.iter().find(|f| has_phrase(&text, f)) {
                let zh_text = chinese.get(id).map(|e| e.text.as_str()).unwrap_or("");
                if !zh_text.contains(&term) {
                    wrong.push(format!("{id}: English says '{form}', Chinese lacks {term}: {zh_text}"));
                }
            }
        }
    }
    assert!(wrong.is_empty(), "{}", wrong.join("\n"));
}

// --- Chinese in images ---

#[test]
fn every_character_of_the_catalogue_has_a_glyph_in_the_label_fonts() {
    for lang in Lang::all() {
        for e in i18n::entries(lang) {
            let missing: String =
                e.text.chars().filter(|c| !c.is_control() && !tutor::text::has_glyph(*c)).collect();
            assert!(
                missing.is_empty(),
                "{}/{} {}: no glyph for {missing:?}; run python3 tools/make_cjk_font.py",
                lang.code(),
                e.file,
                e.id
            );
        }
    }
}

#[test]
fn every_glossary_term_has_its_glyphs() {
    for (term, _) in glossary() {
        let missing: String = term.chars().filter(|c| !tutor::text::has_glyph(*c)).collect();
        assert!(missing.is_empty(), "{term}: no glyph for {missing:?}; run python3 tools/make_cjk_font.py");
    }
}

#[test]
fn the_cjk_subset_is_small_and_has_its_licence_beside_it() {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("assets/fonts");
    let size = std::fs::metadata(dir.join("NotoSansSC-tutor.otf")).unwrap().len();
    assert!(size < 300_000, "the subset is {size} bytes");
    let licence = std::fs::read_to_string(dir.join("OFL.txt")).unwrap();
    assert!(licence.contains("SIL OPEN FONT LICENSE Version 1.1"));
}

/// The columns of `img` with ink (alpha over 128) in rows y0..y1.
fn inked_columns(img: &tiny_skia::Pixmap, y0: u32, y1: u32) -> Vec<u32> {
    (0..img.width()).filter(|&x| (y0..y1).any(|y| img.pixel(x, y).unwrap().alpha() > 128)).collect()
}

#[test]
fn chinese_labels_are_drawn_with_ink_where_measure_says() {
    let label = "视口变换 α = 0.31 深度缓冲";
    let (w, h) = tutor::text::measure(label, 24.0);
    let mut img = tiny_skia::Pixmap::new(420, 90).unwrap();
    img.fill(tiny_skia::Color::WHITE);
    tutor::text::draw_text(&mut img, 10.0, 10.0, label, 24.0, [0, 0, 0, 255]);
    tutor::text::draw_text(&mut img, 10.0, 50.0, "重心坐标 (α, β, γ) = (⅓, ⅓, ⅓)", 24.0, [200, 30, 30, 255]);
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("i18n");
    std::fs::create_dir_all(&dir).unwrap();
    img.save_png(dir.join("chinese_labels.png")).unwrap();
    // Ink: dark pixels on the white page, in the first line's rows.
    let dark: Vec<u32> = (0..img.width())
        .filter(|&x| (10..10 + h as u32).any(|y| img.pixel(x, y).unwrap().red() < 100))
        .collect();
    let (first, last) = (dark[0], *dark.last().unwrap());
    assert!((first as f32 - 10.0).abs() <= 3.0, "ink starts at {first}");
    assert!((last as f32 - (10.0 + w)).abs() <= 4.0, "ink ends at {last}, measure says {}", 10.0 + w);
    // 视 alone: a Chinese glyph as wide as about one em, not an empty box.
    let mut one = tiny_skia::Pixmap::new(60, 40).unwrap();
    tutor::text::draw_text(&mut one, 5.0, 5.0, "视", 24.0, [0, 0, 0, 255]);
    let cols = inked_columns(&one, 0, 40);
    let width = cols.last().unwrap() - cols[0] + 1;
    assert!((15..=21).contains(&width), "视 is {width} px wide at 24 px");
    // Its advance is one em of DejaVu at 24 px (ab_glyph's 24 px is DejaVu's ascent − descent,
    // 2384 of its 2048 units an em).
    let em = 24.0 * 2048.0 / 2384.0;
    assert!((tutor::text::measure("视", 24.0).0 - em).abs() < 0.5, "{}", tutor::text::measure("视", 24.0).0);
}

// --- Choosing the language ---

fn env_of<'a>(pairs: &'a [(&'a str, &'a str)]) -> impl Fn(&str) -> Option<String> + 'a {
    move |name| pairs.iter().find(|(k, _)| *k == name).map(|(_, v)| v.to_string())
}

#[test]
fn the_flag_comes_before_tutor_lang_and_tutor_lang_before_the_locale() {
    let env = [("TUTOR_LANG", "en"), ("LC_ALL", "zh_CN.UTF-8")];
    assert_eq!(i18n::choose(Some("zh"), &env_of(&env)), Ok(zh()));
    assert_eq!(i18n::choose(None, &env_of(&env)), Ok(Lang::ENGLISH));
    let env = [("TUTOR_LANG", "zh"), ("LANG", "en_US.UTF-8")];
    assert_eq!(i18n::choose(None, &env_of(&env)), Ok(zh()));
    assert_eq!(i18n::choose(Some("en"), &env_of(&env)), Ok(Lang::ENGLISH));
}

#[test]
fn lc_all_comes_before_lc_messages_and_lc_messages_before_lang() {
    let all = [("LC_ALL", "zh_CN.UTF-8"), ("LC_MESSAGES", "en_US.UTF-8"), ("LANG", "en_US.UTF-8")];
    assert_eq!(i18n::choose(None, &env_of(&all)), Ok(zh()));
    let messages = [("LC_ALL", "C"), ("LC_MESSAGES", "zh_CN.UTF-8")];
    assert_eq!(i18n::choose(None, &env_of(&messages)), Ok(Lang::ENGLISH), "LC_ALL=C decides");
    let messages = [("LC_MESSAGES", "zh_TW"), ("LANG", "en_GB.UTF-8")];
    assert_eq!(i18n::choose(None, &env_of(&messages)), Ok(zh()));
    let lang = [("LC_ALL", ""), ("LANG", "zh_CN.GB18030")];
    assert_eq!(i18n::choose(None, &env_of(&lang)), Ok(zh()), "an empty LC_ALL is not set");
}

#[test]
fn a_locale_of_another_language_or_none_is_english() {
    assert_eq!(i18n::choose(None, &env_of(&[("LANG", "fr_FR.UTF-8")])), Ok(Lang::ENGLISH));
    assert_eq!(i18n::choose(None, &env_of(&[("LANG", "zhx")])), Ok(Lang::ENGLISH));
    assert_eq!(i18n::choose(None, &env_of(&[])), Ok(Lang::ENGLISH));
}

#[test]
fn region_forms_of_a_language_are_accepted() {
    for v in ["zh", "zh-CN", "zh_CN", "ZH-Hans"] {
        assert_eq!(i18n::choose(Some(v), &env_of(&[])), Ok(zh()), "{v}");
    }
}

#[test]
fn an_unknown_language_names_where_it_came_from_and_the_languages() {
    let err = i18n::choose(Some("fr"), &env_of(&[])).unwrap_err();
    assert_eq!(err, "--lang 'fr' is not a language of the tutor; choose one of: en, zh");
    let err = i18n::choose(None, &env_of(&[("TUTOR_LANG", "klingon")])).unwrap_err();
    assert_eq!(err, "TUTOR_LANG 'klingon' is not a language of the tutor; choose one of: en, zh");
}

#[test]
fn the_flag_is_found_in_either_spelling_and_not_after_a_double_dash() {
    let args = |v: &[&str]| v.iter().map(Into::into).collect::<Vec<std::ffi::OsString>>();
    assert_eq!(i18n::flag_in_args(&args(&["tutor", "list", "--lang", "zh"])).as_deref(), Some("zh"));
    assert_eq!(i18n::flag_in_args(&args(&["tutor", "--lang=en", "list"])).as_deref(), Some("en"));
    assert_eq!(i18n::flag_in_args(&args(&["tutor", "list", "--", "--lang", "zh"])), None);
    assert_eq!(i18n::flag_in_args(&args(&["tutor", "list", "--lang"])), None);
}

// --- The command line in Chinese ---

fn tutor(args: &[&str], env: &[(&str, &str)]) -> Output {
    let mut cmd = Command::new(env!("CARGO_BIN_EXE_tutor"));
    cmd.args(args)
        .env_remove("TUTOR_LANG")
        .env_remove("LC_ALL")
        .env_remove("LC_MESSAGES")
        .env("LANG", "C.UTF-8");
    for (k, v) in env {
        cmd.env(k, v);
    }
    cmd.output().expect("tutor runs")
}

fn out(o: &Output) -> String {
    String::from_utf8_lossy(&o.stdout).into_owned()
}

fn err(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

#[test]
fn help_in_chinese_has_chinese_headings_and_texts() {
    let o = tutor(&["--lang", "zh", "--help"], &[]);
    assert!(o.status.success());
    let help = out(&o);
    assert!(help.contains("用法：tutor [OPTIONS] <命令>"), "{help}");
    assert!(help.contains("  list     列出各课及其标题"), "{help}");
    assert!(help.contains("  -h, --help               打印帮助"), "{help}");
    assert!(!help.contains("Usage:") && !help.contains("Print help"), "{help}");
    let run = out(&tutor(&["run", "--help"], &[("TUTOR_LANG", "zh")]));
    assert!(run.contains("渲染图的尺寸，如 640x480（每边 1 到 8192）"), "{run}");
    let diff = out(&tutor(&["diff", "--help"], &[("LANG", "zh_CN.UTF-8")]));
    assert!(diff.contains("[默认：8]"), "{diff}");
}

#[test]
fn help_in_english_is_clap_s_own() {
    let help = out(&tutor(&["--help"], &[]));
    assert!(help.contains("Usage: tutor [OPTIONS] <COMMAND>"), "{help}");
    assert!(help.contains("  -h, --help               Print help"), "{help}");
}

#[test]
fn list_in_chinese_has_chinese_headings() {
    let o = tutor(&["list", "--lang", "zh"], &[("TUTOR_STATE", "/nonexistent/progress.json")]);
    assert!(o.status.success(), "{}", err(&o));
    let lines: Vec<String> = out(&o).lines().map(String::from).collect();
    assert!(lines[0].starts_with("课       名字           标题"), "{}", lines[0]);
    assert!(lines[1].starts_with("lesson1  transforms     "), "{}", lines[1]);
    assert!(lines[1].ends_with("尚未开始"), "{}", lines[1]);
    assert!(out(&o).contains("检查你的函数，并更新最后一列。"));
}

#[test]
fn errors_in_chinese_are_one_clean_line() {
    let o = tutor(&["--lang", "zh", "diff", "/nonexistent/a.png", "/nonexistent/b.png"], &[]);
    assert!(!o.status.success());
    assert_eq!(err(&o).lines().count(), 1, "{}", err(&o));
    assert!(err(&o).starts_with("错误：无法读取 /nonexistent/a.png："), "{}", err(&o));
    assert!(err(&o).ends_with("；请检查路径\n"), "{}", err(&o));
    let o = tutor(&["--lang", "zh", "run", "lesson1", "--size", "abc"], &[]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        err(&o).starts_with("错误：'abc' 不是 '--size <WxH>' 的有效值：'abc' 不是 WxH 格式"),
        "{}",
        err(&o)
    );
    let o = tutor(&["--lang", "zh", "--bogus"], &[]);
    assert!(err(&o).starts_with("错误：没有参数 '--bogus'"), "{}", err(&o));
    assert!(!err(&o).contains("panicked"));
}

#[test]
fn an_unknown_language_is_a_one_line_error_naming_the_flag_and_the_languages() {
    let o = tutor(&["list", "--lang", "fr"], &[]);
    assert_eq!(o.status.code(), Some(2));
    assert_eq!(err(&o), "error: --lang 'fr' is not a language of the tutor; choose one of: en, zh\n");
    assert!(out(&o).is_empty());
    let o = tutor(&["list"], &[("TUTOR_LANG", "xx")]);
    assert_eq!(err(&o), "error: TUTOR_LANG 'xx' is not a language of the tutor; choose one of: en, zh\n");
}

#[test]
fn a_page_in_chinese_says_so_and_has_chinese_headings() {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("i18n").join("lesson1-zh");
    let _ = std::fs::remove_dir_all(&dir);
    let o = tutor(&["--lang", "zh", "run", "lesson1", "--out", dir.to_str().unwrap()], &[]);
    assert!(o.status.success(), "{}", err(&o));
    assert!(out(&o).contains("lesson1 完成，用时"), "{}", out(&o));
    let page = std::fs::read_to_string(dir.join("index.html")).unwrap();
    assert!(page.starts_with("<!DOCTYPE html>\n<html lang=\"zh-CN\">"));
    for heading in
        ["<h2>本页内容</h2>", ">本阶段的步骤</h2>", ">公式与图</h2>", ">自己动手写</h2>", "<title>第 1 课："]
    {
        assert!(page.contains(heading), "no {heading}");
    }
}

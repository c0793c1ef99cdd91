//! The tutor in more than one language. Every string a learner reads lives in the message
//! catalogue, `i18n/<lang>/*.ftl` (Project Fluent files, embedded at build time by `build.rs`),
//! so adding a language is adding a folder of files. `i18n/README.md` tells how to add a message
//! and how a lesson's strings move into the catalogue.
//!
//! The language is chosen once, before anything is printed ([`choose`]: `--lang`, then
//! `TUTOR_LANG`, then the locale), and kept for the process like the C locale: [`set_current`]
//! takes the first value, and [`current`] is English until then, so the library's own users and
//! tests read English unless they ask. Functions with `_in` take the language explicitly.

#[cfg(feature = "native")]
pub mod help;
mod pick;

use std::collections::BTreeSet;
use std::sync::OnceLock;

use fluent_bundle::concurrent::FluentBundle;
use fluent_bundle::{FluentArgs, FluentResource};
use fluent_syntax::ast;

pub use pick::{choose, flag_in_args, from_args_and_env};

include!(concat!(env!("OUT_DIR"), "/catalogue.rs"));

/// A language of the catalogue, named by its folder in `i18n/` (`en`, `zh`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Lang(&'static str);

impl Lang {
    /// English, the language of the code's own texts and the fallback for a missing message.
    pub const ENGLISH: Lang = Lang("en");

    /// The folder name, which is also the value of `--lang` (`en`, `zh`).
    pub fn code(self) -> &'static str {
        self.0
    }

    /// Every language the catalogue has, in folder order.
    pub fn all() -> Vec<Lang> {
        codes().map(Lang).collect()
    }

    /// The language whose code is `code` exactly.
    pub fn from_code(code: &str) -> Option<Lang> {
        codes().find(|&c| c == code).map(Lang)
    }

    /// The language's BCP 47 tag for `<html lang>`: its message `lang-tag` (`zh-CN`).
    pub fn html_tag(self) -> String {
        text_in(self, "lang-tag", &[])
    }
}

/// One language's messages.
struct Language {
    bundle: FluentBundle<FluentResource>,
}

/// The codes of the catalogue's languages, in folder order, each once.
fn codes() -> impl Iterator<Item = &'static str> {
    FILES.iter().enumerate().filter(|&(k, f)| FILES[..k].iter().all(|g| g.0 != f.0)).map(|(_, f)| f.0)
}

/// The messages of the language `code`, parsed the first time they are asked for: a command
/// parses its own language (and English, where that lacks a message), not every language.
fn language(code: &str) -> Option<&'static Language> {
    /// One slot per language, in the order of [`codes`].
    static LANGUAGES: OnceLock<Vec<OnceLock<Language>>> = OnceLock::new();
    let k = codes().position(|c| c == code)?;
    let slots = LANGUAGES.get_or_init(|| codes().map(|_| OnceLock::new()).collect());
    Some(slots[k].get_or_init(|| {
        let id = code.parse().unwrap_or_default();
        let mut bundle = FluentBundle::new_concurrent(vec![id]);
        // Keep the text as written: no Unicode isolation marks around placeables.
        bundle.set_use_isolating(false);
        for (_, resource) in resources(code) {
            let _ = bundle.add_resource(resource);
        }
        Language { bundle }
    }))
}

/// The files of the language `code`, parsed. A file with a syntax error still gives its good
/// messages; tests/i18n.rs fails on it.
fn resources(code: &str) -> impl Iterator<Item = (&'static str, FluentResource)> + '_ {
    FILES
        .iter()
        .filter(move |f| f.0 == code)
        .map(|&(_, file, text)| (file, FluentResource::try_new(text.to_string()).unwrap_or_else(|(r, _)| r)))
}

/// The environment variable that chooses the language when `--lang` is not given.
pub const LANG_VAR: &str = "TUTOR_LANG";

static CURRENT: OnceLock<Lang> = OnceLock::new();

/// Sets the language of this process's texts; only the first call counts. Returns whether this
/// call set it.
pub fn set_current(lang: Lang) -> bool {
    CURRENT.set(lang).is_ok()
}

/// The language chosen for this process, English until [`set_current`].
pub fn current() -> Lang {
    CURRENT.get().copied().unwrap_or(Lang::ENGLISH)
}

/// The message `key` in `lang` with its placeholders filled from `args` (name, value). A message
/// `lang` lacks comes from English; one neither has is the key itself, so it shows, not panics.
pub fn text_in(lang: Lang, key: &str, args: &[(&str, String)]) -> String {
    let mut fluent_args = FluentArgs::new();
    for (name, value) in args {
        fluent_args.set(*name, value.clone());
    }
    for code in [lang.0, Lang::ENGLISH.0] {
        let Some(l) = language(code) else { continue };
        if let Some(pattern) = l.bundle.get_message(key).and_then(|m| m.value()) {
            let mut errors = Vec::new();
            return l.bundle.format_pattern(pattern, Some(&fluent_args), &mut errors).into_owned();
        }
    }
    key.to_string()
}

/// The message `key` in the [`current`] language; see [`text_in`].
pub fn text(key: &str, args: &[(&str, String)]) -> String {
    text_in(current(), key, args)
}

/// Whether English, the fallback, has the message `key`.
pub fn has(key: &str) -> bool {
    language(Lang::ENGLISH.0).is_some_and(|l| l.bundle.has_message(key))
}

/// `text` when it is a message id of the catalogue (`lesson3-check-…-about`), else `text` itself:
/// a `&'static str` field holds either an id or, in a lesson whose texts are not yet in the
/// catalogue, the English.
pub fn localized(text: &str) -> String {
    if has(text) {
        self::text(text, &[])
    } else {
        text.to_string()
    }
}

/// The messages `prefix-1`, `prefix-2`, … in the current language, as many as English has.
pub fn numbered(prefix: &str) -> Vec<String> {
    (1..)
        .map(|k| format!("{prefix}-{k}"))
        .take_while(|key| has(key))
        .map(|key| self::text(&key, &[]))
        .collect()
}

/// `t!("key")` or `t!("key", name = value, …)`: the message in the current language, each value
/// turned into text with `to_string()` (so numbers keep the format the code gives them).
#[macro_export]
macro_rules! t {
    ($key:expr) => { $crate::i18n::text($key, &[]) };
    ($key:expr, $($name:ident = $value:expr),+ $(,)?) => {
        $crate::i18n::text($key, &[$((stringify!($name), ($value).to_string())),+])
    };
}

/// One message of the catalogue as written, for the catalogue's tests and the font script.
#[derive(Debug, Clone)]
pub struct Entry {
    /// The file it is in (`cli.ftl`).
    pub file: &'static str,
    /// The message id (`error-read`).
    pub id: String,
    /// The names of its placeholders (`$path` → `path`).
    pub placeholders: BTreeSet<String>,
    /// Its literal text, every variant, without placeholders.
    pub text: String,
}

/// Every message of `lang` (terms, `-name`, included with their dash).
pub fn entries(lang: Lang) -> Vec<Entry> {
    let mut out = Vec::new();
    for (file, resource) in resources(lang.0) {
        for entry in resource.entries() {
            let (id, pattern) = match entry {
                ast::Entry::Message(m) => (m.id.name.to_string(), m.value.as_ref()),
                ast::Entry::Term(t) => (format!("-{}", t.id.name), Some(&t.value)),
                _ => continue,
            };
            let mut e = Entry { file, id, placeholders: BTreeSet::new(), text: String::new() };
            if let Some(p) = pattern {
                walk(p, &mut e);
            }
            out.push(e);
        }
    }
    out
}

/// The syntax errors of each catalogue file, as "lang/file: error".
pub fn syntax_errors() -> Vec<String> {
    FILES
        .iter()
        .filter_map(|&(code, file, text)| {
            FluentResource::try_new(text.to_string())
                .err()
                .map(|(_, errs)| format!("{code}/{file}: {errs:?}"))
        })
        .collect()
}

fn walk(pattern: &ast::Pattern<&str>, e: &mut Entry) {
    for element in &pattern.elements {
        match element {
            ast::PatternElement::TextElement { value } => e.text.push_str(value),
            ast::PatternElement::Placeable { expression } => walk_expression(expression, e),
        }
    }
}

fn walk_expression(expression: &ast::Expression<&str>, e: &mut Entry) {
    match expression {
        ast::Expression::Select { selector, variants } => {
            walk_inline(selector, e);
            for v in variants {
                walk(&v.value, e);
                e.text.push('\n');
            }
        }
        ast::Expression::Inline(inline) => walk_inline(inline, e),
    }
}

fn walk_inline(inline: &ast::InlineExpression<&str>, e: &mut Entry) {
    match inline {
        ast::InlineExpression::StringLiteral { value } => e.text.push_str(value),
        ast::InlineExpression::VariableReference { id } => {
            e.placeholders.insert(id.name.to_string());
        }
        ast::InlineExpression::Placeable { expression } => walk_expression(expression, e),
        _ => {}
    }
}

/// `text` ready to stand before more text on a line: "error: " but "错误：" (a full-width
/// colon has its space in it).
pub fn lead(mut text: String) -> String {
    if text.ends_with(|c: char| c.is_ascii()) {
        text.push(' ');
    }
    text
}

/// The columns `c` takes in a terminal: two for the wide CJK characters, one for the others.
fn columns(c: char) -> usize {
    let wide = matches!(c as u32,
        0x1100..=0x115F | 0x2E80..=0x303E | 0x3041..=0x33FF | 0x3400..=0x4DBF | 0x4E00..=0x9FFF
        | 0xA000..=0xA4CF | 0xAC00..=0xD7A3 | 0xF900..=0xFAFF | 0xFE30..=0xFE4F | 0xFF00..=0xFF60
        | 0xFFE0..=0xFFE6);
    if wide {
        2
    } else {
        1
    }
}

/// `text` padded with spaces on the right to `width` terminal columns (as `{:<width$}` does
/// for text of one column a character).
pub fn pad(text: &str, width: usize) -> String {
    format!("{text}{}", " ".repeat(width.saturating_sub(columns_of(text))))
}

/// Whether `c` is a wide (CJK) character: two terminal columns, and a line may break before or
/// after it.
pub fn is_wide(c: char) -> bool {
    columns(c) == 2
}

/// The terminal columns `text` takes (see [`pad`]).
pub fn columns_of(text: &str) -> usize {
    text.chars().map(columns).sum()
}

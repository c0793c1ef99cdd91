//! Which language to speak: `--lang`, then `TUTOR_LANG`, then the locale (`LC_ALL`, then
//! `LC_MESSAGES`, then `LANG`, the first one set and not empty), else English.

use std::ffi::OsString;

use super::Lang;

/// The language a value names: its code exactly, or the code followed by a region or script
/// (`zh`, `zh-CN`, `zh_CN`, `ZH-hans`).
fn named(value: &str) -> Option<Lang> {
    let value = value.trim().to_ascii_lowercase();
    Lang::all().into_iter().find(|l| {
        value == l.code() || value.strip_prefix(l.code()).is_some_and(|rest| rest.starts_with(['-', '_']))
    })
}

/// The language a locale names (`zh_CN.UTF-8` → zh), or none (`C`, `fr_FR`).
fn of_locale(value: &str) -> Option<Lang> {
    let language = value.split(['_', '-', '.', '@']).next().unwrap_or("");
    Lang::from_code(&language.to_ascii_lowercase())
}

fn bad_value(source: &str, value: &str) -> String {
    let codes: Vec<&str> = Lang::all().iter().map(|l| l.code()).collect();
    format!("{source} '{value}' is not a language of the tutor; choose one of: {}", codes.join(", "))
}

/// The language from the `--lang` value (if given) and the environment (`env` looks a variable
/// up): an unknown `--lang` or `TUTOR_LANG` is an error that names it and the languages; a
/// locale of another language is English.
pub fn choose(flag: Option<&str>, env: &dyn Fn(&str) -> Option<String>) -> Result<Lang, String> {
    if let Some(value) = flag {
        return named(value).ok_or_else(|| bad_value("--lang", value));
    }
    if let Some(value) = env("TUTOR_LANG").filter(|v| !v.trim().is_empty()) {
        return named(&value).ok_or_else(|| bad_value("TUTOR_LANG", &value));
    }
    let locale = ["LC_ALL", "LC_MESSAGES", "LANG"].iter().find_map(|v| env(v).filter(|s| !s.is_empty()));
    Ok(locale.and_then(|l| of_locale(&l)).unwrap_or(Lang::ENGLISH))
}

/// The value of `--lang VALUE` or `--lang=VALUE` in a command line (its program name first),
/// the last one if repeated; arguments after `--` are not flags.
pub fn flag_in_args(args: &[OsString]) -> Option<String> {
    let mut found = None;
    let mut words = args.iter().skip(1).map(|a| a.to_string_lossy());
    while let Some(word) = words.next() {
        if word == "--" {
            break;
        } else if word == "--lang" {
            found = words.next().map(|v| v.into_owned()).or(found);
        } else if let Some(value) = word.strip_prefix("--lang=") {
            found = Some(value.to_string());
        }
    }
    found
}

/// The language for this process's command line and environment.
pub fn from_args_and_env(args: &[OsString]) -> Result<Lang, String> {
    choose(flag_in_args(args).as_deref(), &|name| std::env::var(name).ok())
}

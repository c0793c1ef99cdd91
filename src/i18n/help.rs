//! `--help` and the command line's parse errors in the chosen language. clap builds the help
//! from the doc comments of `src/cli.rs` (English); for another language every about and help
//! text is replaced from the catalogue after clap has built the command:
//!
//! - a command's about: `about` (the tutor), `cmd-run`, `cmd-render`, …;
//! - an argument's help: `arg-<command>-<id>` (`arg-run-out`), a global one `arg-<id>`;
//!   their long forms, where clap has one, end in `-long`;
//! - `-h`/`--help`, `-V`/`--version`, the `help` command: `flag-help`, `flag-version`, `cmd-help`;
//! - the headings and clap's notes: `heading-*`, `help-default`, `help-values`.
//!
//! tests/i18n.rs checks that every such key exists in every language and that the English ones
//! say what the doc comments say.

use clap::error::{ContextKind, ContextValue, ErrorKind};
use clap::{Arg, Command};

use super::{text_in, Lang};

/// The catalogue key of the about text of the command at `path` (`[]` is the tutor itself).
pub fn about_key(path: &[&str]) -> String {
    if path.is_empty() {
        "about".to_string()
    } else {
        format!("cmd-{}", path.join("-"))
    }
}

/// The catalogue key of the help of argument `id` of the command at `path`.
pub fn arg_key(path: &[&str], id: &str) -> String {
    match id {
        "help" => "flag-help".to_string(),
        "version" => "flag-version".to_string(),
        _ if path.is_empty() => format!("arg-{id}"),
        _ => format!("arg-{}-{id}", path.join("-")),
    }
}

/// Every (key, English text as clap has it) of the built command's about and help texts, the
/// long forms included; the generated `help` command and the help and version flags left out.
pub fn keys_and_texts(cmd: &mut Command) -> Vec<(String, String)> {
    cmd.build();
    let mut out = Vec::new();
    collect(cmd, &mut Vec::new(), &mut out);
    out
}

fn collect(cmd: &Command, path: &mut Vec<String>, out: &mut Vec<(String, String)>) {
    let p: Vec<&str> = path.iter().map(String::as_str).collect();
    let key = about_key(&p);
    if let Some(about) = cmd.get_about() {
        out.push((key.clone(), about.to_string()));
    }
    if let Some(long) = cmd.get_long_about() {
        out.push((format!("{key}-long"), long.to_string()));
    }
    for arg in cmd.get_arguments() {
        let id = arg.get_id().as_str();
        if id == "help" || id == "version" || (arg.is_global_set() && !path.is_empty()) {
            continue;
        }
        let key = arg_key(&p, id);
        if let Some(help) = arg.get_help() {
            out.push((key.clone(), help.to_string()));
        }
        if let Some(long) = arg.get_long_help() {
            out.push((format!("{key}-long"), long.to_string()));
        }
    }
    for sub in cmd.get_subcommands().filter(|s| s.get_name() != "help") {
        path.push(sub.get_name().to_string());
        collect(sub, path, out);
        path.pop();
    }
}

/// `cmd` with its help in `lang`; English leaves it as clap made it.
pub fn localize(mut cmd: Command, lang: Lang) -> Command {
    if lang == Lang::ENGLISH {
        return cmd;
    }
    cmd.build();
    let usage = super::lead(text_in(lang, "heading-usage", &[]));
    let template =
        format!("{{before-help}}{{about-with-newline}}\n{usage}{{usage}}\n\n{{all-args}}{{after-help}}");
    apply(cmd, &mut Vec::new(), lang, &template)
}

fn apply(mut cmd: Command, path: &mut Vec<String>, lang: Lang, template: &str) -> Command {
    let here = path.clone();
    let p: Vec<&str> = here.iter().map(String::as_str).collect();
    let t = |key: &str| text_in(lang, key, &[]);
    let about = about_key(&p);
    if cmd.get_about().is_some() {
        cmd = cmd.about(t(&about));
    }
    if cmd.get_long_about().is_some() {
        cmd = cmd.long_about(t(&format!("{about}-long")));
    }
    cmd = cmd
        .help_template(template.to_string())
        .subcommand_help_heading(t("heading-commands"))
        .subcommand_value_name(t("heading-command-value"));
    let ids: Vec<String> = cmd.get_arguments().map(|a| a.get_id().to_string()).collect();
    for id in ids {
        let key = {
            let global = cmd.get_arguments().any(|a| a.get_id() == id.as_str() && a.is_global_set());
            if global {
                arg_key(&[], &id)
            } else {
                arg_key(&p, &id)
            }
        };
        cmd = cmd.mut_arg(&id, |a| localize_arg(a, &key, lang));
    }
    let names: Vec<String> = cmd.get_subcommands().map(|s| s.get_name().to_string()).collect();
    for name in names {
        path.push(name.clone());
        cmd = cmd.mut_subcommand(&name, |sub| {
            if name == "help" && p.is_empty() {
                sub.about(t("cmd-help")).help_template(template.to_string())
            } else {
                apply(sub, path, lang, template)
            }
        });
        path.pop();
    }
    cmd
}

fn localize_arg(mut a: Arg, key: &str, lang: Lang) -> Arg {
    let t = |key: &str, args: &[(&str, String)]| text_in(lang, key, args);
    let mut notes = String::new();
    let defaults: Vec<String> =
        a.get_default_values().iter().map(|v| v.to_string_lossy().into_owned()).collect();
    if !defaults.is_empty() && !a.is_hide_default_value_set() && a.get_action().takes_values() {
        notes += &format!(" {}", t("help-default", &[("value", defaults.join(", "))]));
        a = a.hide_default_value(true);
    }
    let values: Vec<String> = a.get_possible_values().iter().map(|v| v.get_name().to_string()).collect();
    if !values.is_empty() && !a.is_hide_possible_values_set() && a.get_action().takes_values() {
        notes += &format!(" {}", t("help-values", &[("values", values.join(", "))]));
        a = a.hide_possible_values(true);
    }
    let heading = if a.is_positional() { "heading-arguments" } else { "heading-options" };
    a = a.help_heading(t(heading, &[]));
    if a.get_help().is_some() || key.starts_with("flag-") {
        a = a.help(format!("{}{notes}", t(key, &[])));
    }
    if a.get_long_help().is_some() {
        a = a.long_help(format!("{}{notes}", t(&format!("{key}-long"), &[])));
    }
    a
}

fn context(err: &clap::Error, kind: ContextKind) -> String {
    match err.get(kind) {
        Some(ContextValue::String(s)) => s.clone(),
        Some(ContextValue::Strings(v)) => v.join(", "),
        Some(ContextValue::Number(n)) => n.to_string(),
        Some(other) => other.to_string(),
        None => String::new(),
    }
}

/// clap's parse error `err` as `lang` says it, or `None` where clap's own words are the ones
/// to print (English, the help and version "errors", kinds without a message of their own).
pub fn error_text(err: &clap::Error, lang: Lang) -> Option<String> {
    if lang == Lang::ENGLISH {
        return None;
    }
    let t = |key: &str, args: &[(&str, String)]| text_in(lang, key, args);
    let arg = context(err, ContextKind::InvalidArg);
    let value = context(err, ContextKind::InvalidValue);
    let line = match err.kind() {
        ErrorKind::UnknownArgument => t("clap-unknown-argument", &[("arg", arg)]),
        ErrorKind::InvalidSubcommand => {
            t("clap-unknown-command", &[("name", context(err, ContextKind::InvalidSubcommand))])
        }
        ErrorKind::InvalidValue => {
            let valid = context(err, ContextKind::ValidValue);
            t("clap-invalid-value", &[("value", value), ("arg", arg), ("values", valid)])
        }
        ErrorKind::ValueValidation => {
            let why = std::error::Error::source(err).map(|s| s.to_string()).unwrap_or_default();
            t("clap-value-validation", &[("value", value), ("arg", arg), ("why", why)])
        }
        ErrorKind::MissingRequiredArgument => t("clap-missing-argument", &[("arg", arg)]),
        ErrorKind::ArgumentConflict => t("clap-conflict", &[("arg", arg)]),
        ErrorKind::TooManyValues => t("clap-repeated", &[("arg", arg)]),
        _ => return None,
    };
    Some(format!("{}{line}\n\n{}", super::lead(t("error-prefix", &[])), t("clap-more-info", &[])))
}

//! The course's contents, `DIR/index.html` beside the lessons' folders that `tutor run all
//! --out DIR` writes: every lesson with its title, its one-line summary, its first picture and
//! links to its page and, where `--mine` wrote one, the learner's. It is made from the pages
//! found in DIR, so a run with `--mine` adds its links without losing the reference's. Every
//! page records its id, and no run overwrites a page with another id.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use super::page::{head, meta, PAGE_META, PICTURE_META};
use super::{escape, write_atomic};
use crate::error::{Result, TutorError};
use crate::lessons;
use crate::t;

/// The page id of the contents page.
pub const CONTENTS_ID: &str = "contents";

/// Fails when `page` exists and is another page of the tutor's than `id` (another lesson's,
/// the learner's run of it, or the contents), so that writing would overwrite it.
pub fn claim(page: &Path, id: &str) -> Result<()> {
    let Ok(existing) = std::fs::read_to_string(page) else { return Ok(()) };
    let Some(other) = meta(&existing, PAGE_META) else { return Ok(()) };
    if other == id {
        return Ok(());
    }
    let dir = page.parent().unwrap_or(Path::new("."));
    let theirs =
        if other == CONTENTS_ID { t!("error-claim-contents") } else { t!("error-claim-page", other = other) };
    let what = if id == CONTENTS_ID {
        t!("error-claim-contents-advice")
    } else {
        t!("error-claim-page-advice", id = id, suggestion = dir.join(id).display())
    };
    Err(TutorError::Invalid(t!("error-claim", page = page.display(), theirs = theirs, what = what)))
}

/// A lesson's page in `dir/<folder>/index.html`, when there is one: its link and picture.
fn found(dir: &Path, folder: &str) -> Option<(String, Option<String>)> {
    let page = std::fs::read_to_string(dir.join(folder).join("index.html")).ok()?;
    let picture = meta(&page, PICTURE_META).filter(|p| !p.is_empty()).map(|p| format!("{folder}/{p}"));
    Some((format!("{folder}/index.html"), picture))
}

/// The contents page for the lessons' pages found in `dir`.
pub fn contents_page(dir: &Path) -> String {
    let all = lessons::all();
    let mut h = head(&t!("contents-title"), &[(PAGE_META, CONTENTS_ID)]);
    let _ = writeln!(
        h,
        "<h1>{}</h1>\n<p class=\"summary\">{}</p>\n<ol class=\"lessons\">",
        t!("contents-heading"),
        t!("contents-summary", count = all.len())
    );
    for l in all {
        let reference = found(dir, l.id());
        let mine = found(dir, &format!("{}-mine", l.id()));
        let link = reference.as_ref().or(mine.as_ref()).map(|(link, _)| link.clone());
        let picture =
            reference.as_ref().and_then(|r| r.1.clone()).or_else(|| mine.as_ref().and_then(|m| m.1.clone()));
        let title = t!("contents-lesson", number = l.number(), title = escape(&l.title()));
        h.push_str("<li>");
        if let (Some(link), Some(picture)) = (&link, &picture) {
            let _ = write!(
                h,
                "<a href=\"{}\"><img class=\"thumb\" src=\"{}\" alt=\"\"></a>",
                escape(link),
                escape(picture)
            );
        }
        h.push_str("<div>");
        match (&reference, &link) {
            (Some((page, _)), _) => {
                let _ = write!(h, "<h2><a href=\"{}\">{title}</a></h2>", escape(page));
            }
            (None, Some(page)) => {
                let _ = write!(
                    h,
                    "<h2><a href=\"{}\">{title}</a> {}</h2>",
                    escape(page),
                    t!("contents-your-version")
                );
            }
            (None, None) => {
                let _ = write!(h, "<h2>{title}</h2>");
            }
        }
        let _ = write!(h, "<p>{}</p>", escape(&l.in_one_line()));
        match (&reference, &mine) {
            (Some(_), Some((page, _))) => {
                let _ = write!(h, "<p>{}</p>", t!("contents-mine", page = escape(page)));
            }
            (None, None) => {
                let dir = escape(&dir.join(l.id()).display().to_string());
                let _ =
                    write!(h, "<p class=\"full\">{}</p>", t!("contents-not-written", id = l.id(), dir = dir));
            }
            _ => {}
        }
        h.push_str("</div></li>\n");
    }
    h.push_str("</ol>\n</main></body></html>\n");
    h
}

/// Writes `dir/index.html`, the contents of the lessons' pages found in `dir`; returns its path.
pub fn write_contents(dir: &Path) -> Result<PathBuf> {
    super::prepare_dir(dir)?;
    let path = dir.join("index.html");
    claim(&path, CONTENTS_ID)?;
    write_atomic(&path, contents_page(dir).as_bytes())?;
    Ok(path)
}

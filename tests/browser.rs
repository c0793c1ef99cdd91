//! The pages in a browser: `tutor run all --out DIR`, then `tests/browser/check.mjs` opens the
//! contents and every lesson's page in headless Chromium at 1200 and 800 px wide and checks
//! that every image loads, nothing overflows sideways, no formula failed to convert or shows
//! an ASCII minus, no text is squeezed into a narrow column and no image is shrunk with
//! `image-rendering: pixelated`; it saves a full-page screenshot of each page at each width.
//!
//! Ignored by default: it needs Chromium (Debian's `chromium`) and playwright-core
//! (`npm ci` in `tests/browser`). `.ci/run` installs both and runs it; without them it says
//! what is missing and passes, except under CI (`CI=true`), where it fails.
//!
//! It checks the English pages and the Chinese ones (`--lang zh`, `<html lang="zh-CN">`).
//! Run it by hand: `cargo test --test browser -- --ignored`; the screenshots are in
//! `target/tmp/browser/screenshots/<lang>` (or `$TUTOR_SCREENSHOTS/<lang>`).

use std::path::{Path, PathBuf};
use std::process::Command;

/// What is missing to run the check, if anything.
fn missing(chromium: &Path, browser_dir: &Path) -> Option<String> {
    if !chromium.is_file() {
        return Some(format!(
            "no Chromium at {} (apt-get install chromium, or set CHROMIUM)",
            chromium.display()
        ));
    }
    if Command::new("node").arg("--version").output().map(|o| !o.status.success()).unwrap_or(true) {
        return Some("no `node` on PATH (apt-get install nodejs npm)".into());
    }
    if !browser_dir.join("node_modules/playwright-core/package.json").is_file() {
        return Some(format!("playwright-core is not installed: run `npm ci` in {}", browser_dir.display()));
    }
    None
}

#[test]
#[ignore = "needs Chromium and `npm ci` in tests/browser; .ci/run runs it"]
fn every_page_loads_its_images_and_fits_1200_and_800_px_in_chromium() {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let browser_dir = root.join("tests/browser");
    let chromium = PathBuf::from(std::env::var_os("CHROMIUM").unwrap_or_else(|| "/usr/bin/chromium".into()));
    if let Some(what) = missing(&chromium, &browser_dir) {
        assert!(std::env::var_os("CI").is_none(), "the browser test cannot run in CI: {what}");
        eprintln!("skipped: {what}");
        return;
    }
    let tmp = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("browser");
    let pages = tmp.join("pages");
    let shots =
        std::env::var_os("TUTOR_SCREENSHOTS").map(PathBuf::from).unwrap_or_else(|| tmp.join("screenshots"));
    let _ = std::fs::remove_dir_all(&pages);
    let _ = std::fs::remove_dir_all(&shots);

    // The English pages, then the Chinese ones (`--lang zh`, `<html lang="zh-CN">`), each
    // checked the same way at both widths.
    for (lang, tag) in [("en", "en"), ("zh", "zh-CN")] {
        check_pages(lang, tag, &pages.join(lang), &shots.join(lang), &browser_dir, &chromium);
    }
}

/// `tutor run all --lang <lang>` into `pages`, every page tagged `<html lang="<tag>">`, then
/// check.mjs on them with its screenshots in `shots`.
fn check_pages(lang: &str, tag: &str, pages: &Path, shots: &Path, browser_dir: &Path, chromium: &Path) {
    let run = Command::new(env!("CARGO_BIN_EXE_tutor"))
        .args(["run", "all", "--lang", lang, "--out"])
        .arg(pages)
        .output()
        .expect("tutor runs");
    assert!(
        run.status.success(),
        "tutor run all --lang {lang} failed: {}",
        String::from_utf8_lossy(&run.stderr)
    );
    let lessons = tutor::lessons::all();
    let html_lang = format!("<html lang=\"{tag}\"");
    for page in std::iter::once(pages.join("index.html"))
        .chain(lessons.iter().map(|l| pages.join(l.id()).join("index.html")))
    {
        let html = std::fs::read_to_string(&page).unwrap_or_else(|e| panic!("{}: {e}", page.display()));
        assert!(html.contains(&html_lang), "{} is not {html_lang}>", page.display());
    }

    let check = Command::new("node")
        .arg(browser_dir.join("check.mjs"))
        .arg(pages)
        .arg(shots)
        .env("CHROMIUM", chromium)
        .output()
        .expect("node runs");
    let report = String::from_utf8_lossy(&check.stdout);
    println!("{lang}:\n{report}");
    assert!(check.status.success(), "{lang}: {report}\n{}", String::from_utf8_lossy(&check.stderr));
    // The contents and every lesson, each at both widths.
    let pages_checked = 2 * (lessons.len() + 1);
    assert!(report.contains(&format!("\n{pages_checked} passed, 0 failed")), "{lang}: {report}");
    for width in [1200, 800] {
        for name in std::iter::once("contents").chain(lessons.iter().map(|l| l.id())) {
            let shot = shots.join(format!("{name}-{width}.png"));
            assert!(shot.is_file(), "no screenshot {}", shot.display());
        }
    }
}

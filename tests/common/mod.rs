//! Shared helpers of the checkpoint tests: run a lesson's checkpoint by name, and compare an
//! image with a golden one under a stated tolerance.

#![allow(dead_code)]

use std::path::PathBuf;
use std::process::{Command, Output};

use tutor::lessons;

/// Runs checkpoint `name` of `lesson` (the same function `tutor check` runs) and fails the
/// test with its input, expected and actual values and hint.
pub fn assert_checkpoint(lesson: &str, name: &str) {
    let l = lessons::find(lesson).unwrap_or_else(|| panic!("no lesson {lesson}"));
    let c = l.checkpoint(name).unwrap_or_else(|| panic!("{lesson} has no checkpoint {name}"));
    let o = (c.check)();
    assert!(
        o.passed,
        "{lesson} checkpoint {name} failed\n  input:    {}\n  expected: {}\n  actual:   {}\n  hint:     {}",
        o.input, o.expected, o.actual, o.hint
    );
}

/// Every checkpoint of `lesson` must have a test of the same name in `test_source`
/// (include_str! of the test file), so `tutor check` and `cargo test` cannot drift apart.
pub fn assert_every_checkpoint_is_tested(lesson: &str, test_source: &str) {
    let l = lessons::find(lesson).unwrap();
    let missing: Vec<&str> = l
        .checkpoints()
        .iter()
        .map(|c| c.name)
        .filter(|n| !test_source.contains(&format!("fn {n}()")))
        .collect();
    assert!(missing.is_empty(), "{lesson}: checkpoints without a test: {missing:?}");
}

/// Where failing image tests write their actual and diff images.
pub fn output_dir() -> PathBuf {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("golden");
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// Compares `actual` with `tests/golden/<name>.png`: passes when at most `max_bad_share` of
/// pixels differ by more than `tol` (0–255) on any channel. On failure writes
/// `<name>.actual.png` and `<name>.diff.png` (red where over tolerance) and reports the count
/// and the first bad pixel. `TUTOR_BLESS=1` rewrites the golden image instead.
pub fn assert_golden(name: &str, actual: &image::RgbaImage, tol: u8, max_bad_share: f64) {
    let golden_path =
        PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/golden").join(format!("{name}.png"));
    if std::env::var_os("TUTOR_BLESS").is_some() {
        std::fs::create_dir_all(golden_path.parent().unwrap()).unwrap();
        actual.save(&golden_path).unwrap();
        return;
    }
    let golden = image::open(&golden_path)
        .unwrap_or_else(|e| {
            panic!("cannot open {} ({e}); run with TUTOR_BLESS=1 to create it", golden_path.display())
        })
        .to_rgba8();
    assert_eq!(golden.dimensions(), actual.dimensions(), "{name}: size differs from the golden image");
    let mut diff = image::RgbaImage::new(golden.width(), golden.height());
    let mut bad = 0usize;
    let mut first = None;
    for (x, y, g) in golden.enumerate_pixels() {
        let a = actual.get_pixel(x, y);
        let d = (0..4).map(|k| (g[k] as i32 - a[k] as i32).unsigned_abs()).max().unwrap();
        let over = d > tol as u32;
        if over {
            bad += 1;
            first.get_or_insert((x, y, g.0, a.0));
        }
        let v = (d * 4).min(255) as u8;
        diff.put_pixel(x, y, if over { image::Rgba([255, 0, 0, 255]) } else { image::Rgba([v, v, v, 255]) });
    }
    let share = bad as f64 / (golden.width() * golden.height()) as f64;
    if share > max_bad_share {
        let dir = output_dir();
        let (ap, dp) = (dir.join(format!("{name}.actual.png")), dir.join(format!("{name}.diff.png")));
        actual.save(&ap).unwrap();
        diff.save(&dp).unwrap();
        let (x, y, g, a) = first.unwrap();
        panic!(
            "{name}: {bad} pixels ({:.3}%) differ by more than {tol}/255, allowed {:.3}%; first at ({x}, {y}): golden {g:?}, actual {a:?}\n  actual: {}\n  diff:   {}",
            share * 100.0,
            max_bad_share * 100.0,
            ap.display(),
            dp.display()
        );
    }
}

/// Runs the `tutor` binary in English on the tutor's own assets: without
/// `TUTOR_GAMES101_DIR`, which would make `tutor render` pick the course's Spot instead.
pub fn tutor(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_tutor"))
        .args(args)
        .env_remove("TUTOR_GAMES101_DIR")
        .env("TUTOR_LANG", "en")
        .output()
        .expect("tutor runs")
}

/// A fresh, empty folder `area/name` in the tests' temporary folder.
pub fn scratch(area: &str, name: &str) -> PathBuf {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join(area).join(name);
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// Asserts that `o` failed with one line on stderr, `error: …` naming `needle`, and no panic.
pub fn assert_fails_in_one_line(o: &Output, needle: &str) {
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(!o.status.success(), "expected failure");
    assert!(!err.contains("panicked"), "{err}");
    assert!(err.starts_with("error: ") && err.contains(needle), "{err}");
    assert_eq!(err.trim_end().lines().count(), 1, "one line: {err}");
}

/// `tutor` with `--lang zh` and the given arguments: its standard output (it must succeed).
pub fn tutor_in_chinese(args: &[&str]) -> String {
    let o = std::process::Command::new(env!("CARGO_BIN_EXE_tutor"))
        .arg("--lang")
        .arg("zh")
        .args(args)
        .env_remove("TUTOR_LANG")
        .output()
        .expect("tutor runs");
    assert!(o.status.success(), "tutor {args:?}: {}", String::from_utf8_lossy(&o.stderr));
    String::from_utf8(o.stdout).expect("UTF-8")
}

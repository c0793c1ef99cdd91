//! No partial output, no surprise memory, through the command line: a command that fails
//! exits non-zero with a one-line error and leaves its output folder as it was; an input over
//! the memory budget (`src/budget.rs`) is refused up front, naming the budget.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn tutor(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_tutor")).args(args).output().expect("tutor runs")
}

fn scratch(name: &str) -> PathBuf {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("no_partial_output").join(name);
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

fn p(path: &Path) -> &str {
    path.to_str().unwrap()
}

/// Every file under `dir` with its bytes (empty when `dir` does not exist).
fn snapshot(dir: &Path) -> BTreeMap<PathBuf, Vec<u8>> {
    let mut files = BTreeMap::new();
    let mut stack = vec![dir.to_path_buf()];
    while let Some(d) = stack.pop() {
        let Ok(entries) = std::fs::read_dir(&d) else { continue };
        for e in entries {
            let path = e.unwrap().path();
            if path.is_dir() {
                stack.push(path);
            } else {
                files.insert(path.clone(), std::fs::read(&path).unwrap());
            }
        }
    }
    files
}

/// A failure: non-zero exit, no panic, and an `error:` first line that names `needle`.
fn assert_refused(o: &Output, needle: &str) {
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(!o.status.success(), "expected a failure; stdout: {}", String::from_utf8_lossy(&o.stdout));
    assert!(!err.contains("panicked"), "panicked: {err}");
    let first = err.lines().next().unwrap_or("");
    assert!(first.starts_with("error: "), "stderr does not start with 'error: ': {err}");
    assert!(first.contains(needle), "the error line does not name {needle:?}: {first}");
}

/// A PNG of `width`×`height` black pixels (small on disk: it compresses to almost nothing).
fn black_png(path: &Path, width: u32, height: u32) {
    image::GrayImage::new(width, height).save(path).unwrap();
}

#[test]
fn run_all_whose_third_lesson_fails_writes_no_lesson_and_keeps_the_old_files() {
    let dir = scratch("run_all");
    let out = dir.join("out");
    std::fs::create_dir_all(out.join("lesson1")).unwrap();
    std::fs::write(out.join("lesson1/index.html"), "an earlier run").unwrap();
    std::fs::write(out.join("notes.txt"), "mine").unwrap();
    let before = snapshot(&out);
    let broken = dir.join("broken.png");
    std::fs::write(&broken, b"not an image").unwrap();
    // Lessons 1 and 2 run (they do not read --texture); lesson 3 reads it, and fails.
    let o = tutor(&["run", "all", "--out", p(&out), "--texture", p(&broken), "--size", "64x48"]);
    assert_refused(&o, "broken.png");
    assert_eq!(snapshot(&out), before, "the output folder changed");
}

#[test]
fn raster_that_fails_leaves_an_earlier_output_folder_as_it_was() {
    let dir = scratch("raster");
    let out = dir.join("out");
    let scenes = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/scenes");
    let ok = tutor(&["raster", p(&scenes.join("one_triangle.json")), "--out", p(&out)]);
    assert!(ok.status.success());
    let before = snapshot(&out);
    assert!(before.len() >= 9, "{} files", before.len());
    let o = tutor(&["raster", p(&scenes.join("bad_missing_texture.json")), "--out", p(&out)]);
    assert_refused(&o, "texture");
    assert_eq!(snapshot(&out), before, "the output folder changed");
}

#[test]
fn a_render_size_over_the_budget_is_refused_before_anything_is_drawn() {
    let dir = scratch("render_size");
    let png = dir.join("x.png");
    let o = tutor(&["render", "--shader", "normal", "--size", "8192x8192", "-o", p(&png)]);
    assert_refused(&o, "memory budget of 33 177 600 pixels (7680x4320) per frame of tutor render");
    assert!(!png.exists());
}

#[test]
fn a_scene_over_the_budget_is_refused_and_writes_nothing() {
    let dir = scratch("scene_size");
    let scene = dir.join("big.json");
    std::fs::write(&scene, r#"{"width": 8000, "height": 8000, "triangles": []}"#).unwrap();
    let out = dir.join("out");
    let o = tutor(&["raster", p(&scene), "--out", p(&out)]);
    assert_refused(&o, "8000x8000 = 64 000 000 pixels is over the memory budget of 16 777 216 pixels");
    assert!(!out.exists());
}

#[test]
fn a_texture_over_the_budget_is_refused_from_its_header() {
    let dir = scratch("texture_size");
    let big = dir.join("big.png");
    black_png(&big, 5000, 5000);
    let png = dir.join("x.png");
    let o = tutor(&["render", "--shader", "texture", "--texture", p(&big), "-o", p(&png)]);
    assert_refused(&o, "5000x5000 = 25 000 000 texels is over the memory budget of 16 777 216 texels");
    assert!(!png.exists());
}

#[test]
fn a_model_over_the_budget_is_refused_before_it_is_parsed() {
    let dir = scratch("model_size");
    let obj = dir.join("huge.obj");
    let mut text = String::from("v 0 0 0\nv 1 0 0\nv 0 1 0\n");
    text.push_str(&"f 1 2 3\n".repeat((1 << 20) + 1));
    std::fs::write(&obj, text).unwrap();
    let png = dir.join("x.png");
    let o = tutor(&["render", "--shader", "normal", "--model", p(&obj), "-o", p(&png)]);
    assert_refused(&o, "1 048 577 triangles is over the memory budget of 1 048 576 triangles");
    assert!(!png.exists());
}

#[test]
fn diff_of_an_image_over_the_budget_writes_no_heat_map() {
    let dir = scratch("diff_size");
    let (a, b) = (dir.join("a.png"), dir.join("b.png"));
    black_png(&a, 4200, 4200);
    black_png(&b, 4, 4);
    let heat = dir.join("d.png");
    let o = tutor(&["diff", p(&a), p(&b), "-o", p(&heat)]);
    assert_refused(&o, "over the memory budget of 16 777 216 texels");
    assert!(!heat.exists());
}

#[test]
fn check_mine_on_unwritten_stubs_writes_no_picture() {
    let dir = scratch("check_mine");
    let o = Command::new(env!("CARGO_BIN_EXE_tutor"))
        .args(["check", "lesson3", "--mine"])
        .current_dir(&dir)
        .env("TUTOR_STATE", dir.join("progress.json"))
        .output()
        .unwrap();
    assert!(!String::from_utf8_lossy(&o.stderr).contains("panicked"));
    assert!(!dir.join("out").exists(), "a picture folder was made for functions not written yet");
}

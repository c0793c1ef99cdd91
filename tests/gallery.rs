//! The README's gallery is what the code makes now: every `docs/gallery/lessonN_*.png` the
//! README shows is compared with the figure of the same name from a fresh run of its lesson.
//! `TUTOR_BLESS=1 cargo test --test gallery` rewrites the gallery from the current code.

use std::collections::HashMap;
use std::path::PathBuf;

use tutor::learner::{Functions, Mine};
use tutor::lesson::{Figure, Picture, RunContext};
use tutor::lessons;
use tutor::practice::{comparison_figure, picture_within};

/// The README's learner-mode picture: lesson 3 with the first attempt its walkthrough makes,
/// α/w0, β/w1, γ/w2 without dividing by their sum.
fn first_attempt(bary_screen: glam::Vec3, w: glam::Vec3) -> glam::Vec3 {
    bary_screen / w
}

fn practice_figure(file: &str) -> Figure {
    assert_eq!(file, "practice_lesson3_first_attempt.png", "the README's learner picture");
    let functions =
        Functions { perspective_weights: Some(first_attempt), ..Functions::none("yours: bary_screen / w") };
    let (lesson, ctx) = (lessons::find("lesson3").unwrap(), RunContext::default());
    let theirs =
        picture_within(lesson, Mine::lesson(functions, 3), &ctx, std::time::Duration::from_secs(60)).unwrap();
    let mut fig = comparison_figure(lesson, theirs, functions.label, &ctx).unwrap().0;
    fig.file = file.to_string();
    fig
}

fn gallery_files() -> Vec<String> {
    let readme =
        std::fs::read_to_string(PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("README.md")).unwrap();
    let mut files: Vec<String> = readme
        .split("docs/gallery/")
        .skip(1)
        .filter_map(|rest| rest.split(|c: char| c == ')' || c == '"' || c.is_whitespace()).next())
        .map(str::to_string)
        .collect();
    files.dedup();
    files
}

#[test]
fn the_readme_gallery_is_what_the_code_makes_now() {
    let files = gallery_files();
    assert!(files.len() >= 3, "the README shows a gallery: {files:?}");
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("docs/gallery");
    let bless = std::env::var_os("TUTOR_BLESS").is_some();
    let mut runs = HashMap::new();
    let mut stale = Vec::new();
    for file in &files {
        let practice;
        let figure = if file.starts_with("practice_") {
            practice = practice_figure(file);
            &practice
        } else {
            let lesson_id = file.split('_').next().unwrap().to_string();
            let run = runs.entry(lesson_id.clone()).or_insert_with(|| {
                let lesson =
                    lessons::find(&lesson_id).unwrap_or_else(|| panic!("{file}: no lesson {lesson_id}"));
                lesson.run(&RunContext::default()).unwrap()
            });
            run.figures
                .iter()
                .find(|f| &f.file == file)
                .unwrap_or_else(|| panic!("{lesson_id} makes no {file}"))
        };
        let Picture::Png(fresh) = &figure.picture else { panic!("{file} is not a PNG figure") };
        let path = dir.join(file);
        if bless {
            std::fs::create_dir_all(&dir).unwrap();
            fresh.save(&path).unwrap();
            continue;
        }
        let shown = image::open(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display())).to_rgba8();
        let same_size = shown.dimensions() == fresh.dimensions();
        let off = if same_size {
            shown
                .pixels()
                .zip(fresh.pixels())
                .filter(|(a, b)| (0..4).any(|k| a[k].abs_diff(b[k]) > 2))
                .count()
        } else {
            usize::MAX
        };
        // Allow anti-aliasing noise on 0.5% of the pixels, nothing more.
        if !same_size || off as f64 > 0.005 * (shown.width() * shown.height()) as f64 {
            stale.push(format!(
                "{file} ({} pixels differ)",
                if same_size { off.to_string() } else { "size".into() }
            ));
        }
    }
    assert!(stale.is_empty(), "the README shows images the code no longer makes: {stale:?}; run TUTOR_BLESS=1 cargo test --test gallery");
}

//! The README's gallery is what the code makes now: every `docs/gallery/lessonN_*.png` the
//! README (or its Chinese translation, `README.zh-CN.md`) shows is compared with the figure of the
//! same name from a fresh run of its lesson, and both READMEs show the same images.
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

/// The READMEs, English first: each is checked, so a translation's images cannot go stale.
const READMES: [&str; 2] = ["README.md", "README.zh-CN.md"];

fn readme(name: &str) -> String {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join(name);
    std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

/// The `docs/gallery/` files one README shows, in order, each once.
fn gallery_files_of(text: &str) -> Vec<String> {
    let mut files: Vec<String> = Vec::new();
    for file in text
        .split("docs/gallery/")
        .skip(1)
        .filter_map(|rest| rest.split(|c: char| c == ')' || c == '"' || c.is_whitespace()).next())
    {
        if !files.iter().any(|f| f == file) {
            files.push(file.to_string());
        }
    }
    files
}

/// The images a README embeds with `![alt](path)`, in order.
fn embedded_images(text: &str) -> Vec<String> {
    text.split("](")
        .skip(1)
        .filter_map(|rest| rest.split(')').next())
        .filter(|link| link.ends_with(".png"))
        .map(str::to_string)
        .collect()
}

/// Every gallery file either README shows.
fn gallery_files() -> Vec<String> {
    let mut files: Vec<String> = Vec::new();
    for name in READMES {
        for file in gallery_files_of(&readme(name)) {
            if !files.contains(&file) {
                files.push(file);
            }
        }
    }
    files
}

#[test]
fn the_chinese_readme_shows_the_english_readmes_images_and_each_links_the_other() {
    let (en, zh) = (readme(READMES[0]), readme(READMES[1]));
    assert_eq!(
        gallery_files_of(&zh),
        gallery_files_of(&en),
        "README.zh-CN.md's gallery differs from README.md's"
    );
    let (en_images, zh_images) = (embedded_images(&en), embedded_images(&zh));
    assert!(en_images.len() >= 10, "README.md embeds its gallery: {en_images:?}");
    assert_eq!(
        zh_images, en_images,
        "README.zh-CN.md embeds other images than README.md, or in another order"
    );
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let missing: Vec<&String> = en_images.iter().filter(|p| !root.join(p).is_file()).collect();
    assert!(missing.is_empty(), "the READMEs embed images that do not exist: {missing:?}");
    // One line at the top of each points at the other.
    let top = |text: &str| text.lines().take(5).collect::<Vec<_>>().join("\n");
    assert!(top(&en).contains("(README.zh-CN.md)"), "README.md links README.zh-CN.md at the top");
    assert!(top(&zh).contains("(README.md)"), "README.zh-CN.md links README.md at the top");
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

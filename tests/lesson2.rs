//! Lesson 2's checkpoints (the same functions `tutor check lesson2` runs), a golden image of
//! the barycentric-coloured triangle, and checks of the lesson's text and inputs.

mod common;

use std::path::PathBuf;

use tutor::lesson::{Lesson, Picture, RunContext};
use tutor::lessons::lesson2_coverage::{self, Coverage};

#[test]
fn centroid_barycentrics_are_one_third() {
    common::assert_checkpoint("lesson2", "centroid_barycentrics_are_one_third");
}

#[test]
fn barycentrics_sum_to_one() {
    common::assert_checkpoint("lesson2", "barycentrics_sum_to_one");
}

#[test]
fn point_is_rebuilt_from_barycentrics() {
    common::assert_checkpoint("lesson2", "point_is_rebuilt_from_barycentrics");
}

#[test]
fn top_left_rule_owns_top_and_left_edges() {
    common::assert_checkpoint("lesson2", "top_left_rule_owns_top_and_left_edges");
}

#[test]
fn centre_on_an_edge_is_covered_by_exactly_one_triangle() {
    common::assert_checkpoint("lesson2", "centre_on_an_edge_is_covered_by_exactly_one_triangle");
}

#[test]
fn centres_on_vertices_are_covered_once() {
    common::assert_checkpoint("lesson2", "centres_on_vertices_are_covered_once");
}

#[test]
fn jittered_triangulated_grid_has_no_gaps_and_no_double_hits() {
    common::assert_checkpoint("lesson2", "jittered_triangulated_grid_has_no_gaps_and_no_double_hits");
}

#[test]
fn sliver_triangles_are_not_lost_or_doubled() {
    common::assert_checkpoint("lesson2", "sliver_triangles_are_not_lost_or_doubled");
}

#[test]
fn degenerate_triangles_cover_nothing() {
    common::assert_checkpoint("lesson2", "degenerate_triangles_cover_nothing");
}

#[test]
fn bounding_box_is_clamped_to_the_image() {
    common::assert_checkpoint("lesson2", "bounding_box_is_clamped_to_the_image");
}

#[test]
fn every_checkpoint_has_a_test() {
    common::assert_every_checkpoint_is_tested("lesson2", include_str!("lesson2.rs"));
}

#[test]
fn barycentric_triangle_matches_golden_image() {
    let img = lesson2_coverage::barycentric_image(96, 96);
    let rgba = image::DynamicImage::ImageRgb8(img).to_rgba8();
    common::assert_golden("lesson2_barycentric_96", &rgba, 2, 0.002);
}

#[test]
fn barycentric_image_is_pure_at_the_vertices_and_grey_at_the_centroid() {
    // The golden image's numbers: NDC vertices (-0.8, -0.75), (0.85, -0.5), (-0.15, 0.85) on
    // 96×96 land at screen (9.6, 12), (88.8, 24), (40.8, 88.8); the centroid at (46.4, 41.6).
    let img = lesson2_coverage::barycentric_image(96, 96);
    let at = |x: u32, y_screen: u32| img.get_pixel(x, tutor::image_row_of_pixel(y_screen, 96)).0;
    let centroid = at(46, 41);
    assert!(
        centroid.iter().all(|&c| (80..=90).contains(&c)),
        "centroid colour {centroid:?}, expected about (85, 85, 85)"
    );
    let near_a = at(12, 13);
    assert!(
        near_a[0] > 200 && near_a[1] < 40 && near_a[2] < 40,
        "near a: {near_a:?}, expected nearly pure red"
    );
    assert_eq!(at(2, 90), [0, 0, 0], "outside the triangle stays black");
}

#[test]
fn every_formula_converts_to_mathml_and_is_tagged_in_the_code() {
    let code = [
        include_str!("../lessons/lesson2_coverage/mod.rs"),
        include_str!("../lessons/lesson2_coverage/scene.rs"),
        include_str!("../lessons/lesson2_coverage/grid.rs"),
        include_str!("../lessons/lesson2_coverage/shading.rs"),
        include_str!("../lessons/lesson2_coverage/scan.rs"),
        include_str!("../lessons/lesson2_coverage/checkpoints.rs"),
        include_str!("../lessons/lesson2_coverage/tiling.rs"),
        include_str!("../src/raster/clip.rs"),
        include_str!("../src/raster/coverage.rs"),
        include_str!("../src/raster/scan.rs"),
        include_str!("../src/raster/draw.rs"),
    ]
    .join("\n");
    for f in Coverage.explanation().formulas {
        let m = latex2mathml::latex_to_mathml(f.tex, latex2mathml::DisplayStyle::Block)
            .unwrap_or_else(|e| panic!("({}) does not convert: {e:?}", f.tag));
        assert!(!m.contains("PARSE ERROR"), "({}) converts with an error: {m}", f.tag);
        assert!(code.contains(&format!("// ({})", f.tag)), "no `// ({})` comment in the code", f.tag);
    }
}

#[test]
fn default_run_writes_five_labelled_figures_and_the_shared_edge_numbers() {
    let run = Coverage.run(&RunContext::default()).expect("lesson 2 runs");
    assert_eq!(run.figures.len(), 5);
    for f in &run.figures {
        assert!(
            !f.title.is_empty() && !f.caption.is_empty() && !f.tags.is_empty() && !f.numbers.is_empty(),
            "{} is not labelled",
            f.file
        );
    }
    let gif = run.figures.iter().find_map(|f| match &f.picture {
        Picture::Gif(bytes) => Some(bytes.len()),
        Picture::Png(_) => None,
    });
    assert!(gif.is_some_and(|n| n < 2_000_000), "the scan GIF is missing or over 2 MB: {gif:?}");
    let number =
        |name: &str| run.numbers.iter().find(|n| n.name == name).map(|n| n.value.clone()).unwrap_or_default();
    assert_eq!(number("centres exactly on shared edges"), "12");
    assert_eq!(number("… hit once with the top-left rule"), "12");
    assert_eq!(number("… hit twice with naive E ≥ 0"), "12");
    assert_eq!(number("… not hit (holes) with naive E > 0"), "12");
    assert_eq!(number("pixels hit twice anywhere (top-left rule)"), "0");
}

fn scene_file(name: &str, text: &str) -> PathBuf {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("lesson2_scenes");
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join(name);
    std::fs::write(&path, text).unwrap();
    path
}

fn run_scene(path: PathBuf) -> Result<tutor::LessonRun, String> {
    let ctx = RunContext { scene: Some(path), ..RunContext::default() };
    Coverage.run(&ctx).map_err(|e| format!("{e:#}"))
}

#[test]
fn example_scene_file_runs_and_its_shared_edge_is_hit_once() {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("assets/scenes/two_triangles.json");
    let run = run_scene(path).expect("the example scene runs");
    let number =
        |name: &str| run.numbers.iter().find(|n| n.name == name).map(|n| n.value.clone()).unwrap_or_default();
    let on: usize = number("centres exactly on shared edges").parse().unwrap();
    assert!(on > 0, "the example scene should have centres on its shared edge");
    assert_eq!(number("… hit once with the top-left rule"), on.to_string());
}

#[test]
fn bad_scene_files_give_clear_errors_not_panics() {
    let v = r#"{"clip": [0, 0, 0, 1]}"#;
    let tri = |a: &str, b: &str, c: &str| {
        format!(r#"{{"width": 32, "height": 24, "triangles": [[{a}, {b}, {c}]]}}"#)
    };
    let cases: Vec<(PathBuf, &str)> = vec![
        (PathBuf::from("/no/such/scene.json"), "cannot read"),
        (scene_file("malformed.json", "{\"width\": 32, \"height\": "), "not valid scene JSON"),
        (
            scene_file(
                "two_vertices.json",
                &format!(r#"{{"width": 32, "height": 24, "triangles": [[{v}, {v}]]}}"#),
            ),
            "triangle 0 has 2 vertices",
        ),
        (
            scene_file(
                "huge.json",
                &tri(
                    r#"{"clip": [1e39, 0, 0, 1]}"#,
                    r#"{"clip": [0.5, 0.5, 0, 1]}"#,
                    r#"{"clip": [0, 0.5, 0, 1]}"#,
                ),
            ),
            "is not a finite 32-bit float",
        ),
        (
            scene_file(
                "behind_the_eye.json",
                &tri(
                    r#"{"clip": [0.2, 0.1, 0, -1]}"#,
                    r#"{"clip": [0.5, 0.5, 0, -1]}"#,
                    r#"{"clip": [0, 0.5, 0, -2]}"#,
                ),
            ),
            "none of its 1 triangles can be drawn (1 behind the near plane",
        ),
        (
            scene_file("empty.json", r#"{"width": 32, "height": 24, "triangles": []}"#),
            "\"triangles\" is empty",
        ),
        (
            scene_file(
                "offscreen.json",
                &tri(r#"{"clip": [5, 5, 0, 1]}"#, r#"{"clip": [6, 5, 0, 1]}"#, r#"{"clip": [5, 6, 0, 1]}"#),
            ),
            "no triangle lands on the 32x24 image",
        ),
        (scene_file("no_width.json", r#"{"height": 24, "triangles": []}"#), "missing \"width\""),
    ];
    for (path, want) in cases {
        let err = run_scene(path.clone()).err().unwrap_or_else(|| panic!("{} should fail", path.display()));
        assert!(err.contains(want), "{}: error {err:?} should contain {want:?}", path.display());
        assert!(!err.contains('\n'), "{}: error should be one line: {err:?}", path.display());
    }
}

//! Lesson 8, antialiasing: every checkpoint of `tutor check lesson8` as a test of the same
//! name, the formulas' LaTeX and tags, and the lesson's run.

mod common;

use tutor::lessons;

#[test]
fn an_edge_pixel_is_covered_by_k_of_its_n_samples() {
    common::assert_checkpoint("lesson8", "an_edge_pixel_is_covered_by_k_of_its_n_samples");
}

#[test]
fn a_sample_sees_what_lies_at_its_own_position() {
    common::assert_checkpoint("lesson8", "a_sample_sees_what_lies_at_its_own_position");
}

#[test]
fn the_pixel_is_the_mean_of_its_samples() {
    common::assert_checkpoint("lesson8", "the_pixel_is_the_mean_of_its_samples");
}

#[test]
fn supersampled_coverage_approaches_the_triangle_area() {
    common::assert_checkpoint("lesson8", "supersampled_coverage_approaches_the_triangle_area");
}

#[test]
fn msaa_shades_once_per_pixel_and_triangle() {
    common::assert_checkpoint("lesson8", "msaa_shades_once_per_pixel_and_triangle");
}

#[test]
fn msaa_equals_ssaa_for_flat_colours_but_not_for_stripes() {
    common::assert_checkpoint("lesson8", "msaa_equals_ssaa_for_flat_colours_but_not_for_stripes");
}

#[test]
fn a_depth_per_sample_leaves_no_black_edge() {
    common::assert_checkpoint("lesson8", "a_depth_per_sample_leaves_no_black_edge");
}

#[test]
fn every_checkpoint_has_a_test() {
    common::assert_every_checkpoint_is_tested("lesson8", include_str!("lesson8.rs"));
}

#[test]
fn every_formula_converts_to_mathml() {
    let lesson = lessons::find("lesson8").unwrap();
    for f in lesson.explanation().formulas {
        let m = latex2mathml::latex_to_mathml(f.tex, latex2mathml::DisplayStyle::Block)
            .unwrap_or_else(|e| panic!("({}) does not convert: {e}", f.tag));
        assert!(!m.contains("PARSE ERROR"), "({}) converts with an error: {m}", f.tag);
    }
}

#[test]
fn every_formula_tag_sits_on_a_comment_line_above_its_code() {
    // The sampler is the stage: its tags are on `//` lines (not `///` docs) of src/antialias.rs.
    let code = include_str!("../src/antialias.rs");
    let lesson = lessons::find("lesson8").unwrap();
    for f in lesson.explanation().formulas {
        let tag = format!("({})", f.tag);
        let tagged = code.lines().any(|l| {
            let l = l.trim_start();
            l.starts_with("//") && !l.starts_with("///") && l.contains(&tag)
        });
        assert!(tagged, "no `//` comment carries the tag {tag} in src/antialias.rs");
    }
}

#[test]
fn the_run_writes_four_figures_with_their_tags() {
    let run = lessons::find("lesson8").unwrap().run(&tutor::RunContext::default()).unwrap();
    let files: Vec<&str> = run.figures.iter().map(|f| f.file.as_str()).collect();
    assert_eq!(
        files,
        ["lesson8_jaggies.png", "lesson8_patterns.png", "lesson8_msaa.png", "lesson8_black_edges.png"]
    );
    for f in &run.figures {
        assert!(f.tags.iter().all(|t| t.starts_with("8.")), "{} has tags {:?}", f.file, f.tags);
    }
    // Shader runs: MSAA about 4× fewer than SSAA with 4 samples on this scene.
    let number = |name: &str| -> f64 {
        run.numbers
            .iter()
            .find(|n| n.name == name)
            .unwrap_or_else(|| panic!("no number {name}"))
            .value
            .parse()
            .unwrap()
    };
    let ratio = number("shader runs, SSAA 4×") / number("shader runs, MSAA 4×");
    assert!((3.5..4.0).contains(&ratio), "SSAA/MSAA shader runs {ratio:.2}");
}

#[test]
fn a_size_too_small_for_the_close_ups_is_refused_with_the_size_to_use() {
    let ctx = tutor::RunContext { size: Some((8, 8)), ..Default::default() };
    let err = lessons::find("lesson8").unwrap().run(&ctx).unwrap_err().to_string();
    assert!(err.contains("16×16") && err.contains("--size"), "{err}");
}

#[test]
fn odd_sizes_run() {
    for size in [(16, 16), (97, 61), (203, 150)] {
        let ctx = tutor::RunContext { size: Some(size), ..Default::default() };
        let run = lessons::find("lesson8").unwrap().run(&ctx).unwrap();
        assert_eq!(run.figures.len(), 4, "{size:?}");
    }
}

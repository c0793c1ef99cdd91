//! Lesson 3's checkpoints (the same functions `tutor check lesson3` runs), its golden images,
//! and that its formulas reach the page and the code.

mod common;

use image::DynamicImage;
use tutor::lesson::assets_dir;
use tutor::lessons::lesson3_interpolation::scene::{ground_quad, render, with_sky, PlaneScene};
use tutor::{Interpolation, Texture};

#[test]
fn perspective_correct_uv_matches_the_ray_plane_value() {
    common::assert_checkpoint("lesson3", "perspective_correct_uv_matches_the_ray_plane_value");
}

#[test]
fn naive_uv_is_off_on_the_grazing_plane() {
    common::assert_checkpoint("lesson3", "naive_uv_is_off_on_the_grazing_plane");
}

#[test]
fn interpolated_depth_matches_the_exact_view_depth() {
    common::assert_checkpoint("lesson3", "interpolated_depth_matches_the_exact_view_depth");
}

#[test]
fn ndc_depth_with_screen_weights_is_exact() {
    common::assert_checkpoint("lesson3", "ndc_depth_with_screen_weights_is_exact");
}

#[test]
fn both_modes_agree_under_an_orthographic_camera() {
    common::assert_checkpoint("lesson3", "both_modes_agree_under_an_orthographic_camera");
}

#[test]
fn corrected_weights_sum_to_one() {
    common::assert_checkpoint("lesson3", "corrected_weights_sum_to_one");
}

#[test]
fn at_the_vertices_both_modes_give_the_vertex_values() {
    common::assert_checkpoint("lesson3", "at_the_vertices_both_modes_give_the_vertex_values");
}

#[test]
fn draw_interpolates_with_the_mode_it_is_given() {
    common::assert_checkpoint("lesson3", "draw_interpolates_with_the_mode_it_is_given");
}

#[test]
fn one_over_w_is_affine_on_screen_but_w_is_not() {
    common::assert_checkpoint("lesson3", "one_over_w_is_affine_on_screen_but_w_is_not");
}

#[test]
fn corrected_view_position_lies_on_the_pixel_ray() {
    common::assert_checkpoint("lesson3", "corrected_view_position_lies_on_the_pixel_ray");
}

#[test]
fn one_over_w_from_the_plane_equation_equals_the_interpolated_one() {
    common::assert_checkpoint("lesson3", "one_over_w_from_the_plane_equation_equals_the_interpolated_one");
}

#[test]
fn the_swapped_depth_formula_pairs_alpha_with_the_wrong_vertex() {
    common::assert_checkpoint("lesson3", "the_swapped_depth_formula_pairs_alpha_with_the_wrong_vertex");
}

#[test]
fn every_checkpoint_has_a_test() {
    common::assert_every_checkpoint_is_tested("lesson3", include_str!("lesson3.rs"));
}

/// The grazing checker quad at 160×120 with `mode`, as the rasterizer writes it (no overlays).
fn checker_plane(mode: Interpolation) -> image::RgbaImage {
    let texture = Texture::load(&assets_dir().join("checker.png")).expect("assets/checker.png");
    let scene = PlaneScene::grazing(ground_quad(), 160, 120);
    DynamicImage::ImageRgb8(with_sky(&render(&scene, Some(&texture), mode))).to_rgba8()
}

#[test]
fn grazing_checker_plane_with_perspective_correct_uv_matches_its_golden_image() {
    common::assert_golden(
        "lesson3_checker_plane_correct",
        &checker_plane(Interpolation::PerspectiveCorrect),
        8,
        0.005,
    );
}

#[test]
fn grazing_checker_plane_with_naive_uv_matches_its_golden_image() {
    common::assert_golden("lesson3_checker_plane_naive", &checker_plane(Interpolation::Naive), 8, 0.005);
}

#[test]
fn every_formula_converts_to_mathml() {
    let lesson = tutor::lessons::find("lesson3").unwrap();
    for f in lesson.explanation().formulas {
        let m = latex2mathml::latex_to_mathml(f.tex, latex2mathml::DisplayStyle::Block);
        assert!(m.is_ok(), "({}) {} does not convert: {:?}", f.tag, f.tex, m.err());
    }
}

#[test]
fn every_formula_tag_appears_above_a_line_of_the_lesson_code() {
    let code = [
        include_str!("../lessons/lesson3_interpolation/mod.rs"),
        include_str!("../lessons/lesson3_interpolation/scene.rs"),
        include_str!("../lessons/lesson3_interpolation/model.rs"),
        include_str!("../lessons/lesson3_interpolation/lines.rs"),
        include_str!("../lessons/lesson3_interpolation/checks.rs"),
    ]
    .concat();
    let lesson = tutor::lessons::find("lesson3").unwrap();
    for f in lesson.explanation().formulas {
        let tag = format!("// ({})", f.tag);
        assert!(code.contains(&tag), "no `{tag}` comment in lessons/lesson3_interpolation/");
    }
}

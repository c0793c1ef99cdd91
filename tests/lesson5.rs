//! Lesson 5, texture mapping: every checkpoint of `tutor check lesson5` as a test of the same
//! name, the formulas' LaTeX and tags, and a golden image of the textured sphere.

mod common;

use tutor::lesson::assets_dir;
use tutor::lessons::lesson5_texture::{render_textured, DEFAULT_MODEL, DEFAULT_TEXTURE};
use tutor::{lessons, Filter, Mesh, Texture};

#[test]
fn a_known_texel_has_its_colour() {
    common::assert_checkpoint("lesson5", "a_known_texel_has_its_colour");
}

#[test]
fn v_is_flipped_row_is_one_minus_v_times_h() {
    common::assert_checkpoint("lesson5", "v_is_flipped_row_is_one_minus_v_times_h");
}

#[test]
fn uv_is_clamped_at_the_edges() {
    common::assert_checkpoint("lesson5", "uv_is_clamped_at_the_edges");
}

#[test]
fn bilinear_weights_at_texel_centres_and_corners() {
    common::assert_checkpoint("lesson5", "bilinear_weights_at_texel_centres_and_corners");
}

#[test]
fn bilinear_is_the_weighted_mean_of_four_texels() {
    common::assert_checkpoint("lesson5", "bilinear_is_the_weighted_mean_of_four_texels");
}

#[test]
fn nearest_and_bilinear_agree_at_texel_centres() {
    common::assert_checkpoint("lesson5", "nearest_and_bilinear_agree_at_texel_centres");
}

#[test]
fn the_blue_texel_of_uv_0_0_lands_bottom_left_in_the_image() {
    common::assert_checkpoint("lesson5", "the_blue_texel_of_uv_0_0_lands_bottom_left_in_the_image");
}

#[test]
fn the_render_reads_the_texture_at_perspective_correct_uv() {
    common::assert_checkpoint("lesson5", "the_render_reads_the_texture_at_perspective_correct_uv");
}

#[test]
fn kd_from_the_texture_changes_only_the_diffuse_term() {
    common::assert_checkpoint("lesson5", "kd_from_the_texture_changes_only_the_diffuse_term");
}

#[test]
fn the_course_get_color_reads_the_next_row_or_outside_the_image() {
    common::assert_checkpoint("lesson5", "the_course_get_color_reads_the_next_row_or_outside_the_image");
}

#[test]
fn each_mip_level_is_the_mean_of_two_by_two_texels() {
    common::assert_checkpoint("lesson5", "each_mip_level_is_the_mean_of_two_by_two_texels");
}

#[test]
fn a_quad_shrunk_four_times_reads_level_two() {
    common::assert_checkpoint("lesson5", "a_quad_shrunk_four_times_reads_level_two");
}

#[test]
fn trilinear_blends_the_two_levels_around_d() {
    common::assert_checkpoint("lesson5", "trilinear_blends_the_two_levels_around_d");
}

#[test]
fn the_level_on_the_ground_plane_matches_the_ray_cast_footprint() {
    common::assert_checkpoint("lesson5", "the_level_on_the_ground_plane_matches_the_ray_cast_footprint");
}

#[test]
fn trilinear_turns_the_far_checker_grey() {
    common::assert_checkpoint("lesson5", "trilinear_turns_the_far_checker_grey");
}

#[test]
fn every_checkpoint_has_a_test() {
    common::assert_every_checkpoint_is_tested("lesson5", include_str!("lesson5.rs"));
}

#[test]
fn every_formula_converts_to_mathml() {
    let lesson = lessons::find("lesson5").unwrap();
    for f in lesson.explanation().formulas {
        let m = latex2mathml::latex_to_mathml(f.tex, latex2mathml::DisplayStyle::Block)
            .unwrap_or_else(|e| panic!("({}) does not convert: {e}", f.tag));
        assert!(!m.contains("PARSE ERROR"), "({}) converts with an error: {m}", f.tag);
    }
}

#[test]
fn every_formula_tag_sits_above_its_code() {
    let code = [
        include_str!("../src/texture.rs"),
        include_str!("../src/mipmap.rs"),
        include_str!("../lessons/lesson5_texture/scene.rs"),
    ]
    .join("\n");
    let lesson = lessons::find("lesson5").unwrap();
    for f in lesson.explanation().formulas {
        let tag = format!("({})", f.tag);
        let tagged = code.lines().any(|l| {
            let l = l.trim_start();
            (l.starts_with("//") || l.starts_with("///")) && l.contains(&tag)
        });
        assert!(
            tagged,
            "no comment carries the tag {tag} in src/texture.rs, src/mipmap.rs or the lesson's scene.rs"
        );
    }
}

#[test]
fn a_model_without_uvs_is_refused_with_a_clear_message() {
    let path = std::env::temp_dir().join("tutor_lesson5_no_uvs.obj");
    std::fs::write(&path, "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n").unwrap();
    let ctx = tutor::RunContext { model: Some(path.clone()), ..Default::default() };
    let err = lessons::find("lesson5").unwrap().run(&ctx).unwrap_err().to_string();
    assert!(err.contains("texture coordinates") && err.contains(path.to_str().unwrap()), "{err}");
}

#[test]
fn the_textured_sphere_matches_its_golden_image() {
    let mesh = Mesh::load(&assets_dir().join(DEFAULT_MODEL)).unwrap();
    let texture = Texture::load(&assets_dir().join(DEFAULT_TEXTURE)).unwrap();
    let fb = render_textured(&mesh, &texture, (128, 128), Filter::Bilinear);
    // Numbers beside the picture: the sphere covers the middle and not the corners.
    assert!(fb.covered(64, 64) && !fb.covered(2, 2), "the sphere is not centred");
    // A unit sphere 3 away subtends asin(1/3); its outline has NDC radius tan(asin(1/3))/tan(22.5°),
    // 0.854, so it covers π·0.854²/4 = 0.572 of the square image (the 48×24 facets a little less).
    let covered = fb.covered_count() as f64 / (128.0 * 128.0);
    let r_ndc = (1.0f64 / 3.0).asin().tan() / 22.5f64.to_radians().tan();
    let expected = std::f64::consts::PI * r_ndc * r_ndc / 4.0;
    assert!(
        (covered - expected).abs() < 0.01,
        "the sphere covers {covered:.4} of the image, expected {expected:.4}"
    );
    let rgba = image::DynamicImage::ImageRgb8(fb.to_image()).to_rgba8();
    common::assert_golden("lesson5_textured_sphere", &rgba, 3, 0.005);
}

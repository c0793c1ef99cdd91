//! Lesson 4, the Blinn-Phong terms: the same checkpoints `tutor check lesson4` runs, the
//! formulas' LaTeX and tags, and a golden image of the shaded sphere.

mod common;

use tutor::lessons::lesson4_blinn_phong::{sum_image, Scene};

#[test]
fn terms_match_hand_computed_values_at_probe_points() {
    common::assert_checkpoint("lesson4", "terms_match_hand_computed_values_at_probe_points");
}

#[test]
fn light_behind_the_surface_gives_no_diffuse_or_specular() {
    common::assert_checkpoint("lesson4", "light_behind_the_surface_gives_no_diffuse_or_specular");
}

#[test]
fn specular_peaks_where_n_equals_h() {
    common::assert_checkpoint("lesson4", "specular_peaks_where_n_equals_h");
}

#[test]
fn intensity_falls_off_as_one_over_r_squared() {
    common::assert_checkpoint("lesson4", "intensity_falls_off_as_one_over_r_squared");
}

#[test]
fn ambient_is_independent_of_the_light_direction() {
    common::assert_checkpoint("lesson4", "ambient_is_independent_of_the_light_direction");
}

#[test]
fn half_vector_is_unit_and_halfway_between_l_and_v() {
    common::assert_checkpoint("lesson4", "half_vector_is_unit_and_halfway_between_l_and_v");
}

#[test]
fn the_course_adds_the_ambient_once_per_light() {
    common::assert_checkpoint("lesson4", "the_course_adds_the_ambient_once_per_light");
}

#[test]
fn gouraud_loses_the_highlight_between_the_vertices() {
    common::assert_checkpoint("lesson4", "gouraud_loses_the_highlight_between_the_vertices");
}

#[test]
fn rendered_sphere_matches_the_formulas_on_the_true_sphere() {
    common::assert_checkpoint("lesson4", "rendered_sphere_matches_the_formulas_on_the_true_sphere");
}

#[test]
fn every_checkpoint_has_a_test() {
    common::assert_every_checkpoint_is_tested("lesson4", include_str!("lesson4.rs"));
}

#[test]
fn every_formula_converts_to_mathml_and_is_tagged_in_the_shading_code() {
    let lesson = tutor::lessons::find("lesson4").unwrap();
    // The terms are the stages' reference bodies; the half vector is in the shading code; the
    // frequencies are the lesson's.
    let shading = [
        include_str!("../src/shading.rs"),
        include_str!("../src/stages.rs"),
        include_str!("../lessons/lesson4_blinn_phong/frequencies.rs"),
    ]
    .join("\n");
    for f in lesson.explanation().formulas {
        let m = latex2mathml::latex_to_mathml(f.tex, latex2mathml::DisplayStyle::Block)
            .unwrap_or_else(|e| panic!("({}) {} does not convert: {e}", f.tag, f.tex));
        assert!(!m.contains('\\'), "({}) left a raw LaTeX command in the MathML: {m}", f.tag);
        assert!(
            shading.contains(&format!("// ({})", f.tag)),
            "({}) has no `// ({})` line in src/shading.rs, src/stages.rs or the lesson's frequencies.rs",
            f.tag,
            f.tag
        );
    }
}

#[test]
fn the_sphere_lies_in_the_course_scene_without_refitting() {
    let mesh = tutor::Mesh::load(&tutor::lesson::assets_dir().join("sphere.obj")).unwrap();
    let scene = Scene::course(mesh, (64, 64));
    let (centre, radius) = scene.bounds_view();
    assert!(!scene.fitted, "the unit sphere is used as it is");
    assert!((centre - glam::Vec3::new(0.0, 0.0, -10.0)).length() < 1e-3, "centre {centre}");
    assert!((radius - 2.5).abs() < 1e-3, "radius {radius}");
}

#[test]
fn shaded_sphere_matches_the_golden_image() {
    let mesh = tutor::Mesh::load(&tutor::lesson::assets_dir().join("sphere.obj")).unwrap();
    let img = sum_image(mesh, (128, 128));
    common::assert_golden("lesson4_sphere_sum_128", &img, 3, 0.002);
}

//! Lesson 7, displacement mapping: every checkpoint that `tutor check lesson7` runs, the
//! formulas' LaTeX and tags, and one golden image of the truly displaced sphere.

mod common;
#[path = "common/products.rs"]
mod products;

use tutor::lessons::lesson7_displacement::golden_image;
use tutor::Lesson;

#[test]
fn zero_height_map_changes_nothing() {
    common::assert_checkpoint("lesson7", "zero_height_map_changes_nothing");
}

#[test]
fn shading_point_moves_along_n_by_kn_times_h() {
    common::assert_checkpoint("lesson7", "shading_point_moves_along_n_by_kn_times_h");
}

#[test]
fn displacement_uses_the_unperturbed_normal() {
    common::assert_checkpoint("lesson7", "displacement_uses_the_unperturbed_normal");
}

#[test]
fn displaced_vertices_move_by_exactly_kn_h_along_their_normals() {
    common::assert_checkpoint("lesson7", "displaced_vertices_move_by_exactly_kn_h_along_their_normals");
}

#[test]
fn subdivision_keeps_the_mesh_watertight() {
    common::assert_checkpoint("lesson7", "subdivision_keeps_the_mesh_watertight");
}

#[test]
fn midpoints_have_unit_normals_and_averaged_uvs() {
    common::assert_checkpoint("lesson7", "midpoints_have_unit_normals_and_averaged_uvs");
}

#[test]
fn subdivision_alone_keeps_the_silhouette() {
    common::assert_checkpoint("lesson7", "subdivision_alone_keeps_the_silhouette");
}

#[test]
fn shader_keeps_the_silhouette_but_true_displacement_changes_it() {
    common::assert_checkpoint("lesson7", "shader_keeps_the_silhouette_but_true_displacement_changes_it");
}

#[test]
fn seam_copies_move_together_so_no_crack_opens() {
    common::assert_checkpoint("lesson7", "seam_copies_move_together_so_no_crack_opens");
}

#[test]
fn course_constants_reproduce_the_games101_displacement_shader() {
    common::assert_checkpoint("lesson7", "course_constants_reproduce_the_games101_displacement_shader");
}

#[test]
fn bump_normal_matches_the_truly_displaced_surface() {
    common::assert_checkpoint("lesson7", "bump_normal_matches_the_truly_displaced_surface");
}

#[test]
fn every_checkpoint_has_a_test() {
    common::assert_every_checkpoint_is_tested("lesson7", include_str!("lesson7.rs"));
}

#[test]
fn every_formula_converts_to_mathml() {
    for f in tutor::lessons::lesson7_displacement::Displacement.explanation().formulas {
        let m = latex2mathml::latex_to_mathml(f.tex, latex2mathml::DisplayStyle::Block);
        assert!(m.is_ok(), "({}) does not convert: {:?}\n  {}", f.tag, m.err(), f.tex);
        let m = m.unwrap();
        assert!(
            !m.contains("merror") && !m.contains("PARSE ERROR"),
            "({}) converts with an error: {}\n  {m}",
            f.tag,
            f.tex
        );
    }
}

#[test]
fn every_formula_tag_sits_above_its_code() {
    let code =
        [include_str!("../lessons/lesson7_displacement/shade.rs"), include_str!("../src/subdivide.rs")]
            .concat();
    for f in tutor::lessons::lesson7_displacement::Displacement.explanation().formulas {
        assert!(
            code.contains(&format!("// ({})", f.tag)),
            "no `// ({})` comment in the lesson's code",
            f.tag
        );
    }
}

#[test]
fn truly_displaced_sphere_matches_its_golden_image() {
    let img = image::DynamicImage::ImageRgb8(golden_image(128).expect("the assets load")).to_rgba8();
    common::assert_golden("lesson7_displaced_sphere", &img, 8, 0.005);
}

/// Every product and count lesson 7 prints recomputes from its printed digits: the level
/// table's V + E, 2·E + 3·T and 4·T, kn = 0.08·R in model and view units, the largest move
/// kn·h_max, the covered pixels before + gained − lost.
#[test]
fn lesson7_printed_arithmetic_recomputes_from_the_printed_digits() {
    let ctx = tutor::lesson::RunContext { size: Some((97, 61)), ..Default::default() };
    let run = tutor::lessons::find("lesson7").unwrap().run(&ctx).expect("lesson 7 runs");
    let texts = products::texts(&run);
    let n = products::assert_products_recompute("lesson7", &texts);
    assert!(n >= 12, "only {n} equations found in lesson 7's text");
    let table = &run.blocks[0].body;
    assert!(table.contains("2·3430 + 3·2208 = 13484") && table.contains("4·2208 = 8832"), "{table}");
}

/// In Chinese the explanation and the checkpoints come from i18n/zh/lesson7.ftl, with the
/// glossary's terms, while the formulas stay as they are.
#[test]
fn explanation_and_checkpoints_read_in_chinese_with_the_formulas_unchanged() {
    let explain = common::tutor_in_chinese(&["explain", "lesson7"]);
    assert!(explain.starts_with("第 7 课：位移贴图"), "{explain}");
    for text in ["p' = p + kn·n·h(u, v)", "V' = V + E,  T' = 4T", "高度图", "凹凸贴图", "着色器", "图 1："]
    {
        assert!(explain.contains(text), "explain lesson7 in Chinese lacks {text}:\n{explain}");
    }
    assert!(
        !explain.contains("Midpoint subdivision: one new vertex"),
        "an English meaning is left:\n{explain}"
    );
    let check = common::tutor_in_chinese(&["check", "lesson7"]);
    assert!(check.contains("(7.4) 中点位于平的三角形上：覆盖不变"), "{check}");
    assert!(!check.contains("midpoints lie on the flat triangles"), "{check}");
}

/// The contents page's line for the lesson is a message of its own (a Chinese summary has no
/// ". " to cut at); in English it is still the summary's first sentence, up to a colon.
#[test]
fn the_line_in_the_contents_is_the_english_summary_s_first_clause() {
    let lesson = tutor::lessons::find("lesson7").unwrap();
    assert_eq!(lesson.in_one_line(), tutor::lesson::first_clause(&lesson.explanation().summary));
}

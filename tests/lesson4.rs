//! Lesson 4, the Blinn-Phong terms: the same checkpoints `tutor check lesson4` runs, the
//! formulas' LaTeX and tags, and a golden image of the shaded sphere.

mod common;
#[path = "common/products.rs"]
mod products;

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

/// The checker itself: the old lesson 2 figure's "0.020·(171 − 241) = −1.386" is caught, the
/// right value passes, and RGB triples are recomputed channel by channel.
#[test]
fn the_arithmetic_checker_catches_a_wrong_product() {
    let wrong = products::checks("E = 0.020·(171 − 241) = −1.386");
    assert_eq!(wrong.len(), 1, "{wrong:?}");
    assert!(!wrong[0].ok && (wrong[0].recomputed[0] + 1.4).abs() < 1e-9);
    assert!(products::checks("E = 0.020·(171 − 241) = −1.400").iter().all(|c| c.ok));
    let rgb = products::checks("Ld = (0.580, 0.475, 0.361)·0.32834·0.87840 = (0.167, 0.137, 0.104)");
    assert!(rgb.len() == 1 && rgb[0].ok, "{rgb:?}");
    let rgb = products::checks("Ld = (0.580, 0.475, 0.361)·0.32834·0.87840 = (0.167, 0.139, 0.104)");
    assert!(rgb.len() == 1 && !rgb[0].ok, "{rgb:?}");
    assert!(products::checks("×1.98 = 1/0.505").iter().all(|c| c.ok));
    assert!(!products::checks("×1.94 = 1/0.505").iter().all(|c| c.ok));
}

/// A display scale ×k is 1 over the printed peak, so "×k = 1/peak" recomputes for every peak.
#[test]
fn display_scale_is_one_over_the_printed_peak() {
    use tutor::lessons::shown::Scale;
    let s = Scale::of(0.504_97);
    assert_eq!((s.peak.text.as_str(), s.k.text.as_str()), ("0.505", "1.98"));
    assert_eq!(s.text(), "×1.98 = 1/0.505");
    let mut peak = 0.0011f32;
    while peak < 500.0 {
        let s = Scale::of(peak);
        assert_eq!(s.k.text, tutor::figure::format_number(1.0 / s.peak.value), "peak {peak}");
        assert!(products::checks(&s.text()).iter().all(|c| c.ok), "{}", s.text());
        peak *= 1.0137;
    }
}

/// Every product lesson 4 prints, in its text and on the probe figure's numbers panel,
/// recomputes from the printed digits: "Ld = kd·(I/r²)·max(0, n·l) = 0.580·0.3283·0.8784 =
/// 0.167", "(n·h)^p = 0.99394^150 = 0.4018", the sums of the terms.
#[test]
fn lesson4_printed_arithmetic_recomputes_from_the_printed_digits() {
    use tutor::lesson::RunContext;
    use tutor::lessons::lesson4_blinn_phong::{probe_lines, scene::choose_probe};
    for size in [(400, 400), (97, 61)] {
        let ctx = RunContext { size: Some(size), ..RunContext::default() };
        let run = tutor::lessons::find("lesson4").unwrap().run(&ctx).expect("lesson 4 runs");
        let mut texts = products::texts(&run);
        let mesh = tutor::Mesh::load(&ctx.assets.join("sphere.obj")).unwrap();
        let scene = Scene::course(mesh, size);
        let g = scene.render();
        let probe = choose_probe(&scene, &g).expect("the sphere covers a pixel");
        let lines: Vec<String> = probe_lines(&scene, &probe).into_iter().map(|(l, _)| l).collect();
        assert!(lines.iter().any(|l| l.starts_with("(4.2) Ld = kd·(I/r²)·max(0, n·l) = ")), "{lines:?}");
        texts.extend(lines);
        let n = products::assert_products_recompute(&format!("lesson4 at {size:?}"), &texts);
        assert!(n >= 20, "only {n} equations found in lesson 4's text at {size:?}");
    }
}

/// In Chinese the explanation and the checkpoints come from i18n/zh/lesson4.ftl, with the
/// glossary's terms, while the formulas stay as they are.
#[test]
fn explanation_and_checkpoints_read_in_chinese_with_the_formulas_unchanged() {
    let explain = common::tutor_in_chinese(&["explain", "lesson4"]);
    assert!(explain.starts_with("第 4 课：Blinn-Phong 模型的各项"), "{explain}");
    for text in
        ["Ls = ks·(I/r²)·max(0, n·h)^p", "h = (l + v)/|l + v|", "半程向量", "环境光", "漫反射", "高光"]
    {
        assert!(explain.contains(text), "explain lesson4 in Chinese lacks {text}:\n{explain}");
    }
    assert!(!explain.contains("The half vector, halfway"), "an English meaning is left:\n{explain}");
    let check = common::tutor_in_chinese(&["check", "lesson4"]);
    assert!(check.contains("三个点上的 La、Ld、Ls 等于手算写出的结果"), "{check}");
    assert!(!check.contains("equal the arithmetic written out by hand"), "{check}");
}

/// The contents page's line for the lesson is a message of its own (a Chinese summary has no
/// ". " to cut at); in English it is still the summary's first sentence, up to a colon.
#[test]
fn the_line_in_the_contents_is_the_english_summary_s_first_clause() {
    let lesson = tutor::lessons::find("lesson4").unwrap();
    assert_eq!(lesson.in_one_line(), tutor::lesson::first_clause(&lesson.explanation().summary));
}

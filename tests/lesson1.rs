//! Lesson 1: MVP transforms and the viewport matrix. Each checkpoint is the same function that
//! `tutor check lesson1` runs; the golden image pins down one rasterized frame of the chain.

mod common;
#[path = "common/products.rs"]
mod products;

use glam::Vec3;
use tutor::lesson::{Lesson, RunContext};
use tutor::lessons::lesson1_transforms::scene::{Projection, Scene};
use tutor::lessons::lesson1_transforms::Transforms;
use tutor::viewport::image_row;
use tutor::Mesh;

#[test]
fn look_at_puts_the_eye_at_the_origin_looking_down_minus_z() {
    common::assert_checkpoint("lesson1", "look_at_puts_the_eye_at_the_origin_looking_down_minus_z");
}

#[test]
fn a_vertex_lands_on_the_near_plane_at_its_ndc_times_t() {
    common::assert_checkpoint("lesson1", "a_vertex_lands_on_the_near_plane_at_its_ndc_times_t");
}

#[test]
fn normal_matrix_keeps_normals_perpendicular_under_non_uniform_scale() {
    common::assert_checkpoint("lesson1", "normal_matrix_keeps_normals_perpendicular_under_non_uniform_scale");
}

#[test]
fn orthographic_maps_the_box_corners_onto_the_cube() {
    common::assert_checkpoint("lesson1", "orthographic_maps_the_box_corners_onto_the_cube");
}

#[test]
fn squish_keeps_near_and_far_planes_and_pushes_the_middle_back() {
    common::assert_checkpoint("lesson1", "squish_keeps_near_and_far_planes_and_pushes_the_middle_back");
}

#[test]
fn persp_to_ortho_then_ortho_equals_the_closed_form() {
    common::assert_checkpoint("lesson1", "persp_to_ortho_then_ortho_equals_the_closed_form");
}

#[test]
fn perspective_maps_near_and_far_corners_onto_the_cube() {
    common::assert_checkpoint("lesson1", "perspective_maps_near_and_far_corners_onto_the_cube");
}

#[test]
fn points_inside_the_frustum_land_inside_the_cube() {
    common::assert_checkpoint("lesson1", "points_inside_the_frustum_land_inside_the_cube");
}

#[test]
fn viewport_matrix_is_the_seeds() {
    common::assert_checkpoint("lesson1", "viewport_matrix_is_the_seeds");
}

#[test]
fn lessons_chain_agrees_with_the_rasterizers_vertex_stage() {
    common::assert_checkpoint("lesson1", "lessons_chain_agrees_with_the_rasterizers_vertex_stage");
}

#[test]
fn model_up_is_up_in_the_image() {
    common::assert_checkpoint("lesson1", "model_up_is_up_in_the_image");
}

#[test]
fn lecture_perspective_is_the_tutors_with_ndc_z_flipped() {
    common::assert_checkpoint("lesson1", "lecture_perspective_is_the_tutors_with_ndc_z_flipped");
}

#[test]
fn every_checkpoint_has_a_test() {
    common::assert_every_checkpoint_is_tested("lesson1", include_str!("lesson1.rs"));
}

fn torus_scene(size: (u32, u32)) -> Scene {
    let mesh = Mesh::load(&RunContext::default().assets.join("torus.obj")).expect("assets/torus.obj loads");
    Scene::new(mesh, size)
}

/// The golden frame: the torus through the lesson's whole chain at 128×128, shaded by the
/// view-space normal, no overlays. Paired with exact numbers of the same frame.
#[test]
fn torus_frame_matches_the_golden_image() {
    let scene = torus_scene((128, 128));
    let fb = scene.render(Projection::Perspective);
    let rgba = image::DynamicImage::ImageRgb8(fb.to_image()).to_rgba8();
    common::assert_golden("lesson1_torus_128", &rgba, 3, 0.002);

    // The camera looks at the model origin, so it lands on the image centre, pixel corner (64, 64).
    let origin = scene.follow(Vec3::ZERO, &scene.matrices).p_screen;
    assert!((origin.x - 64.0).abs() < 1e-4 && (origin.y - 64.0).abs() < 1e-4, "model origin at {origin}");
    // The torus is symmetric about x = 0 and the camera sits in the y–z plane: covered columns
    // are symmetric about the centre, first + last = 127.
    let covered: Vec<(u32, u32)> =
        (0..128).flat_map(|y| (0..128).map(move |x| (x, y))).filter(|&(x, y)| fb.covered(x, y)).collect();
    let (min_x, max_x) = covered.iter().fold((u32::MAX, 0), |(lo, hi), &(x, _)| (lo.min(x), hi.max(x)));
    assert_eq!(min_x + max_x, 127, "covered columns {min_x}..={max_x} are not symmetric");
    // The top of the ring (largest screen y) is in a smaller image row than its bottom.
    let (min_y, max_y) = covered.iter().fold((u32::MAX, 0), |(lo, hi), &(_, y)| (lo.min(y), hi.max(y)));
    assert!(image_row(max_y as f32 + 0.5, 128) < image_row(min_y as f32 + 0.5, 128));
    // The line of sight through the origin passes the hole and hits the ring's far inner side.
    assert!(fb.covered(64, 64), "the centre pixel should see the far inner side of the ring");
}

#[test]
fn every_formula_converts_to_mathml() {
    for f in Transforms.explanation().formulas {
        let m = latex2mathml::latex_to_mathml(f.tex, latex2mathml::DisplayStyle::Block)
            .unwrap_or_else(|e| panic!("({}) does not convert: {e}", f.tag));
        assert!(!m.contains('\\'), "({}) left a LaTeX command unconverted: {m}", f.tag);
    }
}

#[test]
fn every_formula_tag_is_implemented_in_the_code() {
    let code = [
        include_str!("../lessons/lesson1_transforms/scene.rs"),
        include_str!("../lessons/lesson1_transforms/figures_depth.rs"),
        include_str!("../src/transform.rs"),
        include_str!("../src/viewport.rs"),
        include_str!("../src/pipeline.rs"),
        include_str!("../src/raster/clip.rs"),
        include_str!("../src/raster/coverage.rs"),
        include_str!("../src/raster/scan.rs"),
        include_str!("../src/raster/draw.rs"),
    ]
    .concat();
    for f in Transforms.explanation().formulas {
        assert!(
            code.contains(&format!("// ({})", f.tag)) || code.contains(&format!("/// ({})", f.tag)),
            "no code is tagged ({})",
            f.tag
        );
    }
}

#[test]
fn run_with_a_tiny_size_gives_every_figure() {
    let ctx = RunContext { size: Some((3, 2)), ..RunContext::default() };
    let run = Transforms.run(&ctx).expect("lesson 1 runs at 3×2");
    assert_eq!(run.figures.len(), 6);
    assert!(run.figures.iter().all(|f| !f.title.is_empty() && !f.caption.is_empty() && !f.tags.is_empty()));
}

#[test]
fn a_missing_model_is_an_error_naming_the_file() {
    let ctx = RunContext { model: Some("/no/such/model.obj".into()), ..RunContext::default() };
    let err = Transforms.run(&ctx).err().expect("a missing model fails").to_string();
    assert!(err.contains("/no/such/model.obj"), "{err}");
}

/// The frustum figure of the default scene: t = 1.5·tan 22.5° = 0.62132, r = t·W/H, and the top
/// vertex's point on the near plane, n·(x, y)/(−z), divided by (r, t), is its NDC x, y.
#[test]
fn frustum_figure_pins_t_r_and_the_projected_vertex() {
    use tutor::lessons::lesson1_transforms::figures_frustum::FrustumSide;
    for (size, aspect) in [((512, 512), 1.0f32), ((97, 61), 97.0 / 61.0)] {
        let scene = torus_scene(size);
        let s = FrustumSide::of(&scene).expect("the torus has a top vertex");
        assert!((s.t - 0.621_320_3).abs() < 1e-5, "t = {}", s.t);
        assert!((s.r - 0.621_320_3 * aspect).abs() < 1e-5, "r = {} at {size:?}", s.r);
        let p = s.vertex.p_view;
        assert!((s.on_near.y - 1.5 * p.y / -p.z).abs() < 1e-6 && (s.on_near.z + 1.5).abs() < 1e-6);
        let ndc = s.ndc_from_near();
        assert!(
            (ndc - s.vertex.p_ndc.truncate()).abs().max_element() < 1e-5,
            "near-plane point / (r, t) = {ndc}, the chain's NDC {}",
            s.vertex.p_ndc
        );
        // The printed numbers: r from the printed t and aspect, y′/t from the printed y′ and t.
        let pr = s.printed();
        assert_eq!(pr.t.text, "0.62132");
        assert!((pr.r.value - pr.t.value * pr.aspect.value).abs() < 0.5e-5);
        assert!(
            (pr.y_ndc.value - s.vertex.p_ndc.y).abs() <= 1e-4,
            "y′/t {} vs NDC y {}",
            pr.y_ndc,
            s.vertex.p_ndc.y
        );
    }
    // The default scene's vertex nearest the upper-right corner, (0.6160, 0.1887, −3.1140) in
    // view space, meets the near plane at y′ = 1.5·0.1887/3.1140 = 0.09090 and x′ =
    // 1.5·0.6160/3.1140 = 0.29672: NDC y 0.09090/0.62132 = 0.1463, x 0.29672/0.62132 = 0.4776.
    let s = FrustumSide::of(&torus_scene((512, 512))).unwrap();
    let pr = s.printed();
    assert_eq!((pr.x.text.as_str(), pr.y.text.as_str(), pr.d.text.as_str()), ("0.6160", "0.1887", "3.1140"));
    assert_eq!((pr.y_near.text.as_str(), pr.y_ndc.text.as_str()), ("0.09090", "0.1463"));
    assert_eq!((pr.x_near.text.as_str(), pr.x_ndc.text.as_str()), ("0.29672", "0.4776"));
}

/// Every product, quotient and sum lesson 1 prints recomputes from its printed digits.
#[test]
fn lesson1_printed_arithmetic_recomputes_from_the_printed_digits() {
    for size in [None, Some((97, 61))] {
        let ctx = RunContext { size, ..RunContext::default() };
        let run = Transforms.run(&ctx).expect("lesson 1 runs");
        let n = products::assert_products_recompute("lesson1", &products::texts(&run));
        assert!(n >= 5, "only {n} equations found in lesson 1's text");
    }
}

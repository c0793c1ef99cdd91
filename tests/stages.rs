//! One pipeline: the reference's fast paths (the vectorized scan, the corrected weights, the
//! closed-form viewport) give the same frames as the readable stage bodies that any other
//! implementation of `Stages` runs, and a stage replaced by a wrong one changes the frame.

use glam::{Vec2, Vec3};
use tutor::games101::{render_with, Frame, Inputs, Shader};
use tutor::stages::{ReadableReference, Stage, StageSet};
use tutor::{Interpolation, Mesh, Reference, Stages, Texture};

fn assets() -> std::path::PathBuf {
    std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("assets")
}

/// The reference's stages, but the coverage and the weights through their readable bodies.
struct ReadableCoverage;

impl Stages for ReadableCoverage {
    fn reference_stages(&self) -> StageSet {
        StageSet::ALL.and(
            [Stage::Inside, Stage::Barycentric, Stage::PerspectiveWeights]
                .into_iter()
                .collect::<StageSet>()
                .complement(),
        )
    }
}

/// The reference's stages, but the course's tangent frame through its readable body: the bump
/// shader then shades one fragment at a time.
struct OneAtATimeBump;

impl Stages for OneAtATimeBump {
    fn reference_stages(&self) -> StageSet {
        StageSet::ALL.and([Stage::Tbn].into_iter().collect::<StageSet>().complement())
    }
}

/// A depth test that keeps the farther fragment.
struct Reversed;

impl Stages for Reversed {
    fn depth_test(&self, z: f32, stored_z: f32) -> bool {
        z > stored_z && stored_z.is_finite() || stored_z == f32::INFINITY
    }
}

fn frames<S: Stages>(stages: &S, shader: Shader, interpolation: Interpolation) -> tutor::Framebuffer {
    let mesh = Mesh::load(&assets().join("sphere.obj")).unwrap();
    let texture = Texture::load(&assets().join("bricks.png")).unwrap();
    let height_map = Texture::load(&assets().join("bricks_height.png")).unwrap();
    let inputs = Inputs { mesh: &mesh, texture: Some(&texture), height_map: Some(&height_map) };
    let frame = Frame { width: 160, height: 120, angle: 30.0, interpolation, ..Frame::default() };
    render_with(stages, shader, inputs, &frame).unwrap().framebuffer
}

/// Colours equal as numbers (−0 = +0), depths and ids equal.
fn assert_same(a: &tutor::Framebuffer, b: &tutor::Framebuffer, what: &str) {
    assert_eq!(a.id, b.id, "{what}: the triangle ids differ");
    let same_depth = a.depth.iter().zip(&b.depth).all(|(x, y)| x == y);
    assert!(same_depth, "{what}: the depths differ");
    let differing = a.color.iter().zip(&b.color).filter(|(x, y)| x != y).count();
    assert_eq!(differing, 0, "{what}: {differing} colours differ");
}

#[test]
fn readable_coverage_and_weights_draw_the_reference_frame_exactly() {
    for shader in Shader::ALL {
        for mode in [Interpolation::Naive, Interpolation::PerspectiveCorrect] {
            let fast = frames(&Reference, shader, mode);
            let readable = frames(&ReadableCoverage, shader, mode);
            assert!(fast.covered_count() > 1500, "only {} pixels covered", fast.covered_count());
            assert_same(&fast, &readable, &format!("{shader:?} {mode:?}"));
        }
    }
}

#[test]
fn bump_four_fragments_at_a_time_is_the_one_at_a_time_frame_to_the_bit() {
    for mode in [Interpolation::Naive, Interpolation::PerspectiveCorrect] {
        let four = frames(&Reference, Shader::Bump, mode);
        let one = frames(&OneAtATimeBump, Shader::Bump, mode);
        assert!(four.covered_count() > 1500, "only {} pixels covered", four.covered_count());
        assert_same(&four, &one, &format!("bump {mode:?}"));
        let bits = |fb: &tutor::Framebuffer| {
            fb.color.iter().map(|c| c.to_array().map(f32::to_bits)).collect::<Vec<_>>()
        };
        assert!(bits(&four) == bits(&one), "bump {mode:?}: the colours' bits differ (a sign of zero?)");
    }
}

#[test]
fn the_readable_viewport_matrix_agrees_with_the_closed_form_to_rounding() {
    let fast = frames(&Reference, Shader::Phong, Interpolation::PerspectiveCorrect);
    let readable = frames(&ReadableReference, Shader::Phong, Interpolation::PerspectiveCorrect);
    let n = fast.id.len();
    let same_id = fast.id.iter().zip(&readable.id).filter(|(a, b)| a == b).count();
    assert!(same_id as f64 >= 0.999 * n as f64, "only {same_id} of {n} pixels have the same triangle");
    let close = fast
        .color
        .iter()
        .zip(&readable.color)
        .filter(|(a, b)| (**a - **b).abs().max_element() < 2e-3)
        .count();
    assert!(close as f64 >= 0.999 * n as f64, "only {close} of {n} pixels are within 2e-3");
}

#[test]
fn a_reversed_depth_test_changes_the_frame() {
    let good = frames(&Reference, Shader::Normal, Interpolation::PerspectiveCorrect);
    let bad = frames(&Reversed, Shader::Normal, Interpolation::PerspectiveCorrect);
    let differing = good.color.iter().zip(&bad.color).filter(|(a, b)| a != b).count();
    assert!(differing > 1000, "only {differing} pixels changed");
}

#[test]
fn default_stage_bodies_give_the_hand_worked_values() {
    let tri = [Vec2::new(1.0, 1.0), Vec2::new(9.0, 2.0), Vec2::new(4.0, 8.0)];
    let p = Vec2::new(5.0, 4.0);
    let b = ReadableReference.barycentric(tri, p);
    assert!((b.element_sum() - 1.0).abs() < 1e-6 && b.min_element() > 0.0);
    assert!(ReadableReference.inside(tri, p));
    // (3.2) by hand: q = (0.2/1, 0.3/2, 0.5/4), over its sum 0.475.
    let w = ReadableReference.perspective_weights(Vec3::new(0.2, 0.3, 0.5), Vec3::new(1.0, 2.0, 4.0));
    assert!((w - Vec3::new(0.2, 0.15, 0.125) / 0.475).abs().max_element() < 1e-6);
    assert_eq!(ReadableReference.texel_index(Vec2::new(0.3, 0.8), 8, 4), (2, 0));
}

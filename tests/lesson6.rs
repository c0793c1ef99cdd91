//! Lesson 6, bump mapping: the checkpoints that `tutor check lesson6` runs, one test each, and
//! a golden image of the bumped normals.

mod common;

use tutor::lessons::lesson6_bump::scene::{normal_image, rasterize, NormalShown, TangentFrame};
use tutor::{Mesh, Texture};

#[test]
fn height_is_the_length_of_rgb_on_the_0_255_scale() {
    common::assert_checkpoint("lesson6", "height_is_the_length_of_rgb_on_the_0_255_scale");
}

#[test]
fn flat_height_map_leaves_the_normal_unchanged() {
    common::assert_checkpoint("lesson6", "flat_height_map_leaves_the_normal_unchanged");
}

#[test]
fn known_slope_gives_a_known_normal() {
    common::assert_checkpoint("lesson6", "known_slope_gives_a_known_normal");
}

#[test]
fn tbn_maps_ln_with_columns_not_rows() {
    common::assert_checkpoint("lesson6", "tbn_maps_ln_with_columns_not_rows");
}

#[test]
fn tbn_columns_are_orthogonal_and_n_has_unit_length() {
    common::assert_checkpoint("lesson6", "tbn_columns_are_orthogonal_and_n_has_unit_length");
}

#[test]
fn course_t_is_not_perpendicular_to_n_off_the_equator() {
    common::assert_checkpoint("lesson6", "course_t_is_not_perpendicular_to_n_off_the_equator");
}

#[test]
fn no_nan_where_x_and_z_are_zero() {
    common::assert_checkpoint("lesson6", "no_nan_where_x_and_z_are_zero");
}

#[test]
fn uv_tangent_points_where_u_grows() {
    common::assert_checkpoint("lesson6", "uv_tangent_points_where_u_grows");
}

#[test]
fn tangent_goes_to_view_space_with_the_model_view_matrix() {
    common::assert_checkpoint("lesson6", "tangent_goes_to_view_space_with_the_model_view_matrix");
}

#[test]
fn bumped_normals_are_finite_unit_vectors_on_the_sphere() {
    common::assert_checkpoint("lesson6", "bumped_normals_are_finite_unit_vectors_on_the_sphere");
}

#[test]
fn every_checkpoint_has_a_test() {
    common::assert_every_checkpoint_is_tested("lesson6", include_str!("lesson6.rs"));
}

/// The sphere's bumped normals in the uv frame as colours (n' + 1)/2, 128×128, no overlays:
/// at most 1% of pixels may differ by more than 8/255 (the bevels are a texel wide, so a
/// rounding change in uv may flip a few of them).
#[test]
fn bumped_sphere_normals_match_the_golden_image() {
    let assets = tutor::lesson::assets_dir();
    let mesh = Mesh::load(&assets.join("sphere.obj")).unwrap();
    let map = Texture::load(&assets.join("bricks_height.png")).unwrap();
    let uvs = mesh.uvs.clone().unwrap();
    let samples = rasterize(&mesh, &uvs, (128, 128));
    let img =
        normal_image(&samples, &map, NormalShown::Bumped(TangentFrame::UvDerivatives), glam::Vec3::ZERO);
    let rgba = image::DynamicImage::ImageRgb8(img).to_rgba8();
    common::assert_golden("lesson6_bumped_normals", &rgba, 8, 0.01);
}

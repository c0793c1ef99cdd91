//! The seed's viewport matrix and the one screen → image row conversion.

use glam::{Mat4, Vec3};

/// (1.6) The viewport matrix: NDC [−1, 1]² → screen [0, W] × [0, H], y up; z is kept.
pub fn viewport(width: u32, height: u32) -> Mat4 {
    let (w, h) = (width as f32, height as f32);
    Mat4::from_cols_array_2d(&[
        [w / 2.0, 0.0, 0.0, 0.0],
        [0.0, h / 2.0, 0.0, 0.0],
        [0.0, 0.0, 1.0, 0.0],
        [w / 2.0, h / 2.0, 0.0, 1.0],
    ])
}

/// Applies the viewport to an NDC point (same as `viewport(w, h).transform_point3(p_ndc)`).
pub fn screen_from_ndc(p_ndc: Vec3, width: u32, height: u32) -> Vec3 {
    Vec3::new((p_ndc.x + 1.0) * 0.5 * width as f32, (p_ndc.y + 1.0) * 0.5 * height as f32, p_ndc.z)
}

/// The image row (top-down, as PNG stores it) of screen y (up): `row = H − 1 − floor(y)`.
/// This is the one place the flip happens.
pub fn image_row(y_screen: f32, height: u32) -> i64 {
    height as i64 - 1 - y_screen.floor() as i64
}

/// The image row of pixel row `j` counted from the bottom.
pub fn image_row_of_pixel(j: u32, height: u32) -> u32 {
    height - 1 - j
}

/// The pixel row counted from the bottom (screen y) of image row `row`: the same flip read
/// the other way, `j = H − 1 − row`.
pub fn pixel_row_of_image_row(row: u32, height: u32) -> u32 {
    image_row_of_pixel(row, height)
}
